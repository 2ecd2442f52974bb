#pragma once
// A strip chart of the tracking residual of every frame of an utterance, under the video:
// flagged frames in red, annotated frames marked, the current frame as a line. It draws on
// a TimeAxis, so it can be linked with the timeline and any other time-aligned view;
// Ctrl+wheel zooms, the wheel scrolls, and clicking (or dragging) goes to a frame.

#include "dv/core/timebase.h"
#include "timeline/timeaxis.h"
#include "timeline/timelinerows.h"

#include <QWidget>

#include <vector>

namespace dv {

class ResidualPlot : public QWidget
{
    Q_OBJECT

public:
    explicit ResidualPlot(QWidget *parent = nullptr);

    TimeAxis *timeAxis() const { return mLink.axis(); }
    // Links the plot to `axis` (not owned); null goes back to the plot's own.
    void setTimeAxis(TimeAxis *axis) { mLink.link(axis); }

    // The utterance's video: its rate and number of frames, which set the axis's extent.
    void showFrames(TimeBase rate, qint64 frameCount);
    // One entry per frame; empty: the utterance is not tracked.
    void setResiduals(std::vector<double> residuals, std::vector<bool> flagged, std::vector<bool> annotated,
                      double threshold);
    void setCurrentFrame(qint64 frame);
    // The frame under x, and the x of a frame's start (widget pixels).
    qint64 frameAt(int x) const;
    int xOf(qint64 frame) const;

    QSize sizeHint() const override { return {600, 96}; }
    QSize minimumSizeHint() const override { return {200, 72}; }

signals:
    void frameClicked(qint64 frame);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    AxisLink mLink;
    FramePlotRow::Data mData;
    qint64 mFrameCount = 0;
    qint64 mCurrent = 0;
};

} // namespace dv
