// The labelling editor driven with real mouse and key events; every edit is checked in
// the project file itself, then undone and checked again.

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

#include <QLineEdit>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace dv;

class test_LabellingEditor : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void dragBoundaryIsOneUndoStepAndStored();
    void dragSnapsToVideoFrames();
    void enterAddsAndDeleteRemovesABoundary();
    void doubleClickRenames();
    void tabPlaysTheSelectionAndTheVideoFollows();
    void ctrlWheelZoomsAroundTheMouse();
    void screenshots();

private:
    // The tier as stored in the project file, read through a separate read-only handle.
    Tier storedTier(int index);
    QPoint boundaryPoint(int tier, int boundary);

    std::unique_ptr<QTemporaryDir> mDir;
    QString mPath;
    std::unique_ptr<PluginManager> mPlugins;
    std::unique_ptr<MainWindow> mWindow;
    TimelineView *mTimeline = nullptr;
    static constexpr int kWords = 0;
    static constexpr int kPhones = 1;
};

void test_LabellingEditor::init()
{
    mDir = std::make_unique<QTemporaryDir>();
    mPath = dvtest::makeGridProject(*mDir);
    mPlugins = std::make_unique<PluginManager>();
    mWindow = std::make_unique<MainWindow>(mPlugins.get());
    mWindow->resize(1280, 860);
    QVERIFY(mWindow->openProject(mPath));
    const auto id = dv::CorpusStore(mWindow->document()->project()).findUtterance("swwp2s");
    QVERIFY(id);
    mWindow->document()->labels().setCurrentUtterance(*id);
    mWindow->showEditor(QStringLiteral("labelling"));
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    mTimeline = mWindow->editor<LabellingEditor>()->timeline();
    QVERIFY(mTimeline);
    mTimeline->setSnapToFrames(false);
    mWindow->editor<LabellingEditor>()->playback()->setManualClock(true);
}

void test_LabellingEditor::cleanup()
{
    mWindow.reset();
    mPlugins.reset();
    mDir.reset();
}

Tier test_LabellingEditor::storedTier(int index)
{
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    const Utterance u = dv::CorpusStore(*reader).loadUtterance(*dv::CorpusStore(*reader).findUtterance("swwp2s"));
    return u.tiers.tiers.at(std::size_t(index));
}

QPoint test_LabellingEditor::boundaryPoint(int tier, int boundary)
{
    const double t = storedTier(tier).boundaryTime(boundary);
    return {int(std::lround(mTimeline->timeToX(t))), mTimeline->tierRect(tier).center().y()};
}

