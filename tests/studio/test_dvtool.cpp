// dvtool as a user meets it: help, version, usage errors, and a whole import / info /
// export cycle on the real GRID clips, run as a separate process.

#include "dv/aam/pts.h"
#include "dv/aam/trackfile.h"
#include "dv/aam/trackstore.h"
#include "dv/aam/imagesetstore.h"
#include "dv/gestures/gesturestore.h"
#include "dv/plugin/qtconvert.h"
#include "dv/store/corpusstore.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "dv/visemes/visemestore.h"
#include "uitestsupport.h"

#include <QDir>
#include <QMap>

#include <cmath>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run
{
    int code = -1;
    QString out;
    QString err;
};

Run dvtool(const QStringList &args, const QString &workDir = {})
{
    QProcess p;
    if (!workDir.isEmpty())
        p.setWorkingDirectory(workDir);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("DV_LANGUAGE"), QStringLiteral("en"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(DVTOOL_PATH), args);
    p.waitForFinished(60000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

// ffprobe's `key=value` fields of one stream ("v:0", "a:0") of a file; empty when ffprobe
// could not run or found no such stream (callers fail on that).
QMap<QString, QString> ffprobeStream(const QString &file, const QString &stream)
{
    QProcess p;
    p.start(QStringLiteral("ffprobe"),
            {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-count_frames"), QStringLiteral("-select_streams"),
             stream, QStringLiteral("-show_entries"),
             QStringLiteral("stream=codec_type,nb_read_frames,r_frame_rate,duration,sample_rate"), QStringLiteral("-of"),
             QStringLiteral("default=noprint_wrappers=1"), file});
    p.waitForFinished(60000);
    QMap<QString, QString> fields;
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return fields;
    for (const QString &line : QString::fromUtf8(p.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        const qsizetype eq = line.indexOf(QLatin1Char('='));
        if (eq > 0)
            fields.insert(line.left(eq), line.mid(eq + 1).trimmed());
    }
    return fields;
}

// A 16 kHz mono 16-bit WAV of `seconds` of a quiet tone.
void writeWav(const QString &path, double seconds)
{
    const int rate = 16000;
    const quint32 samples = quint32(std::lround(seconds * rate));
    QByteArray data;
    for (quint32 i = 0; i < samples; ++i) {
        const qint16 v = qint16(3000.0 * std::sin(2.0 * M_PI * 220.0 * double(i) / rate));
        data.append(char(v & 0xff)).append(char((v >> 8) & 0xff));
    }
    const auto u32 = [](quint32 x) {
        const char b[4] = {char(x & 0xff), char((x >> 8) & 0xff), char((x >> 16) & 0xff), char(x >> 24)};
        return QByteArray(b, 4);
    };
    const auto u16 = [](quint16 x) {
        const char b[2] = {char(x & 0xff), char(x >> 8)};
        return QByteArray(b, 2);
    };
    QByteArray wav = QByteArray("RIFF") + u32(36 + quint32(data.size())) + "WAVEfmt " + u32(16) + u16(1) + u16(1) + u32(rate) +
                     u32(rate * 2) + u16(2) + u16(16) + "data" + u32(quint32(data.size())) + data;
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(wav);
}

QString copyReal(const QTemporaryDir &dir, const char *from, const QString &to)
{
    const QString target = dir.filePath(to);
    QDir().mkpath(QFileInfo(target).absolutePath());
    QFile::copy(QStringLiteral(DV_TEST_DATA_DIR) + QLatin1Char('/') + QLatin1String(from), target);
    return target;
}

} // namespace

class test_Dvtool : public QObject
{
    Q_OBJECT

private slots:
    void helpAndVersion();
    void everyCommandHasHelp_data();
    void everyCommandHasHelp();
    void badCommandLinesSayWhatToDo();
    void importInfoExportCycle();
    void malformedLabelsAreNamedWithTheirLine();
    void sampleAnnotateBuildTrackCycle();
    void rigImportAndList();
    void imageSetsImportListExport();

private:
    void discoveryOnTrackedSample(const QString &project);
    void rigOnTrackedSample(const QString &project, const QTemporaryDir &dir);
    void trackExportOnTrackedSample(const QString &project, const QTemporaryDir &dir);
    void animationOnTrackedSample(const QString &project, const QTemporaryDir &dir);
};

void test_Dvtool::helpAndVersion()
{
    const Run help = dvtool({QStringLiteral("--help")});
    QCOMPARE(help.code, 0);
    QVERIFY(help.out.startsWith(QStringLiteral("Usage: dvtool COMMAND")));
    for (const char *cmd : {"new", "import", "info", "labels", "formats", "plugins"})
        QVERIFY2(help.out.contains(QStringLiteral("\n  %1 ").arg(QLatin1String(cmd))), cmd);
    QVERIFY(help.err.isEmpty());
    const Run version = dvtool({QStringLiteral("--version")});
    QCOMPARE(version.code, 0);
    QVERIFY(version.out.startsWith(QStringLiteral("dvtool (DV Studio) 0.")));
    // "help import" is "import --help".
    QCOMPARE(dvtool({QStringLiteral("help"), QStringLiteral("import")}).out,
             dvtool({QStringLiteral("import"), QStringLiteral("--help")}).out);
}

void test_Dvtool::everyCommandHasHelp_data()
{
    QTest::addColumn<QString>("command");
    for (const char *cmd : {"new", "import", "info", "labels", "formats", "plugins", "segment", "superfeatures", "cluster",
                            "discover", "visemes", "animate", "evaluate", "export-library"})
        QTest::newRow(cmd) << QString::fromLatin1(cmd);
}

void test_Dvtool::everyCommandHasHelp()
{
    QFETCH(QString, command);
    const Run r = dvtool({command, QStringLiteral("--help")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.startsWith(QStringLiteral("Usage: dvtool %1").arg(command)));
    QVERIFY(r.out.contains(QStringLiteral("-h, --help")));
    // No line of the help is wider than a terminal.
    for (const QString &line : r.out.split(QLatin1Char('\n')))
        QVERIFY2(line.size() <= 100, qPrintable(line));
}

void test_Dvtool::badCommandLinesSayWhatToDo()
{
    QTemporaryDir dir;
    Run r = dvtool({});
    QCOMPARE(r.code, 2);
    QVERIFY(r.err.contains(QStringLiteral("Usage:")));

    r = dvtool({QStringLiteral("frobnicate")});
    QCOMPARE(r.code, 2);
    QCOMPARE(r.err, QStringLiteral("dvtool: no command 'frobnicate'\nTry 'dvtool --help' for the list of commands.\n"));

    r = dvtool({QStringLiteral("info"), QStringLiteral("--bogus"), QStringLiteral("x.dvproj")});
    QCOMPARE(r.code, 2);
    QCOMPARE(r.err, QStringLiteral("dvtool info: unknown option '--bogus'\nTry 'dvtool info --help' for more information.\n"));

    r = dvtool({QStringLiteral("import")});
    QCOMPARE(r.code, 2);
    QVERIFY(r.err.startsWith(QStringLiteral("dvtool import: missing PROJECT\n")));

    r = dvtool({QStringLiteral("labels"), QStringLiteral("p.dvproj"), QStringLiteral("u"), QStringLiteral("--format")});
    QCOMPARE(r.code, 2);
    QVERIFY(r.err.startsWith(QStringLiteral("dvtool labels: --format needs a value (FORMAT)")));

    r = dvtool({QStringLiteral("info"), QStringLiteral("a"), QStringLiteral("b")});
    QCOMPARE(r.code, 2);
    QVERIFY(r.err.startsWith(QStringLiteral("dvtool info: unexpected argument 'b'")));

    // Failures of the work itself: exit 1, one line naming the file.
    const QString missing = dir.filePath(QStringLiteral("missing.dvproj"));
    r = dvtool({QStringLiteral("info"), missing});
    QCOMPARE(r.code, 1);
    QCOMPARE(r.err, QStringLiteral("dvtool info: %1: no such project file\n").arg(missing));

    const QString project = dir.filePath(QStringLiteral("p.dvproj"));
    QCOMPARE(dvtool({QStringLiteral("new"), project}).code, 0);
    r = dvtool({QStringLiteral("new"), project});
    QCOMPARE(r.code, 1);
    QVERIFY(r.err.contains(QStringLiteral("already exists")));
    QCOMPARE(dvtool({QStringLiteral("new"), QStringLiteral("--force"), project}).code, 0);

    r = dvtool({QStringLiteral("labels"), project, QStringLiteral("u"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x.zzz"))});
    QCOMPARE(r.code, 2);
    QVERIFY(r.err.contains(QStringLiteral("cannot tell the format from")));

    // Head motion (issue 12): a word or a factor of realistic, and the corpus says which.
    const QString corpus = dir.filePath(QStringLiteral("moving"));
    for (const QString &bad : {QStringLiteral("wild"), QStringLiteral("9")}) {
        r = dvtool({QStringLiteral("sample-corpus"), QStringLiteral("-o"), corpus, QStringLiteral("--head-motion"), bad});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("--head-motion is slight, still, realistic, large or a factor")), qPrintable(r.err));
    }
    r = dvtool({QStringLiteral("sample-corpus"), QStringLiteral("-o"), corpus, QStringLiteral("-n"), QStringLiteral("1"),
                QStringLiteral("--landmarks-only"), QStringLiteral("--head-motion"), QStringLiteral("realistic")});
    QCOMPARE(r.code, 0);
    QFile json(dir.filePath(QStringLiteral("moving/corpus.json")));
    QVERIFY(json.open(QIODevice::ReadOnly));
    QVERIFY(json.readAll().contains("\"headMotion\": {\"style\": \"conversational\", \"timesRealistic\": 1.000}"));
}

void test_Dvtool::importInfoExportCycle()
{
    QTemporaryDir dir;
    copyReal(dir, "real/video/grid-id2_vcd_swwp2s.mpg", QStringLiteral("media/swwp2s.mpg"));
    copyReal(dir, "real/video/grid-swwp2s.align", QStringLiteral("media/swwp2s.align"));
    copyReal(dir, "real/video/grid-bbaf2n.mpg", QStringLiteral("media/bbaf2n.mpg"));
    const QString project = dir.filePath(QStringLiteral("grid.dvproj"));
    QCOMPARE(dvtool({QStringLiteral("new"), project}).code, 0);
    Run r = dvtool({QStringLiteral("import"), project, dir.filePath(QStringLiteral("media"))});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains(QStringLiteral("imported 2 utterance")));
    QVERIFY(r.err.contains(QStringLiteral("bbaf2n: no label file")));

    r = dvtool({QStringLiteral("info"), QStringLiteral("--json"), project});
    QCOMPARE(r.code, 0);
    const QJsonObject info = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(info.value(QStringLiteral("utterances")).toInt(), 2);
    QCOMPARE(info.value(QStringLiteral("frames")).toInt(), 150);
    QCOMPARE(info.value(QStringLiteral("frameRates")).toArray().first().toString(), QStringLiteral("25 fps"));
    QCOMPARE(info.value(QStringLiteral("words")).toInt(), 6);

    // Export in every writable format, then import the exports into a fresh project.
    const QString exports = dir.filePath(QStringLiteral("exports"));
    QDir().mkpath(exports);
    for (const char *ext : {"TextGrid", "eaf", "wrd", "lab", "segs"}) {
        const QString out = exports + QStringLiteral("/swwp2s.%1").arg(QLatin1String(ext));
        r = dvtool({QStringLiteral("labels"), project, QStringLiteral("swwp2s"), QStringLiteral("--out"), out,
                    QStringLiteral("--tier"), QStringLiteral("words")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFileInfo(out).size() > 20);
    }
    QFile tg(exports + QStringLiteral("/swwp2s.TextGrid"));
    QVERIFY(tg.open(QIODevice::ReadOnly));
    const QByteArray grid = tg.readAll();
    QVERIFY(grid.contains("text = \"white\""));
    QVERIFY(grid.contains("xmin = 0.77"));

    // The TextGrid and the ELAN file come back with the same words and times.
    for (const char *ext : {"TextGrid", "eaf"}) {
        const QString p2 = dir.filePath(QStringLiteral("back-%1.dvproj").arg(QLatin1String(ext)));
        QCOMPARE(dvtool({QStringLiteral("new"), p2}).code, 0);
        r = dvtool({QStringLiteral("import"), p2, exports + QStringLiteral("/swwp2s.%1").arg(QLatin1String(ext))});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QString again = dir.filePath(QStringLiteral("again-%1.TextGrid").arg(QLatin1String(ext)));
        QCOMPARE(dvtool({QStringLiteral("labels"), p2, QStringLiteral("swwp2s"), QStringLiteral("--out"), again}).code, 0);
        QFile f(again);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), grid);
    }
}

void test_Dvtool::malformedLabelsAreNamedWithTheirLine()
{
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.dvproj"));
    QCOMPARE(dvtool({QStringLiteral("new"), project}).code, 0);
    const QString bad = dir.filePath(QStringLiteral("bad.phn"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("0 1600 h#\n1600 3200 sh\n3000 4000 iy\n");
    f.close();
    const Run r = dvtool({QStringLiteral("import"), project, bad});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("%1:3: segment \"iy\" starts (3000) before the previous segment ends").arg(bad)),
             qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("1 failed")));
}

void test_Dvtool::sampleAnnotateBuildTrackCycle()
{
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("s.dvproj"));
    Run r = dvtool({QStringLiteral("new"), project, QStringLiteral("--from-sample"), QStringLiteral("--sentences"),
                    QStringLiteral("6"), QStringLiteral("--speech"), QStringLiteral("shipped")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("Imported 6 synthetic utterances")));

    // Usage errors of the two-word commands.
    r = dvtool({QStringLiteral("landmarks"), QStringLiteral("frobnicate"), project});
    QCOMPARE(r.code, 2);
    QVERIFY(r.err.startsWith(QStringLiteral("dvtool landmarks: no subcommand 'frobnicate'")));
    r = dvtool({QStringLiteral("aam"), QStringLiteral("build"), project});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("has 0 annotated frames and images; an appearance model needs at least 3")), qPrintable(r.err));
    QCOMPARE(dvtool({QStringLiteral("help"), QStringLiteral("aam"), QStringLiteral("build")}).code, 0);
    r = dvtool({QStringLiteral("aam"), QStringLiteral("build"), QStringLiteral("--jaw-rim"), QStringLiteral("0.9"), project});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(QStringLiteral("the jaw rim must be between 0 and 0.5")), qPrintable(r.err));
    r = dvtool({QStringLiteral("aam"), QStringLiteral("build"), QStringLiteral("--jaw-rim"), QStringLiteral("wide"), project});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(QStringLiteral("--jaw-rim needs a number such as 0.35, not 'wide'")), qPrintable(r.err));

    r = dvtool({QStringLiteral("landmarks"), QStringLiteral("import"), QStringLiteral("--ground-truth"),
                QStringLiteral("--frames"), QStringLiteral("20"), project});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.startsWith(QStringLiteral("Annotated 20 frames")));
    r = dvtool({QStringLiteral("aam"), QStringLiteral("build"), project});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("from 20 annotated frames")));
    r = dvtool({QStringLiteral("track"), project});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    // The sample corpus has ground truth, so track says how close it came.
    const QRegularExpression accuracy(QStringLiteral("ground truth: median ([0-9.]+)%, 95th percentile ([0-9.]+)%"));
    const QRegularExpressionMatch m = accuracy.match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    QVERIFY2(m.captured(1).toDouble() < 2.0, qPrintable(r.out));
    QVERIFY2(m.captured(2).toDouble() < 5.0, qPrintable(r.out));
    r = dvtool({QStringLiteral("info"), QStringLiteral("--json"), project});
    const QJsonObject info = QJsonDocument::fromJson(r.out.toUtf8()).object();
    int tracked = 0, frames = 0, annotated = 0;
    for (const QJsonValue &u : info.value(QStringLiteral("utteranceList")).toArray()) {
        tracked += u.toObject().value(QStringLiteral("trackedFrames")).toInt();
        frames += u.toObject().value(QStringLiteral("frames")).toInt();
        annotated += u.toObject().value(QStringLiteral("annotatedFrames")).toInt();
    }
    QCOMPARE(tracked, frames);
    QCOMPARE(annotated, 20);

    trackExportOnTrackedSample(project, dir);
    if (QTest::currentTestFailed())
        return;
    discoveryOnTrackedSample(project);
    if (QTest::currentTestFailed())
        return;
    animationOnTrackedSample(project, dir);
    if (QTest::currentTestFailed())
        return;
    rigOnTrackedSample(project, dir);
    if (QTest::currentTestFailed())
        return;

    // Pictures of the modes, and the landmarks out and back in.
    r = dvtool({QStringLiteral("aam"), QStringLiteral("modes"), project, QStringLiteral("--png"), dir.filePath(QStringLiteral("modes"))});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QImage strip(dir.filePath(QStringLiteral("modes/shape-mode-1.png")));
    QCOMPARE(strip.width(), 720);
    r = dvtool({QStringLiteral("landmarks"), QStringLiteral("export"), project, QStringLiteral("--out"), dir.filePath(QStringLiteral("pts"))});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(QDir(dir.filePath(QStringLiteral("pts"))).entryList({QStringLiteral("*.pts")}).size(), 20);
    const QString other = dir.filePath(QStringLiteral("other.dvproj"));
    QCOMPARE(dvtool({QStringLiteral("new"), other}).code, 0);
    QCOMPARE(dvtool({QStringLiteral("import"), other, dir.filePath(QStringLiteral("s-sample"))}).code, 0);
    r = dvtool({QStringLiteral("landmarks"), QStringLiteral("import"), other, dir.filePath(QStringLiteral("pts"))});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.startsWith(QStringLiteral("Imported 20 landmark files")));

    // A damaged model (truncated, then one flipped bit) is refused by name, never used.
    std::string good;
    {
        auto p = dv::Project::open(project.toStdString());
        dv::ModelStore models(*p);
        good = models.modelData(models.newestModel("aam")->id);
        models.addModel({0, "truncated", "aam", "lips-and-jaw-34", "", "", ""}, good.substr(0, good.size() / 2));
    }
    r = dvtool({QStringLiteral("aam"), QStringLiteral("modes"), project, QStringLiteral("--png"), dir.filePath(QStringLiteral("m2"))});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("(truncated) cannot be used: the stored appearance model is damaged: it is truncated")),
             qPrintable(r.err));
    {
        auto p = dv::Project::open(project.toStdString());
        std::string flipped = good;
        flipped[flipped.size() / 3] = char(flipped[flipped.size() / 3] ^ 0x10);
        dv::ModelStore(*p).addModel({0, "flipped", "aam", "lips-and-jaw-34", "", "", ""}, flipped);
    }
    r = dvtool({QStringLiteral("track"), project});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("(flipped) cannot be used: the stored appearance model is damaged: its checksum")),
             qPrintable(r.err));
}

