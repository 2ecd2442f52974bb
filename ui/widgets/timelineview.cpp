#include "timelineview.h"

#include "document/gesturesfacet.h"
#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/plugin/qtconvert.h"
#include "media/playback.h"
#include "timeline/timeaxis.h"
#include "timeline/timelinerows.h"

#include <QKeyEvent>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QToolTip>
#include <QUndoCommand>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace dv {

namespace {
constexpr int kBoundaryGrab = 4; // pixels either side of a boundary that grab it
// The scroll bar counts milliseconds.
constexpr double kScrollUnit = 1000.0;
} // namespace

TimelineView::TimelineView(ProjectDocument *document, Playback *playback, QWidget *parent)
    : QWidget(parent)
    , mDocument(document)
    , mPlayback(playback)
    , mLink(this, [this] { onViewChanged(); })
    , mScroll(new QScrollBar(Qt::Horizontal, this))
    , mEdits(document)
    , mEditor(new QLineEdit(this))
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    mEditor->hide();
    mEditor->installEventFilter(this);
    connect(mScroll, &QScrollBar::valueChanged, this, [this](int v) {
        if (mUpdatingScroll)
            return;
        const double start = double(v) / kScrollUnit;
        axis()->setView(start, start + axis()->viewLength());
    });
    connect(&document->labels(), &LabelsFacet::tierChanged, this, [this](std::int64_t id, int) {
        if (id == mEdits.utteranceId())
            update();
    });
    connect(&document->labels(), &LabelsFacet::selectionChanged, this, [this] { update(); });
    connect(&document->gestures(), &GesturesFacet::gesturesChanged, this, [this] {
        // Another run (or none): a selected gesture that is not there any more, or is
        // another one now, is no longer selected; its range stays.
        LabelSelection sel = mDocument->labels().selection();
        if (sel.gesture >= 0) {
            const std::vector<ShownGesture> &all = shownGestures();
            const bool same = sel.gesture < int(all.size()) && all[std::size_t(sel.gesture)].start == sel.start
                && all[std::size_t(sel.gesture)].end == sel.end;
            if (!same) {
                sel.gesture = -1;
                mDocument->labels().setSelection(sel);
            }
        }
        updateGeometry();
        update();
    });
    connect(playback, &Playback::positionChanged, this, [this](double t) {
        followPlayhead(t);
        update();
    });
}

void TimelineView::showUtterance(std::int64_t id)
{
    finishRename(false);
    mDrag.cancel();
    mRange.end();
    mEdits.setUtterance(id);
    mPeaks = mPlayback->hasAudio() ? waveformPyramid(mPlayback->audio()) : std::vector<WaveformPeaks>{};
    if (const Utterance *u = utterance())
        axis()->setFrameRate(u->fps);
    axis()->setDuration(mEdits.duration());
    updateGeometry();
    update();
}

void TimelineView::setSnapToFrames(bool snap)
{
    mEdits.setSnapToFrames(snap);
    update();
}

void TimelineView::setShowGestures(bool show)
{
    if (show == mShowGestures)
        return;
    mShowGestures = show;
    mGestureTool.end();
    // A hidden gesture stays out of the selection; its range stays selected.
    LabelSelection sel = mDocument->labels().selection();
    if (!show && sel.gesture >= 0) {
        sel.gesture = -1;
        mDocument->labels().setSelection(sel);
    }
    updateGeometry();
    update();
}

void TimelineView::report(const QString &error)
{
    if (!error.isEmpty())
        emit message(error);
}

// ---------------------------------------------------------------- geometry

double TimelineView::timeToX(double seconds) const
{
    return axis()->toX(seconds, width());
}

double TimelineView::xToTime(double x) const
{
    return axis()->toSeconds(x, width());
}

QRect TimelineView::rulerRect() const
{
    return {0, 0, width(), RulerRow::kHeight};
}

QRect TimelineView::waveformRect() const
{
    const int h = mPeaks.empty() ? 0 : WaveformRow::kHeight;
    return {0, RulerRow::kHeight, width(), h};
}

QRect TimelineView::tierRect(int index) const
{
    const QRect w = waveformRect();
    return {0, w.bottom() + 1 + index * TierRow::kHeight, width(), TierRow::kHeight};
}

bool TimelineView::hasGestureRow() const
{
    return mShowGestures && utterance() && mDocument->gestures().run() != 0;
}

