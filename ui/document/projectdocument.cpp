#include "projectdocument.h"

#include "dv/aam/landmarkstore.h"
#include "dv/aam/trackstore.h"
#include "dv/core/error.h"
#include "dv/core/phoneset.h"
#include "dv/plugin/qtconvert.h"
#include "dv/store/corpusstore.h"
#include "dv/store/importer.h"
#include "dv/store/project.h"

#include <QFileInfo>
#include <QUndoStack>

namespace dv {

ProjectDocument::ProjectDocument(std::unique_ptr<Project> project)
    : mProject(std::move(project))
    , mUndoStack(new QUndoStack(this))
{
    reloadUtterances();
}

ProjectDocument::~ProjectDocument() = default;

std::unique_ptr<ProjectDocument> ProjectDocument::open(const QString &path, QString *error)
{
    try {
        return std::unique_ptr<ProjectDocument>(new ProjectDocument(Project::open(toPath(path))));
    } catch (const Error &e) {
        *error = toQString(e.what());
        return nullptr;
    }
}

std::unique_ptr<ProjectDocument> ProjectDocument::create(const QString &path, QString *error)
{
    try {
        return std::unique_ptr<ProjectDocument>(new ProjectDocument(Project::create(toPath(path))));
    } catch (const Error &e) {
        *error = toQString(e.what());
        return nullptr;
    }
}

QString ProjectDocument::path() const
{
    return toQString(mProject->path());
}

QString ProjectDocument::displayName() const
{
    return QFileInfo(path()).fileName();
}

const Utterance *ProjectDocument::utterance(std::int64_t id)
{
    auto it = mLoaded.find(id);
    if (it != mLoaded.end())
        return &it->second;
    try {
        auto [pos, inserted] = mLoaded.emplace(id, dv::CorpusStore(*mProject).loadUtterance(id));
        return &pos->second;
    } catch (const Error &e) {
        emit errorOccurred(toQString(e.what()));
        return nullptr;
    }
}

pipeline::UtteranceProgress ProjectDocument::progress(std::int64_t id) const
{
    const auto it = mProgress.find(id);
    return it == mProgress.end() ? pipeline::UtteranceProgress{} : it->second;
}

void ProjectDocument::reloadUtterances()
{
    try {
        mSummaries = dv::CorpusStore(*mProject).utterances();
        mProgress = pipeline::utteranceProgress(*mProject);
    } catch (const Error &e) {
        emit errorOccurred(toQString(e.what()));
    }
    mLoaded.clear();
    mLandmarks.clear();
    mTracks.clear();
    bool currentExists = false;
    for (const UtteranceSummary &s : mSummaries)
        currentExists |= s.id == mCurrent;
    if (!currentExists)
        mCurrent = mSummaries.empty() ? 0 : mSummaries.front().id;
    mSelection = defaultSelection(mCurrent);
    emit utterancesChanged();
    emit currentUtteranceChanged(mCurrent);
    emit selectionChanged();
}

LabelSelection ProjectDocument::defaultSelection(std::int64_t id)
{
    LabelSelection sel;
    if (const Utterance *u = id ? utterance(id) : nullptr) {
        if (u->tiers.phonesTier() >= 0)
            sel.tier = u->tiers.phonesTier();
        else if (!u->tiers.tiers.empty())
            sel.tier = 0;
    }
    return sel;
}

void ProjectDocument::setCurrentUtterance(std::int64_t id)
{
    if (id == mCurrent)
        return;
    mCurrent = id;
    mSelection = defaultSelection(id);
    emit currentUtteranceChanged(id);
    emit selectionChanged();
}

bool ProjectDocument::refuseWhileBusy()
{
    if (!isBusy())
        return false;
    emit errorOccurred(tr("%1 is running: wait for it to finish, or cancel it, before editing.").arg(mJob));
    return true;
}

TaskResult ProjectDocument::runJob(QWidget *parent, const QString &label,
                                   const std::function<void(const ProgressCallback &)> &work, QString *error)
{
    if (isBusy()) {
        if (error)
            *error = tr("%1 is running already.").arg(mJob);
        return TaskResult::Failed;
    }
    mJob = label;
    while (mJob.endsWith(QLatin1Char('.')))
        mJob.chop(1);
    // Busy from the first moment, before the progress dialog shows (after 200 ms).
    const bool undoWasActive = mUndoStack->isActive();
    mUndoStack->setActive(false);
    emit busyChanged(true);
    const TaskResult result = runInBackground(parent, label, work, error);
    mJob.clear();
    mUndoStack->setActive(undoWasActive);
    emit busyChanged(false);
    return result;
}

bool ProjectDocument::setTier(std::int64_t id, int index, const Tier &tier)
{
    if (refuseWhileBusy()) {
        emit tierChanged(id, index);
        return false;
    }
    Utterance *u = nullptr;
    if (const Utterance *loaded = utterance(id))
        u = &mLoaded.at(loaded->id);
    if (!u || index < 0 || index >= int(u->tiers.tiers.size()))
        return false;
    try {
        dv::CorpusStore(*mProject).setTier(id, index, tier);
    } catch (const Error &e) {
        emit errorOccurred(toQString(e.what()));
        emit tierChanged(id, index);
        return false;
    }
    u->tiers.tiers[std::size_t(index)] = tier;
    // Keep the corpus table's counts current.
    for (UtteranceSummary &s : mSummaries) {
        if (s.id != id)
            continue;
        const int phones = u->tiers.phonesTier();
        const int words = u->tiers.wordsTier();
        auto count = [&](int t) {
            int n = 0;
            if (t < 0)
                return 0;
            for (const Interval &iv : u->tiers.tiers[std::size_t(t)].intervals)
                n += !iv.label.empty() && !PhoneSet::timit().isSilence(iv.label);
            return n;
        };
        s.phoneCount = count(phones);
        s.wordCount = count(words);
    }
    // A selection pointing past the edited tier's end would dangle.
    if (mSelection.tier == index) {
        if (mSelection.interval >= tier.size())
            mSelection.interval = tier.size() - 1;
        if (mSelection.boundary > tier.boundaryCount())
            mSelection.boundary = 0;
    }
    emit tierChanged(id, index);
    return true;
}

const std::vector<LandmarkAnnotation> &ProjectDocument::landmarks(std::int64_t utterance)
{
    auto it = mLandmarks.find(utterance);
    if (it == mLandmarks.end()) {
        std::vector<LandmarkAnnotation> loaded;
        try {
            loaded = dv::LandmarkStore(*mProject).landmarks(utterance);
        } catch (const Error &e) {
            emit errorOccurred(toQString(e.what()));
        }
        it = mLandmarks.emplace(utterance, std::move(loaded)).first;
    }
    return it->second;
}

const LandmarkAnnotation *ProjectDocument::landmarks(std::int64_t utterance, std::int64_t frame)
{
    for (const LandmarkAnnotation &a : landmarks(utterance)) {
        if (a.frame == frame)
            return &a;
    }
    return nullptr;
}

bool ProjectDocument::setLandmarks(std::int64_t utterance, std::int64_t frame, const Shape2d &points,
                                   const std::string &source)
{
    // A refused or failed write: the views go back to what is stored.
    if (refuseWhileBusy()) {
        emit landmarksChanged(utterance, frame);
        return false;
    }
    std::vector<LandmarkAnnotation> &list = const_cast<std::vector<LandmarkAnnotation> &>(landmarks(utterance));
    try {
        if (points.empty())
            dv::LandmarkStore(*mProject).removeLandmarks(utterance, frame);
        else
            dv::LandmarkStore(*mProject).setLandmarks(utterance, {frame, "lips-and-jaw-34", points, source});
    } catch (const Error &e) {
        emit errorOccurred(toQString(e.what()));
        emit landmarksChanged(utterance, frame);
        return false;
    }
    auto it = std::find_if(list.begin(), list.end(), [&](const LandmarkAnnotation &a) { return a.frame == frame; });
    if (points.empty()) {
        if (it != list.end())
            list.erase(it);
    } else if (it != list.end()) {
        it->points = points;
        it->source = source;
    } else {
        list.push_back({frame, "lips-and-jaw-34", points, source});
        std::sort(list.begin(), list.end(), [](const auto &a, const auto &b) { return a.frame < b.frame; });
    }
    mProgress[utterance].annotatedFrames = int(list.size());
    emit landmarksChanged(utterance, frame);
    return true;
}

const pipeline::ProjectModel *ProjectDocument::model()
{
    if (!mModelLoaded) {
        mModelLoaded = true;
        mModelError.clear();
        try {
            mModel = pipeline::loadNewestModel(*mProject);
        } catch (const Error &e) {
            mModelError = toQString(e.what());
            emit errorOccurred(mModelError);
        }
    }
    return mModel ? &*mModel : nullptr;
}

pipeline::ProjectModel ProjectDocument::buildModel(const aam::AamBuildOptions &options, const ProgressCallback &progress)
{
    return pipeline::buildProjectModel(*mProject, options, progress);
}

aam::TrackSummary ProjectDocument::trackUtterances(const std::vector<std::int64_t> &utterances,
                                                  const ProgressCallback &progress)
{
    const pipeline::ProjectModel *m = model();
    if (!m)
        throw Error("the project has no appearance model yet: build one in the model editor");
    return pipeline::trackProject(*mProject, *m, utterances, {}, progress);
}

void ProjectDocument::modelsChanged()
{
    mModelLoaded = false;
    mModel.reset();
    mTracks.clear();
    try {
        mProgress = pipeline::utteranceProgress(*mProject);
    } catch (const Error &e) {
        emit errorOccurred(toQString(e.what()));
    }
    emit modelChanged();
    emit tracksChanged();
}

const std::vector<StoredTrackFrame> &ProjectDocument::track(std::int64_t utterance)
{
    auto it = mTracks.find(utterance);
    if (it == mTracks.end()) {
        std::vector<StoredTrackFrame> t;
        if (const pipeline::ProjectModel *m = model()) {
            try {
                t = dv::TrackStore(*mProject).track(utterance, m->id);
            } catch (const Error &e) {
                emit errorOccurred(toQString(e.what()));
            }
        }
        it = mTracks.emplace(utterance, std::move(t)).first;
    }
    return it->second;
}

void ProjectDocument::setSelection(const LabelSelection &selection)
{
    if (selection == mSelection)
        return;
    mSelection = selection;
    emit selectionChanged();
}

ImportSummary ProjectDocument::importSources(const std::vector<ImportSource> &sources, const ImportOptions &options,
                                             const std::function<bool(double, std::string_view)> &progress)
{
    return dv::importSources(*mProject, sources, options, progress);
}

} // namespace dv
