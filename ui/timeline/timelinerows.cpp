#include "timelinerows.h"

#include "document/gesturesfacet.h"
#include "dv/plugin/qtconvert.h"
#include "timeaxis.h"

#include <QCoreApplication>
#include <QPainter>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace dv {

namespace {
const QColor kBoundary(40, 40, 48);
const QColor kSelectedBoundary(210, 40, 40);
const QColor kSelectedInterval(196, 222, 250);
const QColor kSelectedGutter(214, 226, 242);
const QColor kWave(70, 90, 120);
const QColor kPlotLine(60, 90, 150);
const QColor kThreshold(220, 80, 60);
const QColor kAnnotated(240, 190, 40);
const QColor kFlagged(220, 50, 40);
const QColor kGestureGround[2] = {QColor(246, 243, 251), QColor(235, 229, 246)};
const QColor kGestureBoundary(120, 100, 150);
constexpr int kNamePadding = 6;
} // namespace

int RowGeometry::left() const
{
    return TimeAxis::axisLeft();
}

int RowGeometry::right() const
{
    return TimeAxis::axisRight(width);
}

double RowGeometry::x(double seconds) const
{
    return axis.toX(seconds, width);
}

void TimelineRow::paintName(QPainter &p, const RowGeometry &g, const QString &name, bool bold)
{
    QFont f = p.font();
    f.setBold(bold);
    p.save();
    p.setFont(f);
    const int room = TimeAxis::kGutter - 2 * kNamePadding;
    p.drawText(QRect(kNamePadding, g.rect.top(), room, g.rect.height()), Qt::AlignVCenter | Qt::AlignLeft,
               QFontMetrics(f).elidedText(name, Qt::ElideRight, room));
    p.restore();
}

// ---------------------------------------------------------------- ruler

