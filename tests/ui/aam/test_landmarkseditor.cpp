// The AAM in the studio: drag landmarks (stored, one undo step), rubber-band selection,
// build a model from the model editor and watch the mode explorer move, track an utterance
// and see its status change in the corpus table. Screenshots of each.

#include "document/labelsfacet.h"
#include "document/landmarksfacet.h"
#include "document/modelsfacet.h"
#include "document/projectdocument.h"
#include "dv/aam/landmarkstore.h"
#include "dv/aam/trackstore.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/sample/samplecorpus.h"
#include "dv/store/corpusstore.h"
#include "dv/store/importer.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "editors/corpuseditor.h"
#include "editors/landmarkseditor.h"
#include "editors/modeleditor.h"
#include "mainwindow/mainwindow.h"
#include "models/utterancetablemodel.h"
#include "uitestsupport.h"
#include "widgets/landmarkview.h"
#include "widgets/modelview.h"
#include "widgets/residualplot.h"

#include <QListWidget>
#include <QProgressDialog>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>
#include <QTableView>
#include <QTest>
#include <QDoubleSpinBox>
#include <QTimer>
#include <QUndoGroup>
#include <QUndoStack>

using namespace dv;

class test_LandmarksEditor : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void dragALandmarkIsStoredAndUndone();
    void rubberBandMovesPointsTogether();
    void buildModelAndTheExplorerFollowsTheSliders();
    void aDamagedModelIsRefusedInTheModelEditor();
    void editsAreRefusedWhileTrackingRunsAndCancelKeepsTheProject();
    void trackingChangesTheStatusColumn();
    void oneClickInTheFramesListGoesToTheFrame();

private:
    LandmarkAnnotation stored(std::int64_t frame);
    QPoint pointOnScreen(int index);

    QTemporaryDir mDir;
    QString mPath;
    std::int64_t mUtterance = 0;
    std::int64_t mFrame = 0;
    std::unique_ptr<PluginManager> mPlugins;
    std::unique_ptr<MainWindow> mWindow;
    LandmarksEditor *mEditor = nullptr;
    LandmarkView *mView = nullptr;
};

void test_LandmarksEditor::initTestCase()
{
    // A small synthetic corpus with 12 annotated frames (ground truth as the clicks).
    sample::SampleCorpusOptions o;
    o.outDir = mDir.filePath(QStringLiteral("corpus")).toStdString();
    o.sentences = 4;
    o.speech = sample::SpeechSource::Shipped;
    sample::generateSampleCorpus(o);
    mPath = mDir.filePath(QStringLiteral("sample.dvproj"));
    auto p = Project::create(mPath.toStdString());
    ImportOptions io;
    io.synthetic = true;
    QCOMPARE(importSources(*p, planFolderImport(o.outDir).sources, io).imported, 4);
    QCOMPARE(pipeline::annotateFromGroundTruth(*p, 12), 12);
}

void test_LandmarksEditor::init()
{
    mPlugins = std::make_unique<PluginManager>();
    mWindow = std::make_unique<MainWindow>(mPlugins.get());
    mWindow->resize(1280, 860);
    QVERIFY(mWindow->openProject(mPath));
    // The first utterance with an annotation, at its first annotated frame.
    for (const UtteranceSummary &u : mWindow->document()->labels().utterances()) {
        if (!mWindow->document()->landmarks().annotations(u.id).empty()) {
            mUtterance = u.id;
            mFrame = mWindow->document()->landmarks().annotations(u.id).front().frame;
            break;
        }
    }
    QVERIFY(mUtterance);
    mWindow->document()->labels().setCurrentUtterance(mUtterance);
    mWindow->showEditor(QStringLiteral("landmarks"));
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    mEditor = mWindow->editor<LandmarksEditor>();
    mView = mEditor->view();
    mEditor->goToFrame(mFrame);
    mView->fitToWindow();
    QCOMPARE(mEditor->currentFrame(), mFrame);
}

void test_LandmarksEditor::cleanup()
{
    mWindow.reset();
    mPlugins.reset();
}

LandmarkAnnotation test_LandmarksEditor::stored(std::int64_t frame)
{
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    const auto a = dv::LandmarkStore(*reader).landmarks(mUtterance, frame);
    return a ? *a : LandmarkAnnotation{};
}

QPoint test_LandmarksEditor::pointOnScreen(int index)
{
    return mView->toWidget(mView->shape()[std::size_t(index)]).toPoint();
}

