#pragma once
// Viseme models in a project (§4.5): every clustering the user kept, as a version with its
// settings and where it came from (the discovery run and the appearance model whose
// tracks were cut), exactly one of them "current". Module schema "visemes", table
// `viseme_models`; the model itself is its VisemeModel::serialise() archive (kind
// "visemes": versioned, CRC-checked). A version is deleted with the appearance model its
// gestures came from. Re-running discovery adds a version; the user chooses the current one.
//
// The discovery run is kept as a plain number, not a foreign key, because this module
// does not depend on the gestures module (visemes take plain arrays).
//
// Errors come back as dv::Error naming the project file and the version.

#include "dv/store/moduleschema.h"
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
    int visemes = 0; // k
    std::string method; // "metis-kway", "kmeans++", ...
    std::string settings; // for people
    std::string summary; // for people: VisemeModel::briefReport()
    bool current = false;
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
    // The stored model; a damaged archive is refused with a dv::Error naming the version.
    visemes::VisemeModel load(std::int64_t id) const;
    void removeVersion(std::int64_t id);

private:
    Project *mProject;
};

} // namespace dv
