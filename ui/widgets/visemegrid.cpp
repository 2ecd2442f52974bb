#include "visemegrid.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QTimer>

#include <algorithm>

namespace dv {

namespace {
constexpr int kThumbWidth = 120;
constexpr int kThumbHeight = 90;
constexpr int kSpacing = 8;
// A gesture of four frames at 8 frames a second, then a short hold on its last frame, so
// a person sees the movement rather than a flicker (the video's own rate is too fast for
// a grid of them).
constexpr int kFrameMilliseconds = 125;
constexpr int kHoldFrames = 3;
} // namespace

VisemeGrid::VisemeGrid(QWidget *parent)
    : QWidget(parent)
    , mTimer(new QTimer(this))
{
    setFocusPolicy(Qt::StrongFocus);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    mTimer->setInterval(kFrameMilliseconds);
    connect(mTimer, &QTimer::timeout, this, [this] { setTick(mTick + 1); });
}

QSize VisemeGrid::cellSize() const
{
    const QFontMetrics fm(font());
    return {kThumbWidth + 8, kThumbHeight + 8 + 2 * fm.height() + 4};
}

int VisemeGrid::columns(int width) const
{
    return std::max(1, (width - kSpacing) / (cellSize().width() + kSpacing));
}

int VisemeGrid::heightForWidth(int width) const
{
    const int cols = columns(width);
    const int rows = (int(mCells.size()) + cols - 1) / cols;
    return kSpacing + rows * (cellSize().height() + kSpacing);
}

QSize VisemeGrid::sizeHint() const
{
    const int w = kSpacing + 4 * (cellSize().width() + kSpacing);
    return {w, heightForWidth(w)};
}

void VisemeGrid::resizeEvent(QResizeEvent *)
{
    // Inside a resizable scroll area the grid is as tall as its rows at this width.
    setMinimumHeight(heightForWidth(width()));
}

void VisemeGrid::setCells(std::vector<Cell> cells)
{
    mCells = std::move(cells);
    QList<int> kept;
    for (int v : std::as_const(mSelection))
        if (cellRect(v).isValid())
            kept << v;
    const bool changed = kept != mSelection;
    mSelection = kept;
    setMinimumHeight(heightForWidth(width()));
    updateGeometry();
    update();
    if (changed)
        emit selectionChanged();
}

void VisemeGrid::updateCell(const Cell &cell)
{
    for (Cell &c : mCells)
        if (c.viseme == cell.viseme) {
            c = cell;
            update(cellRect(cell.viseme));
        }
}

void VisemeGrid::setSelection(const QList<int> &visemes)
{
    QList<int> valid;
    for (int v : visemes)
        if (cellRect(v).isValid() && !valid.contains(v))
            valid << v;
    if (valid == mSelection)
        return;
    mSelection = valid;
    update();
    emit selectionChanged();
}

QRect VisemeGrid::cellRect(int viseme) const
{
    const int cols = columns(width());
    const QSize s = cellSize();
    for (std::size_t i = 0; i < mCells.size(); ++i)
        if (mCells[i].viseme == viseme) {
            const int row = int(i) / cols, col = int(i) % cols;
            return {kSpacing + col * (s.width() + kSpacing), kSpacing + row * (s.height() + kSpacing), s.width(),
                    s.height()};
        }
    return {};
}

int VisemeGrid::cellAt(const QPoint &pos) const
{
    for (std::size_t i = 0; i < mCells.size(); ++i)
        if (cellRect(mCells[i].viseme).contains(pos))
            return int(i);
    return -1;
}

void VisemeGrid::setTick(int tick)
{
    mTick = tick;
    update();
}

void VisemeGrid::setAnimating(bool on)
{
    mAnimating = on;
    if (on && isVisible())
        mTimer->start();
    else
        mTimer->stop();
}

void VisemeGrid::showEvent(QShowEvent *)
{
    if (mAnimating)
        mTimer->start();
}

void VisemeGrid::hideEvent(QHideEvent *)
{
    mTimer->stop();
}

void VisemeGrid::paintEvent(QPaintEvent *event)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const QFontMetrics fm(font());
    const QColor highlight = palette().color(QPalette::Highlight);
    for (const Cell &c : mCells) {
        const QRect r = cellRect(c.viseme);
        if (!r.intersects(event->rect()))
            continue;
        const int order = int(mSelection.indexOf(c.viseme));
        p.fillRect(r, order >= 0 ? highlight.lighter(170) : palette().color(QPalette::Base));
        p.setPen(QPen(order >= 0 ? highlight : palette().color(QPalette::Mid), order >= 0 ? 2 : 1));
        p.drawRect(r.adjusted(0, 0, -1, -1));
        const QRect thumb(r.left() + 4, r.top() + 4, kThumbWidth, kThumbHeight);
        p.fillRect(thumb, QColor(40, 40, 40));
        if (!c.frames.empty()) {
            // Loop through the frames, holding the last one a moment.
            const int n = int(c.frames.size());
            const int f = std::min(n - 1, mTick % (n + kHoldFrames));
            const QImage &img = c.frames[std::size_t(f)];
            const QSize s = img.size().scaled(thumb.size(), Qt::KeepAspectRatio);
            p.drawImage(QRect(thumb.center() - QPoint(s.width() / 2, s.height() / 2), s), img);
        } else {
            p.setPen(QColor(190, 190, 190));
            p.drawText(thumb, Qt::AlignCenter | Qt::TextWordWrap, tr("no picture"));
        }
        p.setPen(palette().color(QPalette::Text));
        QFont bold = font();
        bold.setBold(true);
        p.setFont(bold);
        const QRect title(r.left() + 4, thumb.bottom() + 3, r.width() - 8, fm.height());
        p.drawText(title, Qt::AlignHCenter | Qt::AlignTop,
                   QFontMetrics(bold).elidedText(c.title, Qt::ElideRight, title.width()));
        p.setFont(font());
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(title.translated(0, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                   fm.elidedText(c.caption, Qt::ElideRight, title.width()));
        if (order >= 0 && mSelection.size() > 1) {
            // Which was selected first: merging keeps the lower index whatever the order,
            // but the numbers show what is selected.
            const QRect badge(r.right() - 20, r.top() + 6, 16, 16);
            p.setBrush(highlight);
            p.setPen(Qt::NoPen);
            p.drawEllipse(badge);
            p.setPen(palette().color(QPalette::HighlightedText));
            p.drawText(badge, Qt::AlignCenter, QString::number(order + 1));
            p.setBrush(Qt::NoBrush);
        }
    }
    if (mCells.empty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter, tr("No visemes"));
    }
}

