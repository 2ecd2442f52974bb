#include "timelineview.h"

#include "commands/labelcommands.h"
#include "document/projectdocument.h"
#include "dv/plugin/qtconvert.h"
#include "media/playback.h"

#include <QKeyEvent>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace dv {

namespace {

constexpr int kGutter = 112;
constexpr int kRightMargin = 10;
constexpr int kRulerHeight = 22;
constexpr int kWaveHeight = 100;
constexpr int kTierHeight = 46;
constexpr int kBoundaryGrab = 4; // pixels either side of a boundary that grab it
constexpr double kMinViewLength = 0.02;

const QColor kBackground(250, 250, 248);
const QColor kGutterColor(236, 236, 232);
const QColor kGrid(226, 226, 222);
const QColor kBoundary(40, 40, 48);
const QColor kSelectedBoundary(210, 40, 40);
const QColor kSelectedInterval(196, 222, 250);
const QColor kRange(120, 170, 235, 60);
const QColor kCursor(40, 90, 200);
const QColor kPlayhead(220, 50, 40);
const QColor kWave(70, 90, 120);

double niceStep(double roughSeconds)
{
    const double p = std::pow(10.0, std::floor(std::log10(roughSeconds)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (m * p >= roughSeconds)
            return m * p;
    }
    return 10 * p;
}

} // namespace

TimelineView::TimelineView(ProjectDocument *document, Playback *playback, QWidget *parent)
    : QWidget(parent)
    , mDocument(document)
    , mPlayback(playback)
    , mScroll(new QScrollBar(Qt::Horizontal, this))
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
        const double length = mViewEnd - mViewStart;
        const double start = double(v) / 1000.0;
        setView(start, start + length);
    });
    connect(document, &ProjectDocument::tierChanged, this, [this](std::int64_t id, int) {
        if (id == mUtterance)
            update();
    });
    connect(document, &ProjectDocument::selectionChanged, this, [this] { update(); });
    connect(playback, &Playback::positionChanged, this, [this](double t) {
        followPlayhead(t);
        update();
    });
}

void TimelineView::showUtterance(std::int64_t id)
{
    finishRename(false);
    mDrag = Drag::None;
    mUtterance = id;
    mPeaks = mPlayback->hasAudio() ? waveformPyramid(mPlayback->audio()) : std::vector<WaveformPeaks>{};
    zoomToAll();
    updateGeometry();
    update();
}

const Utterance *TimelineView::utterance() const
{
    return mUtterance ? mDocument->utterance(mUtterance) : nullptr;
}

const Tier *TimelineView::tier(int index) const
{
    const Utterance *u = utterance();
    if (!u || index < 0 || index >= int(u->tiers.tiers.size()))
        return nullptr;
    return &u->tiers.tiers[std::size_t(index)];
}

double TimelineView::duration() const
{
    const Utterance *u = utterance();
    if (!u)
        return 1;
    return std::max({u->duration, u->tiers.xmax, 0.001});
}

double TimelineView::frameStep() const
{
    const Utterance *u = utterance();
    return u ? u->fps.frameDuration() : 1.0 / 30;
}

double TimelineView::snap(double seconds) const
{
    const Utterance *u = utterance();
    if (!mSnap || !u)
        return seconds;
    return u->fps.snapToFrame(seconds);
}

void TimelineView::setSnapToFrames(bool snap)
{
    mSnap = snap;
    update();
}

// ---------------------------------------------------------------- geometry

int TimelineView::axisLeft() const
{
    return kGutter;
}

int TimelineView::axisRight() const
{
    return std::max(axisLeft() + 10, width() - kRightMargin);
}

double TimelineView::timeToX(double seconds) const
{
    const double span = std::max(1e-9, mViewEnd - mViewStart);
    return axisLeft() + (seconds - mViewStart) / span * double(axisRight() - axisLeft());
}

double TimelineView::xToTime(double x) const
{
    const double span = mViewEnd - mViewStart;
    return mViewStart + (x - axisLeft()) / double(axisRight() - axisLeft()) * span;
}

QRect TimelineView::rulerRect() const
{
    return {0, 0, width(), kRulerHeight};
}

