#pragma once
// The visemes facet of a ProjectDocument: the viseme model versions (VisemeStore), the
// current one's model, the sweep of k behind it (the knee plot), and what the Visemes
// editor draws and curates with: the super-features of its discovery run, the
// appearance model whose tracks were cut, and those tracks.
//
// Edits come from undo commands (commands/visemecommands.h) through setAssignment() and
// setCurrentVersion(), which store first and only then change what the facet holds and
// emit modelChanged(). Clustering and discovery run as background jobs (call cluster() or
// discover() inside ProjectDocument::runJob), then jobFinished() re-reads the store.

#include "dv/aam/aammodel.h"
#include "dv/aam/trackstore.h"
#include "dv/core/progress.h"
#include "dv/pipeline/discovery.h"
#include "dv/visemes/visememodel.h"
#include "dv/visemes/visemestore.h"

#include <QObject>
#include <QString>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dv {

class ProjectDocument;

class VisemesFacet : public QObject
{
    Q_OBJECT

public:
    explicit VisemesFacet(ProjectDocument &document);
    ~VisemesFacet() override;

    // The stored versions, oldest first (read once, then kept).
    const std::vector<StoredVisemeVersion> &versions();
    // The current version, or null when there is none.
    const StoredVisemeVersion *current();
    // The current version's model, or null (no version, or refused: see modelError()).
    const visemes::VisemeModel *model();
    // Why the current model cannot be used (a damaged archive), or empty.
    const QString &modelError() const { return mModelError; }
    // The newest stored sweep over the current version's discovery run (with no version,
    // over any run), or null.
    const StoredSweep *sweep();

    // The super-features of the current version's run, one row per gesture of model(),
    // loaded on first use. Throws dv::Error when the run has none any more or they do not
    // describe the model's gestures.
    visemes::FeatureView features();
    // The appearance model whose tracks the current version's gestures were cut from, or
    // null (none, or refused: the error has been reported).
    const aam::AamModel *trackModel();
    // That model's track of the utterance `name` (empty when there is none).
    const std::vector<StoredTrackFrame> &track(const std::string &name);
    // The id of the utterance `name`, or 0.
    std::int64_t utteranceId(const std::string &name) const;

    // ---- for undo commands: each stores first; on failure it reports the error, emits
    // modelChanged (the views go back to what is stored) and returns false.
    // Gives version `version` (the current one or another) this assignment of its gestures.
    bool setAssignment(std::int64_t version, const visemes::VisemeAssignment &assignment);
    // Makes `version` the current one; 0: none.
    bool setCurrentVersion(std::int64_t version);

    // ---- background work, on the calling thread (run it inside ProjectDocument::runJob)
    // Clusters the current version's run (or the newest run) into k visemes and stores the
    // model as a new, current version; returns its id. `method`: that of the sweep.
    std::int64_t cluster(int k, visemes::ClusterMethod method, std::int64_t run, const ProgressCallback &progress);
    // Discovery from the tracks: segment, super-features, a stored sweep, the knee's model.
    pipeline::DiscoverProjectSummary discover(const pipeline::DiscoverProjectOptions &options,
                                              const ProgressCallback &progress);
    // After a job that wrote: drop what was read and tell the views.
    void jobFinished();

    // Forgets everything read (ProjectDocument::reload).
    void reload();

signals:
    // The versions, the choice of current one, or the current model changed.
    void modelChanged();

private:
    void loadVersions();

    ProjectDocument &mDocument;
    bool mVersionsLoaded = false;
    std::vector<StoredVisemeVersion> mVersions;
    std::optional<visemes::VisemeModel> mModel;
    bool mModelLoaded = false;
    QString mModelError;
    std::optional<StoredSweep> mSweep;
    bool mSweepLoaded = false;
    // Super-features of run mFeatureRun (for curation).
    std::int64_t mFeatureRun = 0;
    std::vector<double> mFeatures;
    std::size_t mFeatureDim = 0;
    // The tracking model and its tracks by utterance name.
    std::int64_t mTrackModelId = 0;
    std::unique_ptr<aam::AamModel> mTrackModel;
    std::map<std::string, std::vector<StoredTrackFrame>> mTracks;
};

} // namespace dv
