#pragma once
// Models in a project: AAMs now, and later HMMs, clusterings and rig mappings. Each is a
// row of the table `models` (module schema "models") with its kind, a description for
// people, and its bytes (a versioned, checked archive written by the model's module).
// Other modules' tables refer to models by id (tracks are deleted with their model).

#include "dv/store/moduleschema.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dv {

class Project;

struct StoredModel
{
    std::int64_t id = 0;
    std::string name;
    std::string kind;     // "aam"
    std::string scheme;
    std::string settings; // for people: the build options
    std::string summary;  // for people: what the model holds
    std::string created;  // ISO 8601, UTC
};

class ModelStore
{
public:
    static const store::ModuleSchema &schema();

    explicit ModelStore(Project &project);

    std::int64_t addModel(const StoredModel &model, std::string_view data);
    // In id order (oldest first); all kinds when `kind` is empty.
    std::vector<StoredModel> models(std::string_view kind = {}) const;
    std::optional<StoredModel> newestModel(std::string_view kind) const;
    // The model's bytes. Throws when there is no such model.
    std::string modelData(std::int64_t id) const;
    void removeModel(std::int64_t id);
    int count(std::string_view kind = {}) const;

private:
    Project *mProject;
};

} // namespace dv
