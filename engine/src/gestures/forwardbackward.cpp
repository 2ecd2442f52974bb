// The forward-backward recursions (Rabiner 1989; HTK Book §1.4 and §8.4), in log space so
// that long gestures and 60-D emissions neither underflow nor need HTK's scaling.

#include "forwardbackward.h"

#include <algorithm>
#include <cmath>

namespace dv::gestures::detail {

double logAdd(double a, double b)
{
    if (a < b)
        std::swap(a, b);
    if (b == kLogZero)
        return a;
    return a + std::log1p(std::exp(b - a));
}

namespace {

void emissions(const Hmm &hmm, const FrameMatrix &o, std::vector<double> &logB)
{
    const int S = hmm.states();
    logB.resize(std::size_t(o.frames) * std::size_t(S));
    for (int t = 0; t < o.frames; ++t)
        for (int j = 0; j < S; ++j)
            logB[std::size_t(t) * std::size_t(S) + std::size_t(j)] = hmm.logEmission(j, o.row(t));
}

// log αₜ(j): the first frame is in state 0 (HTK's entry state leads only there); state j is
// reached from j by its self-loop or from j−1 by its forward transition.
void alphas(const Hmm &hmm, int T, ForwardBackwardWork &w)
{
    const int S = hmm.states();
    const std::vector<double> &a = hmm.selfLoop();
    w.logAlpha.assign(std::size_t(T) * std::size_t(S), kLogZero);
    w.logAlpha[0] = w.logB[0];
    for (int t = 1; t < T; ++t) {
        const double *prev = w.logAlpha.data() + std::size_t(t - 1) * std::size_t(S);
        double *cur = w.logAlpha.data() + std::size_t(t) * std::size_t(S);
        const double *b = w.logB.data() + std::size_t(t) * std::size_t(S);
        // A state j > t cannot be reached by frame t without skips.
        for (int j = 0; j < std::min(S, t + 1); ++j) {
            double v = prev[j] + std::log(a[std::size_t(j)]);
            if (j > 0)
                v = logAdd(v, prev[j - 1] + std::log1p(-a[std::size_t(j) - 1]));
            cur[j] = v + b[j];
        }
    }
}

} // namespace

double forward(const Hmm &hmm, const FrameMatrix &o, ForwardBackwardWork &w)
{
    const int S = hmm.states(), T = o.frames;
    if (T < S)
        return kLogZero;
    emissions(hmm, o, w.logB);
    alphas(hmm, T, w);
    // Leaving the last state through the exit state.
    return w.logAlpha[std::size_t(T - 1) * std::size_t(S) + std::size_t(S - 1)]
        + std::log1p(-hmm.selfLoop()[std::size_t(S) - 1]);
}

double forwardBackward(const Hmm &hmm, const FrameMatrix &o, std::vector<double> &gamma, ForwardBackwardWork &w)
{
    const int S = hmm.states(), T = o.frames;
    gamma.assign(std::size_t(T) * std::size_t(S), 0.0);
    if (T < S)
        return kLogZero;
    const double logP = forward(hmm, o, w);
    const std::vector<double> &a = hmm.selfLoop();

    // log βₜ(j): the last frame must be in the last state and take the exit.
    w.logBeta.assign(std::size_t(T) * std::size_t(S), kLogZero);
    w.logBeta[std::size_t(T - 1) * std::size_t(S) + std::size_t(S - 1)] = std::log1p(-a[std::size_t(S) - 1]);
    for (int t = T - 2; t >= 0; --t) {
        const double *next = w.logBeta.data() + std::size_t(t + 1) * std::size_t(S);
        const double *b = w.logB.data() + std::size_t(t + 1) * std::size_t(S);
        double *cur = w.logBeta.data() + std::size_t(t) * std::size_t(S);
        for (int j = 0; j < S; ++j) {
            double v = std::log(a[std::size_t(j)]) + b[j] + next[j];
            if (j + 1 < S)
                v = logAdd(v, std::log1p(-a[std::size_t(j)]) + b[j + 1] + next[j + 1]);
            cur[j] = v;
        }
    }
    for (std::size_t k = 0; k < gamma.size(); ++k) {
        const double l = w.logAlpha[k] + w.logBeta[k] - logP;
        gamma[k] = l == kLogZero ? 0.0 : std::exp(l);
    }
    return logP;
}

} // namespace dv::gestures::detail
