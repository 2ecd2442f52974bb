// The gestures tier of the labelling editor (§4.2: "gestures appear as a tier beside words
// and phones, and each one lists the phones it overlaps"), on a small sample-corpus project
// made the quick start's way: annotate from the ground truth, build, track the first of two
// utterances, flag two of its frames, and cut the gestures (segmentProject). Checked with
// real mouse and key events against what the project file holds, read through a separate
// handle: the gestures' boundaries in the grabbed pixels against the time axis, the phones
// each lists, clicking one selects its exact frame range and Tab plays it, dragging a
// boundary changes nothing and says why, flagged frames are marked, the toggle hides the
// tier, a project without gestures shows none, and a new run shows at once.

#include "document/gesturesfacet.h"
#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/aam/trackstore.h"
#include "dv/gestures/gesturestore.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/pipeline/discovery.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/store/corpusstore.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "editors/labellingeditor.h"
#include "mainwindow/mainwindow.h"
#include "media/playback.h"
#include "timeline/timeaxis.h"
#include "timeline/timelinerows.h"
#include "uitestsupport.h"
#include "widgets/timelineview.h"

#include <QAction>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QToolBar>
#include <QToolTip>
#include <QUndoStack>

#include <filesystem>
#include <set>

using namespace dv;

namespace {

// GestureRow's colours (timelinerows.cpp): a gesture boundary, and a flagged frame's mark.
const QRgb kBoundaryColour = qRgb(120, 100, 150);
const QRgb kFlaggedColour = qRgb(220, 50, 40);

// `c` under the selected range's tint (timelinecolors::range, alpha 60 of 255).
QRgb underRange(QRgb c)
{
    const double a = 60.0 / 255.0;
    return qRgb(int(std::lround(qRed(c) * (1 - a) + 120 * a)), int(std::lround(qGreen(c) * (1 - a) + 170 * a)),
                int(std::lround(qBlue(c) * (1 - a) + 235 * a)));
}

bool near(QRgb a, QRgb b)
{
    return std::abs(qRed(a) - qRed(b)) <= 2 && std::abs(qGreen(a) - qGreen(b)) <= 2
        && std::abs(qBlue(a) - qBlue(b)) <= 2;
}

// Pixel columns of `image` on row `y`, between `left` and `right`, whose colour is `c`,
// or `c` under the selected range's tint.
std::vector<int> columnsOf(const QImage &image, int y, int left, int right, QRgb c)
{
    std::vector<int> xs;
    for (int x = left; x < right; ++x) {
        const QRgb p = image.pixel(x, y);
        if ((p & 0xffffff) == (c & 0xffffff) || near(p, underRange(c)))
            xs.push_back(x);
    }
    return xs;
}

// The phones gesture [start, end) frames overlaps, from the stored phones tier: every
// labelled interval sharing more than a nanosecond with it, joined with '-'.
QString expectedPhones(const Utterance &u, const gestures::Gesture &g)
{
    const Tier &phones = u.tiers.tiers.at(std::size_t(u.tiers.phonesTier()));
    const double s = double(g.start) / u.fps.fps(), e = double(g.end) / u.fps.fps();
    QStringList out;
    for (const Interval &iv : phones.intervals)
        if (!iv.label.empty() && std::min(e, iv.end) - std::max(s, iv.start) > 1e-9)
            out << QString::fromStdString(iv.label);
    return out.join(QLatin1Char('-'));
}

} // namespace

class test_GestureTier : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void tierShowsTheRunsGesturesOnTheAxis();
    void eachGestureListsThePhonesItOverlaps();
    void clickingAGestureSelectsItsFramesAndTabPlaysThem();
    void draggingAGestureBoundaryChangesNothing();
    void flaggedFramesAreMarked();
    void toggleHidesTheTier();
    void aNewRunShowsAtOnce();
    void noGesturesNoTier();
    void screenshot();

