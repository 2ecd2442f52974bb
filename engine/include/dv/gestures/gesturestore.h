#pragma once
// Gestures in a project (§4.2-4.3): the discovery runs, each the segmentation of the
// tracks of one appearance model, with every utterance's gestures and, once computed,
// each gesture's super-feature and the background model it was adapted from. Module
// schema "gestures", tables `gesture_runs` and `gestures`.
//
// A run is deleted with the model whose tracks it segmented, and a gesture with its
// utterance or run. The universal background model is not a table of its own: it is a
// row of ModelStore (kind "hmm", its bytes Hmm::serialize()), which already holds every
// trained model with its settings, summary and creation time, and whose archive is
// versioned, CRC-checked and fuzzed (fuzz_hmm). The run refers to it by id; deleting that
// model drops the run's super-features with it (they mean nothing without it).
//
// Errors come back as dv::Error naming the project file and the damaged row.

#include "dv/gestures/segmentation.h"
#include "dv/store/moduleschema.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dv {

class Project;

struct StoredGestureRun
{
    std::int64_t id = 0;
    std::int64_t trackModel = 0; // the AAM (ModelStore id) whose tracks were segmented
    std::optional<std::int64_t> ubmModel; // ModelStore id (kind "hmm") once super-features exist
    std::string settings; // for people: the segmentation options
    std::string created; // ISO 8601, UTC
};

// Gesture `index` (0-based, in time order) of utterance `utterance` in a run.
struct GestureRef
{
    std::int64_t utterance = 0;
    int index = 0;
    friend bool operator==(const GestureRef &, const GestureRef &) = default;
};

// Every super-feature of a run, row-major, in (utterance id, gesture index) order.
struct StoredSuperFeatures
{
    std::int64_t ubmModel = 0;
    int dim = 0; // states × feature dimension (180 for the paper's model)
    std::vector<GestureRef> gestures;
    std::vector<double> values; // gestures.size() × dim
};

class GestureStore
{
public:
    static const store::ModuleSchema &schema();

    // Brings the gesture tables up to date. The project must outlive the store.
    explicit GestureStore(Project &project);

    // A new, empty run over the tracks of `trackModel`; returns its id.
    std::int64_t addRun(std::int64_t trackModel, std::string_view settings);
    // In id order (oldest first).
    std::vector<StoredGestureRun> runs() const;
    std::optional<StoredGestureRun> run(std::int64_t id) const;
    std::optional<StoredGestureRun> newestRun() const;
    void removeRun(std::int64_t id);

    // Replaces the gestures of `utterance` in `run` (super-features of the old ones go too),
    // in one transaction. The gestures must tile [0, n) in order with start < end.
    void setGestures(std::int64_t run, std::int64_t utterance, const std::vector<gestures::Gesture> &gestures);
    // In time order; empty when there are none. A damaged row (an empty or negative span,
    // a gap or overlap with the previous gesture, flags other than 0/1) is refused with a
    // dv::Error naming it.
    std::vector<gestures::Gesture> gestures(std::int64_t run, std::int64_t utterance) const;
    // Every utterance's gestures in the run, by utterance id; refused as gestures() is.
    std::map<std::int64_t, std::vector<gestures::Gesture>> allGestures(std::int64_t run) const;
    std::int64_t gestureCount(std::int64_t run) const;

    // Stores the run's background model reference and one super-feature per gesture
    // (`values` row-major, `refs.size()` × `dim`), in one transaction. Every ref must be a
    // gesture of the run; throws dv::Error otherwise.
    void setSuperFeatures(std::int64_t run, std::int64_t ubmModel, const std::vector<GestureRef> &refs,
                          const std::vector<double> &values, int dim);
    // nullopt when the run has no background model (not computed yet, or its model was
    // deleted). A gesture without a super-feature, or one whose blob is not `dim` finite
    // numbers, is refused with a dv::Error naming it.
    std::optional<StoredSuperFeatures> superFeatures(std::int64_t run) const;

private:
    Project *mProject;
};

} // namespace dv
