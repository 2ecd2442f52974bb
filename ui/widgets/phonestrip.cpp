#include "phonestrip.h"

#include <QPainter>

#include <algorithm>

namespace dv {

PhoneStrip::PhoneStrip(QWidget *parent)
    : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setFixedHeight(40);
}

void PhoneStrip::setPhones(std::vector<Phone> phones, double from, double to, double gestureStart, double gestureEnd)
{
    mPhones = std::move(phones);
    mFrom = from;
    mTo = std::max(to, from + 1e-6);
    mGestureStart = gestureStart;
    mGestureEnd = gestureEnd;
    mPosition = -1;
    update();
}

void PhoneStrip::clear()
{
    mPhones.clear();
    mGestureStart = mGestureEnd = 0;
    mPosition = -1;
    update();
}

void PhoneStrip::setPosition(double seconds)
{
    mPosition = seconds;
    update();
}

QStringList PhoneStrip::gesturePhones() const
{
    QStringList out;
    for (const Phone &p : mPhones)
        if (p.inGesture)
            out << p.label;
    return out;
}

double PhoneStrip::xOf(double seconds) const
{
    return 2 + (seconds - mFrom) / (mTo - mFrom) * (width() - 4);
}

void PhoneStrip::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const QColor text = palette().color(QPalette::Text);
    if (mPhones.empty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter, tr("Choose a member to see its phones"));
        return;
    }
    const QRectF band(xOf(mGestureStart), 0, xOf(mGestureEnd) - xOf(mGestureStart), height());
    QColor shade = palette().color(QPalette::Highlight);
    shade.setAlpha(45);
    p.fillRect(band, shade);
    const QFontMetrics fm(font());
    for (const Phone &ph : mPhones) {
        const double x0 = std::max(2.0, xOf(ph.start)), x1 = std::min(width() - 2.0, xOf(ph.end));
        if (x1 <= x0)
            continue;
        const QRectF box(x0, 6, x1 - x0, height() - 12);
        QColor edge = text;
        edge.setAlpha(ph.inGesture ? 200 : 70);
        p.setPen(QPen(edge, 1));
        p.drawLine(box.topLeft(), box.bottomLeft());
        p.drawLine(box.topRight(), box.bottomRight());
        QFont f = font();
        f.setBold(ph.inGesture);
        p.setFont(f);
        QColor c = text;
        c.setAlpha(ph.inGesture ? 255 : 110);
        p.setPen(c);
        p.drawText(box, Qt::AlignCenter, QFontMetrics(f).elidedText(ph.label, Qt::ElideRight, int(box.width()) - 2));
    }
    if (mPosition >= mFrom && mPosition <= mTo) {
        p.setPen(QPen(QColor(0xd6, 0x27, 0x28), 2));
        p.drawLine(QPointF(xOf(mPosition), 0), QPointF(xOf(mPosition), height()));
    }
}

} // namespace dv