private:
    void openCopy(bool withRun);
    std::vector<gestures::Gesture> storedGestures(std::int64_t run = 1);
    Utterance storedUtterance();
    // The pixel columns of gesture boundaries on the tier, above the labels.
    std::vector<int> boundaryColumns();
    QPoint gestureCentre(const gestures::Gesture &g);

    QTemporaryDir mDir;
    QString mMaster;
    QString mPath;
    int mCopies = 0;
    std::int64_t mTracked = 0; // the first utterance: tracked, two frames flagged
    std::int64_t mUntracked = 0; // the second: no track, so no gestures
    static constexpr int kFlagged = 20; // frames kFlagged and kFlagged + 1 are flagged
    std::unique_ptr<PluginManager> mPlugins;
    std::unique_ptr<MainWindow> mWindow;
    LabellingEditor *mEditor = nullptr;
    TimelineView *mTimeline = nullptr;
};

void test_GestureTier::initTestCase()
{
    mMaster = dvtest::makeSampleProject(mDir, 2);
    auto p = Project::open(mMaster.toStdString());
    QCOMPARE(pipeline::annotateFromGroundTruth(*p, 10), 10);
    const pipeline::ProjectModel model = pipeline::buildProjectModel(*p, {});
    const auto utterances = CorpusStore(*p).utterances();
    mTracked = utterances[0].id;
    mUntracked = utterances[1].id;
    pipeline::trackProject(*p, model, {mTracked});
    // Two failed fits, as the tracker would flag them (the synthetic video tracks cleanly).
    std::vector<StoredTrackFrame> track = TrackStore(*p).track(mTracked, model.id);
    QVERIFY(track.size() > 60);
    for (StoredTrackFrame &f : track)
        f.flagged = f.frame == kFlagged || f.frame == kFlagged + 1;
    TrackStore(*p).setTrack(mTracked, model.id, track);
    const pipeline::SegmentProjectSummary s = pipeline::segmentProject(*p);
    QCOMPARE(s.run, std::int64_t(1));
    QCOMPARE(s.utterances, 1);
    QVERIFY(s.gestures >= 10);
}

void test_GestureTier::init()
{
    openCopy(true);
}

void test_GestureTier::openCopy(bool withRun)
{
    mWindow.reset();
    mPath = mDir.filePath(QStringLiteral("copy-%1.dvproj").arg(++mCopies));
    std::filesystem::copy_file(mMaster.toStdString(), mPath.toStdString());
    if (!withRun) {
        auto p = Project::open(mPath.toStdString());
        GestureStore(*p).removeRun(1);
    }
    mPlugins = std::make_unique<PluginManager>();
    mWindow = std::make_unique<MainWindow>(mPlugins.get());
    mWindow->resize(1280, 860);
    QVERIFY(mWindow->openProject(mPath));
    mWindow->document()->labels().setCurrentUtterance(mTracked);
    mWindow->showEditor(QStringLiteral("labelling"));
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    mEditor = mWindow->editor<LabellingEditor>();
    mTimeline = mEditor->timeline();
    QVERIFY(mTimeline);
    mEditor->playback()->setManualClock(true);
    mEditor->gesturesAction()->setChecked(true);
}

void test_GestureTier::cleanup()
{
    mWindow.reset();
    mPlugins.reset();
}

std::vector<gestures::Gesture> test_GestureTier::storedGestures(std::int64_t run)
{
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    return GestureStore(*reader).gestures(run, mTracked);
}

Utterance test_GestureTier::storedUtterance()
{
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    return CorpusStore(*reader).loadUtterance(mTracked);
}

std::vector<int> test_GestureTier::boundaryColumns()
{
    const QImage image = mTimeline->grab().toImage();
    const QRect row = mTimeline->gestureRect();
    // Near the top, above the centred labels and the flagged marks at the bottom; over six
    // pixel rows, so that the dashed cursor line cannot hide a boundary it lies on.
    std::set<int> xs;
    for (int y = row.top() + 2; y < row.top() + 8; ++y)
        for (int x : columnsOf(image, y, 0, image.width(), kBoundaryColour))
            xs.insert(x);
    return {xs.begin(), xs.end()};
}

