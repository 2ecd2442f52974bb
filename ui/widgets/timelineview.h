#pragma once
// TimelineView: the labelling editor's time-aligned view, after Praat's TextGrid editor:
// a time ruler, the waveform, and one row per tier, all on one TimeAxis (shared with any
// view linked to it). The rows paint (timeline/timelinerows.h); the tools hold each mouse
// gesture and build the undo commands (timeline/timelinetools.h); this widget lays the rows
// out and routes events.
//
// Under the tiers, when the project has a discovery run, a read-only gestures tier
// (GesturesFacet's run, in video-frame time): click a gesture to select its range, hover
// for its frames and phones; its boundaries cannot be dragged (the status bar says why).
//
// Mouse: click a tier to select an interval; drag a boundary to move it (one undo step
// per drag, snapped to video frames when snapping is on); drag on the waveform to select
// a time range; double-click an interval to rename it; Ctrl+wheel zooms, wheel scrolls.
// Keys: Enter adds a boundary at the cursor, Delete removes the selected boundary and
// joins the labels, Tab plays the selection, F2 renames, Up/Down change tier, Left/Right
// move the cursor by a frame, Shift+Left/Right select the previous/next boundary,
// Alt+Left/Right nudge the selected boundary by a frame.

#include "dv/media/audio.h"
#include "timeline/timeaxis.h"
#include "timeline/timelinetools.h"

#include <QPointer>
#include <QWidget>

#include <cstdint>
#include <vector>

class QLineEdit;
class QScrollBar;

namespace dv {

class Playback;
class ProjectDocument;
struct ShownGesture;

class TimelineView : public QWidget
{
    Q_OBJECT

public:
    TimelineView(ProjectDocument *document, Playback *playback, QWidget *parent = nullptr);

    // Follows the document's current utterance; call after the playback has loaded it.
    void showUtterance(std::int64_t id);

    // The time axis this view draws on (its own until linked to another's).
    TimeAxis *timeAxis() const { return mLink.axis(); }
    // Links the view to `axis` (not owned); null goes back to the view's own.
    void setTimeAxis(TimeAxis *axis) { mLink.link(axis); }

    double viewStart() const;
    double viewEnd() const;
    void setView(double start, double end);
    void zoomBy(double factor, double anchorTime);
    void zoomIn();
    void zoomOut();
    void zoomToAll();
    void zoomToSelection();

    bool snapToFrames() const { return mEdits.snapToFrames(); }
    void setSnapToFrames(bool snap);

    // Geometry, for painting, hit-testing and tests. x in widget pixels.
    double timeToX(double seconds) const;
    double xToTime(double x) const;
    QRect rulerRect() const;
    QRect waveformRect() const;
    QRect tierRect(int tier) const;
    int tierAt(int y) const;

    // The gestures tier: shown when showGestures() is on and the project has a discovery
    // run (an utterance the run has no gestures for shows the row with a note saying so).
    bool showGestures() const { return mShowGestures; }
    void setShowGestures(bool show);
    bool hasGestureRow() const;
    // The gestures tier's rect (whole width), empty when it is not shown.
    QRect gestureRect() const;
    // The gesture of the current utterance under widget x, or -1.
    int gestureAt(double x) const;
    // What hovering gesture `index` shows: its number, frames, duration, phones and flags.
    QString gestureToolTip(int index) const;

    // The inline label editor (visible while renaming).
    QLineEdit *labelEditor() const { return mEditor; }

    // The editing actions, also bound to keys (see above). They report problems through
    // message().
    void addBoundaryAtCursor();
    void removeSelectedBoundary();
    void renameSelectedInterval();
    void playSelection();

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void playRequested(double from, double to);
    void message(const QString &text);
    void viewChanged();

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    const Utterance *utterance() const { return mEdits.utterance(); }
    const Tier *tier(int index) const { return mEdits.tier(index); }
    int boundaryAt(int tier, double x) const;
    const std::vector<ShownGesture> &shownGestures() const;
    int gestureAtTime(double seconds) const;
    bool isOnGestureBoundary(double x) const;
    // Where the rows end: the cursor's time readout goes under it.
    int rowsBottom() const;
    void paintGestures(QPainter &p, const LabelSelection &sel);
    void report(const QString &error);
    void onViewChanged();
    void paintOverlays(QPainter &p);
    void updateScrollBar();
    void startRename(int tier, int interval);
    void finishRename(bool commit);
    void followPlayhead(double seconds);

    ProjectDocument *mDocument;
    Playback *mPlayback;
    AxisLink mLink;
    TimeAxis *axis() const { return mLink.axis(); }
    std::vector<WaveformPeaks> mPeaks;
    QScrollBar *mScroll;
    bool mUpdatingScroll = false;

    TierEditTool mEdits;
    BoundaryDragTool mDrag;
    RangeSelectTool mRange;
    GestureTierTool mGestureTool;
    bool mShowGestures = true;

    QLineEdit *mEditor;
    int mEditTier = -1;
    int mEditInterval = -1;
};

} // namespace dv
