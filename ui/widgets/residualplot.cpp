#include "residualplot.h"

#include "timeline/timeaxis.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>

namespace dv {

ResidualPlot::ResidualPlot(QWidget *parent)
    : QWidget(parent)
    , mLink(this, [this] { update(); })
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    mData.name = tr("fit residual");
    mData.empty = tr("Not tracked yet");
}

void ResidualPlot::showFrames(TimeBase rate, qint64 frameCount)
{
    mFrameCount = std::max<qint64>(0, frameCount);
    mLink.axis()->setFrameRate(rate);
    mLink.axis()->setDuration(double(std::max<qint64>(1, mFrameCount)) * rate.frameDuration());
}

void ResidualPlot::setResiduals(std::vector<double> residuals, std::vector<bool> flagged, std::vector<bool> annotated,
                                double threshold)
{
    mData.values = std::move(residuals);
    mData.flagged = std::move(flagged);
    mData.annotated = std::move(annotated);
    mData.threshold = threshold;
    update();
}

void ResidualPlot::setCurrentFrame(qint64 frame)
{
    mCurrent = frame;
    update();
}

int ResidualPlot::xOf(qint64 frame) const
{
    return int(std::lround(mLink.axis()->toX(mLink.axis()->frameRate().frameToSeconds(frame), width())));
}

qint64 ResidualPlot::frameAt(int x) const
{
    const qint64 last = std::max<qint64>(0, std::max<qint64>(mFrameCount, qint64(mData.values.size())) - 1);
    return std::clamp<qint64>(mLink.axis()->frameRate().nearestFrame(mLink.axis()->toSeconds(x, width())), 0, last);
}

void ResidualPlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), timelinecolors::background);
    FramePlotRow(mData, height()).paint(p, {*mLink.axis(), width(), rect()});
    if (mData.values.empty())
        return;
    const int x = xOf(mCurrent);
    if (x >= TimeAxis::axisLeft() && x <= TimeAxis::axisRight(width())) {
        p.setPen(QPen(timelinecolors::cursor, 1.5));
        p.drawLine(x, 0, x, height());
    }
}

void ResidualPlot::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && !mData.values.empty() && event->position().x() >= TimeAxis::axisLeft())
        emit frameClicked(frameAt(int(event->position().x())));
}

void ResidualPlot::mouseMoveEvent(QMouseEvent *event)
{
    if ((event->buttons() & Qt::LeftButton) && !mData.values.empty())
        emit frameClicked(frameAt(int(event->position().x())));
}

void ResidualPlot::wheelEvent(QWheelEvent *event)
{
    if (mLink.axis()->wheel(event, width()))
        event->accept();
    else
        QWidget::wheelEvent(event);
}

} // namespace dv
