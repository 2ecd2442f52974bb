#include "timeaxis.h"

#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace dv {

TimeAxis::TimeAxis(QObject *parent)
    : QObject(parent)
{
}

void TimeAxis::setDuration(double seconds)
{
    mDuration = std::max(seconds, 0.001);
    mStart = 0;
    mEnd = mDuration;
    emit viewChanged();
}

void TimeAxis::setFrameRate(TimeBase rate)
{
    mRate = rate;
    emit viewChanged();
}

void TimeAxis::setView(double start, double end)
{
    const double length = std::clamp(end - start, std::min(kMinViewLength, mDuration), mDuration);
    start = std::clamp(start, 0.0, std::max(0.0, mDuration - length));
    if (start == mStart && start + length == mEnd)
        return;
    mStart = start;
    mEnd = start + length;
    emit viewChanged();
}

void TimeAxis::zoomBy(double factor, double anchor)
{
    const double length = viewLength() / factor;
    const double f = (anchor - mStart) / std::max(1e-9, viewLength());
    setView(anchor - f * length, anchor - f * length + length);
}

void TimeAxis::zoomToAll()
{
    setView(0, mDuration);
}

void TimeAxis::scrollBy(double fraction)
{
    const double d = fraction * viewLength();
    setView(mStart + d, mEnd + d);
}

void TimeAxis::ensureVisible(double seconds, double where)
{
    if (seconds >= mStart && seconds <= mEnd)
        return;
    const double length = viewLength();
    setView(seconds - where * length, seconds - where * length + length);
}

int TimeAxis::axisRight(int width)
{
    return std::max(axisLeft() + 10, width - kRightMargin);
}

double TimeAxis::toX(double seconds, int width) const
{
    const double span = std::max(1e-9, viewLength());
    return axisLeft() + (seconds - mStart) / span * double(axisRight(width) - axisLeft());
}

double TimeAxis::toSeconds(double x, int width) const
{
    return mStart + (x - axisLeft()) / double(axisRight(width) - axisLeft()) * viewLength();
}

bool TimeAxis::wheel(QWheelEvent *event, int width)
{
    const QPoint delta = event->angleDelta();
    if (delta.isNull())
        return false;
    const double steps = (delta.y() != 0 ? delta.y() : delta.x()) / 120.0;
    if (event->modifiers() & Qt::ControlModifier)
        zoomBy(std::pow(1.25, steps), toSeconds(event->position().x(), width));
    else
        scrollBy(-0.1 * steps);
    return true;
}

AxisLink::AxisLink(QObject *view, std::function<void()> changed)
    : mView(view)
    , mOwn(new TimeAxis(view))
    , mAxis(mOwn)
    , mChanged(std::move(changed))
{
    // Not mChanged() here: the view is still being constructed.
    mOnChange = QObject::connect(mAxis, &TimeAxis::viewChanged, mView, [this] { mChanged(); });
}

void AxisLink::link(TimeAxis *axis)
{
    if (!axis)
        axis = mOwn;
    if (axis == mAxis)
        return;
    QObject::disconnect(mOnChange);
    QObject::disconnect(mOnDestroyed);
    mAxis = axis;
    mOnChange = QObject::connect(mAxis, &TimeAxis::viewChanged, mView, [this] { mChanged(); });
    if (mAxis != mOwn) {
        mOnDestroyed = QObject::connect(mAxis, &QObject::destroyed, mView, [this] {
            mAxis = nullptr;
            link(nullptr);
        });
    }
    mChanged();
}

} // namespace dv