QRect TimelineView::gestureRect() const
{
    if (!hasGestureRow())
        return {};
    // Under the tiers; under the "no tiers" note when there are none.
    const int tiers = std::max(1, int(utterance()->tiers.tiers.size()));
    return {0, tierRect(tiers).top(), width(), GestureRow::kHeight};
}

int TimelineView::rowsBottom() const
{
    const QRect g = gestureRect();
    if (!g.isNull())
        return g.bottom() + 1;
    return tierRect(utterance() ? int(utterance()->tiers.tiers.size()) : 0).top();
}

const std::vector<ShownGesture> &TimelineView::shownGestures() const
{
    static const std::vector<ShownGesture> none;
    return hasGestureRow() ? mDocument->gestures().gestures(mEdits.utteranceId()) : none;
}

int TimelineView::gestureAt(double x) const
{
    return gestureAtTime(xToTime(x));
}

int TimelineView::gestureAtTime(double t) const
{
    for (const ShownGesture &g : shownGestures()) {
        if (t >= g.start && t < g.end)
            return g.index;
    }
    return -1;
}

bool TimelineView::isOnGestureBoundary(double x) const
{
    for (const ShownGesture &g : shownGestures()) {
        if (std::abs(timeToX(g.start) - x) <= kBoundaryGrab + 0.5
            || std::abs(timeToX(g.end) - x) <= kBoundaryGrab + 0.5)
            return true;
    }
    return false;
}

QString TimelineView::gestureToolTip(int index) const
{
    const std::vector<ShownGesture> &all = shownGestures();
    if (index < 0 || index >= int(all.size()))
        return {};
    const ShownGesture &g = all[std::size_t(index)];
    QStringList lines;
    lines
        << tr("Gesture %1 of %2 (discovery run %3)").arg(g.index + 1).arg(all.size()).arg(mDocument->gestures().run());
    lines << tr("Frames %1 to %2: %n frame(s), %3 s", nullptr, g.frames())
                 .arg(g.startFrame)
                 .arg(g.endFrame - 1)
                 .arg(g.end - g.start, 0, 'f', 3);
    QStringList phones;
    for (const std::string &ph : g.phones)
        phones << toQString(ph);
    lines << (phones.isEmpty() ? tr("Overlaps no labelled phone")
                               : tr("Phones: %1").arg(phones.join(QLatin1Char(' '))));
    if (!g.flaggedFrames.empty()) {
        QStringList frames;
        for (int f : g.flaggedFrames)
            frames << QString::number(f);
        lines << tr("Flagged frames %1: interpolated before cutting, no boundary beside them")
                     .arg(frames.join(QStringLiteral(", ")));
    } else if (g.hasFlagged) {
        lines << tr("Has flagged frames: interpolated before cutting, no boundary beside them");
    }
    return lines.join(QLatin1Char('\n'));
}

int TimelineView::tierAt(int y) const
{
    const Utterance *u = utterance();
    if (!u)
        return -1;
    for (int i = 0; i < int(u->tiers.tiers.size()); ++i) {
        if (tierRect(i).contains(QPoint(TimeAxis::axisLeft(), y)))
            return i;
    }
    return -1;
}

int TimelineView::boundaryAt(int tierIndex, double x) const
{
    const Tier *t = tier(tierIndex);
    if (!t || !t->isInterval())
        return 0;
    int best = 0;
    double bestDistance = kBoundaryGrab + 0.5;
    for (int b = 1; b <= t->boundaryCount(); ++b) {
        const double d = std::abs(timeToX(t->boundaryTime(b)) - x);
        if (d < bestDistance) {
            best = b;
            bestDistance = d;
        }
    }
    return best;
}

QSize TimelineView::sizeHint() const
{
    const Utterance *u = utterance();
    const int tiers = u ? int(u->tiers.tiers.size()) : 2;
    return {800,
            RulerRow::kHeight + (mPeaks.empty() ? 0 : WaveformRow::kHeight) + tiers * TierRow::kHeight
                + (hasGestureRow() ? GestureRow::kHeight : 0) + mScroll->sizeHint().height()};
}

QSize TimelineView::minimumSizeHint() const
{
    return {300, sizeHint().height()};
}

// ---------------------------------------------------------------- view range

double TimelineView::viewStart() const
{
    return axis()->viewStart();
}

double TimelineView::viewEnd() const
{
    return axis()->viewEnd();
}

void TimelineView::setView(double start, double end)
{
    axis()->setView(start, end);
}

