#include "timelinetools.h"

#include "commands/labelcommands.h"
#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/plugin/qtconvert.h"

#include <QCoreApplication>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace dv {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("dv::TierEditTool", text);
}
} // namespace

// ---------------------------------------------------------------- TierEditTool

TierEditTool::TierEditTool(ProjectDocument *document)
    : mDocument(document)
{
}

const Utterance *TierEditTool::utterance() const
{
    return mUtterance ? mDocument->labels().utterance(mUtterance) : nullptr;
}

const Tier *TierEditTool::tier(int index) const
{
    const Utterance *u = utterance();
    if (!u || index < 0 || index >= int(u->tiers.tiers.size()))
        return nullptr;
    return &u->tiers.tiers[std::size_t(index)];
}

double TierEditTool::duration() const
{
    const Utterance *u = utterance();
    return u ? std::max({u->duration, u->tiers.xmax, 0.001}) : 1.0;
}

double TierEditTool::snap(double seconds) const
{
    const Utterance *u = utterance();
    return mSnap && u ? u->fps.snapToFrame(seconds) : seconds;
}

double TierEditTool::frameDuration() const
{
    const Utterance *u = utterance();
    return u ? u->fps.frameDuration() : 1.0 / 30;
}

QString TierEditTool::addBoundaryAtCursor()
{
    const LabelSelection &sel = mDocument->labels().selection();
    const Tier *t = tier(sel.tier);
    if (!t)
        return tr("Select a tier first.");
    if (!t->isInterval())
        return tr("Tier \"%1\" is a point tier; boundaries belong to interval tiers.").arg(toQString(t->name));
    const double at = snap(sel.cursor);
    Tier after = *t;
    const auto b = after.insertBoundary(at);
    if (!b)
        return tr("There is already a boundary at %1 s on tier \"%2\".").arg(at, 0, 'f', 3).arg(toQString(t->name));
    const int tierIndex = sel.tier;
    mDocument->undoStack()->push(new AddBoundary(mDocument, mUtterance, tierIndex, *t, after));
    LabelSelection next = mDocument->labels().selection();
    next.tier = tierIndex;
    next.boundary = *b;
    next.interval = -1;
    next.cursor = at;
    next.start = next.end = 0;
    startRun();
    mDocument->labels().setSelection(next);
    return {};
}

const Tier *TierEditTool::selectedBoundaryTier(QString *error) const
{
    const LabelSelection &sel = mDocument->labels().selection();
    const Tier *t = tier(sel.tier);
    if (!t || sel.boundary <= 0 || sel.boundary > t->boundaryCount()) {
        *error = tr("Select a boundary first: click it, or use Shift+Left/Right.");
        return nullptr;
    }
    return t;
}

QString TierEditTool::removeSelectedBoundary()
{
    QString error;
    const Tier *t = selectedBoundaryTier(&error);
    if (!t)
        return error;
    const LabelSelection &sel = mDocument->labels().selection();
    const int tierIndex = sel.tier;
    const int joined = sel.boundary - 1;
    Tier after = *t;
    after.removeBoundary(sel.boundary);
    mDocument->undoStack()->push(new RemoveBoundary(mDocument, mUtterance, tierIndex, *t, after));
    selectInterval(tierIndex, joined, mDocument->labels().selection().cursor);
    return {};
}

QString TierEditTool::nudgeSelectedBoundary(int frames)
{
    QString error;
    const Tier *t = selectedBoundaryTier(&error);
    if (!t)
        return error;
    const LabelSelection &sel = mDocument->labels().selection();
    const double to = snap(t->boundaryTime(sel.boundary) + frames * frameDuration());
    Tier after = *t;
    if (!after.moveBoundary(sel.boundary, to))
        return tr("The boundary cannot move past its neighbours.");
    const int tierIndex = sel.tier;
    const int boundary = sel.boundary;
    mDocument->undoStack()->push(new MoveBoundary(mDocument, mUtterance, tierIndex, boundary, mRun, *t, after));
    LabelSelection next = mDocument->labels().selection();
    next.cursor = to;
    next.boundary = boundary;
    mDocument->labels().setSelection(next);
    return {};
}

QString TierEditTool::renameInterval(int tierIndex, int interval, const QString &label)
{
    const Tier *t = tier(tierIndex);
    if (!t || !t->isInterval() || interval < 0 || interval >= t->size())
        return tr("Select an interval first.");
    const std::string text = toStdString(label);
    if (text == t->intervals[std::size_t(interval)].label)
        return {};
    Tier after = *t;
    after.intervals[std::size_t(interval)].label = text;
    mDocument->undoStack()->push(new RenameInterval(mDocument, mUtterance, tierIndex, *t, after));
    return {};
}