// `track export` (issue 12): the CSV reads back to exactly what the project stores (what
// the studio draws), and the .pts files to their three decimals.
void test_Dvtool::trackExportOnTrackedSample(const QString &project, const QTemporaryDir &dir)
{
    const QString csv = dir.filePath(QStringLiteral("track.csv"));
    Run r = dvtool({QStringLiteral("track"), QStringLiteral("export"), project, QStringLiteral("--out"), csv});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    std::map<std::pair<std::string, std::int64_t>, dv::StoredTrackFrame> stored;
    std::map<std::string, double> fps;
    {
        auto p = dv::Project::open(project.toStdString(), dv::OpenMode::ReadOnly);
        const auto model = dv::ModelStore(*p).newestModel("aam");
        QVERIFY(model);
        for (const dv::UtteranceSummary &u : dv::CorpusStore(*p).utterances()) {
            fps[u.name] = u.fps.fps();
            for (const dv::StoredTrackFrame &f : dv::TrackStore(*p).track(u.id, model->id))
                stored[{u.name, f.frame}] = f;
        }
    }
    QVERIFY2(r.out.startsWith(QStringLiteral("Wrote %1 frame").arg(stored.size())) && r.out.contains(QStringLiteral(" of 6 utterance")), qPrintable(r.out));
    const std::vector<dv::aam::TrackCsvRow> rows = dv::aam::readTrackCsv(csv.toStdString());
    QCOMPARE(rows.size(), stored.size());
    int flagged = 0;
    for (const dv::aam::TrackCsvRow &row : rows) {
        const auto it = stored.find({row.utterance, row.frame});
        QVERIFY2(it != stored.end(), row.utterance.c_str());
        const dv::StoredTrackFrame &f = it->second;
        QCOMPARE(row.points.size(), std::size_t(34));
        for (std::size_t i = 0; i < row.points.size(); ++i) {
            // Exactly: the shortest round-trip form loses nothing.
            QCOMPARE(row.points[i].x, f.points[i].x);
            QCOMPARE(row.points[i].y, f.points[i].y);
        }
        QCOMPARE(row.c, f.params);
        QCOMPARE(row.residual, f.residual);
        QCOMPARE(row.flagged, f.flagged);
        QCOMPARE(row.annotated, f.annotated);
        QCOMPARE(row.reinitialised, f.reinitialised);
        QVERIFY(std::abs(row.time - double(row.frame) / fps[row.utterance]) < 1e-9);
        flagged += row.flagged ? 1 : 0;
    }
    QVERIFY(!rows.front().c.empty());

    // .pts, for one utterance: a file per frame, the points to 1e-3 px.
    const std::string first = rows.front().utterance;
    const QString ptsDir = dir.filePath(QStringLiteral("track-pts"));
    r = dvtool({QStringLiteral("track"), QStringLiteral("export"), project, QStringLiteral("--format"), QStringLiteral("pts"),
                QStringLiteral("--utterance"), QString::fromStdString(first), QStringLiteral("--out"), ptsDir});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QStringList files = QDir(ptsDir).entryList({QStringLiteral("*.pts")});
    int frames = 0;
    for (const auto &[key, f] : stored) {
        if (key.first != first)
            continue;
        ++frames;
        const dv::Shape2d s = dv::aam::readPts(
            (ptsDir + QLatin1Char('/') + QString::fromStdString(dv::aam::trackPtsFileName(first, key.second))).toStdString());
        QCOMPARE(s.size(), f.points.size());
        for (std::size_t i = 0; i < s.size(); ++i)
            QVERIFY(std::abs(s[i].x - f.points[i].x) < 6e-4 && std::abs(s[i].y - f.points[i].y) < 6e-4);
    }
    QCOMPARE(files.size(), frames);

    // Usage errors, and an utterance that is not there.
    r = dvtool({QStringLiteral("track"), QStringLiteral("export"), project, QStringLiteral("--format"), QStringLiteral("xml"),
                QStringLiteral("--out"), csv});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(QStringLiteral("--format must be csv or pts, not 'xml'")), qPrintable(r.err));
    r = dvtool({QStringLiteral("track"), QStringLiteral("export"), project});
    QCOMPARE(r.code, 2);
    r = dvtool({QStringLiteral("track"), QStringLiteral("export"), project, QStringLiteral("--utterance"),
                QStringLiteral("nope"), QStringLiteral("--out"), csv});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("the project has no utterance 'nope'")), qPrintable(r.err));
}

