#include "landmarkview.h"

#include "dv/aam/landmarkscheme.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace dv {

namespace {

constexpr double kGrab = 7.0; // widget pixels

QColor contourColour(const std::string &name)
{
    if (name == "jaw")
        return {240, 200, 60};
    if (name == "outer lip")
        return {240, 80, 80};
    return {80, 210, 240};
}

} // namespace

LandmarkView::LandmarkView(QWidget *parent)
    : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(200, 150);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void LandmarkView::setImage(const QImage &image)
{
    const bool sizeChanged = image.size() != mImage.size();
    mImage = image;
    if (sizeChanged || !mFitted)
        fitToWindow();
    update();
}

void LandmarkView::setShape(const Shape2d &shape)
{
    mShape = shape;
    if (mDrag == Drag::Points)
        mDrag = Drag::None;
    mSelection.erase(std::remove_if(mSelection.begin(), mSelection.end(), [&](int i) { return i >= int(mShape.size()); }),
                     mSelection.end());
    update();
}

void LandmarkView::setTrackedShape(const Shape2d &shape, bool flagged)
{
    mTracked = shape;
    mTrackedFlagged = flagged;
    update();
}

void LandmarkView::setShowMesh(bool show)
{
    mShowMesh = show;
    update();
}

void LandmarkView::setCaption(const QString &caption)
{
    mCaption = caption;
    update();
}

void LandmarkView::setSelection(std::vector<int> points)
{
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points == mSelection)
        return;
    mSelection = std::move(points);
    update();
    emit selectionChanged();
}

QPointF LandmarkView::toWidget(Point2d p) const
{
    return {mOffset.x() + p.x * mScale, mOffset.y() + p.y * mScale};
}

Point2d LandmarkView::toImage(QPointF p) const
{
    return {(p.x() - mOffset.x()) / mScale, (p.y() - mOffset.y()) / mScale};
}

void LandmarkView::fitToWindow()
{
    if (mImage.isNull() || width() <= 0)
        return;
    mScale = std::min(double(width()) / mImage.width(), double(height()) / mImage.height());
    mOffset = {(width() - mImage.width() * mScale) / 2.0, (height() - mImage.height() * mScale) / 2.0};
    mFitted = true;
    update();
}

void LandmarkView::zoomBy(double factor, QPointF anchor)
{
    const Point2d at = toImage(anchor);
    mScale = std::clamp(mScale * factor, 0.1, 40.0);
    mOffset = {anchor.x() - at.x * mScale, anchor.y() - at.y * mScale};
    update();
}

void LandmarkView::resizeEvent(QResizeEvent *)
{
    fitToWindow();
}

int LandmarkView::pointAt(QPointF pos) const
{
    int best = -1;
    double bestDistance = kGrab;
    for (int i = 0; i < int(mShape.size()); ++i) {
        const QPointF w = toWidget(mShape[std::size_t(i)]);
        const double d = std::hypot(w.x() - pos.x(), w.y() - pos.y());
        if (d <= bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

void LandmarkView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(28, 28, 30));
    if (mImage.isNull()) {
        p.setPen(QColor(170, 170, 175));
        p.drawText(rect(), Qt::AlignCenter, tr("No video frame"));
        return;
    }
    p.setRenderHint(QPainter::SmoothPixmapTransform, mScale < 2.0);
    p.drawImage(QRectF(mOffset, QSizeF(mImage.width() * mScale, mImage.height() * mScale)), mImage);
    p.setRenderHint(QPainter::Antialiasing);

    const LandmarkScheme &scheme = LandmarkScheme::lipsAndJaw34();
    // The track of this frame, thin, when it is not the annotation being edited.
    if (!mTracked.empty() && int(mTracked.size()) == scheme.pointCount()) {
        p.setPen(QPen(mTrackedFlagged ? QColor(255, 90, 40) : QColor(90, 255, 120), 1.2, Qt::DashLine));
        for (const LandmarkContour &c : scheme.contours()) {
            QPolygonF poly;
            for (int i : c.points)
                poly << toWidget(mTracked[std::size_t(i)]);
            if (c.closed)
                p.drawPolygon(poly);
            else
                p.drawPolyline(poly);
        }
    }
    const Shape2d &shape = mDrag == Drag::Points ? mPreview : mShape;
    if (int(shape.size()) == scheme.pointCount()) {
        if (mShowMesh && !mTriangles.empty()) {
            p.setPen(QPen(QColor(255, 255, 255, 70), 0.8));
            for (const aam::Triangle &t : mTriangles) {
                const QPointF a = toWidget(shape[std::size_t(t[0])]), b = toWidget(shape[std::size_t(t[1])]),
                              c = toWidget(shape[std::size_t(t[2])]);
                p.drawLine(a, b);
                p.drawLine(b, c);
                p.drawLine(c, a);
            }
        }
        for (const LandmarkContour &c : scheme.contours()) {
            QPolygonF poly;
            for (int i : c.points)
                poly << toWidget(shape[std::size_t(i)]);
            p.setPen(QPen(contourColour(c.name), 1.5));
            if (c.closed)
                p.drawPolygon(poly);
            else
                p.drawPolyline(poly);
        }
        for (int i = 0; i < int(shape.size()); ++i) {
            const bool selected = std::binary_search(mSelection.begin(), mSelection.end(), i);
            const QPointF w = toWidget(shape[std::size_t(i)]);
            p.setPen(QPen(Qt::black, 1));
            p.setBrush(selected ? QColor(255, 255, 255) : QColor(255, 230, 90));
            const double r = selected ? 4.5 : 3.0;
            p.drawEllipse(w, r, r);
        }
    }
    if (mDrag == Drag::Band) {
        p.setPen(QPen(QColor(120, 180, 255), 1, Qt::DashLine));
        p.setBrush(QColor(120, 180, 255, 40));
        p.drawRect(mBand);
    }
    if (!mCaption.isEmpty()) {
        const QFontMetrics fm(font());
        const QRect box(8, 8, fm.horizontalAdvance(mCaption) + 14, fm.height() + 8);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0, 0, 0, 160));
        p.drawRoundedRect(box, 3, 3);
        p.setPen(Qt::white);
        p.drawText(box, Qt::AlignCenter, mCaption);
    }
}

