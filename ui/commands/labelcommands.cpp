#include "labelcommands.h"

#include "commandids.h"
#include "document/labelsfacet.h"
#include "document/projectdocument.h"

#include <QCoreApplication>

namespace dv {

EditTier::EditTier(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before, Tier after,
                   const QString &text)
    : QUndoCommand(text)
    , mDocument(document)
    , mUtterance(utterance)
    , mTierIndex(tierIndex)
    , mBefore(std::move(before))
    , mAfter(std::move(after))
{ }

void EditTier::undo()
{
    // A failed undo leaves what is stored, and the document shows what is stored; the
    // command, which no longer describes a step back, is dropped from the history (Qt
    // deletes a command made obsolete in undo()). The document has said what failed.
    if (!mDocument->labels().setTier(mUtterance, mTierIndex, mBefore))
        setObsolete(true);
}

void EditTier::redo()
{
    const bool stored = mDocument->labels().setTier(mUtterance, mTierIndex, mAfter);
    // A refused first redo leaves no step behind; a failed later redo drops the step, as
    // in undo().
    if (!stored)
        setObsolete(true);
}

MoveBoundary::MoveBoundary(ProjectDocument *document, std::int64_t utterance, int tierIndex, int boundary, int drag,
                           Tier before, Tier after)
    : EditTier(document, utterance, tierIndex, std::move(before), std::move(after),
               QCoreApplication::translate("dv::MoveBoundary", "Move Boundary"))
    , mBoundary(boundary)
    , mDrag(drag)
{ }

int MoveBoundary::id() const
{
    return int(CommandId::MoveBoundary);
}

bool MoveBoundary::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const MoveBoundary *>(other);
    if (o->mDrag != mDrag || o->mUtterance != mUtterance || o->mTierIndex != mTierIndex || o->mBoundary != mBoundary)
        return false;
    mAfter = o->mAfter;
    if (mAfter == mBefore)
        setObsolete(true);
    return true;
}

AddBoundary::AddBoundary(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before, Tier after)
    : EditTier(document, utterance, tierIndex, std::move(before), std::move(after),
               QCoreApplication::translate("dv::AddBoundary", "Add Boundary"))
{ }

RemoveBoundary::RemoveBoundary(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before,
                               Tier after)
    : EditTier(document, utterance, tierIndex, std::move(before), std::move(after),
               QCoreApplication::translate("dv::RemoveBoundary", "Remove Boundary"))
{ }

RenameInterval::RenameInterval(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before,
                               Tier after)
    : EditTier(document, utterance, tierIndex, std::move(before), std::move(after),
               QCoreApplication::translate("dv::RenameInterval", "Rename Interval"))
{ }

} // namespace dv
