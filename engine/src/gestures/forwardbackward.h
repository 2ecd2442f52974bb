#pragma once
// Forward-backward in log space for the left-to-right HMMs of dv/gestures/hmm.h (internal).

#include "dv/gestures/framematrix.h"
#include "dv/gestures/hmm.h"

#include <limits>
#include <vector>

namespace dv::gestures::detail {

constexpr double kLogZero = -std::numeric_limits<double>::infinity();

// log(e^a + e^b) without overflow or underflow; kLogZero is the identity.
double logAdd(double a, double b);

// Scratch space reused across gestures, so the E-step allocates nothing per gesture once
// warm.
struct ForwardBackwardWork
{
    std::vector<double> logB; // T × S log emissions
    std::vector<double> logAlpha; // T × S
    std::vector<double> logBeta; // T × S
};

// Fills gamma (T × S, row-major: frame t's state posteriors γ_t(j)) and returns log p(O).
// Requires O.frames >= states (else returns kLogZero and leaves gamma zero).
double forwardBackward(const Hmm &hmm, const FrameMatrix &o, std::vector<double> &gamma, ForwardBackwardWork &work);

// The forward pass alone: log p(O).
double forward(const Hmm &hmm, const FrameMatrix &o, ForwardBackwardWork &work);

} // namespace dv::gestures::detail
