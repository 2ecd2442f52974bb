#pragma once
// A DV Studio project: one SQLite file (.dvproj) in WAL mode that references media by
// path relative to itself and holds the utterances, their tiers and the project settings
// (later also landmarks, models, tracks, gestures, clusterings, rigs and curves).
//
// Every write is one transaction, so a crash at any moment loses at most the write in
// flight. Only one process may have a project open for writing: opening it read-write
// takes an exclusive advisory lock on the file for the lifetime of the Project, and a
// second writer is refused with a dv::Error that says who holds it. Readers never block.
//
// Errors come back as dv::Error naming the project file. A Project is not thread-safe:
// use it from one thread at a time.

#include "dv/core/geometry.h"
#include "dv/core/utterance.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dv {

struct LandmarkAnnotation
{
    std::int64_t frame = 0;
    std::string scheme;
    Shape2d points;     // image pixels
    std::string source; // "manual", "ground truth", "fitted", "imported"
};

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

enum class OpenMode { ReadOnly, ReadWrite };

struct ProjectSummary
{
    std::string path;
    int schemaVersion = 0;
    int utterances = 0;
    int withVideo = 0;
    int synthetic = 0;
    double totalDuration = 0.0; // seconds
    std::int64_t totalFrames = 0;
    int phones = 0; // non-silent phone intervals over all utterances
    int words = 0;
    std::vector<std::string> frameRates; // distinct, as "25 fps", "29.97 fps"
    int annotatedFrames = 0;
    int trackedFrames = 0; // with the newest appearance model
    int flaggedFrames = 0;
    int models = 0;

    // A few lines for people: "12 utterances, 41.2 s, 1234 frames at 25 fps, ...".
    std::string briefReport() const;
};

class Project
{
public:
    // Creates a new project file. Refuses to overwrite an existing file.
    static std::unique_ptr<Project> create(const std::filesystem::path &path);
    // Opens an existing project. Older schemas are migrated (read-write only) inside one
    // transaction; a file that fails to open or migrate is left untouched.
    static std::unique_ptr<Project> open(const std::filesystem::path &path, OpenMode mode = OpenMode::ReadWrite);

    ~Project();
    Project(const Project &) = delete;
    Project &operator=(const Project &) = delete;

    const std::filesystem::path &path() const;
    std::filesystem::path folder() const;
    bool isReadOnly() const;
    int schemaVersion() const;
    static int currentSchemaVersion();

    // ---- utterances
    std::vector<UtteranceSummary> utterances() const;
    std::optional<UtteranceSummary> utteranceSummary(std::int64_t id) const;
    std::optional<std::int64_t> findUtterance(std::string_view name) const;
    // Everything, tiers included. Throws when there is no such utterance.
    Utterance loadUtterance(std::int64_t id) const;
    // Stores a new utterance with its tiers in one transaction; returns its id. The name
    // must not be taken.
    std::int64_t addUtterance(const Utterance &utterance);
    // Replaces the utterance `id` (media, properties, tiers) in one transaction.
    void replaceUtterance(std::int64_t id, const Utterance &utterance);
    void removeUtterance(std::int64_t id);

    // ---- tiers
    // Replaces tier `index` of utterance `id` (an existing index, or size() to append).
    void setTier(std::int64_t id, int index, const Tier &tier);
    // Replaces all tiers of the utterance.
    void setTiers(std::int64_t id, const TierSet &tiers);

    // ---- landmark annotations (one per utterance and frame)
    void setLandmarks(std::int64_t utterance, const LandmarkAnnotation &annotation);
    // Many at once, in one transaction.
    void setLandmarks(std::int64_t utterance, const std::vector<LandmarkAnnotation> &annotations);
    void removeLandmarks(std::int64_t utterance, std::int64_t frame);
    std::vector<LandmarkAnnotation> landmarks(std::int64_t utterance) const;
    std::optional<LandmarkAnnotation> landmarks(std::int64_t utterance, std::int64_t frame) const;
    int landmarkCount() const; // over the project

    // ---- models (the AAM; later the viseme model)
    std::int64_t addModel(const StoredModel &model, std::string_view data);
    std::vector<StoredModel> models(std::string_view kind = {}) const;
    std::optional<StoredModel> newestModel(std::string_view kind) const;
    std::string modelData(std::int64_t id) const;
    void removeModel(std::int64_t id);

    // ---- tracks (per utterance and model; a track replaces the previous one)
    void setTrack(std::int64_t utterance, std::int64_t model, const std::vector<StoredTrackFrame> &frames);
    std::vector<StoredTrackFrame> track(std::int64_t utterance, std::int64_t model) const;

    // ---- settings (key/value, for the project's own preferences)
    std::optional<std::string> setting(std::string_view key) const;
    void setSetting(std::string_view key, std::string_view value);

    ProjectSummary summary() const;
    // "ok", or what SQLite's integrity check found.
    std::string integrityCheck() const;

    // Paths as stored: relative to the project folder (portable when the folder moves),
    // absolute otherwise. fromStoredPath() makes them absolute again.
    std::string toStoredPath(const std::string &absolutePath) const;
    std::string fromStoredPath(const std::string &storedPath) const;

private:
    struct Impl;
    explicit Project(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> d;
};

} // namespace dv