QPoint test_GestureTier::gestureCentre(const gestures::Gesture &g)
{
    const TimeBase fps = storedUtterance().fps;
    const double mid = 0.5 * (fps.frameToSeconds(g.start) + fps.frameToSeconds(g.end));
    return {int(std::lround(mTimeline->timeToX(mid))), mTimeline->gestureRect().center().y()};
}

void test_GestureTier::tierShowsTheRunsGesturesOnTheAxis()
{
    const std::vector<gestures::Gesture> stored = storedGestures();
    const Utterance u = storedUtterance();
    QVERIFY(!stored.empty());
    QVERIFY(mTimeline->hasGestureRow());
    // Under the last tier (phones), on the same axis columns.
    const QRect row = mTimeline->gestureRect();
    QCOMPARE(row.top(), mTimeline->tierRect(int(u.tiers.tiers.size()) - 1).bottom() + 1);
    QCOMPARE(row.height(), GestureRow::kHeight);
    QCOMPARE(mTimeline->timeToX(0), double(TimeAxis::axisLeft()));

    // A line between each two gestures, at the first frame of the second: where the axis
    // puts that frame's start, in video-frame time.
    const std::vector<int> columns = boundaryColumns();
    QCOMPARE(columns.size(), stored.size() - 1);
    for (std::size_t i = 0; i + 1 < stored.size(); ++i) {
        const int frame = stored[i + 1].start;
        const double x = mTimeline->timeToX(u.fps.frameToSeconds(frame));
        QVERIFY2(
            std::abs(columns[i] - x) <= 1.0,
            qPrintable(
                QStringLiteral("boundary %1 at column %2, frame %3 at x %4").arg(i).arg(columns[i]).arg(frame).arg(x)));
    }

    // Zoomed in from the middle of gesture 2 to the middle of 5, the lines follow the axis:
    // the three in view, where the axis now puts them.
    const auto middle = [&](const gestures::Gesture &g) {
        return 0.5 * (u.fps.frameToSeconds(g.start) + u.fps.frameToSeconds(g.end));
    };
    mTimeline->setView(middle(stored[2]), middle(stored[5]));
    const std::vector<int> zoomed = boundaryColumns();
    QCOMPARE(zoomed.size(), std::size_t(3));
    for (std::size_t i = 0; i < zoomed.size(); ++i) {
        const double x = mTimeline->timeToX(u.fps.frameToSeconds(stored[3 + i].start));
        QVERIFY(std::abs(zoomed[i] - x) <= 1.0);
    }
    QVERIFY(zoomed[2] - zoomed[0] > 2 * (columns[4] - columns[2])); // really zoomed in
}