void TimelineView::zoomBy(double factor, double anchor)
{
    axis()->zoomBy(factor, anchor);
}

void TimelineView::zoomIn()
{
    zoomBy(2.0, mDocument->labels().selection().cursor);
}

void TimelineView::zoomOut()
{
    zoomBy(0.5, mDocument->labels().selection().cursor);
}

void TimelineView::zoomToAll()
{
    axis()->zoomToAll();
}

void TimelineView::zoomToSelection()
{
    const LabelSelection &s = mDocument->labels().selection();
    if (s.end > s.start)
        setView(s.start, s.end);
}

void TimelineView::onViewChanged()
{
    if (mEditor->isVisible())
        finishRename(true);
    updateScrollBar();
    update();
    emit viewChanged();
}

void TimelineView::updateScrollBar()
{
    mUpdatingScroll = true;
    const double length = axis()->viewLength();
    const double total = axis()->duration();
    mScroll->setRange(0, int(std::max(0.0, total - length) * kScrollUnit));
    mScroll->setPageStep(int(length * kScrollUnit));
    mScroll->setSingleStep(std::max(1, int(length * kScrollUnit / 10)));
    mScroll->setValue(int(axis()->viewStart() * kScrollUnit));
    mScroll->setVisible(length < total - 1e-9);
    mUpdatingScroll = false;
}

void TimelineView::followPlayhead(double seconds)
{
    if (mPlayback->isPlaying())
        axis()->ensureVisible(seconds, 0.05);
}

void TimelineView::resizeEvent(QResizeEvent *)
{
    const int h = mScroll->sizeHint().height();
    mScroll->setGeometry(TimeAxis::axisLeft(), height() - h, TimeAxis::axisRight(width()) - TimeAxis::axisLeft(), h);
    if (mEditor->isVisible())
        finishRename(true);
}

// ---------------------------------------------------------------- painting

void TimelineView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), timelinecolors::background);
    p.fillRect(QRect(0, 0, TimeAxis::kGutter, height()), timelinecolors::gutter);
    const Utterance *u = utterance();
    if (!u) {
        p.setPen(Qt::darkGray);
        p.drawText(rect(), Qt::AlignCenter, tr("No utterance selected"));
        return;
    }
    const int w = width();
    RulerRow().paint(p, {*axis(), w, rulerRect()});
    if (!mPeaks.empty())
        WaveformRow(mPlayback->audio(), mPeaks).paint(p, {*axis(), w, waveformRect()});
    const LabelSelection &sel = mDocument->labels().selection();
    for (int i = 0; i < int(u->tiers.tiers.size()); ++i) {
        TierRow::Highlight h;
        h.tier = sel.tier == i;
        h.interval = h.tier ? sel.interval : -1;
        h.boundary = h.tier ? sel.boundary : 0;
        h.hiddenLabel = mEditor->isVisible() && mEditTier == i ? mEditInterval : -1;
        if (mDrag.isActive() && mDrag.tier() == i) {
            // During a drag, draw the tier as it will be when the mouse is released.
            h.boundary = mDrag.boundary();
            const Tier preview = mDrag.preview();
            TierRow(preview, h).paint(p, {*axis(), w, tierRect(i)});
        } else {
            TierRow(u->tiers.tiers[std::size_t(i)], h).paint(p, {*axis(), w, tierRect(i)});
        }
    }
    if (u->tiers.tiers.empty()) {
        p.setPen(Qt::darkGray);
        p.drawText(tierRect(0).adjusted(TimeAxis::kGutter, 0, 0, 0), Qt::AlignCenter,
                   tr("This utterance has no tiers: import a label file for it."));
    }
    paintGestures(p, sel);
    paintOverlays(p);
}

void TimelineView::paintGestures(QPainter &p, const LabelSelection &sel)
{
    if (!hasGestureRow())
        return;
    const std::int64_t run = mDocument->gestures().run();
    const GestureRow::Data data{
        shownGestures(), tr("gestures"), tr("run %1").arg(run),
        tr("Discovery run %1 has no gestures for this utterance: it was not tracked, or too short, when the run was "
           "made.")
            .arg(run),
        sel.tier < 0 ? sel.gesture : -1};
    GestureRow(data).paint(p, {*axis(), width(), gestureRect()});
}