void LandmarkView::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    mPressPos = mLastPos = event->position();
    const bool pan = event->button() == Qt::MiddleButton ||
                     (event->button() == Qt::LeftButton && (event->modifiers() & Qt::AltModifier));
    if (pan) {
        mDrag = Drag::Pan;
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    const int hit = pointAt(event->position());
    if (hit >= 0) {
        const bool ctrl = event->modifiers() & Qt::ControlModifier;
        std::vector<int> sel = mSelection;
        const bool already = std::binary_search(sel.begin(), sel.end(), hit);
        if (ctrl && already) {
            sel.erase(std::find(sel.begin(), sel.end(), hit));
            setSelection(sel);
            return;
        }
        if (!already) {
            if (!ctrl)
                sel.clear();
            sel.push_back(hit);
            setSelection(sel);
        }
        mDrag = Drag::Points;
        mDragStart = mShape;
        mPreview = mShape;
        ++mDragSerial;
        return;
    }
    mDrag = Drag::Band;
    mBand = QRectF(event->position(), QSizeF());
    if (!(event->modifiers() & Qt::ControlModifier))
        setSelection({});
}

void LandmarkView::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    if (mDrag == Drag::Pan) {
        mOffset += pos - mLastPos;
        mLastPos = pos;
        update();
        return;
    }
    if (mDrag == Drag::Points) {
        const double dx = (pos.x() - mPressPos.x()) / mScale, dy = (pos.y() - mPressPos.y()) / mScale;
        mPreview = mDragStart;
        for (int i : mSelection) {
            mPreview[std::size_t(i)].x += dx;
            mPreview[std::size_t(i)].y += dy;
        }
        update();
        return;
    }
    if (mDrag == Drag::Band) {
        mBand = QRectF(mPressPos, pos).normalized();
        update();
        return;
    }
    setCursor(pointAt(pos) >= 0 ? Qt::PointingHandCursor : Qt::CrossCursor);
}

void LandmarkView::mouseReleaseEvent(QMouseEvent *event)
{
    if (mDrag == Drag::Pan) {
        mDrag = Drag::None;
        setCursor(Qt::CrossCursor);
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    if (mDrag == Drag::Points) {
        mDrag = Drag::None;
        if (mPreview != mDragStart) {
            mShape = mPreview;
            emit pointsMoved(mPreview, mDragSerial);
        }
        update();
        return;
    }
    if (mDrag == Drag::Band) {
        mDrag = Drag::None;
        std::vector<int> sel = (event->modifiers() & Qt::ControlModifier) ? mSelection : std::vector<int>{};
        for (int i = 0; i < int(mShape.size()); ++i)
            if (mBand.contains(toWidget(mShape[std::size_t(i)])))
                sel.push_back(i);
        setSelection(sel);
        update();
    }
}

void LandmarkView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (event->modifiers() & Qt::ControlModifier) {
        zoomBy(std::pow(1.25, steps), event->position());
    } else {
        mOffset += QPointF(event->angleDelta().x() / 4.0, event->angleDelta().y() / 4.0);
        update();
    }
    event->accept();
}

void LandmarkView::nudge(double dx, double dy)
{
    if (mSelection.empty() || mShape.empty())
        return;
    Shape2d moved = mShape;
    for (int i : mSelection) {
        moved[std::size_t(i)].x += dx;
        moved[std::size_t(i)].y += dy;
    }
    mShape = moved;
    emit pointsMoved(moved, mDragSerial);
    update();
}

bool LandmarkView::event(QEvent *e)
{
    // Tab walks the points instead of the focus.
    if (e->type() == QEvent::KeyPress) {
        auto *ke = static_cast<QKeyEvent *>(e);
        if ((ke->key() == Qt::Key_Tab || ke->key() == Qt::Key_Backtab) && !mShape.empty()) {
            const int n = int(mShape.size());
            const bool back = ke->key() == Qt::Key_Backtab || (ke->modifiers() & Qt::ShiftModifier);
            const int current = mSelection.empty() ? (back ? 0 : -1) : mSelection.front();
            setSelection({((current + (back ? -1 : 1)) % n + n) % n});
            ++mDragSerial;
            return true;
        }
    }
    return QWidget::event(e);
}

void LandmarkView::keyPressEvent(QKeyEvent *event)
{
    const double step = (event->modifiers() & Qt::ShiftModifier) ? 5.0 : 1.0;
    switch (event->key()) {
    case Qt::Key_Left:
        nudge(-step, 0);
        return;
    case Qt::Key_Right:
        nudge(step, 0);
        return;
    case Qt::Key_Up:
        nudge(0, -step);
        return;
    case Qt::Key_Down:
        nudge(0, step);
        return;
    case Qt::Key_Escape:
        setSelection({});
        return;
    case Qt::Key_A:
        if (event->modifiers() & Qt::ControlModifier) {
            std::vector<int> all(mShape.size());
            for (std::size_t i = 0; i < all.size(); ++i)
                all[i] = int(i);
            setSelection(all);
            return;
        }
        break;
    default:
        break;
    }
    QWidget::keyPressEvent(event);
}

} // namespace dv