QRect TimelineView::waveformRect() const
{
    const int h = mPeaks.empty() ? 0 : kWaveHeight;
    return {0, kRulerHeight, width(), h};
}

QRect TimelineView::tierRect(int index) const
{
    const QRect w = waveformRect();
    return {0, w.bottom() + 1 + index * kTierHeight, width(), kTierHeight};
}

int TimelineView::tierAt(int y) const
{
    const Utterance *u = utterance();
    if (!u)
        return -1;
    for (int i = 0; i < int(u->tiers.tiers.size()); ++i) {
        if (tierRect(i).contains(QPoint(axisLeft(), y)))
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
            kRulerHeight + (mPeaks.empty() ? 0 : kWaveHeight) + tiers * kTierHeight + mScroll->sizeHint().height()};
}

QSize TimelineView::minimumSizeHint() const
{
    return {300, sizeHint().height()};
}

// ---------------------------------------------------------------- view range

void TimelineView::setView(double start, double end)
{
    const double total = duration();
    double length = std::clamp(end - start, kMinViewLength, total);
    start = std::clamp(start, 0.0, std::max(0.0, total - length));
    if (start == mViewStart && start + length == mViewEnd)
        return;
    mViewStart = start;
    mViewEnd = start + length;
    if (mEditor->isVisible())
        finishRename(true);
    updateScrollBar();
    update();
    emit viewChanged();
}

void TimelineView::zoomBy(double factor, double anchor)
{
    const double length = (mViewEnd - mViewStart) / factor;
    const double f = (anchor - mViewStart) / std::max(1e-9, mViewEnd - mViewStart);
    setView(anchor - f * length, anchor - f * length + length);
}

void TimelineView::zoomIn()
{
    zoomBy(2.0, mDocument->selection().cursor);
}

void TimelineView::zoomOut()
{
    zoomBy(0.5, mDocument->selection().cursor);
}

void TimelineView::zoomToAll()
{
    mViewStart = 0;
    mViewEnd = duration();
    updateScrollBar();
    update();
    emit viewChanged();
}

void TimelineView::zoomToSelection()
{
    const LabelSelection &s = mDocument->selection();
    if (s.end > s.start)
        setView(s.start, s.end);
}

void TimelineView::updateScrollBar()
{
    mUpdatingScroll = true;
    const double length = mViewEnd - mViewStart;
    mScroll->setRange(0, int(std::max(0.0, duration() - length) * 1000.0));
    mScroll->setPageStep(int(length * 1000.0));
    mScroll->setSingleStep(std::max(1, int(length * 100.0)));
    mScroll->setValue(int(mViewStart * 1000.0));
    mScroll->setVisible(length < duration() - 1e-9);
    mUpdatingScroll = false;
}

void TimelineView::followPlayhead(double seconds)
{
    if (!mPlayback->isPlaying())
        return;
    const double length = mViewEnd - mViewStart;
    if (seconds > mViewEnd || seconds < mViewStart)
        setView(seconds - 0.05 * length, seconds + 0.95 * length);
}

void TimelineView::resizeEvent(QResizeEvent *)
{
    const int h = mScroll->sizeHint().height();
    mScroll->setGeometry(axisLeft(), height() - h, axisRight() - axisLeft(), h);
    if (mEditor->isVisible())
        finishRename(true);
}

// ---------------------------------------------------------------- painting

void TimelineView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), kBackground);
    p.fillRect(QRect(0, 0, kGutter, height()), kGutterColor);
    const Utterance *u = utterance();
    if (!u) {
        p.setPen(Qt::darkGray);
        p.drawText(rect(), Qt::AlignCenter, tr("No utterance selected"));
        return;
    }
    paintRuler(p);
    paintWaveform(p);
    for (int i = 0; i < int(u->tiers.tiers.size()); ++i)
        paintTier(p, i);
    if (u->tiers.tiers.empty()) {
        p.setPen(Qt::darkGray);
        p.drawText(tierRect(0).adjusted(kGutter, 0, 0, 0), Qt::AlignCenter,
                   tr("This utterance has no tiers: import a label file for it."));
    }
    paintOverlays(p);
}