void TimelineView::paintOverlays(QPainter &p)
{
    const LabelSelection &sel = mDocument->labels().selection();
    const int top = waveformRect().top();
    const int bottom = rowsBottom();
    p.save();
    p.setClipRect(QRect(TimeAxis::axisLeft(), 0, TimeAxis::axisRight(width()) - TimeAxis::axisLeft(), height()));
    if (sel.end > sel.start) {
        const double x0 = timeToX(sel.start);
        const double x1 = timeToX(sel.end);
        p.fillRect(QRectF(x0, top, x1 - x0, bottom - top), timelinecolors::range);
    }
    p.setPen(QPen(timelinecolors::cursor, 1, Qt::DashLine));
    const double cx = timeToX(sel.cursor);
    p.drawLine(QPointF(cx, top), QPointF(cx, bottom));
    if (mPlayback->isPlaying()) {
        p.setPen(QPen(timelinecolors::playhead, 1.5));
        const double px = timeToX(mPlayback->position());
        p.drawLine(QPointF(px, 0), QPointF(px, bottom));
    }
    p.restore();
    // The cursor's time in the gutter under the rows; the playhead's while playing.
    const bool playing = mPlayback->isPlaying();
    p.setPen(playing ? timelinecolors::playhead : timelinecolors::cursor);
    p.drawText(QRect(6, bottom + 2, TimeAxis::kGutter - 12, 18), Qt::AlignLeft | Qt::AlignVCenter,
               QStringLiteral("%1 s").arg(playing ? mPlayback->position() : sel.cursor, 0, 'f', 3));
}

// ---------------------------------------------------------------- mouse

void TimelineView::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    if (mEditor->isVisible())
        finishRename(true);
    if (event->button() != Qt::LeftButton || !utterance())
        return;
    const QPointF pos = event->position();
    const int ti = tierAt(int(pos.y()));
    if (gestureRect().contains(pos.toPoint())) {
        // The gestures tier selects, and never edits (GestureTierTool).
        if (pos.x() < TimeAxis::axisLeft())
            return;
        mGestureTool.press(pos.x(), isOnGestureBoundary(pos.x()));
        const int gi = gestureAt(pos.x());
        if (gi >= 0) {
            const ShownGesture &g = shownGestures()[std::size_t(gi)];
            const double t = std::clamp(xToTime(pos.x()), 0.0, mEdits.duration());
            mDocument->labels().setSelection(
                GestureTierTool::select(mDocument->labels().selection(), gi, g.start, g.end, t));
        }
        return;
    }
    if (pos.x() < TimeAxis::axisLeft()) {
        // The gutter: select the tier.
        if (ti >= 0) {
            LabelSelection sel = mDocument->labels().selection();
            sel.tier = ti;
            sel.gesture = -1;
            sel.interval = -1;
            sel.boundary = 0;
            mDocument->labels().setSelection(sel);
        }
        return;
    }
    const double t = std::clamp(xToTime(pos.x()), 0.0, mEdits.duration());
    if (ti >= 0) {
        const Tier *tr = tier(ti);
        const int b = boundaryAt(ti, pos.x());
        if (b > 0) {
            LabelSelection sel = mDocument->labels().selection();
            sel.tier = ti;
            sel.gesture = -1;
            sel.boundary = b;
            sel.interval = -1;
            sel.cursor = tr->boundaryTime(b);
            sel.start = sel.end = 0;
            mDocument->labels().setSelection(sel);
            const Utterance *u = utterance();
            mDrag.begin(ti, b, *tr, mEdits.snapToFrames() ? std::optional<TimeBase>(u->fps) : std::nullopt,
                        mEdits.startRun());
            return;
        }
        mEdits.selectInterval(ti, tr->isInterval() ? tr->intervalAt(t) : -1, t);
        return;
    }
    // Ruler or waveform: place the cursor and start a range selection.
    LabelSelection sel = mDocument->labels().selection();
    sel.cursor = t;
    sel.start = sel.end = t;
    sel.interval = -1;
    sel.boundary = 0;
    sel.gesture = -1;
    mDocument->labels().setSelection(sel);
    mRange.begin(t);
}

void TimelineView::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    if (mGestureTool.isActive()) {
        report(mGestureTool.moveTo(pos.x()));
        setCursor(mGestureTool.isOnBoundary() ? Qt::ForbiddenCursor : Qt::ArrowCursor);
        return;
    }
    if (!mDrag.isActive() && !mRange.isActive()) {
        const int ti = tierAt(int(pos.y()));
        setCursor(ti >= 0 && pos.x() >= TimeAxis::axisLeft() && boundaryAt(ti, pos.x()) > 0 ? Qt::SizeHorCursor
                                                                                           : Qt::ArrowCursor);
        return;
    }
    const double t = std::clamp(xToTime(pos.x()), 0.0, mEdits.duration());
    if (mDrag.isActive()) {
        LabelSelection sel = mDocument->labels().selection();
        sel.cursor = mDrag.moveTo(t);
        mDocument->labels().setSelection(sel);
        update();
    } else {
        mDocument->labels().setSelection(mRange.moveTo(mDocument->labels().selection(), t));
    }
}

