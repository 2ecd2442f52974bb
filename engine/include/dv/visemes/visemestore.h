#pragma once
// Viseme models in a project (§4.5): every clustering the user kept, as a version with its
// settings and where it came from (the discovery run and the appearance model whose
// tracks were cut), at most one of them "current" (one as soon as there is any, unless the
// user's undo took the choice back). Module schema "visemes", table `viseme_models`; the
// model itself is its VisemeModel::serialise() archive (kind "visemes": versioned,
// CRC-checked). A version is deleted with the appearance model its gestures came from.
// Re-running discovery adds a version; the user chooses the current one; curating a
// version (merge, split, move, rename) replaces its model in place.
//
// Sweeps over k (§4.4, figure 5) are kept too (tables `viseme_sweeps` and
// `viseme_sweep_points`, migration 2), so the knee plot is there when the project is
// opened again.
//
// The discovery run is kept as a plain number, not a foreign key, because this module
// does not depend on the gestures module (visemes take plain arrays).
//
// Errors come back as dv::Error naming the project file and the version.

#include "dv/store/moduleschema.h"
#include "dv/visemes/evaluation.h"
#include "dv/visemes/visememodel.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dv {

class Project;

struct StoredVisemeVersion
{
    std::int64_t id = 0;
    std::int64_t gestureRun = 0; // the discovery run whose super-features were clustered
    std::int64_t trackModel = 0; // the appearance model (ModelStore id) whose tracks they came from
    int visemes = 0; // k, as clustered (curation leaves it; the model says how many are non-empty)
    std::string method; // "metis-kway", "kmeans++", ...
    std::string settings; // for people
    std::string summary; // for people: VisemeModel::briefReport()
    bool current = false;
    std::string created; // ISO 8601, UTC
};

// One sweep of k over a discovery run's super-features, as stored.
struct StoredSweep
{
    std::int64_t id = 0;
    std::int64_t gestureRun = 0; // the discovery run whose super-features were clustered
    std::int64_t trackModel = 0; // the appearance model whose tracks they came from
    std::string method; // "metis-kway", "metis-recursive" or "kmeans++"
    int first = 0, last = 0, step = 0; // the range asked for
    int kneeK = 0; // the knee the sweep chose (SweepResult::kneeK)
    std::optional<int> dmKnee, dnKnee;
    std::int64_t gestures = 0; // rows clustered
    std::int64_t dim = 0; // super-feature dimension
    // Ascending k: k, Dm and Dn raw and scaled, edge cut, full searches, seconds.
    std::vector<visemes::SweepPoint> points;
    std::string settings; // for people
    std::string created; // ISO 8601, UTC
};

class VisemeStore
{
public:
    static const store::ModuleSchema &schema();

    explicit VisemeStore(Project &project);

    // Stores a new version (and makes it the current one when `makeCurrent`, or when it is
    // the first); returns its id. Only id, current and created of `version` are ignored.
    std::int64_t addVersion(const StoredVisemeVersion &version, const visemes::VisemeModel &model,
                            bool makeCurrent = true);
    // In id order (oldest first).
    std::vector<StoredVisemeVersion> versions() const;
    std::optional<StoredVisemeVersion> current() const;
    // Throws dv::Error when there is no such version.
    void setCurrent(std::int64_t id);
    // No version is current afterwards (the undo of the first clustering of a project).
    void clearCurrent();
    // The stored model; a damaged archive is refused with a dv::Error naming the version.
    visemes::VisemeModel load(std::int64_t id) const;
    // Replaces version `id`'s model (and its summary) in one transaction: a curation edit.
    // Its settings, run, k and choice as current stay. Throws dv::Error when there is no
    // such version.
    void replaceModel(std::int64_t id, const visemes::VisemeModel &model);
    void removeVersion(std::int64_t id);

    // Stores a sweep; returns its id. Only id and created of `sweep` are ignored. Throws
    // dv::Error when its points are not in ascending k.
    std::int64_t addSweep(const StoredSweep &sweep);
    // In id order (oldest first), with their points.
    std::vector<StoredSweep> sweeps() const;
    // The newest sweep of discovery run `gestureRun` (0: of any run), or nullopt. A sweep
    // whose stored points are impossible (k not ascending, values not finite) is refused
    // with a dv::Error naming it.
    std::optional<StoredSweep> latestSweep(std::int64_t gestureRun = 0) const;

private:
    Project *mProject;
};

} // namespace dv
