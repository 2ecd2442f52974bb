#pragma once
// Tools: what the mouse and keys do on a time-aligned view, as objects that hold the
// state of one gesture and build the undo commands, after Tiled's tools. They need no
// widget: the timeline feeds them times (already mapped through its TimeAxis) and pushes
// what they return; tests drive them directly.

#include "document/labelselection.h"
#include "dv/core/tier.h"
#include "dv/core/timebase.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>

class QUndoCommand;

namespace dv {

class ProjectDocument;
struct Utterance;

// Keyboard editing of an utterance's interval tiers at the document's selection: add,
// remove and nudge boundaries, rename intervals, step between boundaries. Each edit pushes
// one undo command onto the document's stack and updates the selection; one that cannot be
// made changes nothing and returns what to tell the user.
class TierEditTool
{
public:
    explicit TierEditTool(ProjectDocument *document);

    void setUtterance(std::int64_t id) { mUtterance = id; }
    std::int64_t utteranceId() const { return mUtterance; }
    const Utterance *utterance() const;
    const Tier *tier(int index) const;
    // The utterance's extent, seconds (video, else labels; never 0).
    double duration() const;

    bool snapToFrames() const { return mSnap; }
    void setSnapToFrames(bool snap) { mSnap = snap; }
    // `seconds` on the nearest video frame start when snapping is on.
    double snap(double seconds) const;
    double frameDuration() const;

    // Boundary moves with the same run number merge into one undo step; a new selection,
    // drag or added boundary starts a new run.
    int run() const { return mRun; }
    int startRun() { return ++mRun; }

    QString addBoundaryAtCursor();
    QString removeSelectedBoundary();
    QString nudgeSelectedBoundary(int frames);
    QString renameInterval(int tier, int interval, const QString &label);
    // Shift+Left/Right: selects the nearest boundary before (-1) or after (+1) the cursor
    // on the selected tier. False when there is none.
    bool selectAdjacentBoundary(int direction);
    // Selects an interval (its range becomes the selected range) and places the cursor.
    void selectInterval(int tier, int interval, double cursor);

private:
    // The selected boundary's tier, or null after setting *error.
    const Tier *selectedBoundaryTier(QString *error) const;

    ProjectDocument *mDocument;
    std::int64_t mUtterance = 0;
    bool mSnap = true;
    int mRun = 0;
};

// Dragging one boundary of an interval tier. While the mouse moves, the boundary lands on
// the nearest frame start strictly between its neighbours (snapping on), or stays a
// millisecond inside them (off); releasing makes one MoveBoundary step, or none when the
// boundary ends where it started.
class BoundaryDragTool
{
public:
    void begin(int tier, int boundary, const Tier &original, std::optional<TimeBase> snap, int run);
    bool isActive() const { return mActive; }
    int tier() const { return mTier; }
    int boundary() const { return mBoundary; }
    double time() const { return mTime; }

    // Where the boundary lands for the mouse at `seconds`; becomes time().
    double moveTo(double seconds);
    // The tier as it will be on release.
    Tier preview() const;
    // Ends the drag: the command that moves the boundary, or null if it did not move.
    std::unique_ptr<QUndoCommand> finish(ProjectDocument *document, std::int64_t utterance);
    void cancel() { mActive = false; }

private:
    bool mActive = false;
    int mTier = -1;
    int mBoundary = 0;
    int mRun = 0;
    Tier mOriginal;
    std::optional<TimeBase> mSnap;
    double mTime = 0;
};

// The read-only gestures tier (GesturesFacet). A click selects a gesture: its time range
// becomes the selected range, so Tab and Play Selection play it as they play an interval.
// Gestures come from segmentation and nothing here edits them: pressing on a gesture
// boundary and dragging moves nothing, and the first move past kDragThreshold pixels
// (once per press) returns what to tell the user.
class GestureTierTool
{
public:
    static constexpr double kDragThreshold = 3; // pixels

    // `selection` with gesture `index` selected: its range [start, end] (seconds) and the
    // cursor at `cursor`; the tier, interval and boundary selections are cleared.
    static LabelSelection select(LabelSelection selection, int index, double start, double end, double cursor);
    // Why an edit of the tier (a key, a double-click) is refused.
    static QString readOnlyMessage();

    // A press at widget x `x` on the tier; `onBoundary`: on a gesture boundary.
    void press(double x, bool onBoundary);
    bool isActive() const { return mActive; }
    bool isOnBoundary() const { return mActive && mOnBoundary; }
    // The mouse moved to `x`: the message, the first time a pressed boundary has been
    // dragged past the threshold; empty otherwise.
    QString moveTo(double x);
    void end() { mActive = false; }

private:
    bool mActive = false;
    bool mOnBoundary = false;
    bool mTold = false;
    double mPressX = 0;
};

// Dragging out a time range (on the ruler or the waveform) from an anchor.
class RangeSelectTool
{
public:
    void begin(double anchor)
    {
        mActive = true;
        mAnchor = anchor;
    }
    bool isActive() const { return mActive; }
    // The selection with its range from the anchor to `seconds`, and the cursor there.
    LabelSelection moveTo(LabelSelection selection, double seconds) const;
    void end() { mActive = false; }

private:
    bool mActive = false;
    double mAnchor = 0;
};

} // namespace dv