void TimelineView::paintRuler(QPainter &p)
{
    const QRect r = rulerRect();
    p.setPen(QColor(90, 90, 90));
    p.drawLine(axisLeft(), r.bottom(), axisRight(), r.bottom());
    const double span = mViewEnd - mViewStart;
    const double step = niceStep(span / std::max(1.0, double(axisRight() - axisLeft()) / 90.0));
    const int decimals = std::max(0, int(-std::floor(std::log10(step))));
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    for (double t = std::ceil(mViewStart / step) * step; t <= mViewEnd + 1e-9; t += step) {
        const double x = timeToX(t);
        p.drawLine(QPointF(x, r.bottom() - 5), QPointF(x, r.bottom()));
        p.drawText(QPointF(x + 3, r.bottom() - 6), QString::number(t, 'f', decimals));
    }
    p.setFont(font());
    p.drawText(QRect(6, 0, kGutter - 12, kRulerHeight), Qt::AlignVCenter | Qt::AlignLeft, tr("seconds"));
    // Video frame starts as small ticks, once frames are wide enough to tell apart.
    const double frame = frameStep();
    if (timeToX(mViewStart + frame) - timeToX(mViewStart) >= 5) {
        p.setPen(QColor(150, 150, 150));
        for (double ft = std::ceil(mViewStart / frame) * frame; ft < mViewEnd; ft += frame)
            p.drawLine(QPointF(timeToX(ft), r.bottom() - 2), QPointF(timeToX(ft), r.bottom()));
    }
}

void TimelineView::paintWaveform(QPainter &p)
{
    const QRect r = waveformRect();
    if (r.height() <= 0)
        return;
    p.setPen(Qt::NoPen);
    p.fillRect(QRect(axisLeft(), r.top(), axisRight() - axisLeft(), r.height()), Qt::white);
    p.setPen(QColor(60, 60, 60));
    p.drawText(QRect(6, r.top(), kGutter - 12, r.height()), Qt::AlignVCenter | Qt::AlignLeft, tr("waveform"));
    const AudioBuffer &audio = mPlayback->audio();
    if (audio.isEmpty())
        return;
    const double mid = r.center().y();
    const double half = r.height() / 2.0 - 3;
    p.setPen(kGrid);
    p.drawLine(QPointF(axisLeft(), mid), QPointF(axisRight(), mid));
    const double samplesPerPixel
        = (mViewEnd - mViewStart) * audio.sampleRate / double(std::max(1, axisRight() - axisLeft()));
    const WaveformPeaks *level = nullptr;
    for (const WaveformPeaks &l : mPeaks) {
        if (l.samplesPerBucket <= samplesPerPixel)
            level = &l;
    }
    p.setPen(kWave);
    const std::int64_t n = audio.frameCount();
    for (int x = axisLeft(); x < axisRight(); ++x) {
        const double t0 = xToTime(x);
        const double t1 = xToTime(x + 1);
        auto s0 = std::int64_t(t0 * audio.sampleRate);
        auto s1 = std::int64_t(t1 * audio.sampleRate);
        s0 = std::clamp<std::int64_t>(s0, 0, n);
        s1 = std::clamp<std::int64_t>(std::max(s1, s0 + 1), 0, n);
        if (s0 >= n)
            break;
        float lo = 1, hi = -1;
        if (level) {
            const std::int64_t b0 = s0 / level->samplesPerBucket;
            const std::int64_t b1 = std::max(b0 + 1, s1 / level->samplesPerBucket);
            for (std::int64_t b = b0; b < b1 && b < std::int64_t(level->maximum.size()); ++b) {
                lo = std::min(lo, level->minimum[std::size_t(b)]);
                hi = std::max(hi, level->maximum[std::size_t(b)]);
            }
        } else {
            for (std::int64_t s = s0; s < s1; ++s) {
                lo = std::min(lo, audio.samples[std::size_t(s)]);
                hi = std::max(hi, audio.samples[std::size_t(s)]);
            }
        }
        if (hi < lo)
            continue;
        p.drawLine(QPointF(x + 0.5, mid - double(hi) * half), QPointF(x + 0.5, mid - double(lo) * half));
    }
}

