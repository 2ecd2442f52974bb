#pragma once
// Undo commands for the viseme model: curation (merge, split, move a gesture, rename) and
// the choice of the current version (choosing k on the knee plot makes a new version by a
// background job, then this choice is the undoable step).
//
// A curation command keeps the version's assignment before and after the edit
// (visemes::VisemeAssignment: labels, medians, names; small beside the model) and applies
// it through VisemesFacet::setAssignment, which stores it before the views change. Undo
// therefore gives back exactly the earlier model: the same gestures with the earlier
// assignment, whose statistics follow from it.

#include "dv/visemes/visememodel.h"

#include <QUndoCommand>

#include <cstdint>

namespace dv {

class ProjectDocument;

class EditVisemeModel : public QUndoCommand
{
public:
    EditVisemeModel(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                    visemes::VisemeAssignment after, const QString &text);
    void undo() override;
    void redo() override;

private:
    ProjectDocument *mDocument;
    std::int64_t mVersion;
    visemes::VisemeAssignment mBefore, mAfter;
};

// `text` is made from the viseme names the editor shows ("V3"), given already formatted.
class MergeVisemes : public EditVisemeModel
{
public:
    MergeVisemes(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                 visemes::VisemeAssignment after, const QString &kept, const QString &merged);
};

class SplitViseme : public EditVisemeModel
{
public:
    SplitViseme(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                visemes::VisemeAssignment after, const QString &viseme);
};

class MoveGestureToViseme : public EditVisemeModel
{
public:
    MoveGestureToViseme(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                        visemes::VisemeAssignment after, const QString &to);
};

class RenameViseme : public EditVisemeModel
{
public:
    RenameViseme(ProjectDocument *document, std::int64_t version, visemes::VisemeAssignment before,
                 visemes::VisemeAssignment after, const QString &viseme);
};

// Makes `after` the current version; undo makes `before` current again (0: none).
class ChooseVisemeVersion : public QUndoCommand
{
public:
    ChooseVisemeVersion(ProjectDocument *document, std::int64_t before, std::int64_t after, const QString &text);
    void undo() override;
    void redo() override;

private:
    ProjectDocument *mDocument;
    std::int64_t mBefore, mAfter;
};

// The step after clustering into k visemes: the new version (already stored) made current.
class ClusterVisemes : public ChooseVisemeVersion
{
public:
    ClusterVisemes(ProjectDocument *document, std::int64_t before, std::int64_t after, int k);
};

} // namespace dv
