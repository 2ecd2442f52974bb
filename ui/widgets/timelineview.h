#pragma once
// TimelineView: the labelling editor's time-aligned view, after Praat's TextGrid editor:
// a time ruler, the waveform, and one row per tier, all on one time axis.
//
// Mouse: click a tier to select an interval; drag a boundary to move it (one undo step
// per drag, snapped to video frames when snapping is on); drag on the waveform to select
// a time range; double-click an interval to rename it; Ctrl+wheel zooms, wheel scrolls.
// Keys: Enter adds a boundary at the cursor, Delete removes the selected boundary and
// joins the labels, Tab plays the selection, F2 renames, Up/Down change tier, Left/Right
// move the cursor by a frame, Shift+Left/Right select the previous/next boundary,
// Alt+Left/Right nudge the selected boundary by a frame.

#include "dv/core/tier.h"
#include "dv/media/audio.h"

#include <QWidget>

#include <cstdint>
#include <vector>

class QLineEdit;
class QScrollBar;

namespace dv {

class Playback;
class ProjectDocument;
struct Utterance;

class TimelineView : public QWidget
{
    Q_OBJECT

public:
    TimelineView(ProjectDocument *document, Playback *playback, QWidget *parent = nullptr);

    // Follows the document's current utterance; call after the playback has loaded it.
    void showUtterance(std::int64_t id);

    double viewStart() const { return mViewStart; }
    double viewEnd() const { return mViewEnd; }
    void setView(double start, double end);
    void zoomBy(double factor, double anchorTime);
    void zoomIn();
    void zoomOut();
    void zoomToAll();
    void zoomToSelection();

    bool snapToFrames() const { return mSnap; }
    void setSnapToFrames(bool snap);

    // Geometry, for painting, hit-testing and tests. x in widget pixels.
    double timeToX(double seconds) const;
    double xToTime(double x) const;
    QRect rulerRect() const;
    QRect waveformRect() const;
    QRect tierRect(int tier) const;
    int tierAt(int y) const;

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
    const Utterance *utterance() const;
    const Tier *tier(int index) const;
    double duration() const;
    double snap(double seconds) const;
    double frameStep() const;
    int axisLeft() const;
    int axisRight() const;
    int boundaryAt(int tier, double x) const;
    // Where a dragged boundary lands for mouse time t: snapped, and inside its neighbours.
    double dragTarget(double t) const;

    void paintRuler(QPainter &p);
    void paintWaveform(QPainter &p);
    void paintTier(QPainter &p, int index);
    void paintOverlays(QPainter &p);

    void updateScrollBar();
    void selectInterval(int tier, int interval, double cursor);
    void startRename(int tier, int interval);
    void finishRename(bool commit);
    void nudgeSelectedBoundary(int frames);
    void followPlayhead(double seconds);

    ProjectDocument *mDocument;
    Playback *mPlayback;
    std::int64_t mUtterance = 0;
    std::vector<WaveformPeaks> mPeaks;
    double mViewStart = 0;
    double mViewEnd = 1;
    bool mSnap = true;
    QScrollBar *mScroll;
    bool mUpdatingScroll = false;

    enum class Drag { None, Boundary, Range };
    Drag mDrag = Drag::None;
    int mDragTier = -1;
    int mDragBoundary = 0;
    Tier mDragOriginal;
    double mDragTime = 0;
    double mRangeAnchor = 0;
    int mNudge = 0; // merge id of the current run of keyboard nudges

    QLineEdit *mEditor;
    int mEditTier = -1;
    int mEditInterval = -1;
};

} // namespace dv
