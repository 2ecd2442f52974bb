#pragma once
// §4.2: cutting one utterance's AAM parameter trajectory c(t) into visual gestures at the
// zero-crossings of d/dt |dc/dt| (figure 4).
//
// The steps, each an option below:
//  1. Flagged frames (failed fits, TrackStore's `flagged`) are replaced by linear
//     interpolation of c between the nearest good frames on either side (held constant
//     before the first and after the last good frame). A failed fit is a wild jump in c;
//     left in, it would make two sharp speed peaks and a minimum between them, i.e. invent
//     gestures. No boundary is placed on a flagged frame or a frame whose speed uses one
//     (the frames of the run and one good frame either side): a gesture that truly ends
//     inside the run is joined with the next, and the joined gesture is marked.
//  2. Speed s(t) = |dc/dt| in c-units per second, by central differences
//     ((c(t+1) − c(t−1)) / 2Δt; the first and last frame take their neighbour's).
//  3. s is smoothed with a Gaussian of `smoothingSeconds` standard deviation (truncated at
//     3σ, edges renormalised). Tracking jitters c by a little every frame, which puts a
//     tiny extremum of s on almost every frame; a Gaussian of about one frame removes those
//     while keeping the extrema of movements 4+ frames long (the paper's average gesture
//     is "on average four frames", §4.5) within a frame of where they were.
//  4. Boundaries at zero-crossings of ds/dt: by default the minima of s only, where the
//     articulators slow into a target or turn (§4.2: "decelerate as they approach the next
//     target"), so each gesture is one acceleration away from a target and one
//     deceleration into the next. `CutAt::MinimaAndMaxima` also cuts at the speed peaks,
//     as the paper's "locating the zero-crossings" read literally allows; it halves every
//     gesture into an accelerating and a decelerating half, about two frames each at 30
//     fps, which a 3-state HMM cannot model and which separate the two halves of one
//     movement into different visemes. A flat run of equal speeds counts as one extremum,
//     cut at its middle frame.
//  5. Every gesture has at least `minFrames` frames (default 3: a 3-state left-to-right
//     HMM without skips needs one frame per state, §4.3). While a piece is shorter, the
//     shortest such piece (the earliest on ties) loses the boundary on its side whose
//     smoothed speed is higher, i.e. the less pronounced of its two minima, joining it to
//     that neighbour; a piece at either end of the utterance has only one boundary to give.
//
// Gesture g covers frames [start, end): the boundary frame, where speed is least, is the
// first frame of the next gesture. Consecutive gestures tile [0, frames).

#include "dv/core/tier.h"
#include "dv/core/timebase.h"
#include "dv/gestures/framematrix.h"

#include <string>
#include <vector>

namespace dv::gestures {

enum class CutAt {
    Minima, // default: speed minima only
    MinimaAndMaxima, // every zero-crossing of d/dt |dc/dt|
};

struct SegmentOptions
{
    double smoothingSeconds = 1.0 / 30.0; // Gaussian σ on the speed; 0: no smoothing
    CutAt cutAt = CutAt::Minima;
    int minFrames = 3; // shortest gesture (frames); at least 1

    // False with a readable reason in *error (may be null) when an option is out of range.
    bool isValid(std::string *error) const;
};

struct Gesture
{
    int start = 0; // first frame
    int end = 0; // one past the last frame
    bool hasFlagged = false; // some frame in [start, end) was flagged and interpolated

    int frames() const noexcept { return end - start; }
    friend bool operator==(const Gesture &, const Gesture &) = default;
};

struct Segmentation
{
    std::vector<Gesture> gestures; // tiling [0, frames); empty when frames < minFrames
    std::vector<double> speed; // smoothed |dc/dt| per frame, c-units per second
    FrameMatrix trajectory; // c with flagged frames interpolated (what speed was computed from)
    int extrema = 0; // boundaries found before the minimum length was enforced
    int merged = 0; // of those, removed to keep gestures at least minFrames long
    int suppressed = 0; // extrema on or next to flagged frames, not cut
    int flaggedFrames = 0;

    // "42 gestures over 180 frames (mean 4.3 frames); 3 short pieces merged; ..."
    std::string briefReport() const;
};

// Replaces flagged frames of `c` by linear interpolation between the nearest good frames
// (constant beyond the first/last good frame). `flagged` has one entry per frame, or is
// empty (no frame flagged). With no good frame at all, c is returned unchanged.
FrameMatrix interpolateFlagged(const FrameMatrix &c, const std::vector<bool> &flagged);

// Segments one utterance (see above). `c` has one row per frame (any dimension, 20 for the
// paper's model); `flagged` is empty or has c.frames entries; `rate` is the video's frame
// rate. Throws dv::Error for invalid options, a flag count that does not match the frames,
// or a non-finite value of c on a good frame.
Segmentation segment(const FrameMatrix &c, const std::vector<bool> &flagged, TimeBase rate,
                     const SegmentOptions &options = {});

// Indices into phones.intervals of the non-empty-labelled intervals that gesture `g`
// overlaps in time by more than Tier::kEpsilon seconds, in order. Frame f covers
// [rate.frameToSeconds(f), rate.frameToSeconds(f + 1)), so g covers
// [frameToSeconds(start), frameToSeconds(end)).
std::vector<int> overlappedPhones(const Gesture &g, const Tier &phones, TimeBase rate);

// The same for every gesture, with the labels: one vector of phone labels per gesture.
std::vector<std::vector<std::string>> overlappedPhoneLabels(const std::vector<Gesture> &gestures, const Tier &phones,
                                                            TimeBase rate);

} // namespace dv::gestures
