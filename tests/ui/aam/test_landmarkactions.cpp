// The landmarks editor's frame actions, pressed as a user does (their shortcut keys, or
// their toolbar buttons): `[` / `]` step through the annotated frames, Tab / Shift+Tab
// walk the points (and the arrow keys then move the point Tab chose), Place Mean Shape,
// Copy Nearest, Fit AAM Here, Remove Annotation and Suggest Frames. Each result is read
// back from the project file through LandmarkStore, and checked against the sample
// corpus's ground truth where there is one.

#include "document/labelsfacet.h"
#include "document/modelsfacet.h"
#include "document/projectdocument.h"
#include "dv/aam/landmarkstore.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/store/corpusstore.h"
#include "dv/store/project.h"
#include "editors/landmarkseditor.h"
#include "mainwindow/mainwindow.h"
#include "uitestsupport.h"
#include "widgets/landmarkview.h"

#include <QAction>
#include <QApplication>
#include <QListWidget>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <cmath>
#include <filesystem>
#include <set>

using namespace dv;

namespace {

// Mean distance between corresponding points, in pixels.
double meanError(const Shape2d &a, const Shape2d &b)
{
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        sum += std::hypot(a[i].x - b[i].x, a[i].y - b[i].y);
    return sum / double(a.size());
}

} // namespace

class test_LandmarkActions : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void bracketsStepThroughTheAnnotatedFrames();
    void tabWalksThePointsAndTheArrowsMoveTheOneChosen();
    void placeMeanShapeAtTheNearestAnnotation();
    void copyNearestCopiesTheClosestAnnotatedFrame();
    void fitAamHereMovesTheShapeOntoTheMouth();
    void removeAnnotationDeletesItAndUndoBringsItBack();
    void suggestFramesListsUnannotatedFramesAcrossUtterances();

private:
    std::optional<LandmarkAnnotation> stored(std::int64_t utterance, std::int64_t frame);
    std::optional<LandmarkAnnotation> stored(std::int64_t frame) { return stored(mUtterance, frame); }
    QAction *action(const QString &text);
    void press(int key, Qt::KeyboardModifiers modifiers = {});
    QString statusText() const;

    QTemporaryDir mDir;
    QString mMaster;
    QString mPath;
    int mCopies = 0;
    std::int64_t mUtterance = 0;
    std::string mName;
    std::vector<std::int64_t> mAnnotated; // the first utterance's annotated frames
    std::vector<Shape2d> mTruth; // its ground truth, every frame
    std::unique_ptr<PluginManager> mPlugins;
    std::unique_ptr<MainWindow> mWindow;
    LandmarksEditor *mEditor = nullptr;
    LandmarkView *mView = nullptr;
};

void test_LandmarkActions::initTestCase()
{
    // Three synthetic utterances, each annotated with its true landmarks at four frames
    // spread over it (1/8, 3/8, 5/8 and 7/8 of the way), and a model built from those 12.
    mMaster = dvtest::makeSampleProject(mDir, 3);
    auto p = Project::open(mMaster.toStdString());
    const auto utterances = CorpusStore(*p).utterances();
    QCOMPARE(utterances.size(), std::size_t(3));
    for (const UtteranceSummary &u : utterances) {
        const auto truth = dvtest::sampleGroundTruth(mDir, u.name);
        QCOMPARE(std::int64_t(truth.size()), u.frameCount);
        for (int k = 1; k <= 7; k += 2) {
            const std::int64_t f = u.frameCount * k / 8;
            LandmarkStore(*p).setLandmarks(u.id, {f, "lips-and-jaw-34", truth[std::size_t(f)], "ground truth"});
            if (&u == &utterances.front())
                mAnnotated.push_back(f);
        }
    }
    mUtterance = utterances.front().id;
    mName = utterances.front().name;
    mTruth = dvtest::sampleGroundTruth(mDir, mName);
    QVERIFY(mAnnotated[2] - mAnnotated[1] > 8);
    pipeline::buildProjectModel(*p, {});
}