void TimelineView::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    mRange.end();
    if (mGestureTool.isActive()) {
        mGestureTool.end();
        setCursor(Qt::ArrowCursor);
    }
    if (!mDrag.isActive())
        return;
    if (std::unique_ptr<QUndoCommand> move = mDrag.finish(mDocument, mEdits.utteranceId())) {
        mDocument->undoStack()->push(move.release());
        mEdits.startRun(); // keyboard nudges after the drag are steps of their own
    }
    update();
}

void TimelineView::mouseDoubleClickEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    if (gestureRect().contains(pos.toPoint()) && pos.x() >= TimeAxis::axisLeft()) {
        emit message(GestureTierTool::readOnlyMessage());
        return;
    }
    const int ti = tierAt(int(pos.y()));
    const Tier *t = tier(ti);
    if (!t || !t->isInterval() || pos.x() < TimeAxis::axisLeft())
        return;
    const int iv = t->intervalAt(xToTime(pos.x()));
    if (iv < 0)
        return;
    mEdits.selectInterval(ti, iv, xToTime(pos.x()));
    startRename(ti, iv);
}

void TimelineView::wheelEvent(QWheelEvent *event)
{
    if (axis()->wheel(event, width()))
        event->accept();
    else
        QWidget::wheelEvent(event);
}

// ---------------------------------------------------------------- keyboard and editing

bool TimelineView::event(QEvent *e)
{
    if (e->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(e);
        const int gi = gestureRect().contains(help->pos()) && help->pos().x() >= TimeAxis::axisLeft()
            ? gestureAt(help->pos().x())
            : -1;
        if (gi < 0) {
            QToolTip::hideText();
            e->ignore();
            return true;
        }
        // The tip stays while the mouse is over the same gesture.
        const ShownGesture &g = shownGestures()[std::size_t(gi)];
        const QRect over(QPoint(int(timeToX(g.start)), gestureRect().top()),
                         QPoint(int(timeToX(g.end)), gestureRect().bottom()));
        QToolTip::showText(help->globalPos(), gestureToolTip(gi), this, over);
        return true;
    }
    // Tab plays the selection, as in Praat, instead of moving the focus.
    if (e->type() == QEvent::KeyPress) {
        auto *ke = static_cast<QKeyEvent *>(e);
        if (ke->key() == Qt::Key_Tab && ke->modifiers() == Qt::NoModifier) {
            playSelection();
            return true;
        }
    }
    return QWidget::event(e);
}

