#pragma once
// ProjectDocument: an open project as the studio sees it. It owns the engine's Project,
// the document's undo stack, the utterances loaded so far and the selection.
//
// Edits go through undo commands, which call the set...() methods here; each of those
// writes to the project file first (one transaction) and only then changes the document
// and emits the matching signal, so what the views show is always what is stored.

#include "dv/aam/landmarkstore.h"
#include "dv/aam/trackstore.h"
#include "dv/core/utterance.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/pipeline/projectreport.h"
#include "dv/store/project.h"

#include "dialogs/backgroundtask.h"
#include "document/labelselection.h"

#include <QObject>
#include <QString>

#include <functional>
#include <map>
#include <optional>
#include <memory>
#include <string_view>
#include <vector>

class QUndoStack;

namespace dv {

struct ImportSource;
struct ImportOptions;
struct ImportSummary;

class ProjectDocument : public QObject
{
    Q_OBJECT

public:
    // Open or create; on failure returns null and sets *error (the file is untouched).
    static std::unique_ptr<ProjectDocument> open(const QString &path, QString *error);
    static std::unique_ptr<ProjectDocument> create(const QString &path, QString *error);
    ~ProjectDocument() override;

    QString path() const;
    QString displayName() const;
    Project &project() { return *mProject; }
    QUndoStack *undoStack() const { return mUndoStack; }

    // ---- utterances
    const std::vector<UtteranceSummary> &utterances() const { return mSummaries; }
    // Annotated, tracked and flagged frames of an utterance (zero when none).
    pipeline::UtteranceProgress progress(std::int64_t id) const;
    // Loads (once) and returns the utterance; null if there is no such id.
    const Utterance *utterance(std::int64_t id);
    // Re-reads the list from the project (after an import).
    void reloadUtterances();

    std::int64_t currentUtterance() const { return mCurrent; }
    void setCurrentUtterance(std::int64_t id);

    // ---- editing (called by undo commands)
    // Stores `tier` as tier `index` of utterance `id`. On failure emits errorOccurred,
    // changes nothing and returns false.
    bool setTier(std::int64_t id, int index, const Tier &tier);

    // ---- landmarks (called by undo commands; each writes to the project first)
    const std::vector<LandmarkAnnotation> &landmarks(std::int64_t utterance);
    const LandmarkAnnotation *landmarks(std::int64_t utterance, std::int64_t frame);
    // Stores the frame's annotation, or removes it when `points` is empty.
    bool setLandmarks(std::int64_t utterance, std::int64_t frame, const Shape2d &points, const std::string &source);

    // ---- the appearance model and tracks (the project's newest model)
    const pipeline::ProjectModel *model();
    // Why the newest stored model cannot be used (damaged, or built by another version),
    // or empty. Set by model(); such a model is refused, never used.
    const QString &modelError() const { return mModelError; }
    // Builds a model from every annotation (on the calling thread; see runInBackground).
    pipeline::ProjectModel buildModel(const aam::AamBuildOptions &options, const ProgressCallback &progress);
    // Tracks utterances (empty: all) with the model; stores the tracks (calling thread).
    aam::TrackSummary trackUtterances(const std::vector<std::int64_t> &utterances, const ProgressCallback &progress);
    // After a build or tracking on another thread: reload and tell the views.
    void modelsChanged();
    // The newest model's track of an utterance (empty when not tracked).
    const std::vector<StoredTrackFrame> &track(std::int64_t utterance);

    // ---- background jobs (one at a time)
    // Runs `work` on a worker thread while a progress dialog offers Cancel (see
    // runInBackground). From the first moment until the job ends the document is busy:
    // every edit, undo and redo is refused with a message naming the job (the editors also
    // disable their edit actions on busyChanged), so nothing the user does can interleave
    // with the job's writes. Reads stay safe meanwhile: the project's connection is
    // serialised. A second job while one runs is refused (TaskResult::Failed).
    TaskResult runJob(QWidget *parent, const QString &label, const std::function<void(const ProgressCallback &)> &work,
                      QString *error);
    bool isBusy() const { return !mJob.isEmpty(); }
    // The running job's label, or empty.
    const QString &runningJob() const { return mJob; }

    // ---- selection
    const LabelSelection &selection() const { return mSelection; }
    void setSelection(const LabelSelection &selection);

    // Runs an import on this project (called by the import dialog's worker; the document
    // must not be used by anything else meanwhile), then reloads the utterance list.
    ImportSummary importSources(const std::vector<ImportSource> &sources, const ImportOptions &options,
                                const std::function<bool(double, std::string_view)> &progress);

signals:
    void busyChanged(bool busy);
    void utterancesChanged();
    void currentUtteranceChanged(std::int64_t id);
    void tierChanged(std::int64_t id, int tierIndex);
    void selectionChanged();
    void errorOccurred(const QString &message);
    void landmarksChanged(std::int64_t utterance, std::int64_t frame);
    void modelChanged();
    void tracksChanged();

private:
    explicit ProjectDocument(std::unique_ptr<Project> project);
    LabelSelection defaultSelection(std::int64_t id);
    // True, after telling the user why, when a job is running.
    bool refuseWhileBusy();

    std::unique_ptr<Project> mProject;
    QUndoStack *mUndoStack;
    std::vector<UtteranceSummary> mSummaries;
    std::map<std::int64_t, pipeline::UtteranceProgress> mProgress;
    std::map<std::int64_t, Utterance> mLoaded;
    std::int64_t mCurrent = 0;
    LabelSelection mSelection;
    std::map<std::int64_t, std::vector<LandmarkAnnotation>> mLandmarks;
    std::optional<pipeline::ProjectModel> mModel;
    bool mModelLoaded = false;
    QString mModelError;
    QString mJob;
    std::map<std::int64_t, std::vector<StoredTrackFrame>> mTracks;
};

} // namespace dv