double RulerRow::labelStep(double seconds, int pixels)
{
    const double rough = seconds / std::max(1.0, double(pixels) / 90.0);
    const double p = std::pow(10.0, std::floor(std::log10(rough)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (m * p >= rough)
            return m * p;
    }
    return 10 * p;
}

void RulerRow::paint(QPainter &p, const RowGeometry &g) const
{
    const QRect r = g.rect;
    const TimeAxis &axis = g.axis;
    p.setPen(QColor(90, 90, 90));
    p.drawLine(g.left(), r.bottom(), g.right(), r.bottom());
    const double step = labelStep(axis.viewLength(), g.right() - g.left());
    const int decimals = std::max(0, int(-std::floor(std::log10(step))));
    p.save();
    QFont f = p.font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    for (double t = std::ceil(axis.viewStart() / step) * step; t <= axis.viewEnd() + 1e-9; t += step) {
        const double x = g.x(t);
        p.drawLine(QPointF(x, r.bottom() - 5), QPointF(x, r.bottom()));
        p.drawText(QPointF(x + 3, r.bottom() - 6), QString::number(t, 'f', decimals));
    }
    p.restore();
    paintName(p, g, QCoreApplication::translate("dv::TimelineRow", "seconds"));
    const double frame = axis.frameDuration();
    if (g.x(axis.viewStart() + frame) - g.x(axis.viewStart()) >= 5) {
        p.setPen(QColor(150, 150, 150));
        for (double ft = std::ceil(axis.viewStart() / frame) * frame; ft < axis.viewEnd(); ft += frame)
            p.drawLine(QPointF(g.x(ft), r.bottom() - 2), QPointF(g.x(ft), r.bottom()));
    }
}

// ---------------------------------------------------------------- waveform

void WaveformRow::paint(QPainter &p, const RowGeometry &g) const
{
    const QRect r = g.rect;
    p.fillRect(g.content(), Qt::white);
    p.setPen(QColor(60, 60, 60));
    paintName(p, g, QCoreApplication::translate("dv::TimelineRow", "waveform"));
    if (mAudio.isEmpty())
        return;
    const double mid = r.center().y();
    const double half = r.height() / 2.0 - 3;
    p.setPen(timelinecolors::grid);
    p.drawLine(QPointF(g.left(), mid), QPointF(g.right(), mid));
    const double samplesPerPixel
        = g.axis.viewLength() * mAudio.sampleRate / double(std::max(1, g.right() - g.left()));
    const WaveformPeaks *level = nullptr;
    for (const WaveformPeaks &l : mPeaks) {
        if (l.samplesPerBucket <= samplesPerPixel)
            level = &l;
    }
    p.setPen(kWave);
    const std::int64_t n = mAudio.frameCount();
    for (int x = g.left(); x < g.right(); ++x) {
        auto s0 = std::int64_t(g.axis.toSeconds(x, g.width) * mAudio.sampleRate);
        auto s1 = std::int64_t(g.axis.toSeconds(x + 1, g.width) * mAudio.sampleRate);
        s0 = std::clamp<std::int64_t>(s0, 0, n);
        s1 = std::clamp<std::int64_t>(std::max(s1, s0 + 1), 0, n);
        if (s0 >= n)
            break;
        float lo = 1, hi = -1;
        if (level) {
            const std::int64_t b0 = s0 / level->samplesPerBucket;
            const std::int64_t b1 = std::max(b0 + 1, s1 / level->samplesPerBucket);
            for (std::int64_t b = b0; b < b1 && b < std::int64_t(level->maximum.size()); ++b) {
                lo = std::min(lo, level->minimum[std::size_t(b)]);
                hi = std::max(hi, level->maximum[std::size_t(b)]);
            }
        } else {
            for (std::int64_t s = s0; s < s1; ++s) {
                lo = std::min(lo, mAudio.samples[std::size_t(s)]);
                hi = std::max(hi, mAudio.samples[std::size_t(s)]);
            }
        }
        if (hi < lo)
            continue;
        p.drawLine(QPointF(x + 0.5, mid - double(hi) * half), QPointF(x + 0.5, mid - double(lo) * half));
    }
}

// ---------------------------------------------------------------- tiers

void TierRow::paint(QPainter &p, const RowGeometry &g) const
{
    const QRect r = g.rect;
    const TimeAxis &axis = g.axis;
    p.fillRect(QRect(0, r.top(), TimeAxis::kGutter, r.height()),
               mHighlight.tier ? kSelectedGutter : timelinecolors::gutter);
    p.setPen(Qt::black);
    paintName(p, g, toQString(mTier.name), mHighlight.tier);

    const QRect content = g.content();
    p.fillRect(content, Qt::white);
    p.save();
    p.setClipRect(content);
    if (mTier.isInterval()) {
        const QFontMetrics fm(p.font());
        for (int i = 0; i < mTier.size(); ++i) {
            const Interval &iv = mTier.intervals[std::size_t(i)];
            if (iv.end < axis.viewStart() || iv.start > axis.viewEnd())
                continue;
            const double x0 = g.x(iv.start);
            const double x1 = g.x(iv.end);
            const QRectF box(x0, r.top() + 1, x1 - x0, r.height() - 2);
            if (mHighlight.tier && mHighlight.interval == i)
                p.fillRect(box, kSelectedInterval);
            if (mHighlight.hiddenLabel == i)
                continue;
            const QString label = toQString(iv.label).replace(QLatin1Char('\n'), QChar(0x21B5));
            p.setPen(iv.label.empty() ? Qt::gray : Qt::black);
            const int room = int(x1 - x0) - 4;
            if (room > 6)
                p.drawText(box, Qt::AlignCenter, fm.elidedText(label, Qt::ElideRight, room));
        }
        for (int b = 1; b <= mTier.boundaryCount(); ++b) {
            const double x = g.x(mTier.boundaryTime(b));
            const bool marked = mHighlight.boundary == b;
            p.setPen(QPen(marked ? kSelectedBoundary : kBoundary, marked ? 2.5 : 1.2));
            p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        }
    } else {
        p.setPen(QPen(kBoundary, 1.2));
        for (const Point &pt : mTier.points) {
            const double x = g.x(pt.time);
            p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
            p.drawText(QPointF(x + 3, r.center().y() + 4), toQString(pt.mark));
        }
    }
    p.restore();
    p.setPen(timelinecolors::grid);
    p.drawLine(0, r.bottom(), g.width, r.bottom());
}

// ---------------------------------------------------------------- gestures

QString GestureRow::label(const ShownGesture &g)
{
    QStringList phones;
    for (const std::string &ph : g.phones)
        phones << toQString(ph);
    return phones.join(QLatin1Char('-'));
}

void GestureRow::paint(QPainter &p, const RowGeometry &g) const
{
    const QRect r = g.rect;
    const TimeAxis &axis = g.axis;
    const bool selected = mData.selected >= 0;
    p.fillRect(QRect(0, r.top(), TimeAxis::kGutter, r.height()), selected ? kSelectedGutter : timelinecolors::gutter);
    p.setPen(Qt::black);
    const int half = r.height() / 2;
    paintName(p, {axis, g.width, QRect(r.left(), r.top() + 4, r.width(), half - 4)}, mData.name, selected);
    p.save();
    QFont small = p.font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    p.setFont(small);
    p.setPen(Qt::darkGray);
    paintName(p, {axis, g.width, QRect(r.left(), r.top() + half, r.width(), half - 4)}, mData.detail);
    p.restore();

    const QRect content = g.content();
    p.fillRect(content, Qt::white);
    p.save();
    p.setClipRect(content);
    if (mData.gestures.empty()) {
        p.setPen(Qt::darkGray);
        p.drawText(content, Qt::AlignCenter, mData.empty);
    }
    const QFontMetrics fm(p.font());
    const double frame = axis.frameDuration();
    for (const ShownGesture &gs : mData.gestures) {
        if (gs.end < axis.viewStart() || gs.start > axis.viewEnd())
            continue;
        const double x0 = g.x(gs.start);
        const double x1 = g.x(gs.end);
        const QRectF box(x0, r.top() + 1, x1 - x0, r.height() - 2);
        p.fillRect(box, gs.index == mData.selected ? kSelectedInterval : kGestureGround[gs.index % 2]);
        p.setPen(Qt::black);
        const int room = int(x1 - x0) - 4;
        if (room > 6)
            p.drawText(box, Qt::AlignCenter, fm.elidedText(label(gs), Qt::ElideRight, room));
        // Flagged frames: a red mark under each, or a dashed line when only the store's
        // per-gesture flag is known.
        const double markTop = r.bottom() - 5;
        if (!gs.flaggedFrames.empty()) {
            for (int f : gs.flaggedFrames) {
                const double t = axis.frameRate().frameToSeconds(f);
                const double fx0 = g.x(t);
                const double fx1 = std::max(fx0 + 2, g.x(t + frame));
                p.fillRect(QRectF(fx0, markTop, fx1 - fx0, 4), kFlagged);
            }
        } else if (gs.hasFlagged) {
            p.setPen(QPen(kFlagged, 2, Qt::DashLine));
            p.drawLine(QPointF(x0 + 2, markTop + 2), QPointF(x1 - 2, markTop + 2));
        }
    }
    // The boundaries between gestures, as TierRow draws a tier's inner boundaries (the
    // gestures tile the track, whose ends are the utterance's).
    p.setPen(QPen(kGestureBoundary, 1.0));
    for (std::size_t i = 1; i < mData.gestures.size(); ++i) {
        const double x = g.x(mData.gestures[i].start);
        p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
    }
    p.restore();
    p.setPen(timelinecolors::grid);
    p.drawLine(0, r.bottom(), g.width, r.bottom());
}

// ---------------------------------------------------------------- per-frame plots

void FramePlotRow::paint(QPainter &p, const RowGeometry &g) const
{
    const QRect r = g.rect;
    p.setPen(Qt::darkGray);
    p.drawText(QRect(kNamePadding, r.top(), TimeAxis::kGutter - 2 * kNamePadding, r.height()),
               Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, mData.name);
    const std::vector<double> &v = mData.values;
    if (v.empty()) {
        p.drawText(g.content(), Qt::AlignCenter, mData.empty);
        return;
    }
    const double top = std::max({mData.threshold * 1.6, *std::max_element(v.begin(), v.end()), 1e-6});
    auto y = [&](double value) { return r.bottom() - 5 - value / top * (r.height() - 12); };
    const TimeBase rate = g.axis.frameRate();
    auto x = [&](std::size_t k) { return g.x(rate.frameToSeconds(std::int64_t(k))); };
    p.save();
    p.setClipRect(g.content().adjusted(-4, 0, 4, 0));
    p.setRenderHint(QPainter::Antialiasing);
    if (mData.threshold > 0) {
        p.setPen(QPen(kThreshold, 1, Qt::DashLine));
        p.drawLine(QPointF(g.left(), y(mData.threshold)), QPointF(g.right(), y(mData.threshold)));
    }
    QPolygonF line;
    for (std::size_t k = 0; k < v.size(); ++k)
        line << QPointF(x(k), y(v[k]));
    p.setPen(QPen(kPlotLine, 1.4));
    p.drawPolyline(line);
    p.setPen(Qt::NoPen);
    for (std::size_t k = 0; k < v.size(); ++k) {
        if (k < mData.annotated.size() && mData.annotated[k]) {
            p.setBrush(kAnnotated);
            p.drawEllipse(QPointF(x(k), y(v[k])), 3.5, 3.5);
        }
        if (k < mData.flagged.size() && mData.flagged[k]) {
            p.setBrush(kFlagged);
            p.drawEllipse(QPointF(x(k), y(v[k])), 3, 3);
        }
    }
    p.restore();
}

} // namespace dv
