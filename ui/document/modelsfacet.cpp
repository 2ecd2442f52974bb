#include "modelsfacet.h"

#include "document/projectdocument.h"
#include "dv/core/error.h"
#include "dv/plugin/qtconvert.h"

namespace dv {

ModelsFacet::ModelsFacet(ProjectDocument &document)
    : mDocument(document)
{
}

const pipeline::ProjectModel *ModelsFacet::model()
{
    if (!mModelLoaded) {
        mModelLoaded = true;
        mModelError.clear();
        try {
            mModel = pipeline::loadNewestModel(mDocument.project());
        } catch (const Error &e) {
            mModelError = toQString(e.what());
            mDocument.reportError(mModelError);
        }
    }
    return mModel ? &*mModel : nullptr;
}

pipeline::ProjectModel ModelsFacet::buildModel(const aam::AamBuildOptions &options, const ProgressCallback &progress)
{
    return pipeline::buildProjectModel(mDocument.project(), options, progress);
}

aam::TrackSummary ModelsFacet::trackUtterances(const std::vector<std::int64_t> &utterances,
                                              const ProgressCallback &progress)
{
    const pipeline::ProjectModel *m = model();
    if (!m)
        throw Error("the project has no appearance model yet: build one in the model editor");
    return pipeline::trackProject(mDocument.project(), *m, utterances, {}, progress);
}

void ModelsFacet::reload()
{
    mModelLoaded = false;
    mModel.reset();
    mModelError.clear();
    mTracks.clear();
}

void ModelsFacet::modelsChanged()
{
    reload();
    mDocument.reloadProgress();
    emit modelChanged();
    emit tracksChanged();
}

const std::vector<StoredTrackFrame> &ModelsFacet::track(std::int64_t utterance)
{
    auto it = mTracks.find(utterance);
    if (it == mTracks.end()) {
        std::vector<StoredTrackFrame> t;
        if (const pipeline::ProjectModel *m = model()) {
            try {
                t = TrackStore(mDocument.project()).track(utterance, m->id);
            } catch (const Error &e) {
                mDocument.reportError(toQString(e.what()));
            }
        }
        it = mTracks.emplace(utterance, std::move(t)).first;
    }
    return it->second;
}

} // namespace dv
