#pragma once
// Shows one video frame, scaled to fit with its aspect ratio kept, with the frame number
// and time in a corner. Without video it says so.

#include <QImage>
#include <QPolygonF>
#include <QWidget>

#include <vector>

namespace dv {

class VideoView : public QWidget
{
    Q_OBJECT

public:
    explicit VideoView(QWidget *parent = nullptr);

    void setFrame(const QImage &image, qint64 frameIndex, double seconds);
    // Contours drawn over the frame (image pixels; empty: none) and a status for the caption
    // ("tracked", "flagged", "annotated").
    void setOverlay(const std::vector<QPolygonF> &contours, const QColor &colour, const QString &status);
    void setPlaceholder(const QString &text);
    const QImage &image() const { return mImage; }
    qint64 frameIndex() const { return mFrame; }
    QSize sizeHint() const override { return {480, 360}; }

    // Where the image is drawn, in widget coordinates.
    QRect imageRect() const;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    QImage mImage;
    qint64 mFrame = -1;
    double mSeconds = 0;
    QString mPlaceholder;
    std::vector<QPolygonF> mOverlay;
    QColor mOverlayColour;
    QString mStatus;
};

} // namespace dv
