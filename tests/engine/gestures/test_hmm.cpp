// The background model's arithmetic against independent computations: brute-force sums
// over every state path and a separately written scaled forward pass (the likelihood and
// the posteriors), EM never lowering the likelihood, recovery of a known model, and the
// two limits of MAP adaptation (eq 6).

#include "hmmtestutil.h"

#include "dv/core/error.h"
#include "dv/gestures/ubm.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dv::gestures;
using namespace gesturetest;

namespace {

void expectRelativeNear(double expected, double actual, double tolerance, const std::string &what)
{
    EXPECT_LE(std::abs(actual - expected), tolerance * std::abs(expected))
        << what << ": expected " << expected << ", got " << actual;
}

} // namespace

TEST(GestureHmm, ForwardMatchesBruteForceAndScaledForward)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 12; ++trial) {
        const int states = 1 + trial % 3 + (trial % 4 == 0 ? 1 : 0); // 1..4 states
        const Hmm h = randomHmm(states, 3, rng);
        for (int frames = 1; frames <= 8; ++frames) {
            const FrameMatrix o = randomSequence(frames, 3, rng, 1.5);
            const double engine = h.logLikelihood(o);
            if (frames < states) {
                EXPECT_EQ(engine, -INFINITY) << frames << " frames, " << states << " states";
                EXPECT_EQ(bruteForceLogLikelihood(h, o), -INFINITY);
                continue;
            }
            const std::string what = std::to_string(states) + " states, " + std::to_string(frames) + " frames";
            expectRelativeNear(bruteForceLogLikelihood(h, o), engine, 1e-6, what + " (brute force)");
            expectRelativeNear(scaledForwardLogLikelihood(h, o), engine, 1e-6, what + " (scaled forward)");
        }
    }
}

TEST(GestureHmm, LongSequencesDoNotUnderflow)
{
    // 2,000 frames of 60-D: p(O) is far below the smallest double; the log is not.
    std::mt19937 rng(3);
    const Hmm h = randomHmm(3, 60, rng);
    const FrameMatrix o = sample(h, rng, 2000);
    const double engine = h.logLikelihood(o);
    ASSERT_TRUE(std::isfinite(engine));
    expectRelativeNear(scaledForwardLogLikelihood(h, o), engine, 1e-6, "long sequence");
}

TEST(GestureHmm, BaumWelchLikelihoodAndPosteriorsMatchBruteForce)
{
    // Short gestures, so every path can be enumerated: the E-step's total log-likelihood
    // (the last one reported is the returned model's) and its posteriors (through the
    // occupancy MAP reports) must equal the sums over all paths.
    std::mt19937 rng(11);
    const Hmm truth = randomHmm(3, 2, rng, 2.0);
    std::vector<FrameMatrix> gestures;
    while (gestures.size() < 40) {
        FrameMatrix g = sample(truth, rng, 8);
        if (g.frames >= 3 && g.frames <= 8)
            gestures.push_back(std::move(g));
    }
    for (const int iterations : {0, 1, 3}) {
        UbmOptions o;
        o.maxIterations = iterations;
        o.tolerance = 0;
        UbmSummary summary;
        const Hmm ubm = trainUbm(gestures, o, {}, &summary);
        ASSERT_EQ(summary.logLikelihoods.size(), std::size_t(iterations) + 1);
        double brute = 0;
        for (const FrameMatrix &g : gestures)
            brute += bruteForceLogLikelihood(ubm, g);
        expectRelativeNear(brute, summary.logLikelihoods.back(), 1e-6,
                           "total after " + std::to_string(iterations) + " iterations");

        for (std::size_t k = 0; k < 5; ++k) {
            const MapAdaptation m = mapAdapt(ubm, gestures[k], 0.0);
            const std::vector<double> gamma = bruteForcePosteriors(ubm, gestures[k]);
            for (int j = 0; j < 3; ++j) {
                double n = 0;
                for (int t = 0; t < gestures[k].frames; ++t)
                    n += gamma[std::size_t(t * 3 + j)];
                EXPECT_NEAR(m.occupancy[std::size_t(j)], n, 1e-9) << "gesture " << k << " state " << j;
            }
            expectRelativeNear(bruteForceLogLikelihood(ubm, gestures[k]), m.logLikelihood, 1e-6, "MAP's likelihood");
        }
    }
}

