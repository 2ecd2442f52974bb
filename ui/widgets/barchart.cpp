#include "barchart.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace dv {

namespace {
constexpr int kRowHeight = 20; // horizontal bars
const QColor kBarColour(0x1f, 0x77, 0xb4);
const QColor kHighlightColour(0xff, 0x7f, 0x0e);

// A round step for value ticks: about `count` of them up to `max`.
double niceStep(double max, int count)
{
    const double raw = max / std::max(1, count);
    const double mag = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-12))));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw)
            return m * mag;
    return 10 * mag;
}
} // namespace

BarChart::BarChart(Qt::Orientation orientation, QWidget *parent)
    : QWidget(parent)
    , mOrientation(orientation)
{
    setSizePolicy(QSizePolicy::Expanding, orientation == Qt::Vertical ? QSizePolicy::Expanding : QSizePolicy::Fixed);
}

void BarChart::setBars(std::vector<Bar> bars)
{
    mBars = std::move(bars);
    if (mOrientation == Qt::Horizontal)
        setFixedHeight(sizeHint().height());
    updateGeometry();
    update();
}

void BarChart::setAxisTitles(const QString &categories, const QString &values)
{
    mCategoryTitle = categories;
    mValueTitle = values;
    update();
}

void BarChart::setPlaceholder(const QString &text)
{
    mPlaceholder = text;
    update();
}

QSize BarChart::sizeHint() const
{
    const QFontMetrics fm(font());
    if (mOrientation == Qt::Horizontal)
        return {420, std::max(3 * fm.height(), int(mBars.size()) * kRowHeight + 2 * fm.height() + 12)};
    return {480, 260};
}

QSize BarChart::minimumSizeHint() const
{
    return mOrientation == Qt::Horizontal ? QSize(240, sizeHint().height()) : QSize(240, 160);
}

double BarChart::maxValue() const
{
    double m = 0;
    for (const Bar &b : mBars)
        m = std::max(m, b.value);
    return m > 0 ? m : 1;
}

int BarChart::labelWidth() const
{
    const QFontMetrics fm(font());
    int w = 0;
    for (const Bar &b : mBars)
        w = std::max(w, fm.horizontalAdvance(b.label));
    return std::min(w + 8, width() / 2);
}

QRectF BarChart::plotRect() const
{
    const QFontMetrics fm(font());
    if (mOrientation == Qt::Horizontal) {
        const double left = labelWidth() + 4;
        const double valueRoom = fm.horizontalAdvance(QStringLiteral("00000 (100%)")) + 8;
        return QRectF(left, 4, std::max(10.0, width() - left - valueRoom), int(mBars.size()) * kRowHeight);
    }
    double left = fm.horizontalAdvance(QString::number(maxValue(), 'g', 4)) + 14;
    if (!mValueTitle.isEmpty())
        left += fm.height() + 4;
    const double bottom = 2.5 * fm.height() + 10;
    return QRectF(left, fm.height() / 2.0 + 4, std::max(10.0, width() - left - 12),
                  std::max(10.0, height() - bottom - fm.height() / 2.0 - 4));
}

QRectF BarChart::barRect(int i) const
{
    if (i < 0 || i >= int(mBars.size()))
        return {};
    const QRectF r = plotRect();
    const double v = mBars[std::size_t(i)].value / maxValue();
    if (mOrientation == Qt::Horizontal)
        return QRectF(r.left(), r.top() + i * kRowHeight + 3, std::max(1.0, v * r.width()), kRowHeight - 6);
    const double slot = r.width() / double(mBars.size());
    const double gap = slot > 6 ? std::min(slot * 0.2, 6.0) : 0;
    return QRectF(r.left() + i * slot + gap / 2, r.bottom() - v * r.height(), std::max(1.0, slot - gap),
                  v * r.height());
}

