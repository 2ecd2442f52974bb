#include "dv/gestures/hmm.h"

#include "forwardbackward.h"

#include "dv/core/archive.h"
#include "dv/core/error.h"

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace dv::gestures {

namespace {

constexpr std::uint32_t kArchiveVersion = 1;
constexpr int kMaxStates = 64;
constexpr int kMaxDim = 1 << 16;

} // namespace

Hmm::Hmm(int states, int dim, std::vector<double> means, std::vector<double> variances, std::vector<double> selfLoop)
    : mStates(states)
    , mDim(dim)
    , mMeans(std::move(means))
    , mVariances(std::move(variances))
    , mSelfLoop(std::move(selfLoop))
{
    if (states < 1 || states > kMaxStates || dim < 1 || dim > kMaxDim)
        throw Error("an HMM needs 1 to " + std::to_string(kMaxStates) + " states and 1 to " + std::to_string(kMaxDim)
                    + " dimensions, not " + std::to_string(states) + " and " + std::to_string(dim));
    const std::size_t n = std::size_t(states) * std::size_t(dim);
    if (mMeans.size() != n || mVariances.size() != n || mSelfLoop.size() != std::size_t(states))
        throw Error("HMM parameters of the wrong size for " + std::to_string(states) + " states × "
                    + std::to_string(dim) + " dimensions");
    for (const double m : mMeans)
        if (!std::isfinite(m))
            throw Error("an HMM mean is not a finite number");
    for (const double v : mVariances)
        if (!(v > 0) || !std::isfinite(v))
            throw Error("an HMM variance is not a positive finite number");
    for (const double a : mSelfLoop)
        if (!(a > 0 && a < 1))
            throw Error("an HMM self-loop probability is not strictly between 0 and 1");
    precompute();
}

void Hmm::precompute()
{
    mInverseVariances.resize(mVariances.size());
    mLogNormalisers.assign(std::size_t(mStates), 0.0);
    for (int j = 0; j < mStates; ++j) {
        double logDet = 0;
        for (int d = 0; d < mDim; ++d) {
            const std::size_t k = std::size_t(j) * std::size_t(mDim) + std::size_t(d);
            mInverseVariances[k] = 1.0 / mVariances[k];
            logDet += std::log(mVariances[k]);
        }
        mLogNormalisers[std::size_t(j)] = -0.5 * (double(mDim) * std::log(2 * std::numbers::pi) + logDet);
    }
}

double Hmm::logEmission(int state, const double *x) const
{
    using Vec = Eigen::Map<const Eigen::ArrayXd>;
    const std::size_t at = std::size_t(state) * std::size_t(mDim);
    const Vec xs(x, mDim), mu(mMeans.data() + at, mDim), iv(mInverseVariances.data() + at, mDim);
    return mLogNormalisers[std::size_t(state)] - 0.5 * ((xs - mu).square() * iv).sum();
}

double Hmm::logLikelihood(const FrameMatrix &o) const
{
    if (o.dim != mDim)
        throw Error("a sequence of " + std::to_string(o.dim) + "-D features for an HMM of " + std::to_string(mDim)
                    + "-D");
    detail::ForwardBackwardWork work;
    return detail::forward(*this, o, work);
}

std::string Hmm::serialize() const
{
    ArchiveWriter w("hmm", kArchiveVersion);
    w.integer("states", mStates);
    w.integer("dim", mDim);
    // dim × states column-major is states × dim row-major: each state's vector contiguous.
    w.matrix("means", mDim, mStates, mMeans.data());
    w.matrix("variances", mDim, mStates, mVariances.data());
    w.reals("selfLoop", mSelfLoop);
    return w.finish();
}

Hmm Hmm::deserialize(std::string_view bytes)
{
    ArchiveReader r(bytes, "hmm", kArchiveVersion, "the gesture background model");
    const int states = int(r.integer("states", 1, kMaxStates));
    const int dim = int(r.integer("dim", 1, kMaxDim));
    ArchiveReader::Matrix means = r.matrix("means", dim, states);
    ArchiveReader::Matrix variances = r.matrix("variances", dim, states);
    std::vector<double> selfLoop = r.reals("selfLoop", states);
    r.finish();
    for (const double v : variances.values)
        if (!(v > 0))
            r.fail("a variance is not positive");
    for (const double a : selfLoop)
        if (!(a > 0 && a < 1))
            r.fail("a self-loop probability is not strictly between 0 and 1");
    return Hmm(states, dim, std::move(means.values), std::move(variances.values), std::move(selfLoop));
}

} // namespace dv::gestures