bool TierEditTool::selectAdjacentBoundary(int direction)
{
    LabelSelection sel = mDocument->labels().selection();
    const Tier *t = tier(sel.tier);
    if (!t || !t->isInterval() || t->boundaryCount() == 0)
        return false;
    int target = 0;
    for (int b = 1; b <= t->boundaryCount(); ++b) {
        const double bt = t->boundaryTime(b);
        if (direction > 0 && bt > sel.cursor + 1e-9) {
            target = b;
            break;
        }
        if (direction < 0 && bt < sel.cursor - 1e-9)
            target = b;
    }
    if (target == 0)
        return false;
    sel.boundary = target;
    sel.interval = -1;
    sel.cursor = t->boundaryTime(target);
    startRun();
    mDocument->labels().setSelection(sel);
    return true;
}

void TierEditTool::selectInterval(int tierIndex, int interval, double cursor)
{
    LabelSelection sel = mDocument->labels().selection();
    sel.tier = tierIndex;
    sel.gesture = -1;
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
    mDocument->labels().setSelection(sel);
}

// ---------------------------------------------------------------- BoundaryDragTool

void BoundaryDragTool::begin(int tier, int boundary, const Tier &original, std::optional<TimeBase> snap, int run)
{
    mActive = true;
    mTier = tier;
    mBoundary = boundary;
    mOriginal = original;
    mSnap = snap;
    mRun = run;
    mTime = original.boundaryTime(boundary);
}

double BoundaryDragTool::moveTo(double t)
{
    const auto [lo, hi] = mOriginal.boundaryRange(mBoundary);
    const double original = mOriginal.boundaryTime(mBoundary);
    if (mSnap) {
        // The nearest frame start strictly between the neighbouring boundaries.
        const TimeBase fps = *mSnap;
        const double perSecond = fps.fps();
        const auto first = std::int64_t(std::floor(lo * perSecond + 1e-6)) + 1;
        const auto last = std::int64_t(std::ceil(hi * perSecond - 1e-6)) - 1;
        mTime = first > last ? original : fps.frameToSeconds(std::clamp(fps.nearestFrame(t), first, last));
    } else if (hi - lo <= 0.002) {
        mTime = original;
    } else {
        // Without snapping, stay a millisecond inside the neighbours.
        mTime = std::clamp(t, lo + 0.001, hi - 0.001);
    }
    return mTime;
}

Tier BoundaryDragTool::preview() const
{
    Tier t = mOriginal;
    t.moveBoundary(mBoundary, mTime);
    return t;
}

std::unique_ptr<QUndoCommand> BoundaryDragTool::finish(ProjectDocument *document, std::int64_t utterance)
{
    mActive = false;
    if (mTime == mOriginal.boundaryTime(mBoundary))
        return nullptr;
    Tier after = mOriginal;
    if (!after.moveBoundary(mBoundary, mTime))
        return nullptr;
    return std::make_unique<MoveBoundary>(document, utterance, mTier, mBoundary, mRun, mOriginal, after);
}

// ---------------------------------------------------------------- GestureTierTool

LabelSelection GestureTierTool::select(LabelSelection sel, int index, double start, double end, double cursor)
{
    sel.tier = -1;
    sel.interval = -1;
    sel.boundary = 0;
    sel.gesture = index;
    sel.start = start;
    sel.end = end;
    sel.cursor = cursor;
    return sel;
}

QString GestureTierTool::readOnlyMessage()
{
    return QCoreApplication::translate("dv::GestureTierTool",
                                       "The gestures tier is read-only: gestures come from segmentation, and each "
                                       "one's label is the phones it overlaps.");
}

void GestureTierTool::press(double x, bool onBoundary)
{
    mActive = true;
    mOnBoundary = onBoundary;
    mTold = false;
    mPressX = x;
}

QString GestureTierTool::moveTo(double x)
{
    if (!mActive || !mOnBoundary || mTold || std::abs(x - mPressX) < kDragThreshold)
        return {};
    mTold = true;
    return QCoreApplication::translate("dv::GestureTierTool",
                                       "Gesture boundaries cannot be moved: gestures come from segmentation. Cut "
                                       "the gestures again (dvtool segment) to change them.");
}

// ---------------------------------------------------------------- RangeSelectTool

LabelSelection RangeSelectTool::moveTo(LabelSelection sel, double t) const
{
    sel.start = std::min(mAnchor, t);
    sel.end = std::max(mAnchor, t);
    sel.cursor = t;
    return sel;
}

} // namespace dv
