// The timeline's tools without a widget: the tier edits and the boundary drag build their
// undo commands from the document's selection alone, and what they store is read back from
// the project file through a separate handle. Data: the real GRID clip swwp2s (25 fps).

#include "commands/labelcommands.h"
#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/store/corpusstore.h"
#include "dv/store/database.h"
#include "dv/store/project.h"
#include "timeline/timelinetools.h"
#include "uitestsupport.h"

#include <QSignalSpy>
#include <QTest>
#include <QUndoCommand>
#include <QUndoStack>

using namespace dv;

class test_TimelineTools : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void addBoundarySnapsToAFrameAndIsStored();
    void editsThatCannotBeMadeSayWhyAndChangeNothing();
    void removeJoinsAndSelectsTheJoinedInterval();
    void nudgesOfOneRunMergeIntoOneStep();
    void dragLandsOnFramesStrictlyBetweenNeighbours();
    void dragWithoutSnappingStaysInsideAndAnUnmovedDragLeavesNoStep();
    void renameStoresTheLabel();
    void anUndoThatCannotBeStoredSaysSoAndDropsTheStep();

private:
    Tier storedTier(int index);
    void select(int tier, double cursor, int boundary = 0);

    std::unique_ptr<QTemporaryDir> mDir;
    QString mPath;
    std::unique_ptr<ProjectDocument> mDoc;
    std::unique_ptr<TierEditTool> mTool;
    std::int64_t mId = 0;
    static constexpr int kWords = 0;
    static constexpr int kPhones = 1;
    const TimeBase kRate{25, 1};
};

void test_TimelineTools::init()
{
    mDir = std::make_unique<QTemporaryDir>();
    mPath = dvtest::makeGridProject(*mDir);
    QString error;
    mDoc = ProjectDocument::open(mPath, &error);
    QVERIFY2(mDoc, qPrintable(error));
    mId = *CorpusStore(mDoc->project()).findUtterance("swwp2s");
    mDoc->labels().setCurrentUtterance(mId);
    mTool = std::make_unique<TierEditTool>(mDoc.get());
    mTool->setUtterance(mId);
}

void test_TimelineTools::cleanup()
{
    mTool.reset();
    mDoc.reset();
    mDir.reset();
}

Tier test_TimelineTools::storedTier(int index)
{
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    const CorpusStore corpus(*reader);
    return corpus.loadUtterance(*corpus.findUtterance("swwp2s")).tiers.tiers.at(std::size_t(index));
}

void test_TimelineTools::select(int tier, double cursor, int boundary)
{
    LabelSelection s;
    s.tier = tier;
    s.cursor = cursor;
    s.boundary = boundary;
    mDoc->labels().setSelection(s);
}

void test_TimelineTools::addBoundarySnapsToAFrameAndIsStored()
{
    const Tier before = storedTier(kWords);
    const int iv = before.intervalAt(1.0);
    const double mid = 0.5 * (before.intervals[std::size_t(iv)].start + before.intervals[std::size_t(iv)].end);
    select(kWords, mid + 0.013); // off any frame start
    QVERIFY(mTool->snapToFrames());
    QCOMPARE(mTool->addBoundaryAtCursor(), QString());
    const Tier after = storedTier(kWords);
    QCOMPARE(after.boundaryCount(), before.boundaryCount() + 1);
    const double at = kRate.snapToFrame(mid + 0.013);
    const int b = mDoc->labels().selection().boundary;
    QVERIFY(b > 0);
    QCOMPARE(after.boundaryTime(b), at);
    QCOMPARE(mDoc->labels().selection().cursor, at);
    QCOMPARE(mDoc->undoStack()->count(), 1);
    mDoc->undoStack()->undo();
    QCOMPARE(storedTier(kWords).boundaryCount(), before.boundaryCount());

    // Without snapping, exactly at the cursor.
    mTool->setSnapToFrames(false);
    select(kWords, mid + 0.013);
    QCOMPARE(mTool->addBoundaryAtCursor(), QString());
    QCOMPARE(storedTier(kWords).boundaryTime(mDoc->labels().selection().boundary), mid + 0.013);
}

