#include "gesturesfacet.h"

#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/aam/trackstore.h"
#include "dv/core/error.h"
#include "dv/gestures/segmentation.h"
#include "dv/plugin/qtconvert.h"

#include <algorithm>

namespace dv {

GesturesFacet::GesturesFacet(ProjectDocument &document)
    : mDocument(document)
{
    // The phones a gesture lists follow the phones tier as it is edited.
    connect(&document.labels(), &LabelsFacet::tierChanged, this, [this](std::int64_t utterance, int) {
        if (mLoaded.erase(utterance) > 0)
            emit gesturesChanged();
    });
}

void GesturesFacet::reload()
{
    mLoaded.clear();
    mRuns.clear();
    mRun = 0;
    mGestureCount = 0;
    try {
        const GestureStore store(mDocument.project());
        mRuns = store.runs();
        const bool chosenExists
            = std::any_of(mRuns.begin(), mRuns.end(), [&](const StoredGestureRun &r) { return r.id == mChosen; });
        if (!chosenExists)
            mChosen = 0;
        mRun = mChosen ? mChosen : mRuns.empty() ? 0 : mRuns.back().id;
        mGestureCount = mRun ? store.gestureCount(mRun) : 0;
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
    }
}

void GesturesFacet::runsChanged()
{
    reload();
    emit gesturesChanged();
}

bool GesturesFacet::setRun(std::int64_t id)
{
    if (id != 0 && std::none_of(mRuns.begin(), mRuns.end(), [&](const StoredGestureRun &r) { return r.id == id; }))
        return false;
    const std::int64_t before = mRun;
    mChosen = id;
    reload();
    if (mRun != before)
        emit gesturesChanged();
    return true;
}

const std::vector<ShownGesture> &GesturesFacet::gestures(std::int64_t utterance)
{
    auto it = mLoaded.find(utterance);
    if (it == mLoaded.end())
        it = mLoaded.emplace(utterance, load(utterance)).first;
    return it->second;
}

std::vector<ShownGesture> GesturesFacet::load(std::int64_t utterance)
{
    std::vector<ShownGesture> shown;
    const Utterance *u = mRun && utterance ? mDocument.labels().utterance(utterance) : nullptr;
    if (!u)
        return shown;
    try {
        Project &project = mDocument.project();
        const std::vector<gestures::Gesture> stored = GestureStore(project).gestures(mRun, utterance);
        if (stored.empty())
            return shown;
        std::vector<std::vector<std::string>> phones(stored.size());
        if (const int pt = u->tiers.phonesTier(); pt >= 0)
            phones = gestures::overlappedPhoneLabels(stored, u->tiers.tiers[std::size_t(pt)], u->fps);
        // Which frames were flagged is in the track the run cut (the gesture store keeps
        // one flag per gesture); read it only when some gesture has one.
        std::vector<bool> flagged;
        if (std::any_of(stored.begin(), stored.end(), [](const gestures::Gesture &g) { return g.hasFlagged; })) {
            const auto info
                = std::find_if(mRuns.begin(), mRuns.end(), [&](const StoredGestureRun &r) { return r.id == mRun; });
            if (info != mRuns.end()) {
                // Only the frames the gestures cover: a damaged track row with a frame
                // number outside them is ignored, never used as an index or a size.
                flagged.assign(std::size_t(std::max(0, stored.back().end)), false);
                for (const StoredTrackFrame &f : TrackStore(project).track(utterance, info->trackModel)) {
                    if (f.frame >= 0 && f.frame < std::int64_t(flagged.size()))
                        flagged[std::size_t(f.frame)] = f.flagged;
                }
            }
        }
        shown.reserve(stored.size());
        for (std::size_t i = 0; i < stored.size(); ++i) {
            const gestures::Gesture &g = stored[i];
            ShownGesture s;
            s.index = int(i);
            s.startFrame = g.start;
            s.endFrame = g.end;
            s.start = u->fps.frameToSeconds(g.start);
            s.end = u->fps.frameToSeconds(g.end);
            s.phones = std::move(phones[i]);
            s.hasFlagged = g.hasFlagged;
            for (int f = g.start; g.hasFlagged && f < g.end && f < int(flagged.size()); ++f) {
                if (flagged[std::size_t(f)])
                    s.flaggedFrames.push_back(f);
            }
            shown.push_back(std::move(s));
        }
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
        shown.clear();
    }
    return shown;
}

} // namespace dv
