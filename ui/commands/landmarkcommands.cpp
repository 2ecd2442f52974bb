#include "landmarkcommands.h"

#include "commandids.h"
#include "document/landmarksfacet.h"
#include "document/projectdocument.h"

#include <QCoreApplication>

namespace dv {

SetLandmarks::SetLandmarks(ProjectDocument *document, std::int64_t utterance, std::int64_t frame, Shape2d before,
                           std::string beforeSource, Shape2d after, std::string afterSource, const QString &text)
    : QUndoCommand(text)
    , mDocument(document)
    , mUtterance(utterance)
    , mFrame(frame)
    , mBefore(std::move(before))
    , mAfter(std::move(after))
    , mBeforeSource(std::move(beforeSource))
    , mAfterSource(std::move(afterSource))
{
}

void SetLandmarks::undo()
{
    // A failed undo leaves what is stored, and the document shows what is stored; the
    // command, which no longer describes a step back, is dropped from the history (Qt
    // deletes a command made obsolete in undo()). The document has said what failed.
    if (!mDocument->landmarks().setLandmarks(mUtterance, mFrame, mBefore, mBeforeSource))
        setObsolete(true);
}

void SetLandmarks::redo()
{
    const bool stored = mDocument->landmarks().setLandmarks(mUtterance, mFrame, mAfter, mAfterSource);
    // A refused first redo leaves no step behind; a failed later redo drops the step, as
    // in undo().
    if (!stored)
        setObsolete(true);
}

MoveLandmarks::MoveLandmarks(ProjectDocument *document, std::int64_t utterance, std::int64_t frame, int drag,
                             Shape2d before, std::string beforeSource, Shape2d after)
    : SetLandmarks(document, utterance, frame, std::move(before), beforeSource, std::move(after), "manual",
                   QCoreApplication::translate("dv::MoveLandmarks", "Move Landmarks"))
    , mDrag(drag)
{
}

int MoveLandmarks::id() const
{
    return int(CommandId::MoveLandmarks);
}

bool MoveLandmarks::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const MoveLandmarks *>(other);
    if (o->mDrag != mDrag || o->mUtterance != mUtterance || o->mFrame != mFrame)
        return false;
    mAfter = o->mAfter;
    if (mAfter == mBefore)
        setObsolete(true);
    return true;
}

} // namespace dv