void test_LandmarkActions::init()
{
    // Each test edits its own copy of the project.
    mPath = mDir.filePath(QStringLiteral("copy-%1.dvproj").arg(++mCopies));
    std::filesystem::copy_file(mMaster.toStdString(), mPath.toStdString());
    mPlugins = std::make_unique<PluginManager>();
    mWindow = std::make_unique<MainWindow>(mPlugins.get());
    mWindow->resize(1280, 860);
    QVERIFY(mWindow->openProject(mPath));
    mWindow->document()->labels().setCurrentUtterance(mUtterance);
    mWindow->showEditor(QStringLiteral("landmarks"));
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    mWindow->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(mWindow.get()));
    mEditor = mWindow->editor<LandmarksEditor>();
    mView = mEditor->view();
    mView->setFocus();
    QCOMPARE(mEditor->currentFrame(), mAnnotated.front()); // opens on the first annotated frame
    QVERIFY(mWindow->document()->models().model());
}

void test_LandmarkActions::cleanup()
{
    mWindow.reset();
    mPlugins.reset();
}

std::optional<LandmarkAnnotation> test_LandmarkActions::stored(std::int64_t utterance, std::int64_t frame)
{
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    return LandmarkStore(*reader).landmarks(utterance, frame);
}

QAction *test_LandmarkActions::action(const QString &text)
{
    for (QToolBar *bar : mWindow->editor<LandmarksEditor>()->toolBars()) {
        for (QAction *a : bar->actions())
            if (a->text() == text)
                return a;
    }
    return nullptr;
}

void test_LandmarkActions::press(int key, Qt::KeyboardModifiers modifiers)
{
    QTest::keyClick(mView, Qt::Key(key), modifiers);
}

QString test_LandmarkActions::statusText() const
{
    return mWindow->statusBar()->currentMessage();
}

void test_LandmarkActions::bracketsStepThroughTheAnnotatedFrames()
{
    auto *frameBox = mWindow->findChild<QToolBar *>(QStringLiteral("landmarksToolBar"))->findChild<QSpinBox *>();
    QVERIFY(frameBox);
    const auto &a = mAnnotated;
    press(Qt::Key_BracketRight);
    QCOMPARE(mEditor->currentFrame(), a[1]);
    QCOMPARE(frameBox->value(), int(a[1]));
    QCOMPARE(mView->shape(), stored(a[1])->points); // the view shows that frame's annotation
    press(Qt::Key_BracketRight);
    press(Qt::Key_BracketRight);
    QCOMPARE(mEditor->currentFrame(), a[3]);
    // At the last one, `]` stays and says why.
    press(Qt::Key_BracketRight);
    QCOMPARE(mEditor->currentFrame(), a[3]);
    QVERIFY2(statusText().startsWith(QStringLiteral("No annotated frame after this one")), qPrintable(statusText()));
    press(Qt::Key_BracketLeft);
    QCOMPARE(mEditor->currentFrame(), a[2]);
    // From a frame between two annotations, each bracket goes to its neighbour.
    const std::int64_t between = a[1] + 3;
    frameBox->setFocus();
    frameBox->selectAll();
    QTest::keyClicks(frameBox, QString::number(between));
    QCOMPARE(mEditor->currentFrame(), between);
    QVERIFY(!stored(between));
    // Back into the picture (a click on the empty corner), where the keys work again.
    QTest::mouseClick(mView, Qt::LeftButton, {}, QPoint(2, mView->height() - 3));
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget *>(mView));
    press(Qt::Key_BracketLeft);
    QCOMPARE(mEditor->currentFrame(), a[1]);
    press(Qt::Key_Period); // one frame on
    press(Qt::Key_BracketRight);
    QCOMPARE(mEditor->currentFrame(), a[2]);
    press(Qt::Key_BracketLeft);
    press(Qt::Key_BracketLeft);
    QCOMPARE(mEditor->currentFrame(), a[0]);
    press(Qt::Key_BracketLeft);
    QCOMPARE(mEditor->currentFrame(), a[0]);
    QVERIFY2(statusText().startsWith(QStringLiteral("No annotated frame before this one")), qPrintable(statusText()));
    QCOMPARE(mWindow->document()->undoStack()->count(), 0); // moving about edits nothing
}