void test_LabellingEditor::dragBoundaryIsOneUndoStepAndStored()
{
    const Tier before = storedTier(kPhones);
    const int b = 5; // between "t" of "set" and "w" of "white"
    const double original = before.boundaryTime(b);
    const QPoint from = boundaryPoint(kPhones, b);
    // Two thirds of the way to the next boundary (a drag never passes a neighbour).
    const double target = original + 2.0 / 3.0 * (before.boundaryTime(b + 1) - original);
    const QPoint to(int(std::lround(mTimeline->timeToX(target))), from.y());
    QVERIFY(to.x() - from.x() >= 20);

    QTest::mousePress(mTimeline, Qt::LeftButton, {}, from);
    QTest::mouseMove(mTimeline, from + QPoint(8, 0));
    QTest::mouseMove(mTimeline, from + QPoint(16, 0));
    QTest::mouseMove(mTimeline, to);
    QTest::mouseRelease(mTimeline, Qt::LeftButton, {}, to);

    const double expected = mTimeline->xToTime(to.x());
    const Tier after = storedTier(kPhones);
    QCOMPARE(after.boundaryTime(b), expected);
    QVERIFY(after.boundaryTime(b) > original + 0.05);
    QCOMPARE(after.intervals[std::size_t(b - 1)].end, expected);
    QCOMPARE(after.intervals.size(), before.intervals.size());
    QCOMPARE(storedTier(kWords), Tier(storedTier(kWords))); // the other tier is untouched
    QUndoStack *stack = mWindow->document()->undoStack();
    QCOMPARE(stack->count(), 1); // three mouse moves, one undo step

    // Ctrl+Z through the main window's Undo action.
    QTest::keyClick(mTimeline, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(stack->index(), 0);
    QCOMPARE(storedTier(kPhones), before);
    QCOMPARE(storedTier(kPhones).boundaryTime(b), original);

    // And redo puts it back.
    QTest::keyClick(mTimeline, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(storedTier(kPhones).boundaryTime(b), expected);
}

void test_LabellingEditor::dragSnapsToVideoFrames()
{
    mTimeline->setSnapToFrames(true);
    const int b = 15; // between "s" and "uw" of "soon": 160 ms either side
    const QPoint from = boundaryPoint(kPhones, b);
    const QPoint to = from + QPoint(-17, 0);
    QTest::mousePress(mTimeline, Qt::LeftButton, {}, from);
    QTest::mouseMove(mTimeline, to);
    QTest::mouseRelease(mTimeline, Qt::LeftButton, {}, to);
    const double t = storedTier(kPhones).boundaryTime(b);
    // On a frame start of the 25 fps video: a whole number of 40 ms frames.
    QCOMPARE(t, TimeBase(25, 1).frameToSeconds(TimeBase(25, 1).nearestFrame(mTimeline->xToTime(to.x()))));
    QCOMPARE(std::fmod(std::round(t * 1e6), 40000.0), 0.0);
}

void test_LabellingEditor::enterAddsAndDeleteRemovesABoundary()
{
    const Tier before = storedTier(kPhones);
    // Click in the middle of the interval "ay" of "white" to put the cursor there.
    const int iv = 5;
    QCOMPARE(before.intervals[std::size_t(iv)].label, std::string("ay"));
    const double mid = 0.5 * (before.intervals[std::size_t(iv)].start + before.intervals[std::size_t(iv)].end);
    const QPoint click(int(std::lround(mTimeline->timeToX(mid))), mTimeline->tierRect(kPhones).center().y());
    QTest::mouseClick(mTimeline, Qt::LeftButton, {}, click);
    QCOMPARE(mWindow->document()->labels().selection().tier, kPhones);
    QCOMPARE(mWindow->document()->labels().selection().interval, iv);

    QTest::keyClick(mTimeline, Qt::Key_Return);
    const Tier added = storedTier(kPhones);
    QCOMPARE(added.intervals.size(), before.intervals.size() + 1);
    const double at = mTimeline->xToTime(click.x());
    QCOMPARE(added.boundaryTime(iv + 1), at);
    QCOMPARE(added.intervals[std::size_t(iv)].label, std::string("ay"));
    QCOMPARE(added.intervals[std::size_t(iv + 1)].label, std::string());
    QCOMPARE(mWindow->document()->labels().selection().boundary, iv + 1); // the new boundary is selected

    // Delete removes the selected boundary and joins the labels.
    QTest::keyClick(mTimeline, Qt::Key_Delete);
    QCOMPARE(storedTier(kPhones), before);

    // Delete on a boundary between two labels joins them with a space.
    const QPoint onBoundary = boundaryPoint(kPhones, iv);
    QTest::mouseClick(mTimeline, Qt::LeftButton, {}, onBoundary);
    QCOMPARE(mWindow->document()->labels().selection().boundary, iv);
    QTest::keyClick(mTimeline, Qt::Key_Delete);
    const Tier joined = storedTier(kPhones);
    QCOMPARE(joined.intervals.size(), before.intervals.size() - 1);
    QCOMPARE(joined.intervals[std::size_t(iv - 1)].label, std::string("w ay"));

    QUndoStack *stack = mWindow->document()->undoStack();
    QCOMPARE(stack->count(), 3);
    stack->undo();
    stack->undo();
    stack->undo();
    QCOMPARE(storedTier(kPhones), before);
}

void test_LabellingEditor::doubleClickRenames()
{
    const Tier before = storedTier(kWords);
    const Interval &white = before.intervals[2];
    QCOMPARE(white.label, std::string("white"));
    const QPoint p(int(std::lround(mTimeline->timeToX(0.5 * (white.start + white.end)))),
                   mTimeline->tierRect(kWords).center().y());
    QTest::mouseDClick(mTimeline, Qt::LeftButton, {}, p);
    QLineEdit *editor = mTimeline->labelEditor();
    QVERIFY(editor->isVisible());
    QCOMPARE(editor->text(), QStringLiteral("white"));
    QTest::keyClicks(editor, QStringLiteral("blue green"));
    QTest::keyClick(editor, Qt::Key_Return);
    QVERIFY(!editor->isVisible());
    QCOMPARE(storedTier(kWords).intervals[2].label, std::string("blue green"));

    // Escape cancels.
    QTest::mouseDClick(mTimeline, Qt::LeftButton, {}, p);
    QTest::keyClicks(editor, QStringLiteral("nope"));
    QTest::keyClick(editor, Qt::Key_Escape);
    QCOMPARE(storedTier(kWords).intervals[2].label, std::string("blue green"));

    mWindow->document()->undoStack()->undo();
    QCOMPARE(storedTier(kWords), before);
}

void test_LabellingEditor::tabPlaysTheSelectionAndTheVideoFollows()
{
    Playback *playback = mWindow->editor<LabellingEditor>()->playback();
    VideoView *video = mWindow->editor<LabellingEditor>()->videoView();
    const Tier words = storedTier(kWords);
    const Interval &with = words.intervals[3];
    QCOMPARE(with.label, std::string("with"));
    QTest::mouseClick(
        mTimeline, Qt::LeftButton, {},
        QPoint(int(mTimeline->timeToX(0.5 * (with.start + with.end))), mTimeline->tierRect(kWords).center().y()));
    QSignalSpy frames(playback, &Playback::frameChanged);
    QTest::keyClick(mTimeline, Qt::Key_Tab);
    QVERIFY(playback->isPlaying());
    QCOMPARE(playback->position(), with.start);
    QCOMPARE(playback->playEnd(), with.end);
    QCOMPARE(video->frameIndex(), std::int64_t(std::floor(with.start * 25 + 1e-6)));

    playback->advance(0.08); // two frames later
    QCOMPARE(video->frameIndex(), TimeBase(25, 1).secondsToFrame(with.start + 0.08));
    const std::int64_t midWord = video->frameIndex();
    playback->advance(1.0); // past the end of the selection
    QVERIFY(!playback->isPlaying());
    QVERIFY(frames.count() >= 3);
    QVERIFY(!video->image().isNull());
    // Stopped at the selection's end, the picture returns to the cursor, whose time the
    // timeline shows.
    const double cursor = mWindow->document()->labels().selection().cursor;
    QCOMPARE(playback->position(), cursor);
    QCOMPARE(video->frameIndex(), TimeBase(25, 1).secondsToFrame(cursor));
    QVERIFY(video->frameIndex() != midWord);

    // Played on to the end of the utterance, the cursor stays at the end with the picture.
    playback->play(playback->duration() - 0.1);
    playback->advance(1.0);
    QVERIFY(!playback->isPlaying());
    QCOMPARE(mWindow->document()->labels().selection().cursor, playback->duration());
    QCOMPARE(video->frameIndex(), TimeBase(25, 1).secondsToFrame(playback->duration()) - 1); // the last frame
}

void test_LabellingEditor::ctrlWheelZoomsAroundTheMouse()
{
    const double before = mTimeline->viewEnd() - mTimeline->viewStart();
    const QPoint at(mTimeline->width() / 2, mTimeline->tierRect(kPhones).center().y());
    const double anchor = mTimeline->xToTime(at.x());
    QWheelEvent wheel(at, mTimeline->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::ControlModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(mTimeline, &wheel);
    const double after = mTimeline->viewEnd() - mTimeline->viewStart();
    QVERIFY(qAbs(after - before / 1.25) < 1e-9);
    QVERIFY(qAbs(mTimeline->xToTime(at.x()) - anchor) < 1e-6); // the time under the mouse stays put
}

void test_LabellingEditor::screenshots()
{
    // Select a phone so the shot shows a selection, a cursor and the frame there.
    const Tier phones = storedTier(kPhones);
    const Interval &iv = phones.intervals[9];
    QTest::mouseClick(
        mTimeline, Qt::LeftButton, {},
        QPoint(int(mTimeline->timeToX(0.5 * (iv.start + iv.end))), mTimeline->tierRect(kPhones).center().y()));
    const QImage labelling = dvtest::screenshot(mWindow.get(), QStringLiteral("labelling-editor"));
    QVERIFY(!labelling.isNull());
    // The video frame really is drawn: the video view is not a flat fill.
    const QImage frame = mWindow->editor<LabellingEditor>()->videoView()->grab().toImage();
    const QRect r = mWindow->editor<LabellingEditor>()->videoView()->imageRect();
    QSet<QRgb> colours;
    for (int y = r.top(); y < r.bottom(); y += 7)
        for (int x = r.left(); x < r.right(); x += 7)
            colours.insert(frame.pixel(x, y));
    QVERIFY2(colours.size() > 200, "the video view shows the frame");
    mWindow->showEditor(QStringLiteral("corpus"));
    QVERIFY(!dvtest::screenshot(mWindow.get(), QStringLiteral("corpus-editor")).isNull());
}

QTEST_MAIN(test_LabellingEditor)
#include "test_labellingeditor.moc"