TEST(GestureHmm, EmNeverLowersTheLikelihoodAndRecoversTheModel)
{
    // Data from a known 3-state model whose states are well apart.
    std::mt19937 rng(5);
    const int dim = 6;
    std::vector<double> means, vars;
    for (int j = 0; j < 3; ++j)
        for (int d = 0; d < dim; ++d) {
            means.push_back(3.0 * (j - 1) + 0.5 * d * (j == 1 ? -1 : 1));
            vars.push_back(0.2 + 0.1 * d);
        }
    const Hmm truth(3, dim, means, vars, {0.6, 0.75, 0.5});
    std::vector<FrameMatrix> gestures;
    while (gestures.size() < 600) {
        FrameMatrix g = sample(truth, rng, 40);
        if (g.frames >= 3)
            gestures.push_back(std::move(g));
    }
    UbmOptions o;
    o.maxIterations = 25;
    o.tolerance = 0; // run until the likelihood stops changing at all
    o.threads = 2;
    UbmSummary summary;
    const Hmm ubm = trainUbm(gestures, o, {}, &summary);
    ASSERT_GE(summary.logLikelihoods.size(), 5u);
    for (std::size_t i = 1; i < summary.logLikelihoods.size(); ++i)
        EXPECT_GE(summary.logLikelihoods[i],
                  summary.logLikelihoods[i - 1] - 1e-9 * std::abs(summary.logLikelihoods[i - 1]))
            << "iteration " << i << " lowered the likelihood";
    EXPECT_GT(summary.logLikelihoods.back(), summary.logLikelihoods.front());
    for (int j = 0; j < 3; ++j) {
        for (int d = 0; d < dim; ++d)
            EXPECT_NEAR(ubm.mean(j)[d], truth.mean(j)[d], 0.1) << "state " << j << " dim " << d;
        EXPECT_NEAR(ubm.selfLoop()[std::size_t(j)], truth.selfLoop()[std::size_t(j)], 0.05) << "state " << j;
    }
    // Thread count does not change the result.
    o.threads = 1;
    UbmSummary one;
    EXPECT_EQ(trainUbm(gestures, o, {}, &one), ubm);
    EXPECT_EQ(one.logLikelihoods, summary.logLikelihoods);
}

TEST(GestureHmm, StopsOnRelativeChange)
{
    std::mt19937 rng(2);
    const Hmm truth = randomHmm(3, 4, rng, 3.0);
    std::vector<FrameMatrix> gestures;
    while (gestures.size() < 200) {
        FrameMatrix g = sample(truth, rng, 30);
        if (g.frames >= 3)
            gestures.push_back(std::move(g));
    }
    UbmOptions o;
    o.maxIterations = 200;
    o.tolerance = 1e-4;
    UbmSummary s;
    trainUbm(gestures, o, {}, &s);
    EXPECT_TRUE(s.converged);
    EXPECT_LT(s.iterations, 200);
    const auto &l = s.logLikelihoods;
    ASSERT_GE(l.size(), 2u);
    EXPECT_LE(std::abs(l.back() - l[l.size() - 2]), 1e-4 * std::abs(l[l.size() - 2]));
    EXPECT_GT(std::abs(l[l.size() - 2] - l[l.size() - 3]), 1e-4 * std::abs(l[l.size() - 3]));
    EXPECT_FALSE(s.briefReport().empty());
}

TEST(GestureHmm, VarianceFloorHoldsAStillStateAtAFractionOfTheGlobalVariance)
{
    // The middle third of every gesture is the same frame: without a floor its variance
    // would be zero.
    std::mt19937 rng(4);
    std::normal_distribution<double> n(0, 1);
    std::vector<FrameMatrix> gestures;
    for (int g = 0; g < 50; ++g) {
        FrameMatrix m(9, 2);
        for (int t = 0; t < 9; ++t)
            for (int d = 0; d < 2; ++d)
                m.at(t, d) = t >= 3 && t < 6 ? 0.0 : (t < 3 ? -5 : 5) + n(rng);
        gestures.push_back(m);
    }
    UbmOptions o;
    o.varianceFloor = 0.01;
    UbmSummary s;
    const Hmm ubm = trainUbm(gestures, o, {}, &s);
    double globalVar = 0, mean = 0;
    int count = 0;
    for (const auto &g : gestures)
        for (int t = 0; t < 9; ++t, ++count)
            mean += g.at(t, 0);
    mean /= count;
    for (const auto &g : gestures)
        for (int t = 0; t < 9; ++t)
            globalVar += (g.at(t, 0) - mean) * (g.at(t, 0) - mean);
    globalVar /= count;
    EXPECT_NEAR(ubm.variance(1)[0], 0.01 * globalVar, 1e-9 * globalVar);
    EXPECT_GE(s.flooredVariances, 2);
}