void TimelineView::keyPressEvent(QKeyEvent *event)
{
    const Utterance *u = utterance();
    if (!u) {
        QWidget::keyPressEvent(event);
        return;
    }
    LabelSelection sel = mDocument->labels().selection();
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const bool alt = event->modifiers() & Qt::AltModifier;
    const double duration = mEdits.duration();
    const bool onGestures = sel.tier < 0 && sel.gesture >= 0;
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (onGestures)
            emit message(GestureTierTool::readOnlyMessage());
        else
            addBoundaryAtCursor();
        return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (onGestures)
            emit message(GestureTierTool::readOnlyMessage());
        else
            removeSelectedBoundary();
        return;
    case Qt::Key_F2:
        if (onGestures)
            emit message(GestureTierTool::readOnlyMessage());
        else
            renameSelectedInterval();
        return;
    case Qt::Key_Up:
    case Qt::Key_Down: {
        const int n = int(u->tiers.tiers.size());
        const bool down = event->key() == Qt::Key_Down;
        // The gestures tier is the row under the last tier.
        if (down && sel.tier == n - 1 && hasGestureRow()) {
            const int gi = gestureAtTime(sel.cursor);
            if (gi < 0)
                return;
            sel.tier = -1;
            sel.gesture = gi;
            sel.interval = -1;
            sel.boundary = 0;
            mDocument->labels().setSelection(sel);
            return;
        }
        if (n == 0 || (onGestures && down))
            return;
        sel.gesture = -1;
        sel.tier = onGestures ? n - 1 : std::clamp(sel.tier + (down ? 1 : -1), 0, n - 1);
        const Tier &t = u->tiers.tiers[std::size_t(sel.tier)];
        sel.interval = t.isInterval() ? t.intervalAt(sel.cursor) : -1;
        sel.boundary = 0;
        mDocument->labels().setSelection(sel);
        return;
    }
    case Qt::Key_Left:
    case Qt::Key_Right: {
        const int dir = event->key() == Qt::Key_Left ? -1 : 1;
        if (alt) {
            report(onGestures ? GestureTierTool::readOnlyMessage() : mEdits.nudgeSelectedBoundary(dir));
            return;
        }
        if (shift) {
            mEdits.selectAdjacentBoundary(dir);
            return;
        }
        const Tier *t = tier(sel.tier);
        sel.cursor = std::clamp(mEdits.snap(sel.cursor) + dir * mEdits.frameDuration(), 0.0, duration);
        sel.boundary = 0;
        if (t && t->isInterval())
            sel.interval = t->intervalAt(sel.cursor);
        if (onGestures) {
            // The gesture under the cursor; at the utterance's end, the last one.
            const int gi = gestureAtTime(sel.cursor);
            sel.gesture = gi >= 0 ? gi : sel.gesture;
        }
        mDocument->labels().setSelection(sel);
        axis()->ensureVisible(sel.cursor);
        return;
    }
    case Qt::Key_Home:
        sel.cursor = 0;
        mDocument->labels().setSelection(sel);
        axis()->ensureVisible(0, 0);
        return;
    case Qt::Key_End:
        sel.cursor = duration;
        mDocument->labels().setSelection(sel);
        axis()->ensureVisible(duration, 1);
        return;
    default:
        QWidget::keyPressEvent(event);
    }
}

void TimelineView::addBoundaryAtCursor()
{
    report(mEdits.addBoundaryAtCursor());
}

void TimelineView::removeSelectedBoundary()
{
    report(mEdits.removeSelectedBoundary());
}

void TimelineView::renameSelectedInterval()
{
    const LabelSelection &sel = mDocument->labels().selection();
    const Tier *t = tier(sel.tier);
    if (!t || !t->isInterval() || sel.interval < 0 || sel.interval >= t->size()) {
        emit message(tr("Select an interval first."));
        return;
    }
    startRename(sel.tier, sel.interval);
}

void TimelineView::startRename(int tierIndex, int interval)
{
    const Tier *t = tier(tierIndex);
    if (!t)
        return;
    const Interval &iv = t->intervals[std::size_t(interval)];
    const QRect r = tierRect(tierIndex);
    const int right = TimeAxis::axisRight(width());
    const int x0 = std::max(TimeAxis::axisLeft(), int(timeToX(iv.start)));
    const int x1 = std::min(right, int(timeToX(iv.end)));
    const int w = std::max(120, x1 - x0);
    mEditTier = tierIndex;
    mEditInterval = interval;
    mEditor->setText(toQString(iv.label));
    mEditor->setGeometry(std::min(x0, right - w), r.top() + 6, w, r.height() - 12);
    mEditor->show();
    mEditor->selectAll();
    mEditor->setFocus();
    update();
}

void TimelineView::finishRename(bool commit)
{
    if (!mEditor->isVisible())
        return;
    const int tierIndex = mEditTier;
    const int interval = mEditInterval;
    mEditTier = mEditInterval = -1;
    mEditor->hide();
    setFocus();
    if (commit)
        report(mEdits.renameInterval(tierIndex, interval, mEditor->text()));
    update();
}

bool TimelineView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == mEditor) {
        if (event->type() == QEvent::KeyPress) {
            const int key = static_cast<QKeyEvent *>(event)->key();
            if (key == Qt::Key_Escape) {
                finishRename(false);
                return true;
            }
            // Consume Enter here: QLineEdit passes it on to its parent, where it would
            // add a boundary.
            if (key == Qt::Key_Return || key == Qt::Key_Enter) {
                finishRename(true);
                return true;
            }
        }
        if (event->type() == QEvent::FocusOut && mEditor->isVisible()) {
            finishRename(true);
            return false;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void TimelineView::playSelection()
{
    const LabelSelection &sel = mDocument->labels().selection();
    if (sel.end > sel.start)
        emit playRequested(sel.start, sel.end);
    else
        emit playRequested(sel.cursor, viewEnd());
}

} // namespace dv