void test_LandmarkActions::tabWalksThePointsAndTheArrowsMoveTheOneChosen()
{
    const Shape2d before = stored(mAnnotated[0])->points;
    QVERIFY(mView->selection().empty());
    press(Qt::Key_Tab);
    QCOMPARE(mView->selection(), std::vector<int>{0});
    press(Qt::Key_Tab);
    press(Qt::Key_Tab);
    QCOMPARE(mView->selection(), std::vector<int>{2});
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget *>(mView)); // Tab walks points, not the focus
    press(Qt::Key_Backtab, Qt::ShiftModifier);
    QCOMPARE(mView->selection(), std::vector<int>{1});
    press(Qt::Key_Backtab, Qt::ShiftModifier);
    press(Qt::Key_Backtab, Qt::ShiftModifier);
    QCOMPARE(mView->selection(), std::vector<int>{33}); // wraps to the last inner lip point
    press(Qt::Key_Tab);
    QCOMPARE(mView->selection(), std::vector<int>{0});
    for (int i = 0; i < 20; ++i)
        press(Qt::Key_Tab);
    QCOMPARE(mView->selection(), std::vector<int>{20}); // the right mouth corner
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget *>(mView));
    dvtest::screenshot(mWindow.get(), QStringLiteral("landmarks-tab-selects-point-20"));

    // The arrows move the point Tab chose, and only that one.
    press(Qt::Key_Right, Qt::ShiftModifier);
    press(Qt::Key_Down);
    const Shape2d after = stored(mAnnotated[0])->points;
    QCOMPARE(after[20].x, before[20].x + 5);
    QCOMPARE(after[20].y, before[20].y + 1);
    for (std::size_t i = 0; i < after.size(); ++i)
        if (i != 20)
            QCOMPARE(after[i], before[i]);
    // Tab ends the run of nudges: the next nudge is its own undo step.
    press(Qt::Key_Tab);
    press(Qt::Key_Up);
    QCOMPARE(stored(mAnnotated[0])->points[21].y, before[21].y - 1);
    QCOMPARE(mWindow->document()->undoStack()->count(), 2);
}

void test_LandmarkActions::placeMeanShapeAtTheNearestAnnotation()
{
    // Go to a frame shortly before the last annotation, far from the first one.
    const std::int64_t frame = mAnnotated[3] - 2;
    mEditor->goToFrame(frame);
    QVERIFY(!stored(frame));
    QVERIFY(mView->shape().empty());
    press(Qt::Key_M);
    const auto placed = stored(frame);
    QVERIFY(placed);
    QCOMPARE(placed->points.size(), std::size_t(34));
    QCOMPARE(placed->source, std::string("manual"));
    QCOMPARE(mView->shape(), placed->points);

    // It is the model's mean shape (no shape parameter moved), in the pose of the nearest
    // annotated frame of this utterance.
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    const auto model = pipeline::loadNewestModel(*reader);
    QVERIFY(model);
    Similarity pose, nearestPose;
    for (double p : model->model.shapeParams(placed->points, &pose))
        QVERIFY2(std::abs(p) < 1e-6, qPrintable(QString::number(p)));
    model->model.shapeParams(stored(mAnnotated[3])->points, &nearestPose);
    QVERIFY2(std::abs(pose.tx - nearestPose.tx) < 1e-6 && std::abs(pose.ty - nearestPose.ty) < 1e-6,
             qPrintable(QStringLiteral("placed at (%1, %2), the nearest annotation is at (%3, %4)")
                            .arg(pose.tx)
                            .arg(pose.ty)
                            .arg(nearestPose.tx)
                            .arg(nearestPose.ty)));
    QVERIFY(std::abs(pose.a - nearestPose.a) < 1e-6 && std::abs(pose.b - nearestPose.b) < 1e-6);
    dvtest::screenshot(mWindow.get(), QStringLiteral("landmarks-mean-shape"));

    QTest::keyClick(mView, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!stored(frame));
}

