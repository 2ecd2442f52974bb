// File > New Project from Sample Corpus: the project fills with synthetic utterances in
// the background, opens in the labelling editor, and Cancel really cancels.

#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/store/corpusstore.h"
#include "dv/store/project.h"
#include "editors/labellingeditor.h"
#include "mainwindow/mainwindow.h"
#include "media/playback.h"
#include "uitestsupport.h"
#include "widgets/timelineview.h"
#include "widgets/videoview.h"

#include <QProgressDialog>
#include <QStatusBar>
#include <QTest>
#include <QTimer>

using namespace dv;

class test_SampleCorpusGui : public QObject
{
    Q_OBJECT

private slots:
    void makesAndOpensASyntheticProject();
    void cancelKeepsAnEmptyProject();
};

void test_SampleCorpusGui::makesAndOpensASyntheticProject()
{
    QTemporaryDir dir;
    PluginManager plugins;
    MainWindow w(&plugins);
    w.resize(1280, 860);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString path = dir.filePath(QStringLiteral("sample.dvproj"));
    QVERIFY(w.newProjectFromSample(path, 3, 5, QSize(320, 240)));
    QVERIFY(w.document());
    QCOMPARE(w.document()->labels().utterances().size(), std::size_t(3));
    for (const UtteranceSummary &u : w.document()->labels().utterances()) {
        QVERIFY(u.synthetic);
        QCOMPARE(u.fps, TimeBase(30000, 1001));
    }
    QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("sample-sample/corpus.json"))));
    QCOMPARE(w.currentEditor(), static_cast<Editor *>(w.editor<LabellingEditor>()));
    Playback *playback = w.editor<LabellingEditor>()->playback();
    QVERIFY(playback->hasVideo());
    const Utterance *u = w.document()->labels().utterance(w.document()->labels().currentUtterance());
    QVERIFY(u);
    QCOMPARE(u->tiers.tiers.size(), std::size_t(2));
    QVERIFY(!w.editor<LabellingEditor>()->videoView()->image().isNull());
    // Play a little with the test clock: the picture follows.
    playback->setManualClock(true);
    playback->play(0.5, 1.5);
    playback->advance(0.2);
    QCOMPARE(w.editor<LabellingEditor>()->videoView()->frameIndex(), TimeBase(30000, 1001).secondsToFrame(0.7));
    playback->pause();
    dvtest::screenshot(&w, QStringLiteral("sample-labelling-editor"));
    // Reopening the file shows the same project.
    auto reader = Project::open(path.toStdString(), OpenMode::ReadOnly);
    QCOMPARE(dv::CorpusStore(*reader).summary().synthetic, 3);
}

void test_SampleCorpusGui::cancelKeepsAnEmptyProject()
{
    QTemporaryDir dir;
    PluginManager plugins;
    MainWindow w(&plugins);
    // Press Cancel as soon as the progress dialog exists (its Cancel button's clicked
    // signal is connected to cancel()).
    QTimer::singleShot(0, &w, [&w] {
        auto *progress = w.findChild<QProgressDialog *>(QStringLiteral("backgroundTaskProgress"));
        QVERIFY(progress);
        progress->cancel();
    });
    const QString path = dir.filePath(QStringLiteral("cancelled.dvproj"));
    QVERIFY(!w.newProjectFromSample(path, 200, 1, QSize(320, 240)));
    QVERIFY(w.document());
    QVERIFY(w.statusBar()->currentMessage().startsWith(QStringLiteral("Cancelled")));
    QVERIFY(w.document()->labels().utterances().empty());
    auto reader = Project::open(path.toStdString(), OpenMode::ReadOnly);
    QCOMPARE(reader->integrityCheck(), std::string("ok"));
}

QTEST_MAIN(test_SampleCorpusGui)
#include "test_samplecorpusgui.moc"