// Viseme discovery on the tracked synthetic sample corpus (6 rendered sentences, not
// recorded speech): each step's printed counts agree with what the project stores.
void test_Dvtool::discoveryOnTrackedSample(const QString &project)
{
    // What run `run` stores: gestures, their mean length, and the share spanning 2+ phones.
    struct Stored
    {
        qint64 gestures = 0;
        double meanFrames = 0;
        double multiPhone = 0;
        int superFeatures = 0;
        int dim = 0;
    };
    const auto stored = [&](std::int64_t run) {
        Stored s;
        auto p = dv::Project::open(project.toStdString(), dv::OpenMode::ReadOnly);
        const dv::GestureStore store(*p);
        const dv::CorpusStore corpus(*p);
        qint64 frames = 0, multi = 0;
        for (const auto &[utterance, gs] : store.allGestures(run)) {
            const dv::Utterance u = corpus.loadUtterance(utterance);
            const auto phones = dv::gestures::overlappedPhoneLabels(gs, u.tiers.tiers[u.tiers.phonesTier()], u.fps);
            for (std::size_t i = 0; i < gs.size(); ++i) {
                frames += gs[i].frames();
                multi += phones[i].size() >= 2 ? 1 : 0;
            }
            s.gestures += qint64(gs.size());
        }
        s.meanFrames = s.gestures ? double(frames) / double(s.gestures) : 0;
        s.multiPhone = s.gestures ? 100.0 * double(multi) / double(s.gestures) : 0;
        if (const auto sf = store.superFeatures(run)) {
            s.superFeatures = int(sf->gestures.size());
            s.dim = sf->dim;
        }
        return s;
    };
    const QRegularExpression segmented(QStringLiteral(
        "discovery run (\\d+): (\\d+) gestures in 6 utterances \\(tracks of model 1\\), mean ([0-9.]+) frames, "
        "(\\d+)% span 2 or more phones"));

    Run r = dvtool({QStringLiteral("cluster"), project, QStringLiteral("--k"), QStringLiteral("5")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("no gestures yet; cut them with 'dvtool segment' first")), qPrintable(r.err));
    r = dvtool({QStringLiteral("segment"), project});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QRegularExpressionMatch m = segmented.match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    QCOMPARE(m.captured(1).toInt(), 1);
    Stored s = stored(1);
    QCOMPARE(m.captured(2).toLongLong(), s.gestures);
    QVERIFY2(s.gestures > 45, qPrintable(r.out)); // enough for the sweeps to k = 40 below
    QCOMPARE(m.captured(3), QString::number(s.meanFrames, 'f', 1));
    QCOMPARE(m.captured(4).toInt(), qRound(s.multiPhone));
    QCOMPARE(s.superFeatures, 0);

    r = dvtool({QStringLiteral("cluster"), project, QStringLiteral("--k"), QStringLiteral("5")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("no super-features yet; compute them with 'dvtool superfeatures' first")),
             qPrintable(r.err));
    r = dvtool({QStringLiteral("superfeatures"), project});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    m = QRegularExpression(QStringLiteral("discovery run 1: (\\d+) super-features of (\\d+) dimensions")).match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    s = stored(1);
    QCOMPARE(m.captured(1).toLongLong(), s.gestures);
    QCOMPARE(s.superFeatures, int(s.gestures));
    QCOMPARE(m.captured(2).toInt(), s.dim);
    // 3 states × [c, Δc, ΔΔc] of the model's c.
    QCOMPARE(s.dim % 9, 0);

    r = dvtool({QStringLiteral("cluster"), project, QStringLiteral("--k"), QStringLiteral("8")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("discovery run 1: %1 gestures (mean %2 frames, %3% span 2 or more phones) in 8 "
                                           "visemes by metis-kway")
                                .arg(s.gestures)
                                .arg(QString::number(s.meanFrames, 'f', 1))
                                .arg(qRound(s.multiPhone))),
             qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("stored as viseme model version 1 (current)")), qPrintable(r.out));
    {
        auto p = dv::Project::open(project.toStdString(), dv::OpenMode::ReadOnly);
        const dv::VisemeStore visemes(*p);
        QCOMPARE(int(visemes.versions().size()), 1);
        QCOMPARE(visemes.current()->visemes, 8);
        QCOMPARE(visemes.current()->gestureRun, 1);
        QCOMPARE(qint64(visemes.load(visemes.current()->id).gestureCount()), s.gestures);
    }
    const QString png = QFileInfo(project).absolutePath() + QStringLiteral("/knee.png");
    const QString svg = QFileInfo(project).absolutePath() + QStringLiteral("/knee.svg");
    r = dvtool({QStringLiteral("cluster"), project, QStringLiteral("--sweep"), QStringLiteral("4:40:4"),
                QStringLiteral("--table"), QStringLiteral("--png"), png, QStringLiteral("--svg"), svg});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    m = QRegularExpression(QStringLiteral("Knee: k = (\\d+)")).match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    const int knee = m.captured(1).toInt();
    QVERIFY2(knee >= 4 && knee <= 40 && knee % 4 == 0, qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("sweep over 10 values of k (4..40) on %1 x %2").arg(s.gestures).arg(s.dim)),
             qPrintable(r.out));
    QVERIFY2(r.out.startsWith(QStringLiteral("k\tDm\tDn")), qPrintable(r.out));
    // The knee plot: figure 5's Dm and Dn with the knee marked.
    const QImage plot(png);
    QCOMPARE(plot.size(), QSize(640, 400));
    QFile svgFile(svg);
    QVERIFY(svgFile.open(QIODevice::ReadOnly));
    const QString svgText = QString::fromUtf8(svgFile.readAll());
    QVERIFY2(svgText.contains(QStringLiteral("knee k = %1</text>").arg(knee)), qPrintable(svgText));
    QCOMPARE(svgText.count(QStringLiteral("<polyline")), 2);
    // The sweep is kept in the project for the studio's knee plot.
    {
        auto p = dv::Project::open(project.toStdString(), dv::OpenMode::ReadOnly);
        const auto sweeps = dv::VisemeStore(*p).sweeps();
        QCOMPARE(int(sweeps.size()), 1);
        QCOMPARE(sweeps[0].gestureRun, 1);
        QCOMPARE(sweeps[0].kneeK, knee);
        QCOMPARE(sweeps[0].method, std::string("metis-kway"));
        QCOMPARE(int(sweeps[0].points.size()), 10);
        QCOMPARE(sweeps[0].points.front().k, 4);
        QCOMPARE(sweeps[0].points.back().k, 40);
    }
    r = dvtool({QStringLiteral("cluster"), project, QStringLiteral("--sweep"), QStringLiteral("40:6000:5")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("k up to 6000 needs more than %1 gestures").arg(s.gestures)), qPrintable(r.err));
    r = dvtool({QStringLiteral("cluster"), project, QStringLiteral("--sweep"), QStringLiteral("40-600")});
    QCOMPARE(r.code, 2);

    // All in one: a second run over the same tracks finds the same gestures.
    r = dvtool({QStringLiteral("discover"), project, QStringLiteral("--sweep"), QStringLiteral("4:40:4")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    m = segmented.match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    QCOMPARE(m.captured(1).toInt(), 2);
    const Stored s2 = stored(2);
    QCOMPARE(s2.gestures, s.gestures);
    QCOMPARE(s2.superFeatures, int(s.gestures));
    m = QRegularExpression(QStringLiteral("Knee: k = (\\d+)")).match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("in %1 visemes by metis-kway").arg(m.captured(1))), qPrintable(r.out));
    {
        auto p = dv::Project::open(project.toStdString(), dv::OpenMode::ReadOnly);
        const dv::VisemeStore visemes(*p);
        QCOMPARE(int(visemes.versions().size()), 2);
        QCOMPARE(visemes.current()->gestureRun, 2);
        QCOMPARE(visemes.current()->visemes, m.captured(1).toInt());
        const auto sweep = visemes.latestSweep();
        QVERIFY(sweep);
        QCOMPARE(sweep->gestureRun, 2);
        QCOMPARE(sweep->kneeK, m.captured(1).toInt());
        QCOMPARE(int(visemes.sweeps().size()), 2);
    }

    // The versions, the current model as JSON, and choosing another.
    r = dvtool({QStringLiteral("visemes"), project, QStringLiteral("--json")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject v = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(v.value(QStringLiteral("versions")).toArray().size(), 2);
    const QJsonArray sweeps = v.value(QStringLiteral("sweeps")).toArray();
    QCOMPARE(sweeps.size(), 2);
    QCOMPARE(sweeps[0].toObject().value(QStringLiteral("kneeK")).toInt(), knee);
    QCOMPARE(sweeps[0].toObject().value(QStringLiteral("points")).toArray().size(), 10);
    const QJsonObject current = v.value(QStringLiteral("current")).toObject();
    QCOMPARE(current.value(QStringLiteral("id")).toInt(), 2);
    QCOMPARE(current.value(QStringLiteral("visemes")).toArray().size(), m.captured(1).toInt());
    qint64 members = 0;
    for (const QJsonValue &x : current.value(QStringLiteral("visemes")).toArray())
        members += x.toObject().value(QStringLiteral("members")).toInteger();
    QCOMPARE(members, s.gestures);
    QCOMPARE(qint64(current.value(QStringLiteral("gestures")).toInteger()), s.gestures);
    r = dvtool({QStringLiteral("visemes"), project, QStringLiteral("--current"), QStringLiteral("1")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    r = dvtool({QStringLiteral("visemes"), project});
    QVERIFY2(r.out.contains(QStringLiteral("* version 1: 8 visemes by metis-kway from discovery run 1")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("\n  version 2: ")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("sweep 1: k = 4 to 40 in steps of 4 by metis-kway over discovery run 1; "
                                           "knee k = %1\n")
                                .arg(knee)),
             qPrintable(r.out));
    r = dvtool({QStringLiteral("visemes"), project, QStringLiteral("--current"), QStringLiteral("9")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("there is no viseme model version 9")), qPrintable(r.err));
}

// Speech animation and the evaluation on the tracked synthetic sample (6 sentences, one
// held out of discovery): what dvtool animate writes agrees with itself and with ffprobe.
void test_Dvtool::animationOnTrackedSample(const QString &project, const QTemporaryDir &dir)
{
    Run r = dvtool({QStringLiteral("animate"), project, QStringLiteral("--held-out"), QStringLiteral("1"),
                    QStringLiteral("--out"), dir.filePath(QStringLiteral("a.json"))});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("has 0 held-out utterances")), qPrintable(r.err));
    r = dvtool({QStringLiteral("discover"), project, QStringLiteral("--sweep"), QStringLiteral("4:20:4"),
                QStringLiteral("--hold-out"), QStringLiteral("1")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("in 5 utterances")) && r.out.contains(QStringLiteral("1 utterances held out")),
             qPrintable(r.out));

    // c(t) at 30 fps as JSON and CSV: every frame of the phones' span, the visemes
    // covering the phones in order.
    const QString json = dir.filePath(QStringLiteral("a.json")), csv = dir.filePath(QStringLiteral("a.csv"));
    r = dvtool({QStringLiteral("animate"), project, QStringLiteral("--held-out"), QStringLiteral("1"), QStringLiteral("--fps"),
                QStringLiteral("30"), QStringLiteral("--out"), json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("held out of discovery")), qPrintable(r.out));
    QFile jf(json);
    QVERIFY(jf.open(QIODevice::ReadOnly));
    const QJsonObject a = QJsonDocument::fromJson(jf.readAll()).object();
    const QJsonArray phones = a.value(QStringLiteral("phones")).toArray();
    const QJsonArray units = a.value(QStringLiteral("visemes")).toArray();
    QVERIFY(phones.size() > 5);
    QVERIFY(!units.isEmpty());
    const double span = phones.last().toObject().value(QStringLiteral("end")).toDouble();
    const qint64 frames = qint64(std::ceil(span * 30.0 - 1e-9));
    QCOMPARE(a.value(QStringLiteral("frames")).toInteger(), frames);
    QCOMPARE(a.value(QStringLiteral("c")).toArray().size(), frames);
    QCOMPARE(a.value(QStringLiteral("staticBaseline")).toArray().size(), frames);
    // c has the appearance model's dimension in every frame (18 here: a small model).
    const qsizetype dim = a.value(QStringLiteral("c")).toArray().first().toArray().size();
    QVERIFY(dim >= 10);
    for (const QJsonValue &row : a.value(QStringLiteral("c")).toArray())
        QCOMPARE(row.toArray().size(), dim);
    QCOMPARE(units.first().toObject().value(QStringLiteral("firstPhone")).toInt(), 0);
    QCOMPARE(units.last().toObject().value(QStringLiteral("lastPhone")).toInt(), phones.size() - 1);
    QCOMPARE(units.last().toObject().value(QStringLiteral("end")).toDouble(), span);
    for (qsizetype i = 1; i < units.size(); ++i)
        QCOMPARE(units[i].toObject().value(QStringLiteral("start")).toDouble(),
                 units[i - 1].toObject().value(QStringLiteral("end")).toDouble());
    r = dvtool({QStringLiteral("animate"), project, QStringLiteral("--held-out"), QStringLiteral("1"), QStringLiteral("--fps"),
                QStringLiteral("30"), QStringLiteral("--out"), csv});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QFile cf(csv);
    QVERIFY(cf.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = cf.readAll().split('\n');
    QCOMPARE(qint64(lines.size()), frames + 2); // header, frames, the empty piece after the last newline
    QVERIFY(lines[0].startsWith("frame,time,c1,c2"));

    // A video with the audio: ffprobe finds every frame at 25 fps and the audio's span.
    const QString wav = dir.filePath(QStringLiteral("speech.wav")), video = dir.filePath(QStringLiteral("a.mp4"));
    writeWav(wav, span);
    r = dvtool({QStringLiteral("animate"), project, QStringLiteral("--held-out"), QStringLiteral("1"), QStringLiteral("--fps"),
                QStringLiteral("25"), QStringLiteral("--video"), video, QStringLiteral("--audio"), wav});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const qint64 frames25 = qint64(std::ceil(span * 25.0 - 1e-9));
    const QMap<QString, QString> v = ffprobeStream(video, QStringLiteral("v:0"));
    QVERIFY2(!v.isEmpty(), "ffprobe (installed by packaging/install-deps.sh) read no video stream");
    QCOMPARE(v.value(QStringLiteral("nb_read_frames")).toLongLong(), frames25);
    QCOMPARE(v.value(QStringLiteral("r_frame_rate")), QStringLiteral("25/1"));
    QVERIFY2(std::abs(v.value(QStringLiteral("duration")).toDouble() - double(frames25) / 25.0) < 0.041,
             qPrintable(v.value(QStringLiteral("duration"))));
    const QMap<QString, QString> au = ffprobeStream(video, QStringLiteral("a:0"));
    QVERIFY2(!au.isEmpty(), "the video has no audio stream");
    // Within one AAC frame (1024 samples at 16 kHz: 64 ms) of the phones' span.
    QVERIFY2(std::abs(au.value(QStringLiteral("duration")).toDouble() - span) < 0.065,
             qPrintable(au.value(QStringLiteral("duration")) + QStringLiteral(" vs %1").arg(span)));

    // Table 2 for this tiny corpus: one held-out sentence, five re-synthesised.
    r = dvtool({QStringLiteral("evaluate"), project, QStringLiteral("--json")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject e = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonObject rms = e.value(QStringLiteral("rms")).toObject();
    const QJsonObject dyn = rms.value(QStringLiteral("dynamic")).toObject();
    QCOMPARE(dyn.value(QStringLiteral("testing")).toObject().value(QStringLiteral("n")).toInt(), 1);
    QCOMPARE(dyn.value(QStringLiteral("training")).toObject().value(QStringLiteral("n")).toInt(), 5);
    QVERIFY(dyn.value(QStringLiteral("training")).toObject().value(QStringLiteral("mean")).toDouble() > 0);
    QCOMPARE(e.value(QStringLiteral("sentences")).toArray().size(), 6);
    r = dvtool({QStringLiteral("evaluate"), project});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(QRegularExpression(QStringLiteral("\\ntraining +5 +[0-9.]+ ± [0-9.]+ +[0-9.]+ ± [0-9.]+ *\\n")).match(r.out).hasMatch(),
             qPrintable(r.out));
    QVERIFY2(QRegularExpression(QStringLiteral("\\ntesting +1 +[0-9.]+ ± [0-9.]+ +[0-9.]+ ± [0-9.]+ *\\n")).match(r.out).hasMatch(),
             qPrintable(r.out));
}

// The sample rig on the tracked synthetic sample corpus: mapped from the AAM, its per-viseme
// curves filled, and the mapped controls compared with the corpus's true articulation.
void test_Dvtool::rigOnTrackedSample(const QString &project, const QTemporaryDir &dir)
{
    Run r = dvtool({QStringLiteral("rig"), QStringLiteral("map"), project});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("the project has no rigs")), qPrintable(r.err));
    r = dvtool({QStringLiteral("rig"), QStringLiteral("import"), project, QStringLiteral("--sample-rig")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("Imported the sample rig as 'sample': 11 controls")), qPrintable(r.out));
    r = dvtool({QStringLiteral("rig"), QStringLiteral("map"), project});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    qInfo().noquote() << r.out;
    const QRegularExpressionMatch fit =
        QRegularExpression(QStringLiteral("per-frame RMS median ([0-9.]+), p95 ([0-9.]+) mouth widths")).match(r.out);
    QVERIFY2(fit.hasMatch(), qPrintable(r.out));
    QVERIFY2(fit.captured(2).toDouble() < 0.05, qPrintable(r.out));
    const QRegularExpressionMatch filled = QRegularExpression(QStringLiteral("per-viseme curves: (\\d+) filled")).match(r.out);
    QVERIFY2(filled.hasMatch() && filled.captured(1).toInt() > 0, qPrintable(r.out));
    // The jaw and the lips' rounding follow the truth closely through the AAM; the fine upper-lip
    // controls less so (the figures are printed; see the issue's note).
    for (const char *control : {"jawOpen", "mouthFunnel", "mouthPucker"}) {
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral("\\n  %1 +r = ([-0-9.]+)").arg(QLatin1String(control))).match(r.out);
        QVERIFY2(m.hasMatch(), qPrintable(r.out));
        QVERIFY2(m.captured(1).toDouble() > 0.85, qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(control), r.out)));
    }

    // The example-based mapping from posed frames: a bad control name is refused by line, then
    // a pose that is the same for every frame is learnt exactly (leave-one-out 0).
    const QString poses = dir.filePath(QStringLiteral("poses.csv"));
    auto writePoses = [&](const QByteArray &text) {
        QFile f(poses);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(text);
    };
    writePoses("utterance,frame,jawOpen,mouthSmile\n");
    r = dvtool({QStringLiteral("rig"), QStringLiteral("map"), project, QStringLiteral("--examples"), poses});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(poses + QStringLiteral(":1: rig \"sample\" has no control \"mouthSmile\"")), qPrintable(r.err));
    QByteArray text = "utterance,frame,jawOpen,mouthPucker\n";
    for (int i = 0; i < 6; ++i)
        text += "sample-000" + QByteArray::number(1 + i % 2) + "," + QByteArray::number(5 + 7 * i) + ",0.4,0.25\n";
    writePoses(text);
    r = dvtool({QStringLiteral("rig"), QStringLiteral("map"), project, QStringLiteral("--examples"), poses});
    QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
    const QRegularExpressionMatch loo =
        QRegularExpression(QStringLiteral("from 6 posed frames.*\\n  fit RMS ([0-9.]+), leave-one-out RMS ([0-9.]+)"),
                           QRegularExpression::DotMatchesEverythingOption)
            .match(r.out);
    QVERIFY2(loo.hasMatch(), qPrintable(r.out));
    QVERIFY2(loo.captured(2).toDouble() < 0.01, qPrintable(r.out));

    // The held-out sentence exported for the rig: .anim, glTF and CSV.
    for (const char *ext : {"anim", "glb", "csv"}) {
        const QString out = dir.filePath(QStringLiteral("typed.%1").arg(QLatin1String(ext)));
        r = dvtool({QStringLiteral("export"), project, QStringLiteral("--held-out"), QStringLiteral("1"), QStringLiteral("--out"), out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("11 curves of rig 'sample'")), qPrintable(r.out));
        QVERIFY(QFileInfo(out).size() > 100);
    }
}

