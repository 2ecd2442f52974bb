// dvtool landmarks import | landmarks export | landmarks suggest | aam build | aam modes | track

#include "cli.h"

#include "dv/aam/landmarkscheme.h"
#include "dv/aam/landmarkstore.h"
#include "dv/aam/modepictures.h"
#include "dv/aam/pts.h"
#include "dv/core/error.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/plugin/qtconvert.h"
#include "dv/store/corpusstore.h"
#include "dv/store/project.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>

namespace dvtool {

namespace {

bool positiveInt(Invocation &inv, const QString &option, int fallback, int *value, int *code)
{
    if (!inv.isSet(option)) {
        *value = fallback;
        return true;
    }
    bool ok = false;
    *value = inv.value(option).toInt(&ok);
    if (!ok || *value < 1) {
        *code = inv.usageError(Tr::tr("--%1 needs a positive whole number, not '%2'").arg(option, inv.value(option)));
        return false;
    }
    return true;
}

int runLandmarksImport(Invocation &inv)
{
    int code = 0;
    auto project = openProject(inv, dv::OpenMode::ReadWrite, &code);
    if (!project)
        return code;
    const dv::LandmarkScheme &scheme = dv::LandmarkScheme::lipsAndJaw34();
    try {
        if (inv.isSet(QStringLiteral("ground-truth"))) {
            int frames = 0;
            if (!positiveInt(inv, QStringLiteral("frames"), 30, &frames, &code))
                return code;
            const int n = dv::pipeline::annotateFromGroundTruth(*project, frames, inv.progress());
            inv.endProgress();
            inv.out() << Tr::tr("Annotated %n frame(s) from the sample corpus's ground truth (standing in for a "
                                "person's clicks)", nullptr, n)
                      << Qt::endl;
            return Success;
        }
        QStringList files;
        for (const QString &a : inv.args().mid(1)) {
            if (QFileInfo(a).isDir()) {
                for (const QFileInfo &f : QDir(a).entryInfoList({QStringLiteral("*.pts")}, QDir::Files, QDir::Name))
                    files << f.absoluteFilePath();
            } else {
                files << a;
            }
        }
        if (files.isEmpty())
            return inv.usageError(Tr::tr("give .pts files or a folder of them, or --ground-truth"));
        const bool explicitFrame = inv.isSet(QStringLiteral("utterance")) || inv.isSet(QStringLiteral("frame"));
        if (explicitFrame && files.size() != 1)
            return inv.usageError(Tr::tr("--utterance and --frame apply to one file"));
        static const QRegularExpression named(QStringLiteral("^(.+)_(\\d+)$"));
        int imported = 0;
        for (const QString &file : files) {
            QString utterance = inv.value(QStringLiteral("utterance"));
            qint64 frame = inv.value(QStringLiteral("frame"), QStringLiteral("-1")).toLongLong();
            if (!explicitFrame) {
                const auto m = named.match(QFileInfo(file).completeBaseName());
                if (!m.hasMatch())
                    return inv.fail(Tr::tr("%1: the file name does not give the utterance and frame "
                                           "(UTTERANCE_FRAME.pts); give --utterance and --frame")
                                        .arg(file));
                utterance = m.captured(1);
                frame = m.captured(2).toLongLong();
            }
            const auto id = dv::CorpusStore(*project).findUtterance(dv::toStdString(utterance));
            if (!id)
                return inv.fail(Tr::tr("%1: the project has no utterance '%2'").arg(file, utterance));
            const auto summary = dv::CorpusStore(*project).utteranceSummary(*id);
            if (frame < 0 || frame >= summary->frameCount)
                return inv.fail(Tr::tr("%1: utterance '%2' has no frame %3 (it has %4)")
                                    .arg(file, utterance)
                                    .arg(frame)
                                    .arg(summary->frameCount));
            const dv::Shape2d shape = dv::aam::readPtsForScheme(dv::toPath(file), scheme);
            dv::LandmarkStore(*project).setLandmarks(*id, {frame, scheme.name(), shape, "imported"});
            ++imported;
        }
        inv.out() << Tr::tr("Imported %n landmark file(s)", nullptr, imported) << Qt::endl;
    } catch (const dv::Error &e) {
        return inv.fail(dv::toQString(e.what()));
    } catch (const dv::Cancelled &) {
        return inv.fail(Tr::tr("interrupted"));
    }
    return Success;
}

int runLandmarksExport(Invocation &inv)
{
    int code = 0;
    auto project = openProject(inv, dv::OpenMode::ReadOnly, &code);
    if (!project)
        return code;
    const QString out = inv.value(QStringLiteral("out"));
    if (out.isEmpty())
        return inv.usageError(Tr::tr("--out DIR is required"));
    if (!QDir().mkpath(out))
        return inv.fail(Tr::tr("%1: cannot be created").arg(out));
    int written = 0;
    try {
        for (const dv::UtteranceSummary &u : dv::CorpusStore(*project).utterances()) {
            if (inv.isSet(QStringLiteral("utterance")) && dv::toQString(u.name) != inv.value(QStringLiteral("utterance")))
                continue;
            for (const dv::LandmarkAnnotation &a : dv::LandmarkStore(*project).landmarks(u.id)) {
                const QString file = QStringLiteral("%1/%2_%3.pts").arg(out, dv::toQString(u.name)).arg(a.frame);
                dv::aam::writePts(dv::toPath(file), a.points);
                ++written;
            }
        }
    } catch (const dv::Error &e) {
        return inv.fail(dv::toQString(e.what()));
    }
    inv.out() << Tr::tr("Wrote %n landmark file(s) to %1", nullptr, written).arg(out) << Qt::endl;
    return Success;
}

int runLandmarksSuggest(Invocation &inv)
{
    int code = 0;
    auto project = openProject(inv, dv::OpenMode::ReadOnly, &code);
    if (!project)
        return code;
    int frames = 0;
    if (!positiveInt(inv, QStringLiteral("frames"), 20, &frames, &code))
        return code;
    try {
        const auto suggested = dv::pipeline::suggestFrames(*project, frames, 3, inv.progress());
        inv.endProgress();
        for (const dv::pipeline::FrameRef &f : suggested)
            inv.out() << dv::toQString(dv::CorpusStore(*project).utteranceSummary(f.utterance)->name) << ' ' << f.frame << '\n';
    } catch (const dv::Error &e) {
        return inv.fail(dv::toQString(e.what()));
    }
    return Success;
}

bool fraction(Invocation &inv, const QString &option, double *value, int *code)
{
    if (!inv.isSet(option))
        return true;
    bool ok = false;
    double v = inv.value(option).toDouble(&ok);
    if (ok && v > 1)
        v /= 100.0; // "95" means 95%
    if (!ok || !(v > 0 && v <= 1)) {
        *code = inv.usageError(Tr::tr("--%1 needs a fraction such as 0.95 or 95, not '%2'").arg(option, inv.value(option)));
        return false;
    }
    *value = v;
    return true;
}

int runAamBuild(Invocation &inv)
{
    int code = 0;
    dv::aam::AamBuildOptions o;
    if (!fraction(inv, QStringLiteral("shape-variance"), &o.shapeVariance, &code) ||
        !fraction(inv, QStringLiteral("appearance-variance"), &o.appearanceVariance, &code) ||
        !positiveInt(inv, QStringLiteral("modes"), o.combinedModes, &o.combinedModes, &code) ||
        !positiveInt(inv, QStringLiteral("reference-width"), o.referenceWidth, &o.referenceWidth, &code) ||
        !positiveInt(inv, QStringLiteral("levels"), o.levels, &o.levels, &code))
        return code;
    if (inv.isSet(QStringLiteral("jaw-rim"))) {
        bool ok = false;
        o.jawRim = inv.value(QStringLiteral("jaw-rim")).toDouble(&ok);
        if (!ok)
            return inv.usageError(
                Tr::tr("--jaw-rim needs a number such as 0.35, not '%1'").arg(inv.value(QStringLiteral("jaw-rim"))));
    }
    std::string why;
    if (!o.isValid(&why))
        return inv.usageError(dv::toQString(why));
    dv::pipeline::TrainingData from = dv::pipeline::TrainingData::All;
    if (inv.isSet(QStringLiteral("from")) &&
        !dv::pipeline::parseTrainingData(dv::toStdString(inv.value(QStringLiteral("from"))), &from))
        return inv.usageError(Tr::tr("--from is frames, images or all, not '%1'").arg(inv.value(QStringLiteral("from"))));
    auto project = openProject(inv, dv::OpenMode::ReadWrite, &code);
    if (!project)
        return code;
    try {
        const dv::pipeline::ProjectModel m = dv::pipeline::buildProjectModel(*project, o, inv.progress(), from);
        inv.endProgress();
        inv.out() << Tr::tr("Built model %1: %2").arg(m.id).arg(dv::toQString(m.model.summary())) << Qt::endl;
    } catch (const dv::Error &e) {
        return inv.fail(dv::toQString(e.what()));
    } catch (const dv::Cancelled &) {
        return inv.fail(Tr::tr("interrupted"));
    }
    return Success;
}

QImage toQImage(const dv::Image &img)
{
    return QImage(img.pixels.data(), img.width, img.height, img.width * 3, QImage::Format_RGB888).copy();
}

int runAamModes(Invocation &inv)
{
    int code = 0;
    auto project = openProject(inv, dv::OpenMode::ReadOnly, &code);
    if (!project)
        return code;
    const QString dir = inv.value(QStringLiteral("png"));
    if (dir.isEmpty())
        return inv.usageError(Tr::tr("--png DIR is required"));
    int modes = 0;
    if (!positiveInt(inv, QStringLiteral("modes"), 3, &modes, &code))
        return code;
    if (!QDir().mkpath(dir))
        return inv.fail(Tr::tr("%1: cannot be created").arg(dir));
    try {
        const auto m = dv::pipeline::loadNewestModel(*project);
        if (!m)
            return inv.fail(Tr::tr("the project has no appearance model; build one with 'dvtool aam build'"));
        int written = 0;
        for (dv::aam::ModeKind kind : {dv::aam::ModeKind::Shape, dv::aam::ModeKind::Inner, dv::aam::ModeKind::Face,
                                       dv::aam::ModeKind::Combined}) {
            for (int i = 0; i < std::min(modes, dv::aam::modeCount(m->model, kind)); ++i) {
                const QImage strip = toQImage(dv::aam::modeStrip(m->model, kind, i));
                const QString file =
                    QStringLiteral("%1/%2-mode-%3.png").arg(dir, dv::toQString(dv::aam::modeKindName(kind))).arg(i + 1);
                if (!strip.save(file))
                    return inv.fail(Tr::tr("%1: cannot be written").arg(file));
                ++written;
            }
        }
        inv.out() << Tr::tr("Wrote %n picture(s) of the modes of model %1 to %2", nullptr, written).arg(m->id).arg(dir)
                  << Qt::endl;
    } catch (const dv::Error &e) {
        return inv.fail(dv::toQString(e.what()));
    }
    return Success;
}

int runTrack(Invocation &inv)
{
    int code = 0;
    dv::aam::TrackOptions o;
    if (!positiveInt(inv, QStringLiteral("threads"), 0 + 1, &o.threads, &code))
        return code;
    if (!inv.isSet(QStringLiteral("threads")))
        o.threads = 0;
    auto project = openProject(inv, dv::OpenMode::ReadWrite, &code);
    if (!project)
        return code;
    try {
        const auto m = dv::pipeline::loadNewestModel(*project);
        if (!m)
            return inv.fail(Tr::tr("the project has no appearance model; build one with 'dvtool aam build'"));
        std::vector<std::int64_t> which;
        if (inv.isSet(QStringLiteral("utterance"))) {
            const auto id = dv::CorpusStore(*project).findUtterance(dv::toStdString(inv.value(QStringLiteral("utterance"))));
            if (!id)
                return inv.fail(Tr::tr("the project has no utterance '%1'").arg(inv.value(QStringLiteral("utterance"))));
            which.push_back(*id);
        }
        const dv::aam::TrackSummary s = dv::pipeline::trackProject(*project, *m, which, o, inv.progress());
        inv.endProgress();
        inv.out() << Tr::tr("Tracked with model %1: %2").arg(m->id).arg(dv::toQString(s.briefReport())) << Qt::endl;
        // The synthetic sample corpus knows where the points really are: say how close.
        if (const auto a = dv::pipeline::trackAccuracy(*project, which))
            inv.out() << Tr::tr("Against the sample corpus's ground truth: %1").arg(dv::toQString(a->briefReport()))
                      << Qt::endl;
    } catch (const dv::Error &e) {
        return inv.fail(dv::toQString(e.what()));
    } catch (const dv::Cancelled &) {
        return inv.fail(Tr::tr("interrupted; nothing of this run was stored"));
    }
    return Success;
}

} // namespace

void registerAamCommands(Cli &cli)
{
    cli.add({QStringLiteral("landmarks import"),
             Tr::tr("Import landmark annotations (.pts files, or the sample corpus's ground truth)"),
             QStringLiteral("PROJECT [FILE.pts... | FOLDER]"),
             Tr::tr("Imports landmark files into the project: files named UTTERANCE_FRAME.pts (as 'landmarks export' "
                    "writes them), or one file with --utterance and --frame. Files in the 34-point lips-and-jaw "
                    "scheme are taken as they are; iBUG-68 files (300-W markup) are converted (the lips are "
                    "points 48-67, the jaw is resampled evenly from points 1-15). With --ground-truth, frames of the synthetic sample corpus are annotated from its true "
                    "landmarks instead, spread over utterances and mouth shapes."),
             {{QStringLiteral("utterance"), QChar(), QStringLiteral("NAME"), Tr::tr("The utterance of a single file")},
              {QStringLiteral("frame"), QChar(), QStringLiteral("N"), Tr::tr("The frame of a single file (from 0)")},
              {QStringLiteral("ground-truth"), QChar(), {}, Tr::tr("Annotate sample-corpus frames from their ground truth")},
              {QStringLiteral("frames"), QChar(), QStringLiteral("N"), Tr::tr("How many frames, with --ground-truth (default 30)")}},
             1,
             -1,
             runLandmarksImport});
    cli.add({QStringLiteral("landmarks export"),
             Tr::tr("Export landmark annotations as .pts files"),
             QStringLiteral("PROJECT"),
             Tr::tr("Writes every landmark annotation of the project (or of one utterance) to DIR as "
                    "UTTERANCE_FRAME.pts in the 34-point scheme."),
             {{QStringLiteral("out"), QLatin1Char('o'), QStringLiteral("DIR"), Tr::tr("The folder to write (required)")},
              {QStringLiteral("utterance"), QChar(), QStringLiteral("NAME"), Tr::tr("Only this utterance")}},
             1,
             1,
             runLandmarksExport});
    cli.add({QStringLiteral("landmarks suggest"),
             Tr::tr("Suggest frames to annotate"),
             QStringLiteral("PROJECT"),
             Tr::tr("Lists frames worth annotating by hand, spread over the utterances and over the mouth's "
                    "appearance, one 'UTTERANCE FRAME' per line."),
             {{QStringLiteral("frames"), QChar(), QStringLiteral("N"), Tr::tr("How many (default 20)")}},
             1,
             1,
             runLandmarksSuggest});
    cli.add({QStringLiteral("aam build"),
             Tr::tr("Build the active appearance model from the annotated frames and images"),
             QStringLiteral("PROJECT"),
             Tr::tr("Builds the AAM of §4.1 from every annotated frame and image (or those --from says): shape model, two-segment appearance model "
                    "(inner mouth and the rest) and the combined model whose parameters c describe each frame, and "
                    "stores it in the project as its newest model."),
             {{QStringLiteral("shape-variance"), QChar(), QStringLiteral("F"), Tr::tr("Shape variance to keep (default 0.95)")},
              {QStringLiteral("appearance-variance"), QChar(), QStringLiteral("F"),
               Tr::tr("Appearance variance to keep per segment (default 0.95)")},
              {QStringLiteral("modes"), QChar(), QStringLiteral("N"), Tr::tr("Dimension of c (default 20)")},
              {QStringLiteral("reference-width"), QChar(), QStringLiteral("PX"),
               Tr::tr("Width in pixels of the mean-shape mesh the appearance is sampled on (default 120)")},
              {QStringLiteral("levels"), QChar(), QStringLiteral("N"), Tr::tr("Resolution levels for fitting (default 2)")},
              {QStringLiteral("jaw-rim"), QChar(), QStringLiteral("F"),
               Tr::tr("Band outside the jaw line the appearance covers, as a fraction of each jaw point's distance "
                      "from the mouth (0 to 0.5; 0 none; default 0.35 from video frames only, none when images are among "
                      "the training frames)")},
              {QStringLiteral("from"), QChar(), QStringLiteral("frames|images|all"),
               Tr::tr("Build from annotated video frames, annotated images of the image sets, or both (default all)")}},
             1,
             1,
             runAamBuild});
    cli.add({QStringLiteral("aam modes"),
             Tr::tr("Draw pictures of the model's modes"),
             QStringLiteral("PROJECT"),
             Tr::tr("Writes one picture per mode (shape, inner-mouth appearance, face appearance, combined) of the "
                    "newest model: the mode at minus two standard deviations, the mean, and plus two."),
             {{QStringLiteral("png"), QChar(), QStringLiteral("DIR"), Tr::tr("The folder to write (required)")},
              {QStringLiteral("modes"), QChar(), QStringLiteral("N"), Tr::tr("How many modes of each kind (default 3)")}},
             1,
             1,
             runAamModes});
    cli.add({QStringLiteral("track"),
             Tr::tr("Track utterances with the appearance model"),
             QStringLiteral("PROJECT"),
             Tr::tr("Fits the newest model to every frame of every utterance with video (or of the one given by --utterance), frame after frame "
                    "from the nearest annotated frame, on all cores, and stores shape, c and residual per frame. "
                    "Frames whose fit looks wrong are flagged."),
             {{QStringLiteral("utterance"), QChar(), QStringLiteral("NAME"), Tr::tr("Only this utterance")},
              {QStringLiteral("threads"), QChar(), QStringLiteral("N"), Tr::tr("Worker threads (default: one per core)")}},
             1,
             1,
             runTrack});
}

} // namespace dvtool