void test_LandmarksEditor::dragALandmarkIsStoredAndUndone()
{
    const LandmarkAnnotation before = stored(mFrame);
    QCOMPARE(before.points.size(), std::size_t(34));
    const int corner = 20; // the right mouth corner
    const QPoint from = pointOnScreen(corner);
    const QPoint to = from + QPoint(24, -9);
    QTest::mousePress(mView, Qt::LeftButton, {}, from);
    QTest::mouseMove(mView, from + QPoint(8, -3));
    QTest::mouseMove(mView, from + QPoint(16, -6));
    QTest::mouseMove(mView, to);
    QTest::mouseRelease(mView, Qt::LeftButton, {}, to);

    const LandmarkAnnotation after = stored(mFrame);
    const double dx = 24 / mView->zoom(), dy = -9 / mView->zoom();
    QVERIFY(std::abs(after.points[corner].x - (before.points[corner].x + dx)) < 1e-9);
    QVERIFY(std::abs(after.points[corner].y - (before.points[corner].y + dy)) < 1e-9);
    QCOMPARE(after.points[0], before.points[0]); // the others stay
    QCOMPARE(after.source, std::string("manual"));
    QUndoStack *stack = mWindow->document()->undoStack();
    QCOMPARE(stack->count(), 1); // one step for the whole drag

    QTest::keyClick(mView, Qt::Key_Z, Qt::ControlModifier);
    const LandmarkAnnotation undone = stored(mFrame);
    QCOMPARE(undone.points, before.points);
    QCOMPARE(undone.source, before.source);

    // Arrow keys nudge the selected point by one pixel; a run of nudges is one step.
    QCOMPARE(mView->selection(), std::vector<int>{corner});
    QTest::keyClick(mView, Qt::Key_Left);
    QTest::keyClick(mView, Qt::Key_Left);
    QCOMPARE(stored(mFrame).points[corner].x, before.points[corner].x - 2);
    QCOMPARE(stack->index(), 1);
}

void test_LandmarksEditor::rubberBandMovesPointsTogether()
{
    const LandmarkAnnotation before = stored(mFrame);
    // A band round the inner lip, from above-left to below-right of its points.
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (int i = 26; i < 34; ++i) {
        const QPointF w = mView->toWidget(before.points[std::size_t(i)]);
        x0 = std::min(x0, w.x());
        y0 = std::min(y0, w.y());
        x1 = std::max(x1, w.x());
        y1 = std::max(y1, w.y());
    }
    // Start the band on empty image: left of the inner corner but inside the outer lip.
    const QPoint a(int(x0) - 3, int(y0) - 3), b(int(x1) + 3, int(y1) + 3);
    QTest::mousePress(mView, Qt::LeftButton, {}, a);
    QTest::mouseMove(mView, (a + b) / 2);
    QTest::mouseMove(mView, b);
    QTest::mouseRelease(mView, Qt::LeftButton, {}, b);
    std::vector<int> selection = mView->selection();
    // The band holds the inner lip (and may catch outer points close to it).
    for (int i = 26; i < 34; ++i)
        QVERIFY2(std::find(selection.begin(), selection.end(), i) != selection.end(), qPrintable(QString::number(i)));
    const QPoint grab = pointOnScreen(28);
    QTest::mousePress(mView, Qt::LeftButton, {}, grab);
    QTest::mouseMove(mView, grab + QPoint(0, 12));
    QTest::mouseRelease(mView, Qt::LeftButton, {}, grab + QPoint(0, 12));
    const LandmarkAnnotation after = stored(mFrame);
    for (int i : selection)
        QVERIFY(std::abs(after.points[std::size_t(i)].y - (before.points[std::size_t(i)].y + 12 / mView->zoom())) < 1e-9);
    QCOMPARE(after.points[0], before.points[0]);
    dvtest::screenshot(mWindow.get(), QStringLiteral("landmarks-editor"));
}

void test_LandmarksEditor::buildModelAndTheExplorerFollowsTheSliders()
{
    mWindow->showEditor(QStringLiteral("model"));
    ModelEditor *editor = mWindow->editor<ModelEditor>();
    QVERIFY(editor->buildButton()->isEnabled());
    // The jaw rim: automatic by default (video frames only here, so 35%); typed down to
    // 0 the model has none, and back to automatic.
    QCOMPARE(editor->jawRimBox()->text(), QStringLiteral("Automatic"));
    QTest::mouseClick(editor->buildButton(), Qt::LeftButton);
    QVERIFY(mWindow->document()->models().model());
    QCOMPARE(mWindow->document()->models().model()->model.options().jawRim, 0.35);
    editor->jawRimBox()->setFocus();
    editor->jawRimBox()->selectAll();
    QTest::keyClicks(editor->jawRimBox(), QStringLiteral("0"));
    QTest::keyClick(editor->jawRimBox(), Qt::Key_Return);
    QCOMPARE(editor->jawRimBox()->value(), 0.0);
    QTest::mouseClick(editor->buildButton(), Qt::LeftButton);
    QCOMPARE(mWindow->document()->models().model()->model.options().jawRim, 0.0);
    QTest::keyClick(editor->jawRimBox(), Qt::Key_Down);
    QCOMPARE(editor->jawRimBox()->text(), QStringLiteral("Automatic"));
    QTest::mouseClick(editor->buildButton(), Qt::LeftButton);
    QVERIFY(mWindow->document()->models().model());
    QVERIFY(!editor->sliders().empty());
    const QImage mean = editor->modelView()->image();
    QVERIFY(!mean.isNull());
    // Move the first shape mode with the keyboard: the picture changes.
    QSlider *slider = editor->sliders().front().slider;
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_PageUp);
    QTest::keyClick(slider, Qt::Key_PageUp);
    QCOMPARE(slider->value(), 100);
    const QImage moved = editor->modelView()->image();
    QVERIFY(moved != mean);
    int different = 0;
    for (int y = 0; y < moved.height(); y += 2)
        for (int x = 0; x < moved.width(); x += 2)
            different += moved.pixel(x, y) != mean.pixel(x, y);
    QVERIFY2(different > 200, qPrintable(QString::number(different)));
    dvtest::screenshot(mWindow.get(), QStringLiteral("model-editor"));
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    QVERIFY(dv::ModelStore(*reader).newestModel("aam"));
}