void TimelineView::paintTier(QPainter &p, int index)
{
    const Tier *t = tier(index);
    const QRect r = tierRect(index);
    const LabelSelection &sel = mDocument->selection();
    const bool selectedTier = sel.tier == index;

    // Name in the gutter.
    p.fillRect(QRect(0, r.top(), kGutter, r.height()), selectedTier ? QColor(214, 226, 242) : kGutterColor);
    QFont bold = font();
    bold.setBold(selectedTier);
    p.setFont(bold);
    p.setPen(Qt::black);
    const QString name = toQString(t->name);
    p.drawText(QRect(6, r.top(), kGutter - 12, r.height()), Qt::AlignVCenter | Qt::AlignLeft,
               QFontMetrics(bold).elidedText(name, Qt::ElideRight, kGutter - 12));
    p.setFont(font());

    const QRect axis(axisLeft(), r.top(), axisRight() - axisLeft(), r.height());
    p.fillRect(axis, Qt::white);
    p.save();
    p.setClipRect(axis);

    if (t->isInterval()) {
        // During a drag, draw the tier as it will be when the mouse is released.
        Tier preview;
        const Tier *shown = t;
        if (mDrag == Drag::Boundary && mDragTier == index) {
            preview = mDragOriginal;
            preview.moveBoundary(mDragBoundary, mDragTime);
            shown = &preview;
        }
        const QFontMetrics fm(font());
        for (int i = 0; i < shown->size(); ++i) {
            const Interval &iv = shown->intervals[std::size_t(i)];
            if (iv.end < mViewStart || iv.start > mViewEnd)
                continue;
            const double x0 = timeToX(iv.start);
            const double x1 = timeToX(iv.end);
            const QRectF box(x0, r.top() + 1, x1 - x0, r.height() - 2);
            if (selectedTier && sel.interval == i)
                p.fillRect(box, kSelectedInterval);
            if (mEditor->isVisible() && mEditTier == index && mEditInterval == i)
                continue;
            const QString label = toQString(iv.label).replace(QLatin1Char('\n'), QChar(0x21B5));
            p.setPen(iv.label.empty() ? Qt::gray : Qt::black);
            const int room = int(x1 - x0) - 4;
            if (room > 6)
                p.drawText(box, Qt::AlignCenter, fm.elidedText(label, Qt::ElideRight, room));
        }
        for (int b = 1; b <= shown->boundaryCount(); ++b) {
            const double x = timeToX(shown->boundaryTime(b));
            const bool selected = selectedTier && sel.boundary == b;
            const bool dragged = mDrag == Drag::Boundary && mDragTier == index && mDragBoundary == b;
            p.setPen(QPen(selected || dragged ? kSelectedBoundary : kBoundary, selected || dragged ? 2.5 : 1.2));
            p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        }
    } else {
        p.setPen(QPen(kBoundary, 1.2));
        for (const Point &pt : t->points) {
            const double x = timeToX(pt.time);
            p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
            p.drawText(QPointF(x + 3, r.center().y() + 4), toQString(pt.mark));
        }
    }
    p.restore();
    p.setPen(kGrid);
    p.drawLine(0, r.bottom(), width(), r.bottom());
}

void TimelineView::paintOverlays(QPainter &p)
{
    const LabelSelection &sel = mDocument->selection();
    const Utterance *u = utterance();
    const int top = waveformRect().top();
    const int bottom = tierRect(int(u->tiers.tiers.size())).top();
    p.save();
    p.setClipRect(QRect(axisLeft(), 0, axisRight() - axisLeft(), height()));
    if (sel.end > sel.start) {
        const double x0 = timeToX(sel.start);
        const double x1 = timeToX(sel.end);
        p.fillRect(QRectF(x0, top, x1 - x0, bottom - top), kRange);
    }
    p.setPen(QPen(kCursor, 1, Qt::DashLine));
    const double cx = timeToX(sel.cursor);
    p.drawLine(QPointF(cx, top), QPointF(cx, bottom));
    if (mPlayback->isPlaying()) {
        p.setPen(QPen(kPlayhead, 1.5));
        const double px = timeToX(mPlayback->position());
        p.drawLine(QPointF(px, 0), QPointF(px, bottom));
    }
    p.restore();
    // Cursor time in the ruler's gutter corner.
    p.setPen(kCursor);
    p.drawText(QRect(6, bottom + 2, kGutter - 12, 18), Qt::AlignLeft | Qt::AlignVCenter,
               QStringLiteral("%1 s").arg(sel.cursor, 0, 'f', 3));
}

