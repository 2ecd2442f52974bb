#include "modelview.h"

#include <QPainter>

namespace dv {

ModelView::ModelView(QWidget *parent)
    : QWidget(parent)
{
    setMinimumSize(240, 180);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ModelView::setImage(const QImage &image)
{
    mImage = image;
    update();
}

void ModelView::setPlaceholder(const QString &text)
{
    mPlaceholder = text;
    mImage = {};
    update();
}

void ModelView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 40, 40));
    if (mImage.isNull()) {
        p.setPen(QColor(190, 190, 190));
        p.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, mPlaceholder);
        return;
    }
    const QSize s = mImage.size().scaled(size(), Qt::KeepAspectRatio);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(QRect(QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s), mImage);
}

} // namespace dv