void test_Dvtool::rigImportAndList()
{
    for (const char *cmd : {"import", "list"}) {
        const Run h = dvtool({QStringLiteral("rig"), QLatin1String(cmd), QStringLiteral("--help")});
        QCOMPARE(h.code, 0);
        QVERIFY(h.out.startsWith(QStringLiteral("Usage: dvtool rig %1").arg(QLatin1String(cmd))));
    }
    // A real Khronos sample, read from the workspace's shared data (third-party, not copied here).
    const QString morph = QStringLiteral(DV_SHARED_DATA_DIR "/rigs/khronos-SimpleMorph/SimpleMorph.gltf");
    if (!QFileInfo::exists(morph))
        QSKIP(qPrintable(QStringLiteral("the shared real rigs are not here: %1").arg(morph)));
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("rigs.dvproj"));
    QCOMPARE(dvtool({QStringLiteral("new"), project}).code, 0);
    Run r = dvtool({QStringLiteral("rig"), QStringLiteral("list"), project});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains(QStringLiteral("no rigs")), qPrintable(r.out));

    r = dvtool({QStringLiteral("rig"), QStringLiteral("import"), project, morph});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.startsWith(QStringLiteral("Imported rig 'SimpleMorph' (glTF): 2 controls, 1 part(s), 3 vertices")),
             qPrintable(r.out));
    r = dvtool({QStringLiteral("rig"), QStringLiteral("import"), QStringLiteral("--name"), QStringLiteral("second"),
                QStringLiteral("--fps"), QStringLiteral("30"), project, morph});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    // The same name twice is refused, and says so.
    r = dvtool({QStringLiteral("rig"), QStringLiteral("import"), project, morph});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("already has a rig called \"SimpleMorph\"")), qPrintable(r.err));

    // A file that requires meshopt compression is refused by the extension's name.
    const QString meshopt = dir.filePath(QStringLiteral("packed.gltf"));
    QFile f(meshopt);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"asset": {"version": "2.0"}, "extensionsUsed": ["EXT_meshopt_compression"],
               "extensionsRequired": ["EXT_meshopt_compression"], "buffers": [{"byteLength": 12}]})");
    f.close();
    r = dvtool({QStringLiteral("rig"), QStringLiteral("import"), project, meshopt});
    QCOMPARE(r.code, 1);
    QCOMPARE(r.err, QStringLiteral("dvtool rig import: %1: requires EXT_meshopt_compression, which DV Studio does not "
                                   "decode (save the file without it)\n")
                        .arg(meshopt));

    r = dvtool({QStringLiteral("rig"), QStringLiteral("list"), project});
    QCOMPARE(r.code, 0);
    const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    QCOMPARE(lines[0], QStringLiteral("name\tformat\tcontrols\tparts\tvertices\tfps\tsource"));
    // The source as stored: the path, normalised.
    QCOMPARE(lines[1], QStringLiteral("SimpleMorph\tglTF\t2\t1\t3\t25\t%1").arg(QDir::cleanPath(morph)));
    QCOMPARE(lines[2], QStringLiteral("second\tglTF\t2\t1\t3\t30\t%1").arg(QDir::cleanPath(morph)));
}