void test_GestureTier::eachGestureListsThePhonesItOverlaps()
{
    const std::vector<gestures::Gesture> stored = storedGestures();
    const Utterance u = storedUtterance();
    const auto &shown = mWindow->document()->gestures().gestures(mTracked);
    QCOMPARE(shown.size(), stored.size());
    int multi = 0;
    for (std::size_t i = 0; i < stored.size(); ++i) {
        const QString expected = expectedPhones(u, stored[i]);
        QVERIFY(!expected.isEmpty());
        QCOMPARE(GestureRow::label(shown[i]), expected);
        multi += expected.contains(QLatin1Char('-'));
    }
    QVERIFY(multi > 0); // some gesture spans two or more phones

    // And that is what is painted: in each gesture's box, the dark text pixels span the
    // width of its label (elided to the box, as the row does).
    const QImage image = mTimeline->grab().toImage();
    const QRect row = mTimeline->gestureRect();
    const QFontMetrics fm(mTimeline->font());
    for (std::size_t i = 0; i < stored.size(); ++i) {
        const int x0 = int(std::ceil(mTimeline->timeToX(u.fps.frameToSeconds(stored[i].start)))) + 1;
        const int x1 = int(std::floor(mTimeline->timeToX(u.fps.frameToSeconds(stored[i].end)))) - 1;
        const QString text = fm.elidedText(GestureRow::label(shown[i]), Qt::ElideRight, x1 - x0 - 2);
        int left = x1, right = x0 - 1;
        for (int y = row.top() + 8; y < row.bottom() - 8; ++y)
            for (int x = x0; x < x1; ++x)
                if (qGray(image.pixel(x, y)) < 110) {
                    left = std::min(left, x);
                    right = std::max(right, x);
                }
        const int painted = right - left + 1;
        QVERIFY2(std::abs(painted - fm.horizontalAdvance(text)) <= 3,
                 qPrintable(QStringLiteral("gesture %1: %2 px of text, \"%3\" is %4 px")
                                .arg(i)
                                .arg(painted)
                                .arg(text)
                                .arg(fm.horizontalAdvance(text))));
    }

    // Hovering shows the gesture's number, frames and phones.
    const std::size_t k = 3;
    const QPoint at = gestureCentre(stored[k]);
    QHelpEvent help(QEvent::ToolTip, at, mTimeline->mapToGlobal(at));
    QApplication::sendEvent(mTimeline, &help);
    const QString tip = QToolTip::text();
    QVERIFY2(tip.contains(QStringLiteral("Gesture 4 of %1 (discovery run 1)").arg(stored.size())), qPrintable(tip));
    QVERIFY2(tip.contains(QStringLiteral("Frames %1 to %2").arg(stored[k].start).arg(stored[k].end - 1)),
             qPrintable(tip));
    QVERIFY2(tip.contains(QStringLiteral("%1 s").arg(double(stored[k].frames()) / u.fps.fps(), 0, 'f', 3)),
             qPrintable(tip));
    QVERIFY2(tip.contains(QStringLiteral("Phones: ")
                          + expectedPhones(u, stored[k]).replace(QLatin1Char('-'), QLatin1Char(' '))),
             qPrintable(tip));

    // Renaming a phone in the phones tier changes what the gestures over it list.
    const int phonesTier = u.tiers.phonesTier();
    const Tier &phones = u.tiers.tiers[std::size_t(phonesTier)];
    const double mid = 0.5 * (u.fps.frameToSeconds(stored[k].start) + u.fps.frameToSeconds(stored[k].end));
    const int iv = phones.intervalAt(mid);
    QTest::mouseDClick(mTimeline, Qt::LeftButton, {},
                       QPoint(int(std::lround(mTimeline->timeToX(mid))), mTimeline->tierRect(phonesTier).center().y()));
    QVERIFY(mTimeline->labelEditor()->isVisible());
    mTimeline->labelEditor()->selectAll();
    QTest::keyClicks(mTimeline->labelEditor(), QStringLiteral("zz"));
    QTest::keyClick(mTimeline->labelEditor(), Qt::Key_Return);
    QCOMPARE(storedUtterance().tiers.tiers[std::size_t(phonesTier)].intervals[std::size_t(iv)].label,
             std::string("zz"));
    const QString relabelled = GestureRow::label(mWindow->document()->gestures().gestures(mTracked)[k]);
    QCOMPARE(relabelled, expectedPhones(storedUtterance(), stored[k]));
    QVERIFY(relabelled.split(QLatin1Char('-')).contains(QStringLiteral("zz")));
}