void test_LandmarkActions::copyNearestCopiesTheClosestAnnotatedFrame()
{
    // Three frames before the third annotation and many after the second: the nearest
    // annotated frame is the next one, not the previous one.
    const std::int64_t frame = mAnnotated[2] - 3;
    QVERIFY(frame - mAnnotated[1] > 3);
    mEditor->goToFrame(frame);
    QVERIFY(!stored(frame));
    press(Qt::Key_C);
    const auto copied = stored(frame);
    QVERIFY(copied);
    QCOMPARE(copied->points, stored(mAnnotated[2])->points);
    QCOMPARE(copied->source, std::string("manual"));
    QCOMPARE(mView->shape(), copied->points);
    QVERIFY2(mEditor->frameList()->findItems(QStringLiteral("frame %1 ").arg(frame), Qt::MatchStartsWith).size() == 1,
             "the frame is listed as annotated");

    // Right after the second annotation, the nearest is the second.
    const std::int64_t early = mAnnotated[1] + 2;
    mEditor->goToFrame(early);
    press(Qt::Key_C);
    QCOMPARE(stored(early)->points, stored(mAnnotated[1])->points);

    // On an annotated frame it takes the nearest other frame, which now is `early`.
    mEditor->goToFrame(mAnnotated[1]);
    const Shape2d own = stored(mAnnotated[1])->points;
    press(Qt::Key_C);
    QCOMPARE(stored(mAnnotated[1])->points, stored(early)->points);
    QCOMPARE(mWindow->document()->undoStack()->count(), 3);
    QTest::keyClick(mView, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(stored(mAnnotated[1])->points, own);
    QCOMPARE(stored(mAnnotated[1])->source, std::string("ground truth"));
}

void test_LandmarkActions::fitAamHereMovesTheShapeOntoTheMouth()
{
    // Between the second and the third annotation, where the mouth has moved most since
    // the nearest annotated frame: copy that frame's shape, then fit the model from it.
    std::int64_t frame = -1;
    double worst = 0;
    for (std::int64_t f = mAnnotated[1] + 1; f < mAnnotated[2]; ++f) {
        const std::int64_t nearest = f - mAnnotated[1] <= mAnnotated[2] - f ? mAnnotated[1] : mAnnotated[2];
        const double e = meanError(mTruth[std::size_t(f)], mTruth[std::size_t(nearest)]);
        if (e > worst) {
            worst = e;
            frame = f;
        }
    }
    mEditor->goToFrame(frame);
    press(Qt::Key_C);
    const Shape2d start = stored(frame)->points;
    const double startError = meanError(start, mTruth[std::size_t(frame)]);
    // A start a user would want to correct: the copied mouth is visibly off.
    QVERIFY2(startError > 1.0, qPrintable(QString::number(startError)));

    QTest::mouseClick(qobject_cast<QToolButton *>(mWindow->findChild<QToolBar *>(QStringLiteral("landmarksToolBar"))
                                                      ->widgetForAction(action(QStringLiteral("Fit AAM Here")))),
                      Qt::LeftButton);
    const auto fitted = stored(frame);
    QVERIFY(fitted);
    QCOMPARE(fitted->source, std::string("fitted"));
    QCOMPARE(mView->shape(), fitted->points);
    const double fitError = meanError(fitted->points, mTruth[std::size_t(frame)]);
    qInfo("frame %lld: copied shape %.2f px from the truth, fitted %.2f px", qlonglong(frame), startError, fitError);
    QVERIFY2(fitError < 0.5 * startError && fitError < 1.0,
             qPrintable(QStringLiteral("start %1 px, fitted %2 px").arg(startError).arg(fitError)));
    QVERIFY2(statusText().startsWith(QStringLiteral("Fitted in ")), qPrintable(statusText()));
    dvtest::screenshot(mWindow.get(), QStringLiteral("landmarks-fitted"));

    // The F key does the same, and one Ctrl+Z takes the fit back to the copied start.
    press(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(stored(frame)->points, start);
    press(Qt::Key_F);
    QCOMPARE(stored(frame)->points, fitted->points);
    QCOMPARE(mWindow->document()->undoStack()->count(), 2);
}

void test_LandmarkActions::removeAnnotationDeletesItAndUndoBringsItBack()
{
    const std::int64_t frame = mAnnotated[1];
    const LandmarkAnnotation before = *stored(frame);
    mEditor->goToFrame(frame);
    auto listed = [&] {
        return mEditor->frameList()
            ->findItems(QStringLiteral("frame %1 · annotated").arg(frame), Qt::MatchStartsWith)
            .size();
    };
    QCOMPARE(listed(), 1);
    press(Qt::Key_Delete, Qt::ControlModifier);
    QVERIFY(!stored(frame));
    QVERIFY(stored(mAnnotated[0]) && stored(mAnnotated[2])); // the others stay
    QVERIFY(mView->shape().empty());
    QCOMPARE(listed(), 0);
    QCOMPARE(mWindow->document()->undoStack()->count(), 1);
    // On a frame without annotation it does nothing, and makes no undo step.
    press(Qt::Key_Delete, Qt::ControlModifier);
    QCOMPARE(mWindow->document()->undoStack()->count(), 1);

    press(Qt::Key_Z, Qt::ControlModifier);
    const auto back = stored(frame);
    QVERIFY(back);
    QCOMPARE(back->points, before.points);
    QCOMPARE(back->source, before.source);
    QCOMPARE(listed(), 1);
    QCOMPARE(mView->shape(), before.points);
}

void test_LandmarkActions::suggestFramesListsUnannotatedFramesAcrossUtterances()
{
    // Suggest Frames has no key: click its toolbar button.
    QAction *suggest = action(QStringLiteral("Suggest Frames"));
    QVERIFY(suggest);
    QToolButton *button = nullptr;
    for (QObject *o : suggest->associatedObjects())
        button = button ? button : qobject_cast<QToolButton *>(o);
    QVERIFY(button && button->isVisible());
    QTest::mouseClick(button, Qt::LeftButton);
    // "20 frame(s) suggested" untranslated, as QTEST_MAIN installs no translator.
    QVERIFY2(statusText().startsWith(QStringLiteral("20 frame"))
                 && statusText().endsWith(QStringLiteral("suggested in the Frames list")),
             qPrintable(statusText()));

    std::map<QString, std::int64_t> ids;
    for (const UtteranceSummary &u : mWindow->document()->labels().utterances())
        ids[QString::fromStdString(u.name)] = u.id;
    QListWidget *list = mEditor->frameList();
    std::set<std::pair<std::int64_t, std::int64_t>> suggested;
    std::set<std::int64_t> utterances;
    QListWidgetItem *elsewhere = nullptr; // a suggestion in another utterance
    for (int i = 0; i < list->count(); ++i) {
        const QString text = list->item(i)->text();
        if (!text.startsWith(QStringLiteral("suggested: ")))
            continue;
        // "suggested: NAME, frame N"
        const QString name = text.mid(11).section(QStringLiteral(", frame "), 0, 0);
        const std::int64_t frame = text.section(QStringLiteral(", frame "), 1, 1).toLongLong();
        QVERIFY2(ids.count(name), qPrintable(text));
        QVERIFY2(!stored(ids[name], frame), qPrintable(text + QStringLiteral(" is annotated already")));
        QVERIFY2(suggested.insert({ids[name], frame}).second, qPrintable(text + QStringLiteral(" twice")));
        utterances.insert(ids[name]);
        if (ids[name] != mUtterance && !elsewhere)
            elsewhere = list->item(i);
    }
    QCOMPARE(suggested.size(), std::size_t(20));
    QCOMPARE(utterances.size(), std::size_t(3)); // spread over every utterance
    dvtest::screenshot(mWindow.get(), QStringLiteral("landmarks-suggested-frames"));

    // One click on a suggestion in another utterance opens it; annotating it there
    // (Copy Nearest) takes it off the list, and the other suggestions stay.
    QVERIFY(elsewhere);
    const QString text = elsewhere->text();
    const std::int64_t utt = ids[text.mid(11).section(QStringLiteral(", frame "), 0, 0)];
    const std::int64_t frame = text.section(QStringLiteral(", frame "), 1, 1).toLongLong();
    list->scrollToItem(elsewhere);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(elsewhere).center());
    QCOMPARE(mWindow->document()->labels().currentUtterance(), utt);
    QCOMPARE(mEditor->currentFrame(), frame);
    // On a loaded machine the suggesting shows a progress dialog, and when it closes
    // Xvfb (no window manager) gives the activation back to no window, so the shortcut
    // would go nowhere: the window is activated again, as a click on it would.
    mWindow->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(mWindow.get()));
    mView->setFocus();
    press(Qt::Key_C);
    QVERIFY(stored(utt, frame));
    QCOMPARE(list->findItems(QStringLiteral("suggested: "), Qt::MatchStartsWith).size(), 19);
    QCOMPARE(list->findItems(text, Qt::MatchExactly).size(), 0);
}

QTEST_MAIN(test_LandmarkActions)
#include "test_landmarkactions.moc"
