#pragma once
// TimeAxis: the time view that every time-aligned widget draws on: the labelling editor's
// timeline, the tracking-residual plot, and the gesture, synthesis and curve views to come.
//
// It holds what is shown (a range of seconds inside the utterance's duration), the video
// frame rate that snapping and frame ticks use, and the pixel columns: each widget on an
// axis leaves kGutter pixels on the left for row names and kRightMargin on the right, and
// maps the view onto the rest of its width. Widgets that share one TimeAxis are linked:
// zooming or scrolling one moves them all, and widgets of equal width map each second to
// the same pixel.

#include "dv/core/timebase.h"

#include <QObject>

#include <cstdint>
#include <functional>

class QWheelEvent;

namespace dv {

class TimeAxis : public QObject
{
    Q_OBJECT

public:
    static constexpr int kGutter = 112;
    static constexpr int kRightMargin = 10;
    // The shortest view, seconds: 20 ms is a few audio periods and half a video frame.
    static constexpr double kMinViewLength = 0.02;

    explicit TimeAxis(QObject *parent = nullptr);

    // The extent the view stays inside, seconds from 0. Setting it shows all of it.
    double duration() const { return mDuration; }
    void setDuration(double seconds);

    // The frame rate that snapping and frame ticks follow.
    TimeBase frameRate() const { return mRate; }
    void setFrameRate(TimeBase rate);
    double frameDuration() const { return mRate.frameDuration(); }
    double snapToFrame(double seconds) const { return mRate.snapToFrame(seconds); }

    double viewStart() const { return mStart; }
    double viewEnd() const { return mEnd; }
    double viewLength() const { return mEnd - mStart; }
    // Shows [start, end], kept inside the duration and at least kMinViewLength long.
    void setView(double start, double end);
    // Zooms by `factor` (> 1 in) keeping the time `anchor` where it is on screen.
    void zoomBy(double factor, double anchor);
    void zoomToAll();
    // Scrolls by a fraction of the view's length (negative: towards 0).
    void scrollBy(double fraction);
    // Scrolls so that `seconds` is in view, placing it `where` (0..1) across when it was not.
    void ensureVisible(double seconds, double where = 0.5);

    // Pixel columns of a widget `width` pixels wide.
    static int axisLeft() { return kGutter; }
    static int axisRight(int width);
    double toX(double seconds, int width) const;
    double toSeconds(double x, int width) const;

    // The mouse wheel as every view on an axis reads it: Ctrl+wheel zooms about the time
    // under the mouse, the wheel alone scrolls. Returns true when the event was used.
    bool wheel(QWheelEvent *event, int width);

signals:
    void viewChanged();

private:
    double mDuration = 1;
    TimeBase mRate{30, 1};
    double mStart = 0;
    double mEnd = 1;
};

// How a view holds its axis: its own (a child of the view) until linked to another, and
// its own again when that one is destroyed. `changed` runs on every change of the view
// range and on each relink (not on construction).
class AxisLink
{
public:
    AxisLink(QObject *view, std::function<void()> changed);
    TimeAxis *axis() const { return mAxis; }
    TimeAxis *ownAxis() const { return mOwn; }
    // Links to `axis` (not owned); null goes back to the view's own.
    void link(TimeAxis *axis);

private:
    QObject *mView;
    TimeAxis *mOwn;
    TimeAxis *mAxis = nullptr;
    std::function<void()> mChanged;
    QMetaObject::Connection mOnChange;
    QMetaObject::Connection mOnDestroyed;
};

} // namespace dv
