#pragma once
// §4.3: the features a gesture HMM is trained on, the AAM parameters "appended with the
// velocity and acceleration coefficients", [c, Δc, ΔΔc] (20 × 3 = 60-D for the paper's
// model), computed as HTK computes them.

#include "dv/gestures/framematrix.h"
#include "dv/gestures/segmentation.h"

#include <vector>

namespace dv::gestures {

// HTK's regression formula (HTK Book §5.9, eq 5.16), window Θ:
//     d_t = Σ_{θ=1..Θ} θ (c_{t+θ} − c_{t−θ}) / (2 Σ_{θ=1..Θ} θ²)
// with c_{t±θ} beyond the sequence replaced by the first / last frame, as HTK does ("the
// first and last frames are replicated"). Θ ≥ 1; a sequence of one frame has zero deltas.
FrameMatrix regressionDeltas(const FrameMatrix &c, int window = 2);

// [c, Δc, ΔΔc] per frame: Δc = regressionDeltas(c, window), ΔΔc = regressionDeltas(Δc,
// window) (HTK's DELTAWINDOW and ACCWINDOW, both 2 by default). 3 × c.dim columns.
FrameMatrix deltaFeatures(const FrameMatrix &c, int window = 2);

// The features of each gesture of one utterance: deltaFeatures over the whole utterance
// (its interpolated trajectory, Segmentation::trajectory), then frames [start, end) of
// each gesture. Over the whole utterance rather than per gesture, because a gesture's first
// and last frames are in motion from and into its neighbours: computed per gesture, the
// replicated edge frames would claim the articulators stand still at every boundary, and
// with 4-frame gestures and a window of 2 most frames are edge frames. It is also what HTK
// does: HCopy parameterises whole files and training reads labelled segments from them.
std::vector<FrameMatrix> gestureFeatures(const FrameMatrix &c, const std::vector<Gesture> &gestures, int window = 2);

} // namespace dv::gestures