void VisemeGrid::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    setFocus(Qt::MouseFocusReason);
    const int i = cellAt(event->position().toPoint());
    if (i < 0)
        return;
    const int v = mCells[std::size_t(i)].viseme;
    QList<int> sel = mSelection;
    if (event->modifiers() & Qt::ControlModifier) {
        if (sel.contains(v))
            sel.removeAll(v);
        else
            sel << v;
    } else {
        sel = {v};
    }
    setSelection(sel);
}

void VisemeGrid::mouseDoubleClickEvent(QMouseEvent *event)
{
    const int i = cellAt(event->position().toPoint());
    if (i >= 0)
        emit activated(mCells[std::size_t(i)].viseme);
}

void VisemeGrid::keyPressEvent(QKeyEvent *event)
{
    if (mCells.empty())
        return QWidget::keyPressEvent(event);
    int i = 0;
    if (!mSelection.isEmpty())
        for (std::size_t c = 0; c < mCells.size(); ++c)
            if (mCells[c].viseme == mSelection.back())
                i = int(c);
    const int cols = columns(width());
    int to = i;
    switch (event->key()) {
    case Qt::Key_Left:
        to = i - 1;
        break;
    case Qt::Key_Right:
        to = i + 1;
        break;
    case Qt::Key_Up:
        to = i - cols;
        break;
    case Qt::Key_Down:
        to = i + cols;
        break;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (!mSelection.isEmpty())
            emit activated(mSelection.back());
        return;
    default:
        return QWidget::keyPressEvent(event);
    }
    to = std::clamp(to, 0, int(mCells.size()) - 1);
    setSelection({mCells[std::size_t(to)].viseme});
}

} // namespace dv
