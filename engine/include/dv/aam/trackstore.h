#pragma once
// Tracks in a project: per utterance and model, every frame's shape, c, residual and
// flags (table `tracks`, module schema "tracks"), deleted with their utterance or model.
// Tracking an utterance again with the same model replaces its track.

#include "dv/core/geometry.h"
#include "dv/store/moduleschema.h"

#include <cstdint>
#include <map>
#include <vector>

namespace dv {

class Project;

struct StoredTrackFrame
{
    std::int64_t frame = 0;
    Shape2d points;
    std::vector<double> params; // c
    double residual = 0;
    bool flagged = false;
    bool reinitialised = false;
    bool annotated = false;
};

struct TrackCounts
{
    int tracked = 0;
    int flagged = 0;
};

class TrackStore
{
public:
    static const store::ModuleSchema &schema();

    explicit TrackStore(Project &project);

    // Replaces the track of (utterance, model) in one transaction.
    void setTrack(std::int64_t utterance, std::int64_t model, const std::vector<StoredTrackFrame> &frames);
    // In frame order; empty when there is none. A damaged frame (a blob that is no whole
    // number of values) is refused with a dv::Error.
    std::vector<StoredTrackFrame> track(std::int64_t utterance, std::int64_t model) const;
    // Tracked and flagged frames per utterance id, for `model`.
    std::map<std::int64_t, TrackCounts> countsByUtterance(std::int64_t model) const;

private:
    Project *mProject;
};

} // namespace dv
