#pragma once
// The landmarks facet of a ProjectDocument: each utterance's annotated frames (the
// lips-and-jaw-34 shapes, loaded on first use) and their edits.

#include "dv/aam/landmarkstore.h"

#include <QObject>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dv {

class ProjectDocument;

class LandmarksFacet : public QObject
{
    Q_OBJECT

public:
    explicit LandmarksFacet(ProjectDocument &document);

    // In frame order.
    const std::vector<LandmarkAnnotation> &annotations(std::int64_t utterance);
    // The frame's annotation, or null.
    const LandmarkAnnotation *annotation(std::int64_t utterance, std::int64_t frame);
    // Stores the frame's annotation, or removes it when `points` is empty (called by undo
    // commands). On failure reports the error, emits landmarksChanged (the views go back
    // to what is stored) and returns false.
    bool setLandmarks(std::int64_t utterance, std::int64_t frame, const Shape2d &points, const std::string &source);
    // Forgets what was loaded (ProjectDocument::reload).
    void reload() { mLandmarks.clear(); }

signals:
    void landmarksChanged(std::int64_t utterance, std::int64_t frame);

private:
    ProjectDocument &mDocument;
    std::map<std::int64_t, std::vector<LandmarkAnnotation>> mLandmarks;
};

} // namespace dv
