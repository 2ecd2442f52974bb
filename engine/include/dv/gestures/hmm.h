#pragma once
// A left-to-right HMM with self-loops and no skips, one diagonal-covariance Gaussian per
// emitting state: the topology of the paper's universal background model (§4.3, eq 5 with
// M = 1: "three emitting states, each with a single Gaussian mixture component in a
// left-to-right model with self-looping allowed, but no state skipping").
//
// As in HTK, the model is entered into the first emitting state with probability 1 and
// left from the last through a non-emitting exit state: state j < S−1 stays with
// selfLoop[j] and moves on with 1 − selfLoop[j]; the last state stays with selfLoop[S−1]
// and exits with 1 − selfLoop[S−1]. A sequence therefore has non-zero likelihood only if
// it has at least S frames, and
//     p(O) = Σ_paths Π_t a(q_{t−1}, q_t) b_{q_t}(o_t) · (1 − selfLoop[S−1]).

#include <string>
#include <string_view>
#include <vector>

#include "dv/gestures/framematrix.h"

namespace dv::gestures {

class Hmm
{
public:
    Hmm() = default;
    // means and variances: states × dim, row-major (state j's mean is means[j*dim ..]).
    // Throws dv::Error unless sizes agree, variances are positive and finite, and every
    // selfLoop is in (0, 1).
    Hmm(int states, int dim, std::vector<double> means, std::vector<double> variances, std::vector<double> selfLoop);

    int states() const noexcept { return mStates; }
    int dim() const noexcept { return mDim; }
    const std::vector<double> &means() const noexcept { return mMeans; }
    const std::vector<double> &variances() const noexcept { return mVariances; }
    const std::vector<double> &selfLoop() const noexcept { return mSelfLoop; }
    const double *mean(int state) const { return mMeans.data() + std::size_t(state) * std::size_t(mDim); }
    const double *variance(int state) const { return mVariances.data() + std::size_t(state) * std::size_t(mDim); }

    // log N(x; μ_j, diag σ²_j), natural log.
    double logEmission(int state, const double *x) const;
    // log p(O) by the forward algorithm in log space; −inf when O has fewer frames than
    // states. Throws dv::Error when O's dimension is not dim().
    double logLikelihood(const FrameMatrix &o) const;

    // A versioned, dimension-checked, checksummed archive (dv/core/archive.h, kind "hmm").
    std::string serialize() const;
    // Throws dv::Error ("the gesture background model is damaged: ...") for anything that
    // is not an intact archive of a valid model.
    static Hmm deserialize(std::string_view bytes);

    friend bool operator==(const Hmm &, const Hmm &) = default;

private:
    void precompute();

    int mStates = 0;
    int mDim = 0;
    std::vector<double> mMeans;
    std::vector<double> mVariances;
    std::vector<double> mSelfLoop;
    std::vector<double> mInverseVariances; // derived
    std::vector<double> mLogNormalisers; // derived: −½ (D log 2π + Σ log σ²) per state
};

} // namespace dv::gestures
