#pragma once
// The tables of one engine module in the project file, and how they grow.
//
// Each module that stores something (the corpus, models, landmarks, tracks, and later
// gestures, visemes, rigs and curves) declares one ModuleSchema next to its store and
// asks the Project to bring it up to date (Project::ensureSchema) before it reads or
// writes. The project records each module's version in its `modules` table, so modules
// grow independently and a new module needs no change to the Project.

#include <string_view>
#include <vector>

namespace dv::store {

struct ModuleSchema
{
    // Unique within a project: "corpus", "models", "landmarks", "tracks", ...
    std::string_view name;
    // Migration i takes the module's tables from version i to i + 1 (0 = absent). Never
    // edit a released migration; append a new one.
    std::vector<std::string_view> migrations;
    // Schemas whose tables these refer to (foreign keys); they are brought up first.
    std::vector<const ModuleSchema *> dependsOn;

    int version() const { return int(migrations.size()); }
};

} // namespace dv::store