// ---------------------------------------------------------------- mouse

void TimelineView::selectInterval(int tierIndex, int interval, double cursor)
{
    LabelSelection sel = mDocument->selection();
    sel.tier = tierIndex;
    sel.interval = interval;
    sel.boundary = 0;
    sel.cursor = cursor;
    const Tier *t = tier(tierIndex);
    if (t && t->isInterval() && interval >= 0 && interval < t->size()) {
        sel.start = t->intervals[std::size_t(interval)].start;
        sel.end = t->intervals[std::size_t(interval)].end;
    } else {
        sel.start = sel.end = 0;
    }
    mDocument->setSelection(sel);
}

void TimelineView::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    if (mEditor->isVisible())
        finishRename(true);
    if (event->button() != Qt::LeftButton || !utterance())
        return;
    const QPointF pos = event->position();
    if (pos.x() < axisLeft()) {
        const int ti = tierAt(int(pos.y()));
        if (ti >= 0) {
            LabelSelection sel = mDocument->selection();
            sel.tier = ti;
            sel.interval = -1;
            sel.boundary = 0;
            mDocument->setSelection(sel);
        }
        return;
    }
    const double t = std::clamp(xToTime(pos.x()), 0.0, duration());
    const int ti = tierAt(int(pos.y()));
    if (ti >= 0) {
        const Tier *tr = tier(ti);
        const int b = boundaryAt(ti, pos.x());
        if (b > 0) {
            LabelSelection sel = mDocument->selection();
            sel.tier = ti;
            sel.boundary = b;
            sel.interval = -1;
            sel.cursor = tr->boundaryTime(b);
            sel.start = sel.end = 0;
            mDocument->setSelection(sel);
            ++mNudge;
            mDrag = Drag::Boundary;
            mDragTier = ti;
            mDragBoundary = b;
            mDragOriginal = *tr;
            mDragTime = tr->boundaryTime(b);
            return;
        }
        selectInterval(ti, tr->isInterval() ? tr->intervalAt(t) : -1, t);
        return;
    }
    // Ruler or waveform: place the cursor and start a range selection.
    LabelSelection sel = mDocument->selection();
    sel.cursor = t;
    sel.start = sel.end = t;
    sel.interval = -1;
    sel.boundary = 0;
    mDocument->setSelection(sel);
    mDrag = Drag::Range;
    mRangeAnchor = t;
}

void TimelineView::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    if (mDrag == Drag::None) {
        const int ti = tierAt(int(pos.y()));
        setCursor(ti >= 0 && pos.x() >= axisLeft() && boundaryAt(ti, pos.x()) > 0 ? Qt::SizeHorCursor
                                                                                  : Qt::ArrowCursor);
        return;
    }
    const double t = std::clamp(xToTime(pos.x()), 0.0, duration());
    if (mDrag == Drag::Boundary) {
        mDragTime = dragTarget(t);
        LabelSelection sel = mDocument->selection();
        sel.cursor = mDragTime;
        mDocument->setSelection(sel);
        update();
    } else if (mDrag == Drag::Range) {
        LabelSelection sel = mDocument->selection();
        sel.start = std::min(mRangeAnchor, t);
        sel.end = std::max(mRangeAnchor, t);
        sel.cursor = t;
        mDocument->setSelection(sel);
    }
}

double TimelineView::dragTarget(double t) const
{
    const auto [lo, hi] = mDragOriginal.boundaryRange(mDragBoundary);
    const double original = mDragOriginal.boundaryTime(mDragBoundary);
    const Utterance *u = utterance();
    if (mSnap && u) {
        // The nearest frame start strictly between the neighbouring boundaries.
        const TimeBase fps = u->fps;
        const double perSecond = fps.fps();
        const auto first = std::int64_t(std::floor(lo * perSecond + 1e-6)) + 1;
        const auto last = std::int64_t(std::ceil(hi * perSecond - 1e-6)) - 1;
        if (first > last)
            return original;
        return fps.frameToSeconds(std::clamp(fps.nearestFrame(t), first, last));
    }
    // Without snapping, stay a millisecond inside the neighbours.
    if (hi - lo <= 0.002)
        return original;
    return std::clamp(t, lo + 0.001, hi - 0.001);
}

