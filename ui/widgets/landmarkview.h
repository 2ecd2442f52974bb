#pragma once
// LandmarkView: a video frame with the 34 landmarks of the lips-and-jaw scheme over it,
// for annotating by hand. Points are drawn on their contours (jaw, outer lip, inner lip),
// optionally with the model's mesh.
//
// Mouse: press a point and drag to move it (or the selected points together; one undo
// step per drag); drag on empty image to select points with a rubber band (Ctrl adds);
// Ctrl+wheel zooms about the mouse; the middle button (or Alt+left) pans.
// Keys: arrows nudge the selected points by a pixel (Shift: five), Tab / Shift+Tab select
// the next / previous point, Ctrl+A selects all, Escape clears the selection.
//
// The view edits nothing itself: it asks for a move with movePoints(), and the editor
// turns that into an undo command. Coordinates in the API are image pixels.

#include "dv/aam/mesh.h"
#include "dv/core/geometry.h"

#include <QImage>
#include <QWidget>

#include <vector>

namespace dv {

class LandmarkView : public QWidget
{
    Q_OBJECT

public:
    explicit LandmarkView(QWidget *parent = nullptr);

    void setImage(const QImage &image);
    const QImage &image() const { return mImage; }
    // The annotation being edited (empty: none); `tracked` is drawn as a thin overlay.
    void setShape(const Shape2d &shape);
    const Shape2d &shape() const { return mShape; }
    void setTrackedShape(const Shape2d &shape, bool flagged);
    void setMesh(const std::vector<aam::Triangle> &triangles) { mTriangles = triangles; update(); }
    void setShowMesh(bool show);
    void setCaption(const QString &caption);

    const std::vector<int> &selection() const { return mSelection; }
    void setSelection(std::vector<int> points);

    // Image <-> widget coordinates.
    QPointF toWidget(Point2d p) const;
    Point2d toImage(QPointF p) const;
    double zoom() const { return mScale; }
    void fitToWindow();
    void zoomBy(double factor, QPointF anchor);

    QSize sizeHint() const override { return {640, 480}; }

signals:
    // The user moved points; `drag` numbers the gesture so its moves merge into one step.
    void pointsMoved(const Shape2d &shape, int drag);
    void selectionChanged();

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    bool event(QEvent *event) override;

private:
    int pointAt(QPointF widgetPos) const;
    void nudge(double dx, double dy);

    QImage mImage;
    Shape2d mShape;
    Shape2d mTracked;
    bool mTrackedFlagged = false;
    std::vector<aam::Triangle> mTriangles;
    bool mShowMesh = true;
    QString mCaption;
    std::vector<int> mSelection;

    double mScale = 1;
    QPointF mOffset;
    bool mFitted = false;

    enum class Drag { None, Points, Band, Pan };
    Drag mDrag = Drag::None;
    QPointF mPressPos;
    QPointF mLastPos;
    Shape2d mDragStart;
    Shape2d mPreview;
    int mDragSerial = 0;
    QRectF mBand;
};

} // namespace dv
