#pragma once
// Undo commands for landmark annotations. Each keeps the frame's annotation before and
// after (empty points: no annotation) and applies it through ProjectDocument::setLandmarks,
// which stores it before the views change.

#include "dv/core/geometry.h"

#include <QUndoCommand>

#include <cstdint>
#include <string>

namespace dv {

class ProjectDocument;

class SetLandmarks : public QUndoCommand
{
public:
    SetLandmarks(ProjectDocument *document, std::int64_t utterance, std::int64_t frame, Shape2d before,
                 std::string beforeSource, Shape2d after, std::string afterSource, const QString &text);
    void undo() override;
    void redo() override;

protected:
    ProjectDocument *mDocument;
    std::int64_t mUtterance;
    std::int64_t mFrame;
    Shape2d mBefore, mAfter;
    std::string mBeforeSource, mAfterSource;
};

// Moving points: the moves of one drag (or one run of arrow-key nudges, same `drag`
// number) merge into one undo step.
class MoveLandmarks : public SetLandmarks
{
public:
    MoveLandmarks(ProjectDocument *document, std::int64_t utterance, std::int64_t frame, int drag, Shape2d before,
                  std::string beforeSource, Shape2d after);
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    int mDrag;
};

} // namespace dv