void test_GestureTier::clickingAGestureSelectsItsFramesAndTabPlaysThem()
{
    const std::vector<gestures::Gesture> stored = storedGestures();
    const TimeBase fps = storedUtterance().fps;
    const std::size_t k = 4;
    QTest::mouseClick(mTimeline, Qt::LeftButton, {}, gestureCentre(stored[k]));
    const LabelSelection &sel = mWindow->document()->labels().selection();
    QCOMPARE(sel.gesture, int(k));
    QCOMPARE(sel.tier, -1); // no tier interval is selected with it
    QCOMPARE(sel.start, fps.frameToSeconds(stored[k].start));
    QCOMPARE(sel.end, fps.frameToSeconds(stored[k].end));
    // The selected gesture is drawn selected, in the labelling selection's blue (under the
    // selected range's tint); the others keep their pale lilac grounds.
    const QImage image = mTimeline->grab().toImage();
    const int y = mTimeline->gestureRect().top() + 8;
    const QRgb selected = image.pixel(gestureCentre(stored[k]).x(), y);
    const QRgb other = image.pixel(gestureCentre(stored[k + 2]).x(), y);
    QVERIFY2(qBlue(selected) - qRed(selected) > 40, qPrintable(QColor(selected).name()));
    QVERIFY2(qBlue(other) - qRed(other) < 15, qPrintable(QColor(other).name()));

    Playback *playback = mEditor->playback();
    QTest::keyClick(mTimeline, Qt::Key_Tab);
    QVERIFY(playback->isPlaying());
    QCOMPARE(playback->position(), fps.frameToSeconds(stored[k].start));
    QCOMPARE(playback->playEnd(), fps.frameToSeconds(stored[k].end));
    playback->advance(1.0);
    QVERIFY(!playback->isPlaying());

    // Up goes to the phones tier above, Down back to the gesture under the cursor.
    const int phonesTier = storedUtterance().tiers.phonesTier();
    QCOMPARE(phonesTier, int(storedUtterance().tiers.tiers.size()) - 1);
    QTest::keyClick(mTimeline, Qt::Key_Up);
    QCOMPARE(mWindow->document()->labels().selection().tier, phonesTier);
    QCOMPARE(mWindow->document()->labels().selection().gesture, -1);
    QTest::keyClick(mTimeline, Qt::Key_Down);
    QCOMPARE(mWindow->document()->labels().selection().tier, -1);
    QCOMPARE(mWindow->document()->labels().selection().gesture, int(k));

    // Keys that would edit a tier refuse, and leave the file as it was.
    QSignalSpy messages(mTimeline, &TimelineView::message);
    const Utterance before = storedUtterance();
    QTest::keyClick(mTimeline, Qt::Key_Return);
    QTest::keyClick(mTimeline, Qt::Key_Delete);
    QCOMPARE(messages.count(), 2);
    QVERIFY(messages.at(0).at(0).toString().contains(QStringLiteral("read-only")));
    QCOMPARE(storedUtterance().tiers, before.tiers);
    QCOMPARE(mWindow->document()->undoStack()->count(), 0);
}

void test_GestureTier::draggingAGestureBoundaryChangesNothing()
{
    const std::vector<gestures::Gesture> stored = storedGestures();
    const Utterance before = storedUtterance();
    const std::size_t k = 5;
    const QPoint from(int(std::lround(mTimeline->timeToX(before.fps.frameToSeconds(stored[k].start)))),
                      mTimeline->gestureRect().center().y());
    const std::vector<int> columnsBefore = boundaryColumns();
    QSignalSpy messages(mTimeline, &TimelineView::message);

    QTest::mousePress(mTimeline, Qt::LeftButton, {}, from);
    QTest::mouseMove(mTimeline, from + QPoint(6, 0));
    QTest::mouseMove(mTimeline, from + QPoint(14, 0));
    QTest::mouseMove(mTimeline, from + QPoint(22, 0));
    QCOMPARE(mTimeline->cursor().shape(), Qt::ForbiddenCursor);
    QCOMPARE(boundaryColumns(), columnsBefore); // nothing follows the mouse
    QTest::mouseRelease(mTimeline, Qt::LeftButton, {}, from + QPoint(22, 0));

    // Said once, in the status bar, and nothing changed: not the gestures, not the tiers,
    // not the undo stack, not the drawing.
    QCOMPARE(messages.count(), 1);
    QVERIFY(messages.at(0).at(0).toString().contains(QStringLiteral("cannot be moved")));
    QVERIFY(mWindow->statusBar()->currentMessage().contains(QStringLiteral("segmentation")));
    QCOMPARE(storedGestures(), stored);
    QCOMPARE(storedUtterance().tiers, before.tiers);
    QCOMPARE(mWindow->document()->undoStack()->count(), 0);
    QCOMPARE(boundaryColumns(), columnsBefore);
    QCOMPARE(mTimeline->cursor().shape(), Qt::ArrowCursor);

    // A double-click, which renames an interval on a tier, refuses too.
    QTest::mouseDClick(mTimeline, Qt::LeftButton, {}, gestureCentre(stored[k]));
    QVERIFY(!mTimeline->labelEditor()->isVisible());
    QVERIFY(messages.last().at(0).toString().contains(QStringLiteral("read-only")));
}

