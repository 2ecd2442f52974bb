#include "visemesfacet.h"

#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/core/error.h"
#include "dv/plugin/qtconvert.h"
#include "dv/store/modelstore.h"

namespace dv {

VisemesFacet::VisemesFacet(ProjectDocument &document)
    : mDocument(document)
{ }

VisemesFacet::~VisemesFacet() = default;

void VisemesFacet::reload()
{
    mVersionsLoaded = false;
    mVersions.clear();
    mModel.reset();
    mModelLoaded = false;
    mModelError.clear();
    mSweep.reset();
    mSweepLoaded = false;
    // The super-features, the tracking model and its tracks go too: an import or tracking
    // again may have changed them.
    mFeatureRun = 0;
    mFeatures.clear();
    mFeatureDim = 0;
    mTrackModelId = 0;
    mTrackModel.reset();
    mTracks.clear();
}

void VisemesFacet::loadVersions()
{
    if (mVersionsLoaded)
        return;
    mVersionsLoaded = true;
    try {
        mVersions = VisemeStore(mDocument.project()).versions();
    } catch (const Error &e) {
        mVersions.clear();
        mDocument.reportError(toQString(e.what()));
    }
}

const std::vector<StoredVisemeVersion> &VisemesFacet::versions()
{
    loadVersions();
    return mVersions;
}

const StoredVisemeVersion *VisemesFacet::current()
{
    for (const StoredVisemeVersion &v : versions())
        if (v.current)
            return &v;
    return nullptr;
}

const visemes::VisemeModel *VisemesFacet::model()
{
    if (!mModelLoaded) {
        mModelLoaded = true;
        mModelError.clear();
        if (const StoredVisemeVersion *v = current()) {
            try {
                mModel = VisemeStore(mDocument.project()).load(v->id);
            } catch (const Error &e) {
                mModelError = toQString(e.what());
                mDocument.reportError(mModelError);
            }
        }
    }
    return mModel ? &*mModel : nullptr;
}

const StoredSweep *VisemesFacet::sweep()
{
    if (!mSweepLoaded) {
        mSweepLoaded = true;
        const StoredVisemeVersion *v = current();
        try {
            mSweep = VisemeStore(mDocument.project()).latestSweep(v ? v->gestureRun : 0);
        } catch (const Error &e) {
            mDocument.reportError(toQString(e.what()));
        }
    }
    return mSweep ? &*mSweep : nullptr;
}

visemes::FeatureView VisemesFacet::features()
{
    const StoredVisemeVersion *v = current();
    const visemes::VisemeModel *m = model();
    if (!v || !m)
        throw Error("there is no viseme model to edit");
    if (mFeatureRun != v->gestureRun || mFeatures.empty()) {
        pipeline::DiscoveryData d = pipeline::loadDiscoveryData(mDocument.project(), v->gestureRun);
        // The rows must be the model's gestures, in its order: clusterProject made the
        // model from this very list.
        bool same = d.gestures.size() == m->gestureCount();
        for (std::size_t i = 0; same && i < d.gestures.size(); ++i) {
            const visemes::GestureInfo &a = d.gestures[i], &b = m->gesture(i);
            same = a.utterance == b.utterance && a.firstFrame == b.firstFrame && a.endFrame == b.endFrame;
        }
        if (!same)
            throw Error("the super-features of discovery run " + std::to_string(v->gestureRun)
                        + " no longer describe the gestures of viseme model version " + std::to_string(v->id));
        mFeatures = std::move(d.features);
        mFeatureDim = d.dim;
        mFeatureRun = v->gestureRun;
    }
    return {mFeatures.data(), m->gestureCount(), mFeatureDim};
}

const aam::AamModel *VisemesFacet::trackModel()
{
    const StoredVisemeVersion *v = current();
    if (!v)
        return nullptr;
    if (mTrackModelId != v->trackModel) {
        mTrackModelId = v->trackModel;
        mTrackModel.reset();
        mTracks.clear();
        try {
            mTrackModel = std::make_unique<aam::AamModel>(
                aam::AamModel::deserialize(ModelStore(mDocument.project()).modelData(v->trackModel)));
        } catch (const Error &e) {
            mDocument.reportError(
                tr("The appearance model %1 cannot draw the visemes: %2").arg(v->trackModel).arg(toQString(e.what())));
        }
    }
    return mTrackModel.get();
}

std::int64_t VisemesFacet::utteranceId(const std::string &name) const
{
    for (const UtteranceSummary &u : mDocument.labels().utterances())
        if (u.name == name)
            return u.id;
    return 0;
}

const std::vector<StoredTrackFrame> &VisemesFacet::track(const std::string &name)
{
    trackModel(); // the tracks belong to it; a change of model drops them
    auto it = mTracks.find(name);
    if (it == mTracks.end()) {
        std::vector<StoredTrackFrame> t;
        const std::int64_t id = utteranceId(name);
        if (id && mTrackModelId) {
            try {
                t = TrackStore(mDocument.project()).track(id, mTrackModelId);
            } catch (const Error &e) {
                mDocument.reportError(toQString(e.what()));
            }
        }
        it = mTracks.emplace(name, std::move(t)).first;
    }
    return it->second;
}

bool VisemesFacet::setAssignment(std::int64_t version, const visemes::VisemeAssignment &assignment)
{
    if (mDocument.refuseWhileBusy()) {
        emit modelChanged();
        return false;
    }
    const StoredVisemeVersion *cur = current();
    const bool isCurrent = cur && cur->id == version;
    try {
        VisemeStore store(mDocument.project());
        const visemes::VisemeModel base = isCurrent && model() ? *model() : store.load(version);
        visemes::VisemeModel edited = base.withAssignment(assignment);
        store.replaceModel(version, edited);
        if (isCurrent) {
            mModel = std::move(edited);
            mModelLoaded = true;
            mModelError.clear();
        }
        // The summaries in the version list changed.
        mVersionsLoaded = false;
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
        emit modelChanged();
        return false;
    }
    emit modelChanged();
    return true;
}

bool VisemesFacet::setCurrentVersion(std::int64_t version)
{
    if (mDocument.refuseWhileBusy()) {
        emit modelChanged();
        return false;
    }
    try {
        VisemeStore store(mDocument.project());
        if (version == 0)
            store.clearCurrent();
        else
            store.setCurrent(version);
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
        emit modelChanged();
        return false;
    }
    reload();
    emit modelChanged();
    return true;
}

std::int64_t VisemesFacet::cluster(int k, visemes::ClusterMethod method, std::int64_t run,
                                   const ProgressCallback &progress)
{
    pipeline::ClusterProjectOptions o;
    o.method = method;
    o.run = run;
    o.store = true;
    return pipeline::clusterProject(mDocument.project(), k, o, progress).visemeVersion;
}

pipeline::DiscoverProjectSummary VisemesFacet::discover(const pipeline::DiscoverProjectOptions &options,
                                                        const ProgressCallback &progress)
{
    return pipeline::discoverProject(mDocument.project(), options, progress);
}

void VisemesFacet::jobFinished()
{
    reload();
    emit modelChanged();
}

} // namespace dv