void test_TimelineTools::editsThatCannotBeMadeSayWhyAndChangeNothing()
{
    const Tier before = storedTier(kWords);
    select(-1, 1.0);
    QVERIFY(mTool->addBoundaryAtCursor().contains(QStringLiteral("Select a tier")));
    mTool->setSnapToFrames(false);
    select(kWords, before.boundaryTime(2));
    QVERIFY(mTool->addBoundaryAtCursor().contains(QStringLiteral("already a boundary")));
    select(kWords, 1.0, 0);
    QVERIFY(mTool->removeSelectedBoundary().contains(QStringLiteral("Select a boundary")));
    // Nudging boundary 1 left past its neighbour (the tier's start) is refused.
    select(kWords, before.boundaryTime(1), 1);
    const int frames = int(std::ceil(before.boundaryTime(1) * 25)) + 1;
    QVERIFY(mTool->nudgeSelectedBoundary(-frames).contains(QStringLiteral("neighbours")));
    QVERIFY(mTool->renameInterval(kWords, 999, QStringLiteral("x")).contains(QStringLiteral("Select an interval")));
    QCOMPARE(mDoc->undoStack()->count(), 0);
    QVERIFY(storedTier(kWords) == before);
}

void test_TimelineTools::removeJoinsAndSelectsTheJoinedInterval()
{
    const Tier before = storedTier(kPhones);
    select(kPhones, before.boundaryTime(3), 3);
    const std::string left = before.intervals[2].label;
    QCOMPARE(mTool->removeSelectedBoundary(), QString());
    const Tier after = storedTier(kPhones);
    QCOMPARE(after.boundaryCount(), before.boundaryCount() - 1);
    QCOMPARE(after.intervals[2].start, before.intervals[2].start);
    QCOMPARE(after.intervals[2].end, before.intervals[3].end);
    QCOMPARE(mDoc->labels().selection().interval, 2);
    QCOMPARE(mDoc->labels().selection().start, before.intervals[2].start);
    QCOMPARE(mDoc->labels().selection().end, before.intervals[3].end);
    QVERIFY(after.intervals[2].label.find(left) != std::string::npos);
}

void test_TimelineTools::nudgesOfOneRunMergeIntoOneStep()
{
    const Tier before = storedTier(kPhones);
    // Shift+Right from just before boundary 4 selects it and starts a run.
    select(kPhones, before.boundaryTime(4) - 0.001);
    QVERIFY(mTool->selectAdjacentBoundary(+1));
    QCOMPARE(mDoc->labels().selection().boundary, 4);
    QCOMPARE(mTool->nudgeSelectedBoundary(+1), QString());
    QCOMPARE(mTool->nudgeSelectedBoundary(+1), QString());
    QCOMPARE(mDoc->undoStack()->count(), 1);
    QCOMPARE(storedTier(kPhones).boundaryTime(4), kRate.snapToFrame(kRate.snapToFrame(before.boundaryTime(4) + 0.04) + 0.04));
    // A new run is a new step.
    QVERIFY(mTool->selectAdjacentBoundary(-1));
    QVERIFY(mTool->selectAdjacentBoundary(+1));
    QCOMPARE(mTool->nudgeSelectedBoundary(-1), QString());
    QCOMPARE(mDoc->undoStack()->count(), 2);
    mDoc->undoStack()->undo();
    mDoc->undoStack()->undo();
    QVERIFY(storedTier(kPhones) == before);
}

