#pragma once
// Landmark annotations in a project (§4.1: "a few frames are landmarked by hand"): one
// per utterance and frame, in the table `landmarks` (module schema "landmarks"), deleted
// with their utterance.

#include "dv/core/geometry.h"
#include "dv/store/moduleschema.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dv {

class Project;

struct LandmarkAnnotation
{
    std::int64_t frame = 0;
    std::string scheme;
    Shape2d points;     // image pixels
    std::string source; // "manual", "ground truth", "fitted", "imported"
};

class LandmarkStore
{
public:
    static const store::ModuleSchema &schema();

    explicit LandmarkStore(Project &project);

    // Adds or replaces the annotation of (utterance, annotation.frame).
    void setLandmarks(std::int64_t utterance, const LandmarkAnnotation &annotation);
    // Many at once, in one transaction.
    void setLandmarks(std::int64_t utterance, const std::vector<LandmarkAnnotation> &annotations);
    void removeLandmarks(std::int64_t utterance, std::int64_t frame);
    // In frame order. A stored shape that is damaged (a blob that is no whole number of
    // points, or the wrong number for its scheme) is refused with a dv::Error.
    std::vector<LandmarkAnnotation> landmarks(std::int64_t utterance) const;
    std::optional<LandmarkAnnotation> landmarks(std::int64_t utterance, std::int64_t frame) const;
    int count() const; // over the project
    // Annotated frames per utterance id (utterances without any are absent).
    std::map<std::int64_t, int> countsByUtterance() const;

private:
    Project *mProject;
};

} // namespace dv