void TimelineView::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    if (mDrag == Drag::Boundary) {
        mDrag = Drag::None;
        const double original = mDragOriginal.boundaryTime(mDragBoundary);
        if (mDragTime != original) {
            Tier after = mDragOriginal;
            if (after.moveBoundary(mDragBoundary, mDragTime)) {
                mDocument->undoStack()->push(
                    new MoveBoundary(mDocument, mUtterance, mDragTier, mDragBoundary, mNudge, mDragOriginal, after));
            }
            ++mNudge; // keyboard nudges after the drag are steps of their own
        }
        update();
        return;
    }
    mDrag = Drag::None;
}

void TimelineView::mouseDoubleClickEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    const int ti = tierAt(int(pos.y()));
    const Tier *t = tier(ti);
    if (!t || !t->isInterval() || pos.x() < axisLeft())
        return;
    const int iv = t->intervalAt(xToTime(pos.x()));
    if (iv < 0)
        return;
    selectInterval(ti, iv, xToTime(pos.x()));
    startRename(ti, iv);
}

void TimelineView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (event->modifiers() & Qt::ControlModifier) {
        zoomBy(std::pow(1.25, steps), xToTime(event->position().x()));
    } else {
        const double delta = event->angleDelta().y() != 0 ? steps : event->angleDelta().x() / 120.0;
        const double length = mViewEnd - mViewStart;
        setView(mViewStart - delta * 0.1 * length, mViewEnd - delta * 0.1 * length);
    }
    event->accept();
}

// ---------------------------------------------------------------- keyboard and editing

bool TimelineView::event(QEvent *e)
{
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
    LabelSelection sel = mDocument->selection();
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const bool alt = event->modifiers() & Qt::AltModifier;
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        addBoundaryAtCursor();
        return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        removeSelectedBoundary();
        return;
    case Qt::Key_F2:
        renameSelectedInterval();
        return;
    case Qt::Key_Up:
    case Qt::Key_Down: {
        const int n = int(u->tiers.tiers.size());
        if (n == 0)
            return;
        sel.tier = std::clamp(sel.tier + (event->key() == Qt::Key_Up ? -1 : 1), 0, n - 1);
        const Tier &t = u->tiers.tiers[std::size_t(sel.tier)];
        sel.interval = t.isInterval() ? t.intervalAt(sel.cursor) : -1;
        sel.boundary = 0;
        mDocument->setSelection(sel);
        return;
    }
    case Qt::Key_Left:
    case Qt::Key_Right: {
        const int dir = event->key() == Qt::Key_Left ? -1 : 1;
        if (alt) {
            nudgeSelectedBoundary(dir);
            return;
        }
        const Tier *t = tier(sel.tier);
        if (shift && t && t->isInterval() && t->boundaryCount() > 0) {
            // Select the next boundary in that direction from the cursor.
            int target = 0;
            for (int b = 1; b <= t->boundaryCount(); ++b) {
                const double bt = t->boundaryTime(b);
                if (dir > 0 && bt > sel.cursor + 1e-9) {
                    target = b;
                    break;
                }
                if (dir < 0 && bt < sel.cursor - 1e-9)
                    target = b;
            }
            if (target > 0) {
                sel.boundary = target;
                sel.interval = -1;
                sel.cursor = t->boundaryTime(target);
                ++mNudge;
                mDocument->setSelection(sel);
            }
            return;
        }
        sel.cursor = std::clamp(snap(sel.cursor) + dir * frameStep(), 0.0, duration());
        sel.boundary = 0;
        if (t && t->isInterval())
            sel.interval = t->intervalAt(sel.cursor);
        mDocument->setSelection(sel);
        if (sel.cursor < mViewStart || sel.cursor > mViewEnd)
            setView(sel.cursor - 0.5 * (mViewEnd - mViewStart), sel.cursor + 0.5 * (mViewEnd - mViewStart));
        return;
    }
    case Qt::Key_Home:
        sel.cursor = 0;
        mDocument->setSelection(sel);
        setView(0, mViewEnd - mViewStart);
        return;
    case Qt::Key_End:
        sel.cursor = duration();
        mDocument->setSelection(sel);
        setView(duration() - (mViewEnd - mViewStart), duration());
        return;
    default:
        QWidget::keyPressEvent(event);
    }
}