void BarChart::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const QFontMetrics fm(font());
    const QColor text = palette().color(QPalette::Text);
    if (mBars.empty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, mPlaceholder);
        return;
    }
    const QRectF r = plotRect();
    if (mOrientation == Qt::Horizontal) {
        for (int i = 0; i < int(mBars.size()); ++i) {
            const Bar &b = mBars[std::size_t(i)];
            const QRectF bar = barRect(i);
            p.setPen(text);
            p.drawText(QRectF(0, r.top() + i * kRowHeight, r.left() - 6, kRowHeight), Qt::AlignRight | Qt::AlignVCenter,
                       fm.elidedText(b.label, Qt::ElideRight, int(r.left()) - 8));
            p.fillRect(bar, b.highlighted ? kHighlightColour : kBarColour);
            p.drawText(QRectF(bar.right() + 4, r.top() + i * kRowHeight, width() - bar.right() - 4, kRowHeight),
                       Qt::AlignLeft | Qt::AlignVCenter,
                       b.valueText.isEmpty() ? QString::number(b.value, 'g', 6) : b.valueText);
        }
        return;
    }

    // Value axis with round ticks and light grid lines.
    QColor grid = text;
    grid.setAlpha(40);
    const double max = maxValue();
    double step = niceStep(max, std::max(2, int(r.height() / (2.5 * fm.height()))));
    // Counts get whole-number ticks.
    const bool whole
        = std::all_of(mBars.begin(), mBars.end(), [](const Bar &b) { return b.value == std::floor(b.value); });
    if (whole)
        step = std::max(1.0, std::round(step));
    for (double v = 0; v <= max + 1e-9; v += step) {
        const double y = r.bottom() - v / max * r.height();
        p.setPen(QPen(grid, 1));
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        p.setPen(text);
        p.drawText(QRectF(0, y - fm.height() / 2.0, r.left() - 6, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(v, 'g', 4));
    }
    for (int i = 0; i < int(mBars.size()); ++i)
        p.fillRect(barRect(i), mBars[std::size_t(i)].highlighted ? kHighlightColour : kBarColour);
    p.setPen(text);
    p.drawLine(r.bottomLeft(), r.bottomRight());
    p.drawLine(r.bottomLeft(), r.topLeft());
    // Category labels: every n-th, so that none overlaps the next.
    int widest = 1;
    for (const Bar &b : mBars)
        widest = std::max(widest, fm.horizontalAdvance(b.label));
    const double slot = r.width() / double(mBars.size());
    const int every = std::max(1, int(std::ceil((widest + 8) / slot)));
    for (int i = 0; i < int(mBars.size()); i += every) {
        const double x = r.left() + (i + 0.5) * slot;
        p.drawText(QRectF(x - widest, r.bottom() + 3, 2.0 * widest, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                   mBars[std::size_t(i)].label);
    }
    if (!mCategoryTitle.isEmpty())
        p.drawText(QRectF(r.left(), r.bottom() + fm.height() + 6, r.width(), fm.height()), Qt::AlignHCenter,
                   mCategoryTitle);
    if (!mValueTitle.isEmpty()) {
        p.save();
        p.translate(fm.height() * 0.5 + 2, r.center().y());
        p.rotate(-90);
        p.drawText(QRectF(-r.height() / 2, -fm.height() / 2.0, r.height(), fm.height()), Qt::AlignCenter, mValueTitle);
        p.restore();
    }
}

void BarChart::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    const QRectF r = plotRect();
    for (int i = 0; i < int(mBars.size()); ++i) {
        // The bar's whole row or column counts, so a short bar is easy to hit.
        QRectF hit = barRect(i);
        if (mOrientation == Qt::Horizontal)
            hit = QRectF(0, hit.top() - 3, width(), kRowHeight);
        else
            hit = QRectF(hit.left(), r.top(), hit.width(), r.height());
        if (hit.contains(event->position())) {
            emit barClicked(i);
            return;
        }
    }
}

} // namespace dv
