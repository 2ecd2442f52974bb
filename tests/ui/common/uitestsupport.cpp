#include "uitestsupport.h"

#include "dv/io/labelfile.h"
#include "dv/io/textgrid.h"
#include "dv/sample/samplecorpus.h"
#include "dv/store/importer.h"
#include "dv/store/project.h"

#include <QDir>
#include <QFile>
#include <QWidget>

#include <filesystem>
#include <map>
#include <stdexcept>

namespace dvtest {

namespace {

std::filesystem::path data(const char *relative)
{
    return std::filesystem::path(DV_TEST_DATA_DIR) / relative;
}

} // namespace

QString makeGridProject(const QTemporaryDir &dir)
{
    const std::filesystem::path root = dir.path().toStdString();
    const auto media = root / "media";
    std::filesystem::create_directories(media);
    std::filesystem::copy_file(data("real/video/grid-id2_vcd_swwp2s.mpg"), media / "swwp2s.mpg");
    std::filesystem::copy_file(data("real/video/grid-bbaf2n.mpg"), media / "bbaf2n.mpg");

    // Words from the GRID alignment; phones by splitting each word into its phones.
    dv::TierSet set = dv::io::readLabelFile(data("real/video/grid-swwp2s.align"), dv::io::LabelFormat::GridAlign);
    const dv::Tier &words = set.tiers[0];
    dv::Tier phones = dv::Tier::intervalTier("phones", words.xmin, words.xmax);
    phones.intervals.clear();
    const std::map<std::string, std::vector<std::string>> lexicon{
        {"sil", {"sil"}},   {"set", {"s", "eh", "t"}}, {"white", {"w", "ay", "t"}}, {"with", {"w", "ih", "th"}},
        {"p", {"p", "iy"}}, {"two", {"t", "uw"}},      {"soon", {"s", "uw", "n"}}};
    for (const dv::Interval &w : words.intervals) {
        const auto &ph = lexicon.at(w.label);
        const double step = (w.end - w.start) / double(ph.size());
        for (std::size_t i = 0; i < ph.size(); ++i) {
            const double s = i == 0 ? w.start : w.start + step * double(i);
            const double e = i + 1 == ph.size() ? w.end : w.start + step * double(i + 1);
            phones.intervals.push_back({s, e, ph[i]});
        }
    }
    set.tiers.push_back(phones);
    dv::io::writeTextGrid(media / "swwp2s.TextGrid", set);

    const auto projectPath = root / "grid.dvproj";
    auto project = dv::Project::create(projectPath);
    const auto plan = dv::planFolderImport(media);
    const auto summary = dv::importSources(*project, plan.sources, {});
    if (summary.imported != 2)
        throw std::runtime_error("test project import failed: " + summary.briefReport());
    return QString::fromStdString(projectPath.string());
}

QString makeSampleProject(const QTemporaryDir &dir, int sentences)
{
    dv::sample::SampleCorpusOptions o;
    o.outDir = std::filesystem::path(dir.path().toStdString()) / "corpus";
    o.sentences = sentences;
    o.speech = dv::sample::SpeechSource::Shipped;
    dv::sample::generateSampleCorpus(o);
    const auto projectPath = std::filesystem::path(dir.path().toStdString()) / "sample.dvproj";
    auto project = dv::Project::create(projectPath);
    dv::ImportOptions io;
    io.synthetic = true;
    const auto summary = dv::importSources(*project, dv::planFolderImport(o.outDir).sources, io);
    if (summary.imported != sentences)
        throw std::runtime_error("sample project import failed: " + summary.briefReport());
    return QString::fromStdString(projectPath.string());
}

std::vector<dv::Shape2d> sampleGroundTruth(const QTemporaryDir &dir, const std::string &name)
{
    const auto csv = std::filesystem::path(dir.path().toStdString()) / "corpus" / (name + ".landmarks.csv");
    std::vector<dv::Shape2d> shapes;
    for (const auto &frame : dv::sample::readLandmarksCsv(csv))
        shapes.emplace_back(frame.begin(), frame.end());
    return shapes;
}

QImage screenshot(QWidget *widget, const QString &name)
{
    const QImage image = widget->grab().toImage();
    const QString dir = qEnvironmentVariable("DV_SCREENSHOT_DIR");
    if (!dir.isEmpty()) {
        QDir().mkpath(dir);
        image.save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
    }
    return image;
}

} // namespace dvtest
