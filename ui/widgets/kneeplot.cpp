#include "kneeplot.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace dv {

namespace {
// Figure 5's colours, as dvtool's plot draws them.
const QColor kDmColour(0x1f, 0x77, 0xb4);
const QColor kDnColour(0xd6, 0x27, 0x28);
const QColor kChosenColour(0x2c, 0xa0, 0x2c);
} // namespace

KneePlot::KneePlot(QWidget *parent)
    : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setToolTip(tr("Click a k to cluster the gestures into that many visemes"));
}

void KneePlot::setSweep(std::vector<Point> points, int knee)
{
    mPoints = std::move(points);
    mKnee = knee;
    mHover = -1;
    update();
}

void KneePlot::setChosenK(int k)
{
    mChosen = k;
    update();
}

void KneePlot::setPlaceholder(const QString &text)
{
    mPlaceholder = text;
    update();
}

QRectF KneePlot::plotRect() const
{
    const QFontMetrics fm(font());
    const double left = fm.horizontalAdvance(QStringLiteral("0.00")) + 16;
    const double top = fm.height() * 1.6 + 6;
    const double bottom = fm.height() * 2.6 + 6;
    return QRectF(left, top, std::max(10.0, width() - left - 16), std::max(10.0, height() - top - bottom));
}

double KneePlot::xOf(double k) const
{
    const QRectF r = plotRect();
    if (mPoints.empty())
        return r.left();
    const double k0 = mPoints.front().k, k1 = mPoints.back().k;
    return r.left() + (k - k0) / std::max(1e-9, k1 - k0) * r.width();
}

double KneePlot::yOf(double v) const
{
    const QRectF r = plotRect();
    return r.bottom() - std::clamp(v, 0.0, 1.0) * r.height();
}

QPoint KneePlot::pointOf(int k) const
{
    for (const Point &p : mPoints)
        if (p.k == k)
            return QPointF(xOf(k), yOf(p.dmScaled)).toPoint();
    return {};
}

int KneePlot::kAt(double x) const
{
    int best = 0;
    double bestDist = 1e300;
    for (const Point &p : mPoints) {
        const double d = std::abs(xOf(p.k) - x);
        if (d < bestDist) {
            bestDist = d;
            best = p.k;
        }
    }
    return best;
}

void KneePlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QFontMetrics fm(font());
    if (mPoints.size() < 2) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect().adjusted(16, 16, -16, -16), Qt::AlignCenter | Qt::TextWordWrap, mPlaceholder);
        return;
    }
    const QRectF r = plotRect();
    const QColor text = palette().color(QPalette::Text);
    QColor grid = text;
    grid.setAlpha(40);

    // Grid, axes and ticks.
    for (int i = 0; i <= 4; ++i) {
        const double y = yOf(i / 4.0);
        p.setPen(QPen(grid, 1));
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        p.setPen(text);
        p.drawText(QRectF(0, y - fm.height() / 2.0, r.left() - 6, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(i / 4.0, 'f', 2));
    }
    const int k0 = mPoints.front().k, k1 = mPoints.back().k;
    // About one tick per 70 px, on round values of k.
    const double span = std::max(1, k1 - k0);
    const double raw = span / std::max(1.0, r.width() / 70.0);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double tick = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw) {
            tick = m * mag;
            break;
        }
    p.setPen(text);
    for (double k = std::ceil(k0 / tick) * tick; k <= k1 + 1e-9; k += tick) {
        const double x = xOf(k);
        p.drawLine(QPointF(x, r.bottom()), QPointF(x, r.bottom() + 4));
        p.drawText(QRectF(x - 40, r.bottom() + 5, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                   QString::number(qRound(k)));
    }
    p.drawLine(r.bottomLeft(), r.bottomRight());
    p.drawLine(r.bottomLeft(), r.topLeft());
    p.drawText(QRectF(r.left(), r.bottom() + fm.height() + 6, r.width(), fm.height()), Qt::AlignHCenter,
               tr("number of visemes k"));

    // The knee and the chosen k, behind the curves.
    const auto marker = [&](int k, const QColor &colour, Qt::PenStyle style, const QString &label, int row) {
        if (k < k0 || k > k1)
            return;
        const double x = xOf(k);
        p.setPen(QPen(colour, 1.5, style));
        p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        p.setPen(colour);
        const double w = fm.horizontalAdvance(label) + 6;
        // The label beside the line, on the side with room, over a backing so that the
        // curves do not run through it.
        const double lx = x + 4 + w < r.right() ? x + 4 : x - 4 - w;
        const QRectF box(lx, r.top() + 2 + row * (fm.height() + 2), w, fm.height());
        QColor backing = palette().color(QPalette::Base);
        backing.setAlpha(220);
        p.fillRect(box, backing);
        p.drawText(box, Qt::AlignCenter, label);
    };
    marker(mKnee, palette().color(QPalette::PlaceholderText), Qt::DashLine, tr("knee k = %1").arg(mKnee), 0);
    marker(mChosen, kChosenColour, Qt::SolidLine, tr("chosen k = %1").arg(mChosen), 1);

    const auto curve = [&](double Point::*v, const QColor &colour) {
        QPainterPath path;
        for (std::size_t i = 0; i < mPoints.size(); ++i) {
            const QPointF pt(xOf(mPoints[i].k), yOf(mPoints[i].*v));
            if (i == 0)
                path.moveTo(pt);
            else
                path.lineTo(pt);
        }
        p.setPen(QPen(colour, 2));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        // Dots at every swept k while there is room for them.
        if (r.width() / double(mPoints.size()) >= 6) {
            p.setBrush(colour);
            p.setPen(Qt::NoPen);
            for (const Point &pt : mPoints)
                p.drawEllipse(QPointF(xOf(pt.k), yOf(pt.*v)), 2.2, 2.2);
        }
    };
    curve(&Point::dmScaled, kDmColour);
    curve(&Point::dnScaled, kDnColour);

    // Legend, above the plot.
    double lx = r.left();
    const double ly = fm.height() * 0.3;
    for (const auto &[colour, name] :
         {std::pair{kDmColour, tr("Dm (own median)")}, std::pair{kDnColour, tr("Dn (nearest other)")}}) {
        p.setPen(QPen(colour, 3));
        p.drawLine(QPointF(lx, ly + fm.height() / 2.0), QPointF(lx + 18, ly + fm.height() / 2.0));
        p.setPen(text);
        const double w = fm.horizontalAdvance(name);
        p.drawText(QRectF(lx + 22, ly, w + 4, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, name);
        lx += 22 + w + 18;
    }

    if (mHover >= 0 && mHover < int(mPoints.size())) {
        const Point &h = mPoints[std::size_t(mHover)];
        const double x = xOf(h.k);
        QColor hl = palette().color(QPalette::Highlight);
        p.setPen(QPen(hl, 1));
        p.setBrush(Qt::NoBrush);
        for (double v : {h.dmScaled, h.dnScaled})
            p.drawEllipse(QPointF(x, yOf(v)), 5, 5);
    }
    if (hasFocus()) {
        p.setPen(QPen(palette().color(QPalette::Highlight), 1, Qt::DotLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(rect().adjusted(1, 1, -2, -2));
    }
}

void KneePlot::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || mPoints.size() < 2)
        return;
    const QRectF r = plotRect().adjusted(-8, -8, 8, 8);
    if (!r.contains(event->position()))
        return;
    emit kClicked(kAt(event->position().x()));
}

void KneePlot::mouseMoveEvent(QMouseEvent *event)
{
    if (mPoints.size() < 2)
        return;
    const int k = kAt(event->position().x());
    for (std::size_t i = 0; i < mPoints.size(); ++i)
        if (mPoints[i].k == k && int(i) != mHover) {
            mHover = int(i);
            const Point &h = mPoints[i];
            QToolTip::showText(event->globalPosition().toPoint(),
                               tr("k = %1\nDm %2 (scaled %3)\nDn %4 (scaled %5)\nClick to cluster into %1 visemes")
                                   .arg(h.k)
                                   .arg(h.dm, 0, 'g', 4)
                                   .arg(h.dmScaled, 0, 'f', 2)
                                   .arg(h.dn, 0, 'g', 4)
                                   .arg(h.dnScaled, 0, 'f', 2),
                               this);
            update();
        }
}

void KneePlot::leaveEvent(QEvent *)
{
    mHover = -1;
    update();
}

void KneePlot::keyPressEvent(QKeyEvent *event)
{
    if (mPoints.size() < 2)
        return QWidget::keyPressEvent(event);
    if (mHover < 0) {
        // Start from the chosen k, else the knee.
        for (std::size_t i = 0; i < mPoints.size(); ++i)
            if (mPoints[i].k == (mChosen ? mChosen : mKnee))
                mHover = int(i);
    }
    switch (event->key()) {
    case Qt::Key_Left:
        mHover = std::max(0, mHover - 1);
        update();
        return;
    case Qt::Key_Right:
        mHover = std::min(int(mPoints.size()) - 1, mHover + 1);
        update();
        return;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (mHover >= 0)
            emit kClicked(mPoints[std::size_t(mHover)].k);
        return;
    default:
        QWidget::keyPressEvent(event);
    }
}

} // namespace dv
