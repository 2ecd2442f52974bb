#pragma once
// The corpus in a project: utterances (media, properties) and their label tiers. The
// store owns the tables `utterances`, `tiers`, `intervals` and `points` (module schema
// "corpus"); other modules' tables refer to utterances by id and are deleted with them.
//
// Errors come back as dv::Error naming the project file.

#include "dv/core/utterance.h"
#include "dv/store/moduleschema.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dv {

class Project;

// What the whole corpus holds, counted in one pass.
struct CorpusSummary
{
    std::string path; // the project file
    int schemaVersion = 0;
    int utterances = 0;
    int withVideo = 0;
    int synthetic = 0;
    double totalDuration = 0.0; // seconds
    std::int64_t totalFrames = 0;
    int phones = 0; // non-silent phone intervals over all utterances
    int words = 0;
    std::vector<std::string> frameRates; // distinct, as "25 fps", "29.97 fps"

    // A few lines for people: "12 utterances, 41.2 s", "12 with video, 1234 frames at 25 fps", ...
    std::string briefReport() const;
};

class CorpusStore
{
public:
    static const store::ModuleSchema &schema();

    // Brings the corpus tables up to date (see Project::ensureSchema). The project must
    // outlive the store.
    explicit CorpusStore(Project &project);

    // Every utterance, without tiers, in id order: one query for the properties and one
    // pass over the labels for the phone and word counts.
    std::vector<UtteranceSummary> utterances() const;
    // One utterance's summary (its own rows only, no corpus scan); nullopt when absent.
    std::optional<UtteranceSummary> utteranceSummary(std::int64_t id) const;
    std::optional<std::int64_t> findUtterance(std::string_view name) const;
    // Everything, tiers included. Throws when there is no such utterance.
    Utterance loadUtterance(std::int64_t id) const;
    // Stores a new utterance with its tiers in one transaction; returns its id. The name
    // must not be taken.
    std::int64_t addUtterance(const Utterance &utterance);
    // Replaces the utterance `id` (media, properties, tiers) in one transaction.
    void replaceUtterance(std::int64_t id, const Utterance &utterance);
    // Removes the utterance and, through foreign keys, every module's rows about it.
    void removeUtterance(std::int64_t id);

    // Replaces tier `index` of utterance `id` (an existing index, or the tier count to
    // append). Only the rows that differ are written (see the implementation).
    void setTier(std::int64_t id, int index, const Tier &tier);
    // Replaces all tiers of the utterance.
    void setTiers(std::int64_t id, const TierSet &tiers);

    CorpusSummary summary() const;

private:
    Project *mProject;
};

} // namespace dv