void test_LandmarksEditor::aDamagedModelIsRefusedInTheModelEditor()
{
    // Store a copy of the model built above with one bit flipped, as the newest model.
    mWindow.reset();
    std::int64_t damaged = 0;
    {
        auto p = Project::open(mPath.toStdString());
        ModelStore models(*p);
        std::string bytes = models.modelData(models.newestModel("aam")->id);
        bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x04);
        damaged = models.addModel({0, "damaged", "aam", "lips-and-jaw-34", "", "", ""}, bytes);
    }
    init();
    mWindow->showEditor(QStringLiteral("model"));
    ModelEditor *editor = mWindow->editor<ModelEditor>();
    QVERIFY(!mWindow->document()->models().model());
    QVERIFY2(mWindow->document()->models().modelError().contains(QStringLiteral("checksum")),
             qPrintable(mWindow->document()->models().modelError()));
    QVERIFY(editor->statusText().contains(QStringLiteral("The stored model cannot be used.")));
    QVERIFY(editor->statusText().contains(QStringLiteral("(damaged) cannot be used: the stored appearance model is damaged")));
    QVERIFY(editor->sliders().empty());
    dvtest::screenshot(mWindow.get(), QStringLiteral("model-editor-damaged-model"));
    // Remove it again for the tests that follow.
    mWindow.reset();
    ModelStore(*Project::open(mPath.toStdString())).removeModel(damaged);
}