void test_GestureTier::flaggedFramesAreMarked()
{
    const std::vector<gestures::Gesture> stored = storedGestures();
    const TimeBase fps = storedUtterance().fps;
    std::size_t k = 0;
    while (k < stored.size() && stored[k].end <= kFlagged)
        ++k;
    QVERIFY(k < stored.size());
    QVERIFY(stored[k].hasFlagged);
    const auto &shown = mWindow->document()->gestures().gestures(mTracked);
    QVERIFY(!shown[k].flaggedFrames.empty());

    // Red along the bottom of the row over exactly the flagged frames.
    const QImage image = mTimeline->grab().toImage();
    const int y = mTimeline->gestureRect().bottom() - 3;
    const std::vector<int> red = columnsOf(image, y, 0, image.width(), kFlaggedColour);
    QVERIFY(!red.empty());
    const double x0 = mTimeline->timeToX(fps.frameToSeconds(kFlagged));
    const double x1 = mTimeline->timeToX(fps.frameToSeconds(kFlagged + 2));
    for (int x : red)
        QVERIFY2(x >= x0 - 1 && x <= x1 + 1,
                 qPrintable(QStringLiteral("red at %1 outside [%2, %3]").arg(x).arg(x0).arg(x1)));
    QVERIFY(red.back() - red.front() >= int(x1 - x0) - 3);

    const QPoint at(int(std::lround(x0 + 1)), mTimeline->gestureRect().center().y());
    QHelpEvent help(QEvent::ToolTip, at, mTimeline->mapToGlobal(at));
    QApplication::sendEvent(mTimeline, &help);
    QVERIFY2(QToolTip::text().contains(QStringLiteral("Flagged frames %1, %2").arg(kFlagged).arg(kFlagged + 1)),
             qPrintable(QToolTip::text()));
}

void test_GestureTier::toggleHidesTheTier()
{
    QAction *toggle = mEditor->gesturesAction();
    QVERIFY(toggle->isEnabled());
    QWidget *button = mEditor->toolBars().front()->widgetForAction(toggle);
    QVERIFY(button);
    const int withRow = mTimeline->sizeHint().height();
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(!toggle->isChecked());
    QVERIFY(mTimeline->gestureRect().isNull());
    QCOMPARE(mTimeline->sizeHint().height(), withRow - GestureRow::kHeight);
    const QImage hidden = mTimeline->grab().toImage();
    int boundary = 0;
    for (int y = 0; y < hidden.height(); y += 2)
        boundary += int(columnsOf(hidden, y, 0, hidden.width(), kBoundaryColour).size());
    QCOMPARE(boundary, 0);
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(toggle->isChecked());
    QCOMPARE(boundaryColumns().size(), storedGestures().size() - 1);
}