// Image sets (issue 12): the real iBUG photos as a folder with .pts files, listed, exported
// as dlib XML and as .pts, and imported again from both with the same points and files.
void test_Dvtool::imageSetsImportListExport()
{
    QTemporaryDir dir;
    for (const char *f :
         {"breakingbad.jpg", "breakingbad.pts", "einstein.jpg", "einstein.pts", "takeo.ppm", "takeo.pts"})
        copyReal(dir, (std::string("real/landmarks/") + f).c_str(), QStringLiteral("photos/") + QLatin1String(f));
    const QString project = dir.filePath(QStringLiteral("faces.dvproj"));
    QCOMPARE(dvtool({QStringLiteral("new"), project}).code, 0);
    Run r
        = dvtool({QStringLiteral("images"), QStringLiteral("import"), project, dir.filePath(QStringLiteral("photos"))});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.startsWith(QStringLiteral("Imported 3 images into the image set 'photos': 3 with landmarks")),
             qPrintable(r.out));
    r = dvtool(
        {QStringLiteral("images"), QStringLiteral("list"), project, QStringLiteral("--set"), QStringLiteral("photos")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains(QStringLiteral("breakingbad.jpg\t1920x1080\timported")), qPrintable(r.out));
    const QString xml = dir.filePath(QStringLiteral("export/faces.xml"));
    r = dvtool({QStringLiteral("images"), QStringLiteral("export"), project, QStringLiteral("--format"),
                QStringLiteral("dlib"), QStringLiteral("--exact"), QStringLiteral("--out"), xml});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QString pts = dir.filePath(QStringLiteral("export/pts"));
    r = dvtool({QStringLiteral("images"), QStringLiteral("export"), project, QStringLiteral("--out"), pts});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("not iBUG-68")), qPrintable(r.out));
    QVERIFY(QFileInfo::exists(pts + QStringLiteral("/einstein.pts")));
    QCOMPARE(dvtool({QStringLiteral("images"), QStringLiteral("import"), project, xml}).code, 0);
    QCOMPARE(dvtool({QStringLiteral("images"), QStringLiteral("import"), project, pts, QStringLiteral("--name"),
                     QStringLiteral("pts")})
                 .code,
             0);
    // Several sets: which one must be said.
    r = dvtool({QStringLiteral("images"), QStringLiteral("export"), project, QStringLiteral("--out"), pts});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(QStringLiteral("--set NAME")), qPrintable(r.err));
    r = dvtool({QStringLiteral("images"), QStringLiteral("import"), project, dir.filePath(QStringLiteral("photos"))});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(QStringLiteral("already has an image set named 'photos'")), qPrintable(r.err));

    auto p = dv::Project::open(dv::toPath(project), dv::OpenMode::ReadOnly);
    const dv::ImageSetStore store(*p);
    const auto sets = store.sets();
    QCOMPARE(int(sets.size()), 3);
    const auto original = store.findSet("photos"), viaXml = store.findSet("faces"), viaPts = store.findSet("pts");
    QVERIFY(original && viaXml && viaPts);
    const auto a = store.images(original->id), b = store.images(viaXml->id), c = store.images(viaPts->id);
    QCOMPARE(int(a.size()), 3);
    QCOMPARE(int(b.size()), 3);
    QCOMPARE(int(c.size()), 3);
    for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(b[i].path, a[i].path); // the XML names the original files
        QCOMPARE(c[i].file, a[i].file);
        const auto pa = store.landmarks(a[i].id)->points, pb = store.landmarks(b[i].id)->points,
                   pc = store.landmarks(c[i].id)->points;
        for (std::size_t k = 0; k < pa.size(); ++k) {
            QVERIFY(std::abs(pa[k].x - pb[k].x) < 1e-6 && std::abs(pa[k].y - pb[k].y) < 1e-6);
            QVERIFY(std::abs(pa[k].x - pc[k].x) < 1e-6 && std::abs(pa[k].y - pc[k].y) < 1e-6);
        }
    }
}

QTEST_GUILESS_MAIN(test_Dvtool)
#include "test_dvtool.moc"
