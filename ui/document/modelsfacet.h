#pragma once
// The models facet of a ProjectDocument: the project's newest appearance model and the
// utterances' tracks with it.

#include "dv/aam/trackstore.h"
#include "dv/core/progress.h"
#include "dv/pipeline/aamworkflow.h"

#include <QObject>
#include <QString>

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace dv {

class ProjectDocument;

class ModelsFacet : public QObject
{
    Q_OBJECT

public:
    explicit ModelsFacet(ProjectDocument &document);

    // The newest model, or null (none, or refused: see modelError).
    const pipeline::ProjectModel *model();
    // Why the newest stored model cannot be used (damaged, or built by another version),
    // or empty. Set by model(); such a model is refused, never used.
    const QString &modelError() const { return mModelError; }
    // Builds a model from every annotation (on the calling thread: run it as a job).
    pipeline::ProjectModel buildModel(const aam::AamBuildOptions &options, const ProgressCallback &progress);
    // Tracks utterances (empty: all) with the model; stores the tracks (calling thread).
    aam::TrackSummary trackUtterances(const std::vector<std::int64_t> &utterances, const ProgressCallback &progress);
    // After a build or tracking: reload and tell the views.
    void modelsChanged();
    // The newest model's track of an utterance (empty when not tracked).
    const std::vector<StoredTrackFrame> &track(std::int64_t utterance);
    // Forgets what was loaded (ProjectDocument::reload).
    void reload();

signals:
    void modelChanged();
    void tracksChanged();

private:
    ProjectDocument &mDocument;
    std::optional<pipeline::ProjectModel> mModel;
    bool mModelLoaded = false;
    QString mModelError;
    std::map<std::int64_t, std::vector<StoredTrackFrame>> mTracks;
};

} // namespace dv