void test_TimelineTools::dragLandsOnFramesStrictlyBetweenNeighbours()
{
    const Tier before = storedTier(kPhones);
    const int b = 5;
    const auto [lo, hi] = before.boundaryRange(b);
    BoundaryDragTool drag;
    drag.begin(kPhones, b, before, kRate, mTool->startRun());
    QVERIFY(drag.isActive());
    // Far past the right neighbour: the last frame start before it.
    const double right = drag.moveTo(hi + 1.0);
    QVERIFY(right < hi);
    QVERIFY(right > hi - 0.04 - 1e-9);
    QCOMPARE(right, kRate.frameToSeconds(kRate.nearestFrame(right)));
    // Far past the left: the first frame start after it.
    const double left = drag.moveTo(lo - 1.0);
    QVERIFY(left > lo);
    QVERIFY(left < lo + 0.04 + 1e-9);
    // In between: the nearest frame.
    const double target = 0.5 * (lo + hi) + 0.011;
    QCOMPARE(drag.moveTo(target), kRate.snapToFrame(target));
    QCOMPARE(drag.preview().boundaryTime(b), kRate.snapToFrame(target));
    std::unique_ptr<QUndoCommand> move = drag.finish(mDoc.get(), mId);
    QVERIFY(!drag.isActive());
    QVERIFY(move);
    mDoc->undoStack()->push(move.release());
    QCOMPARE(storedTier(kPhones).boundaryTime(b), kRate.snapToFrame(target));
    mDoc->undoStack()->undo();
    QVERIFY(storedTier(kPhones) == before);
}

void test_TimelineTools::dragWithoutSnappingStaysInsideAndAnUnmovedDragLeavesNoStep()
{
    const Tier before = storedTier(kPhones);
    const int b = 2;
    const auto [lo, hi] = before.boundaryRange(b);
    BoundaryDragTool drag;
    drag.begin(kPhones, b, before, std::nullopt, mTool->startRun());
    QCOMPARE(drag.moveTo(hi + 5), hi - 0.001);
    QCOMPARE(drag.moveTo(lo - 5), lo + 0.001);
    QCOMPARE(drag.moveTo(0.5 * (lo + hi) + 0.0123), 0.5 * (lo + hi) + 0.0123);
    drag.moveTo(before.boundaryTime(b)); // back where it began
    QVERIFY(!drag.finish(mDoc.get(), mId));

    RangeSelectTool range;
    range.begin(1.2);
    const LabelSelection s = range.moveTo({}, 0.7);
    QCOMPARE(s.start, 0.7);
    QCOMPARE(s.end, 1.2);
    QCOMPARE(s.cursor, 0.7);
}

void test_TimelineTools::renameStoresTheLabel()
{
    QCOMPARE(mTool->renameInterval(kWords, 1, QStringLiteral("größer")), QString());
    QCOMPARE(storedTier(kWords).intervals[1].label, std::string("größer"));
    // The same label again makes no step.
    QCOMPARE(mTool->renameInterval(kWords, 1, QStringLiteral("größer")), QString());
    QCOMPARE(mDoc->undoStack()->count(), 1);
}

void test_TimelineTools::anUndoThatCannotBeStoredSaysSoAndDropsTheStep()
{
    mTool->setSnapToFrames(false);
    select(kWords, 1.013);
    QCOMPARE(mTool->addBoundaryAtCursor(), QString());
    const Tier after = storedTier(kWords);
    QCOMPARE(mDoc->undoStack()->count(), 1);
    // From now on this connection's writes to the tiers fail, as on a full disk (TEMP
    // triggers live in this connection only; the file is not changed).
    for (const char *op : {"INSERT", "UPDATE", "DELETE"}) {
        for (const char *table : {"intervals", "points", "tiers"}) {
            mDoc->project().database().exec(std::string("CREATE TEMP TRIGGER refuse_") + op + "_" + table + " BEFORE "
                                            + op + " ON main." + table
                                            + " BEGIN SELECT RAISE(ABORT, 'database or disk is full'); END;");
        }
    }
    QSignalSpy errors(mDoc.get(), &ProjectDocument::errorOccurred);
    mDoc->undoStack()->undo();
    QCOMPARE(errors.count(), 1);
    QVERIFY2(errors.front().front().toString().contains(QStringLiteral("disk is full")),
             qPrintable(errors.front().front().toString()));
    // What is stored, and what the document shows, is the edit; the history no longer
    // offers a step it cannot take.
    QVERIFY(storedTier(kWords) == after);
    QVERIFY(mDoc->labels().utterance(mId)->tiers.tiers[kWords] == after);
    QCOMPARE(mDoc->undoStack()->count(), 0);
    QVERIFY(!mDoc->undoStack()->canUndo());
}

QTEST_MAIN(test_TimelineTools)
#include "test_timelinetools.moc"
