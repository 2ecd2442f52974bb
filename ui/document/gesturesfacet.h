#pragma once
// The gestures facet of a ProjectDocument: one discovery run's visual gestures (§4.2) per
// utterance, each with the phones it overlaps, as the labelling editor's gestures tier and
// other views show them. Read-only: gestures come from segmentation (dvtool segment), and
// nothing in the studio edits them.
//
// The run shown is the newest discovery run unless setRun() chose another; reload() and
// runsChanged() fall back to the newest when the chosen run is gone. Gestures are loaded
// per utterance on first use. The phones come from the utterance's phones tier as it is
// now (LabelsFacet), so editing a phone boundary changes the phones a gesture lists; the
// gestures' frames never change. Errors reading the store (a damaged row) go to
// ProjectDocument::reportError and the utterance shows no gestures.

#include "dv/gestures/gesturestore.h"

#include <QObject>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dv {

class ProjectDocument;

// One gesture of an utterance, ready to draw.
struct ShownGesture
{
    int index = 0; // 0-based, in time order within the utterance
    int startFrame = 0; // first video frame
    int endFrame = 0; // one past the last frame
    double start = 0; // seconds: startFrame by the utterance's frame rate
    double end = 0; // seconds: endFrame by the utterance's frame rate
    std::vector<std::string> phones; // labels of the phones it overlaps, in time order
    // Frames of [startFrame, endFrame) flagged by the tracker (failed fits, interpolated
    // before cutting), in order. Empty when none, or when the run's track is gone (then
    // only hasFlagged says so).
    std::vector<int> flaggedFrames;
    bool hasFlagged = false; // as the gesture store records it

    int frames() const { return endFrame - startFrame; }
};

class GesturesFacet : public QObject
{
    Q_OBJECT

public:
    explicit GesturesFacet(ProjectDocument &document);

    // Every discovery run, oldest first (empty: the project has no gestures yet).
    const std::vector<StoredGestureRun> &runs() const { return mRuns; }
    // The run shown: the newest, or the one setRun() chose; 0 when there is none.
    std::int64_t run() const { return mRun; }
    // True when the shown run holds at least one gesture.
    bool hasGestures() const { return mGestureCount > 0; }
    std::int64_t gestureCount() const { return mGestureCount; }
    // Shows run `id` (0: the newest again). False, changing nothing, when there is no such
    // run. Emits gesturesChanged when the run shown changes.
    bool setRun(std::int64_t id);

    // The gestures of `utterance` in the shown run, in time order; empty when it has none
    // (not tracked when the run was made, or too short to cut).
    const std::vector<ShownGesture> &gestures(std::int64_t utterance);

    // Re-reads the runs from the project (ProjectDocument::reload calls it); no signal.
    void reload();
    // After a job stored or removed a discovery run: reload() and tell the views.
    void runsChanged();

signals:
    // The run shown, or what is loaded of it, changed: views re-read gestures().
    void gesturesChanged();

private:
    std::vector<ShownGesture> load(std::int64_t utterance);

    ProjectDocument &mDocument;
    std::vector<StoredGestureRun> mRuns;
    std::int64_t mChosen = 0; // setRun()'s choice, 0: follow the newest
    std::int64_t mRun = 0;
    std::int64_t mGestureCount = 0;
    std::map<std::int64_t, std::vector<ShownGesture>> mLoaded;
};

} // namespace dv