void test_GestureTier::aNewRunShowsAtOnce()
{
    const std::size_t first = storedGestures(1).size();
    gestures::SegmentOptions longer;
    longer.minFrames = 6;
    const auto s = pipeline::segmentProject(mWindow->document()->project(), longer);
    QCOMPARE(s.run, std::int64_t(2));
    mWindow->document()->gestures().runsChanged();
    const std::vector<gestures::Gesture> second = storedGestures(2);
    QVERIFY(second.size() < first);
    QCOMPARE(mWindow->document()->gestures().run(), std::int64_t(2));
    QCOMPARE(boundaryColumns().size(), second.size() - 1);

    // An older run can be chosen, and 0 goes back to the newest. A gesture selected in
    // one run is not selected in another where it is not the same.
    QVERIFY(!(storedGestures(1)[second.size() - 1] == second.back())); // run 1's of that index differs
    QTest::mouseClick(mTimeline, Qt::LeftButton, {}, gestureCentre(second.back()));
    QCOMPARE(mWindow->document()->labels().selection().gesture, int(second.size()) - 1);
    QVERIFY(mWindow->document()->gestures().setRun(1));
    QCOMPARE(mWindow->document()->labels().selection().gesture, -1);
    QCOMPARE(boundaryColumns().size(), first - 1);
    QVERIFY(!mWindow->document()->gestures().setRun(7));
    mWindow->document()->gestures().setRun(0);
    QCOMPARE(boundaryColumns().size(), second.size() - 1);

    // An utterance the run has no track for shows the row, empty, with a note.
    mWindow->document()->labels().setCurrentUtterance(mUntracked);
    QVERIFY(mTimeline->hasGestureRow());
    QVERIFY(mWindow->document()->gestures().gestures(mUntracked).empty());
    QVERIFY(boundaryColumns().empty());
}

void test_GestureTier::noGesturesNoTier()
{
    openCopy(false);
    QCOMPARE(mWindow->document()->gestures().run(), std::int64_t(0));
    QVERIFY(!mTimeline->hasGestureRow());
    QVERIFY(mTimeline->gestureRect().isNull());
    QVERIFY(!mEditor->gesturesAction()->isEnabled());
    QVERIFY(mEditor->gesturesAction()->toolTip().contains(QStringLiteral("no gestures yet")));
    // Nothing drawn under the phones but the cursor's time.
    const QImage image = mTimeline->grab().toImage();
    int boundary = 0;
    for (int y = 0; y < image.height(); y += 2)
        boundary += int(columnsOf(image, y, 0, image.width(), kBoundaryColour).size());
    QCOMPARE(boundary, 0);
    // And no room kept for one: the timeline is as tall as with the tier switched off.
    const int height = mTimeline->sizeHint().height();
    mTimeline->setShowGestures(false);
    QCOMPARE(mTimeline->sizeHint().height(), height);
    mTimeline->setShowGestures(true);

    // Gestures cut while the project is open (as dvtool would), then a reload: the tier
    // and its toggle come.
    const std::int64_t run = pipeline::segmentProject(mWindow->document()->project()).run;
    mWindow->document()->reload();
    QVERIFY(mEditor->gesturesAction()->isEnabled());
    QVERIFY(mTimeline->hasGestureRow());
    QCOMPARE(mTimeline->sizeHint().height(), height + GestureRow::kHeight);
    QCOMPARE(mWindow->document()->gestures().run(), run);
    QCOMPARE(boundaryColumns().size(), storedGestures(run).size() - 1);
}

void test_GestureTier::screenshot()
{
    // A gesture selected and the view zoomed to a second, so labels have room.
    const std::vector<gestures::Gesture> stored = storedGestures();
    const TimeBase fps = storedUtterance().fps;
    mTimeline->setView(fps.frameToSeconds(stored[1].start), fps.frameToSeconds(stored[1].start) + 1.2);
    QTest::mouseClick(mTimeline, Qt::LeftButton, {}, gestureCentre(stored[3]));
    QVERIFY(!dvtest::screenshot(mWindow.get(), QStringLiteral("labelling-gestures")).isNull());
    mTimeline->zoomToAll();
    QVERIFY(!dvtest::screenshot(mWindow.get(), QStringLiteral("labelling-gestures-all")).isNull());
}

QTEST_MAIN(test_GestureTier)
#include "test_gesturetier.moc"