void TimelineView::addBoundaryAtCursor()
{
    const LabelSelection &sel = mDocument->selection();
    const Tier *t = tier(sel.tier);
    if (!t) {
        emit message(tr("Select a tier first."));
        return;
    }
    if (!t->isInterval()) {
        emit message(tr("Tier \"%1\" is a point tier; boundaries belong to interval tiers.").arg(toQString(t->name)));
        return;
    }
    const double at = snap(sel.cursor);
    Tier after = *t;
    const auto b = after.insertBoundary(at);
    if (!b) {
        emit message(
            tr("There is already a boundary at %1 s on tier \"%2\".").arg(at, 0, 'f', 3).arg(toQString(t->name)));
        return;
    }
    const int tierIndex = sel.tier;
    mDocument->undoStack()->push(new AddBoundary(mDocument, mUtterance, tierIndex, *t, after));
    LabelSelection next = mDocument->selection();
    next.tier = tierIndex;
    next.boundary = *b;
    next.interval = -1;
    next.cursor = at;
    next.start = next.end = 0;
    ++mNudge;
    mDocument->setSelection(next);
}

void TimelineView::removeSelectedBoundary()
{
    const LabelSelection &sel = mDocument->selection();
    const Tier *t = tier(sel.tier);
    if (!t || sel.boundary <= 0 || sel.boundary > t->boundaryCount()) {
        emit message(tr("Select a boundary first: click it, or use Shift+Left/Right."));
        return;
    }
    const int tierIndex = sel.tier;
    const int joined = sel.boundary - 1;
    Tier after = *t;
    after.removeBoundary(sel.boundary);
    mDocument->undoStack()->push(new RemoveBoundary(mDocument, mUtterance, tierIndex, *t, after));
    selectInterval(tierIndex, joined, mDocument->selection().cursor);
}

void TimelineView::renameSelectedInterval()
{
    const LabelSelection &sel = mDocument->selection();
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
    const int x0 = std::max(axisLeft(), int(timeToX(iv.start)));
    const int x1 = std::min(axisRight(), int(timeToX(iv.end)));
    const int w = std::max(120, x1 - x0);
    mEditTier = tierIndex;
    mEditInterval = interval;
    mEditor->setText(toQString(iv.label));
    mEditor->setGeometry(std::min(x0, axisRight() - w), r.top() + 6, w, r.height() - 12);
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
    const Tier *t = tier(tierIndex);
    if (commit && t && interval >= 0 && interval < t->size()) {
        const std::string label = toStdString(mEditor->text());
        if (label != t->intervals[std::size_t(interval)].label) {
            Tier after = *t;
            after.intervals[std::size_t(interval)].label = label;
            mDocument->undoStack()->push(new RenameInterval(mDocument, mUtterance, tierIndex, *t, after));
        }
    }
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

void TimelineView::nudgeSelectedBoundary(int frames)
{
    const LabelSelection &sel = mDocument->selection();
    const Tier *t = tier(sel.tier);
    if (!t || sel.boundary <= 0 || sel.boundary > t->boundaryCount()) {
        emit message(tr("Select a boundary first: click it, or use Shift+Left/Right."));
        return;
    }
    const double to = snap(t->boundaryTime(sel.boundary) + frames * frameStep());
    Tier after = *t;
    if (!after.moveBoundary(sel.boundary, to)) {
        emit message(tr("The boundary cannot move past its neighbours."));
        return;
    }
    const int tierIndex = sel.tier;
    const int boundary = sel.boundary;
    mDocument->undoStack()->push(new MoveBoundary(mDocument, mUtterance, tierIndex, boundary, mNudge, *t, after));
    LabelSelection next = mDocument->selection();
    next.cursor = to;
    next.boundary = boundary;
    mDocument->setSelection(next);
}

void TimelineView::playSelection()
{
    const LabelSelection &sel = mDocument->selection();
    if (sel.end > sel.start)
        emit playRequested(sel.start, sel.end);
    else
        emit playRequested(sel.cursor, mViewEnd);
}

} // namespace dv
