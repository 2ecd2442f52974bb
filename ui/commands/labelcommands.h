#pragma once
// Undo commands for editing interval tiers. Each stores the tier before and after the
// edit and applies it through ProjectDocument::setTier(), so undo and redo always write
// to the project. A command whose first redo fails to store marks itself obsolete, and
// QUndoStack drops it: the stack never holds an edit that is not in the file.

#include "dv/core/tier.h"

#include <QUndoCommand>

#include <cstdint>

namespace dv {

class ProjectDocument;

class EditTier : public QUndoCommand
{
public:
    EditTier(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before, Tier after,
             const QString &text);

    void undo() override;
    void redo() override;

protected:
    ProjectDocument *mDocument;
    std::int64_t mUtterance;
    int mTierIndex;
    Tier mBefore;
    Tier mAfter;
};

// Moving a boundary. The moves of one drag (same `drag` number) merge into one undo
// step; a drag that ends where it started leaves no step at all.
class MoveBoundary : public EditTier
{
public:
    MoveBoundary(ProjectDocument *document, std::int64_t utterance, int tierIndex, int boundary, int drag, Tier before,
                 Tier after);
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    int mBoundary;
    int mDrag;
};

class AddBoundary : public EditTier
{
public:
    AddBoundary(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before, Tier after);
};

class RemoveBoundary : public EditTier
{
public:
    RemoveBoundary(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before, Tier after);
};

class RenameInterval : public EditTier
{
public:
    RenameInterval(ProjectDocument *document, std::int64_t utterance, int tierIndex, Tier before, Tier after);
};

} // namespace dv
