#pragma once
// An utterance: one sentence of the corpus, with its media and its labels.

#include "dv/core/tier.h"
#include "dv/core/timebase.h"

#include <cstdint>
#include <string>

namespace dv {

struct Utterance
{
    std::int64_t id = 0; // row id in the project; 0 until stored
    std::string name; // unique within a project; usually the media file's base name

    // Absolute paths in memory; the project stores them relative to its own folder.
    // Either may be empty (labels without video, or a video with its own audio track).
    std::string videoPath;
    std::string audioPath;
    // Where the labels were imported from, for the user's reference (absolute or empty).
    std::string labelPath;

    TimeBase fps = TimeBase::ntsc(); // the video's own rate (GRID: 25; the paper: 30000/1001)
    std::int64_t frameCount = 0; // exact number of decodable video frames
    double duration = 0.0; // seconds: video duration, else label extent
    int width = 0; // video frame size in pixels (0 without video)
    int height = 0;

    std::string transcript; // orthographic transcript, when one came with the labels
    bool synthetic = false; // made by the sample-corpus generator, not recorded

    TierSet tiers;
};

// What the corpus table shows about an utterance, without loading its tiers.
struct UtteranceSummary
{
    std::int64_t id = 0;
    std::string name;
    std::string videoPath; // absolute
    std::string audioPath; // absolute
    TimeBase fps = TimeBase::ntsc();
    std::int64_t frameCount = 0;
    double duration = 0.0;
    int phoneCount = 0; // non-silent intervals of the phones tier
    int wordCount = 0; // non-silent intervals of the words tier
    int tierCount = 0;
    bool synthetic = false;
    // What other modules know of the utterance (annotated and tracked frames, ...) comes
    // from their stores (aam::LandmarkStore, aam::TrackStore), not from here.
};

} // namespace dv