void test_LandmarksEditor::editsAreRefusedWhileTrackingRunsAndCancelKeepsTheProject()
{
    ProjectDocument *doc = mWindow->document();
    QVERIFY(doc->models().model());
    const LandmarkAnnotation before = stored(mFrame);
    const int steps = doc->undoStack()->count();
    QStringList errors;
    connect(doc, &ProjectDocument::errorOccurred, this, [&](const QString &m) { errors << m; });
    bool busyMeanwhile = false, undoMeanwhile = true;
    LandmarkAnnotation during;
    // Runs inside the job's event loop, at its first turn: the job has just started.
    auto duringJob = [&] {
        busyMeanwhile = doc->isBusy();
        undoMeanwhile = mWindow->findChild<QUndoGroup *>() ? mWindow->findChild<QUndoGroup *>()->canUndo() : true;
        // Drag the right mouth corner with the mouse, as in the drag test.
        const QPoint from = pointOnScreen(20), to = from + QPoint(24, -9);
        QTest::mousePress(mView, Qt::LeftButton, {}, from);
        QTest::mouseMove(mView, from + QPoint(12, -4));
        QTest::mouseMove(mView, to);
        QTest::mouseRelease(mView, Qt::LeftButton, {}, to);
        during = stored(mFrame);
        auto *progress = mWindow->findChild<QProgressDialog *>(QStringLiteral("backgroundTaskProgress"));
        QVERIFY(progress);
        progress->cancel();
    };
    const auto started = connect(doc, &ProjectDocument::busyChanged, this, [&](bool busy) {
        if (busy)
            QTimer::singleShot(0, this, duringJob);
    });
    mView->setFocus();
    QTest::keyClick(mView, Qt::Key_T, Qt::ControlModifier | Qt::ShiftModifier); // Track All
    disconnect(started);
    QVERIFY(busyMeanwhile);
    QVERIFY(!undoMeanwhile);
    QVERIFY2(!errors.isEmpty() && errors.front().startsWith(QStringLiteral("Tracking is running")),
             qPrintable(errors.join(QLatin1Char('|'))));
    // The drag was refused: nothing stored, no undo step, and the view shows what is stored.
    QCOMPARE(during.points, before.points);
    QCOMPARE(stored(mFrame).points, before.points);
    QCOMPARE(doc->undoStack()->count(), steps);
    QCOMPARE(mView->shape(), before.points);
    QVERIFY(!doc->isBusy());
    QVERIFY2(mWindow->statusBar()->currentMessage().contains(QStringLiteral("cancelled")),
             qPrintable(mWindow->statusBar()->currentMessage()));
    // The project is consistent: each utterance has a whole track or none.
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    QCOMPARE(reader->integrityCheck(), std::string("ok"));
    const auto model = ModelStore(*reader).newestModel("aam");
    QVERIFY(model);
    int whole = 0;
    for (const UtteranceSummary &u : CorpusStore(*reader).utterances()) {
        const auto track = TrackStore(*reader).track(u.id, model->id);
        QVERIFY2(track.empty() || std::int64_t(track.size()) == u.frameCount, qPrintable(QString::number(track.size())));
        whole += !track.empty();
    }
    QVERIFY2(whole < 4, "cancelled before every utterance was tracked");
    // And editing works again.
    const QPoint from = pointOnScreen(20);
    QTest::mousePress(mView, Qt::LeftButton, {}, from);
    QTest::mouseMove(mView, from + QPoint(10, 0));
    QTest::mouseRelease(mView, Qt::LeftButton, {}, from + QPoint(10, 0));
    QVERIFY(stored(mFrame).points[20].x > before.points[20].x);
    QTest::keyClick(mView, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(stored(mFrame).points, before.points);
}

void test_LandmarksEditor::trackingChangesTheStatusColumn()
{
    if (!mWindow->document()->models().model()) {
        mWindow->showEditor(QStringLiteral("model"));
        QVERIFY(mWindow->editor<ModelEditor>()->buildModel());
        mWindow->showEditor(QStringLiteral("landmarks"));
    }
    QAbstractItemModel *table = mWindow->editor<CorpusEditor>()->table()->model();
    auto rowOf = [&] {
        for (int r = 0; r < table->rowCount(); ++r)
            if (table->index(r, 0).data(UtteranceTableModel::IdRole).toLongLong() == mUtterance)
                return r;
        return -1;
    };
    const int row = rowOf();
    QVERIFY(row >= 0);
    const QString statusBefore = table->index(row, UtteranceTableModel::Status).data().toString();
    QCOMPARE(table->index(row, UtteranceTableModel::Tracked).data().toString(), QString());
    // Ctrl+T in the editor tracks this utterance.
    mView->setFocus();
    QTest::keyClick(mView, Qt::Key_T, Qt::ControlModifier);
    const UtteranceSummary *s = nullptr;
    for (const UtteranceSummary &u : mWindow->document()->labels().utterances())
        if (u.id == mUtterance)
            s = &u;
    QVERIFY(s);
    QCOMPARE(mWindow->document()->progress(mUtterance).trackedFrames, int(s->frameCount));
    const QString tracked = table->index(row, UtteranceTableModel::Tracked).data().toString();
    QVERIFY2(tracked.startsWith(QString::number(s->frameCount)), qPrintable(tracked));
    QVERIFY(table->index(row, UtteranceTableModel::Status).data().toString() != statusBefore);
    QVERIFY(table->index(row, UtteranceTableModel::Status).data().toString().startsWith(QStringLiteral("tracked")));
    // A frame without annotation now shows its track.
    std::int64_t plain = 0;
    while (mWindow->document()->landmarks().annotation(mUtterance, plain))
        ++plain;
    mEditor->goToFrame(plain);
    QCOMPARE(mView->shape().size(), std::size_t(34));
    dvtest::screenshot(mWindow.get(), QStringLiteral("tracking"));
    mWindow->showEditor(QStringLiteral("corpus"));
    dvtest::screenshot(mWindow.get(), QStringLiteral("corpus-tracked"));
}

void test_LandmarksEditor::oneClickInTheFramesListGoesToTheFrame()
{
    // Annotated, flagged and suggested frames share the list; one click reaches any of them.
    QListWidget *list = mEditor->frameList();
    QListWidgetItem *other = nullptr;
    for (int i = 0; i < list->count() && !other; ++i)
        if (!list->item(i)->text().startsWith(QStringLiteral("frame %1 ").arg(mFrame)))
            other = list->item(i);
    QVERIFY2(other, "the list holds a second frame");
    const std::int64_t target = other->text().section(QLatin1Char(' '), 1, 1).toLongLong();
    QVERIFY(target != mFrame);
    list->scrollToItem(other);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(other).center());
    QCOMPARE(mEditor->currentFrame(), target);
    QCOMPARE(mView->shape().size(), std::size_t(34));
}

QTEST_MAIN(test_LandmarksEditor)
#include "test_landmarkseditor.moc"
