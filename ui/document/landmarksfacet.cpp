#include "landmarksfacet.h"

#include "document/projectdocument.h"
#include "dv/core/error.h"
#include "dv/plugin/qtconvert.h"

#include <algorithm>

namespace dv {

namespace {
// The landmark scheme of every annotation the studio makes (DESIGN.md: 34 lip and jaw points).
const char *const kScheme = "lips-and-jaw-34";
} // namespace

LandmarksFacet::LandmarksFacet(ProjectDocument &document)
    : mDocument(document)
{
}

const std::vector<LandmarkAnnotation> &LandmarksFacet::annotations(std::int64_t utterance)
{
    auto it = mLandmarks.find(utterance);
    if (it == mLandmarks.end()) {
        std::vector<LandmarkAnnotation> loaded;
        try {
            loaded = LandmarkStore(mDocument.project()).landmarks(utterance);
        } catch (const Error &e) {
            mDocument.reportError(toQString(e.what()));
        }
        it = mLandmarks.emplace(utterance, std::move(loaded)).first;
    }
    return it->second;
}

const LandmarkAnnotation *LandmarksFacet::annotation(std::int64_t utterance, std::int64_t frame)
{
    for (const LandmarkAnnotation &a : annotations(utterance)) {
        if (a.frame == frame)
            return &a;
    }
    return nullptr;
}

bool LandmarksFacet::setLandmarks(std::int64_t utterance, std::int64_t frame, const Shape2d &points,
                                  const std::string &source)
{
    // A refused or failed write: the views go back to what is stored.
    if (mDocument.refuseWhileBusy()) {
        emit landmarksChanged(utterance, frame);
        return false;
    }
    annotations(utterance); // loaded, so that the list below is the stored one
    std::vector<LandmarkAnnotation> &list = mLandmarks.at(utterance);
    try {
        if (points.empty())
            LandmarkStore(mDocument.project()).removeLandmarks(utterance, frame);
        else
            LandmarkStore(mDocument.project()).setLandmarks(utterance, {frame, kScheme, points, source});
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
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
        list.push_back({frame, kScheme, points, source});
        std::sort(list.begin(), list.end(), [](const auto &a, const auto &b) { return a.frame < b.frame; });
    }
    mDocument.setAnnotatedFrames(utterance, int(list.size()));
    emit landmarksChanged(utterance, frame);
    return true;
}

} // namespace dv
