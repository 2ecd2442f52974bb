#include "visemecommands.h"

#include "document/projectdocument.h"
#include "document/visemesfacet.h"

#include <QCoreApplication>

namespace dv {

EditVisemeModel::EditVisemeModel(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                                 visemes::VisemeAssignment after, const QString &text)
    : QUndoCommand(text)
    , mDocument(document)
    , mVersion(version)
    , mBefore(std::move(before))
    , mAfter(std::move(after))
{ }

void EditVisemeModel::undo()
{
    // A failed undo leaves what is stored, and the document shows what is stored; the
    // command, which no longer describes a step back, is dropped from the history (Qt
    // deletes a command made obsolete in undo()). The document has said what failed.
    if (!mDocument->visemes().setAssignment(mVersion, mBefore))
        setObsolete(true);
}

void EditVisemeModel::redo()
{
    // A refused first redo leaves no step behind; a failed later redo drops the step.
    if (!mDocument->visemes().setAssignment(mVersion, mAfter))
        setObsolete(true);
}

MergeVisemes::MergeVisemes(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                           visemes::VisemeAssignment after, const QString &kept, const QString &merged)
    : EditVisemeModel(document, version, std::move(before), std::move(after),
                      QCoreApplication::translate("dv::MergeVisemes", "Merge %1 into %2").arg(merged, kept))
{ }

SplitViseme::SplitViseme(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                         visemes::VisemeAssignment after, const QString &viseme)
    : EditVisemeModel(document, version, std::move(before), std::move(after),
                      QCoreApplication::translate("dv::SplitViseme", "Split %1").arg(viseme))
{ }

MoveGestureToViseme::MoveGestureToViseme(ProjectDocument *document, std::int64_t version,
                                         visemes::VisemeAssignment before, visemes::VisemeAssignment after,
                                         const QString &to)
    : EditVisemeModel(document, version, std::move(before), std::move(after),
                      QCoreApplication::translate("dv::MoveGestureToViseme", "Move Gesture to %1").arg(to))
{ }

RenameViseme::RenameViseme(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                           visemes::VisemeAssignment after, const QString &viseme)
    : EditVisemeModel(document, version, std::move(before), std::move(after),
                      QCoreApplication::translate("dv::RenameViseme", "Rename %1").arg(viseme))
{ }

ChooseVisemeVersion::ChooseVisemeVersion(ProjectDocument *document, std::int64_t before, std::int64_t after,
                                         const QString &text)
    : QUndoCommand(text)
    , mDocument(document)
    , mBefore(before)
    , mAfter(after)
{ }

void ChooseVisemeVersion::undo()
{
    if (!mDocument->visemes().setCurrentVersion(mBefore))
        setObsolete(true);
}

void ChooseVisemeVersion::redo()
{
    if (!mDocument->visemes().setCurrentVersion(mAfter))
        setObsolete(true);
}

ClusterVisemes::ClusterVisemes(ProjectDocument *document, std::int64_t before, std::int64_t after, int k)
    : ChooseVisemeVersion(document, before, after,
                          QCoreApplication::translate("dv::ClusterVisemes", "Cluster into %n Visemes", nullptr, k))
{ }

} // namespace dv
