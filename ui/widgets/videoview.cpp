#include "videoview.h"

#include <QPainter>

namespace dv {

VideoView::VideoView(QWidget *parent)
    : QWidget(parent)
{
    setMinimumSize(160, 120);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    mPlaceholder = tr("No video");
}

void VideoView::setFrame(const QImage &image, qint64 frameIndex, double seconds)
{
    mImage = image;
    mFrame = frameIndex;
    mSeconds = seconds;
    update();
}

void VideoView::setOverlay(const std::vector<QPolygonF> &contours, const QColor &colour, const QString &status)
{
    mOverlay = contours;
    mOverlayColour = colour;
    mStatus = status;
    update();
}

void VideoView::setPlaceholder(const QString &text)
{
    mPlaceholder = text;
    mImage = {};
    mFrame = -1;
    update();
}

QRect VideoView::imageRect() const
{
    if (mImage.isNull())
        return {};
    const QSize scaled = mImage.size().scaled(size(), Qt::KeepAspectRatio);
    return QRect(QPoint((width() - scaled.width()) / 2, (height() - scaled.height()) / 2), scaled);
}

void VideoView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(24, 24, 26));
    if (mImage.isNull()) {
        p.setPen(QColor(170, 170, 175));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, mPlaceholder);
        return;
    }
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(imageRect(), mImage);
    if (!mOverlay.empty()) {
        const QRect r = imageRect();
        const double sx = double(r.width()) / mImage.width(), sy = double(r.height()) / mImage.height();
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(QPen(mOverlayColour, 1.5));
        for (const QPolygonF &c : mOverlay) {
            QPolygonF q;
            for (const QPointF &pt : c)
                q << QPointF(r.left() + pt.x() * sx, r.top() + pt.y() * sy);
            p.drawPolyline(q);
        }
    }
    QString caption = tr("frame %1  ·  %2 s").arg(mFrame).arg(mSeconds, 0, 'f', 3);
    if (!mStatus.isEmpty())
        caption += QStringLiteral("  ·  ") + mStatus;
    const QFontMetrics fm(font());
    const QRect box(imageRect().left() + 6, imageRect().top() + 6, fm.horizontalAdvance(caption) + 12, fm.height() + 6);
    p.fillRect(box, QColor(0, 0, 0, 150));
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, caption);
}

} // namespace dv
