#pragma once
// Independent reference computations for the gesture HMM tests, written from the
// definitions (not from the engine's recursions): a Gaussian density, a probability of
// every state path, a sampler.

#include "dv/gestures/framematrix.h"
#include "dv/gestures/hmm.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace gesturetest {

using dv::gestures::FrameMatrix;
using dv::gestures::Hmm;

// log N(x; μ, diag σ²), term by term.
inline double logGauss(const Hmm &h, int j, const double *x)
{
    double l = 0;
    for (int d = 0; d < h.dim(); ++d) {
        const double m = h.means()[std::size_t(j * h.dim() + d)], v = h.variances()[std::size_t(j * h.dim() + d)];
        l += -0.5 * std::log(2 * std::numbers::pi * v) - 0.5 * (x[d] - m) * (x[d] - m) / v;
    }
    return l;
}

// a(i, k) of the left-to-right model with an exit state S: self-loop, next, or nothing.
inline double transition(const Hmm &h, int i, int k)
{
    const double a = h.selfLoop()[std::size_t(i)];
    if (k == i)
        return a;
    if (k == i + 1)
        return 1 - a; // for i = S-1 this is the exit
    return 0;
}

// Every sequence of states in {0..S-1}^T (S^T of them), with its log joint probability
// log p(O, q), or -inf when the model cannot take it. Calls visit(q, logp).
template <typename Visit> void forEachPath(const Hmm &h, const FrameMatrix &o, Visit visit)
{
    const int S = h.states(), T = o.frames;
    std::vector<int> q(std::size_t(T), 0);
    for (;;) {
        double logp = 0;
        bool possible = q[0] == 0; // entered into the first state
        for (int t = 0; t < T && possible; ++t) {
            if (t > 0) {
                const double a = transition(h, q[std::size_t(t) - 1], q[std::size_t(t)]);
                possible = a > 0;
                logp += std::log(a);
            }
            logp += logGauss(h, q[std::size_t(t)], o.row(t));
        }
        if (possible && q[std::size_t(T) - 1] == S - 1) {
            logp += std::log(transition(h, S - 1, S)); // exit
            visit(q, logp);
        }
        int k = 0;
        while (k < T && ++q[std::size_t(k)] == S)
            q[std::size_t(k++)] = 0;
        if (k == T)
            return;
    }
}

// log p(O) as log Σ over all paths.
inline double bruteForceLogLikelihood(const Hmm &h, const FrameMatrix &o)
{
    std::vector<double> terms;
    forEachPath(h, o, [&](const std::vector<int> &, double l) { terms.push_back(l); });
    if (terms.empty())
        return -INFINITY;
    double m = terms[0];
    for (double l : terms)
        m = std::max(m, l);
    double s = 0;
    for (double l : terms)
        s += std::exp(l - m);
    return m + std::log(s);
}

// Posterior state occupancies γ_t(j) by brute force: T × S.
inline std::vector<double> bruteForcePosteriors(const Hmm &h, const FrameMatrix &o)
{
    const double logP = bruteForceLogLikelihood(h, o);
    std::vector<double> gamma(std::size_t(o.frames * h.states()), 0.0);
    forEachPath(h, o, [&](const std::vector<int> &q, double l) {
        const double p = std::exp(l - logP);
        for (int t = 0; t < o.frames; ++t)
            gamma[std::size_t(t * h.states() + q[std::size_t(t)])] += p;
    });
    return gamma;
}

// A forward pass in the probability domain with per-frame scaling (Rabiner's), over the
// full (S+1) × (S+1) transition matrix with the exit as state S: a different algorithm
// from the engine's log-space recursion over the two predecessors.
inline double scaledForwardLogLikelihood(const Hmm &h, const FrameMatrix &o)
{
    const int S = h.states();
    std::vector<double> alpha(std::size_t(S) + 1, 0.0), next(alpha.size());
    double logScale = 0;
    for (int t = 0; t < o.frames; ++t) {
        std::fill(next.begin(), next.end(), 0.0);
        std::vector<double> b(static_cast<std::size_t>(S));
        double bmax = -INFINITY;
        for (int j = 0; j < S; ++j)
            bmax = std::max(bmax, b[std::size_t(j)] = logGauss(h, j, o.row(t)));
        for (int k = 0; k < S; ++k) {
            double in = 0;
            if (t == 0)
                in = k == 0 ? 1.0 : 0.0;
            else
                for (int i = 0; i < S; ++i)
                    in += alpha[std::size_t(i)] * transition(h, i, k);
            next[std::size_t(k)] = in * std::exp(b[std::size_t(k)] - bmax);
        }
        double c = 0;
        for (int k = 0; k < S; ++k)
            c += next[std::size_t(k)];
        if (c == 0)
            return -INFINITY;
        for (int k = 0; k < S; ++k)
            alpha[std::size_t(k)] = next[std::size_t(k)] / c;
        logScale += std::log(c) + bmax;
    }
    const double end = alpha[std::size_t(S) - 1] * transition(h, S - 1, S);
    return end > 0 ? logScale + std::log(end) : -INFINITY;
}

// A random model: means N(0, spread²), variances in [0.3, 2], self-loops in [0.2, 0.8].
inline Hmm randomHmm(int states, int dim, std::mt19937 &rng, double spread = 1.0)
{
    std::normal_distribution<double> n(0, spread);
    std::uniform_real_distribution<double> v(0.3, 2.0), a(0.2, 0.8);
    std::vector<double> means, vars, loops;
    for (int k = 0; k < states * dim; ++k) {
        means.push_back(n(rng));
        vars.push_back(v(rng));
    }
    for (int j = 0; j < states; ++j)
        loops.push_back(a(rng));
    return Hmm(states, dim, means, vars, loops);
}

// A sequence drawn from h (walks the states until the exit).
inline FrameMatrix sample(const Hmm &h, std::mt19937 &rng, int maxFrames = 1000)
{
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> n(0, 1);
    std::vector<std::vector<double>> rows;
    int j = 0;
    while (j < h.states() && int(rows.size()) < maxFrames) {
        std::vector<double> x(std::size_t(h.dim()));
        for (int d = 0; d < h.dim(); ++d)
            x[std::size_t(d)] = h.mean(j)[d] + std::sqrt(h.variance(j)[d]) * n(rng);
        rows.push_back(std::move(x));
        if (u(rng) >= h.selfLoop()[std::size_t(j)])
            ++j;
    }
    return FrameMatrix::fromRows(rows);
}

inline FrameMatrix randomSequence(int frames, int dim, std::mt19937 &rng, double spread = 1.0)
{
    std::normal_distribution<double> n(0, spread);
    FrameMatrix m(frames, dim);
    for (double &v : m.values)
        v = n(rng);
    return m;
}

} // namespace gesturetest