TEST(GestureHmm, RefusesWhatItCannotTrainOn)
{
    std::vector<FrameMatrix> gestures{FrameMatrix(5, 3), FrameMatrix(2, 3)};
    try {
        trainUbm(gestures);
        FAIL() << "a 2-frame gesture was accepted by a 3-state model";
    } catch (const dv::Error &e) {
        EXPECT_NE(std::string(e.what()).find("gesture 1 has 2 frames"), std::string::npos) << e.what();
    }
    EXPECT_THROW(trainUbm({FrameMatrix(5, 3), FrameMatrix(5, 4)}), dv::Error);
    EXPECT_THROW(trainUbm({}), dv::Error);
    UbmOptions bad;
    bad.varianceFloor = -1;
    EXPECT_FALSE(bad.isValid(nullptr));
    EXPECT_THROW(trainUbm({FrameMatrix(5, 3)}, bad), dv::Error);
}

TEST(GestureMap, InfiniteTauGivesTheUbmMeansAndZeroGivesTheDataMeans)
{
    std::mt19937 rng(9);
    const Hmm ubm = randomHmm(3, 4, rng);
    for (int k = 0; k < 6; ++k) {
        const FrameMatrix o = randomSequence(3 + k, 4, rng, 2.0);
        const std::vector<double> gamma = bruteForcePosteriors(ubm, o);
        // τ = 0: the occupancy-weighted mean of the gesture's frames, from brute-force γ.
        const MapAdaptation zero = mapAdapt(ubm, o, 0.0);
        for (int j = 0; j < 3; ++j) {
            double n = 0;
            std::vector<double> weighted(4, 0.0);
            for (int t = 0; t < o.frames; ++t) {
                const double w = gamma[std::size_t(t * 3 + j)];
                n += w;
                for (int d = 0; d < 4; ++d)
                    weighted[std::size_t(d)] += w * o.at(t, d);
            }
            EXPECT_GE(n, 1.0 - 1e-12) << "without skips every state holds at least one frame";
            for (int d = 0; d < 4; ++d) {
                EXPECT_NEAR(zero.means[std::size_t(j * 4 + d)], weighted[std::size_t(d)] / n, 1e-9);
                EXPECT_NEAR(zero.dataMeans[std::size_t(j * 4 + d)], weighted[std::size_t(d)] / n, 1e-9);
            }
        }
        // τ very large (and infinite): the UBM's means.
        for (const double tau : {1e12, double(INFINITY)}) {
            const MapAdaptation big = mapAdapt(ubm, o, tau);
            for (std::size_t i = 0; i < big.means.size(); ++i)
                EXPECT_NEAR(big.means[i], ubm.means()[i], 1e-9) << "tau " << tau;
        }
        // In between, eq 6 exactly.
        const MapAdaptation mid = mapAdapt(ubm, o, 10.0);
        for (int j = 0; j < 3; ++j) {
            const double n = mid.occupancy[std::size_t(j)];
            for (int d = 0; d < 4; ++d) {
                const std::size_t i = std::size_t(j * 4 + d);
                EXPECT_NEAR(mid.means[i], (n * zero.dataMeans[i] + 10.0 * ubm.means()[i]) / (n + 10.0), 1e-9);
            }
        }
    }
}

TEST(GestureMap, SuperFeaturesAreAdaptedMinusUbmMeansStacked)
{
    std::mt19937 rng(12);
    const Hmm ubm = randomHmm(3, 5, rng);
    std::vector<FrameMatrix> gestures;
    for (int k = 0; k < 300; ++k)
        gestures.push_back(randomSequence(3 + k % 7, 5, rng));
    MapOptions o;
    o.tau = 4;
    const std::vector<double> sf = superFeatures(ubm, gestures, o);
    ASSERT_EQ(sf.size(), gestures.size() * 15);
    for (const std::size_t g : {std::size_t(0), std::size_t(141), std::size_t(299)}) {
        const MapAdaptation m = mapAdapt(ubm, gestures[g], 4);
        for (std::size_t i = 0; i < 15; ++i)
            EXPECT_NEAR(sf[g * 15 + i], m.means[i] - ubm.means()[i], 1e-12) << "gesture " << g << " element " << i;
    }
    o.tau = 1e15;
    for (const double v : superFeatures(ubm, gestures, o))
        ASSERT_NEAR(v, 0.0, 1e-9);
    EXPECT_THROW(superFeatures(ubm, {FrameMatrix(2, 5)}), dv::Error);
    EXPECT_THROW(superFeatures(ubm, {FrameMatrix(4, 6)}), dv::Error);
}
