#pragma once
// §4.3: the universal background model (UBM) over all gestures, and the HMM
// super-features: each gesture's MAP-adapted means (eq 6) minus the UBM's means.

#include "dv/core/progress.h"
#include "dv/gestures/framematrix.h"
#include "dv/gestures/hmm.h"

#include <string>
#include <vector>

namespace dv::gestures {

struct UbmOptions
{
    int states = 3; // emitting states (the paper's 3)
    // Every variance is kept at least this fraction of the variance of that feature over
    // all training frames, as HTK's HCompV -f / HERest's vFloor do; 0.01 is the value of
    // the HTK Book's tutorial (HCompV -f 0.01). Without a floor a state that only ever sees
    // a few near-identical frames (a held closure) collapses to a spike of unbounded
    // likelihood.
    double varianceFloor = 0.01;
    int maxIterations = 20; // Baum-Welch re-estimations at most (HRest's -i default)
    double tolerance = 1e-4; // stop when |ΔL| / |L| falls below this (HRest's -e default)
    int threads = 0; // 0: one per core

    bool isValid(std::string *error) const;
};

struct UbmSummary
{
    // Total log-likelihood of all training gestures, one entry per model: [0] the
    // uniform-segmentation start, [i] after i re-estimations; the returned model's is last.
    std::vector<double> logLikelihoods;
    int iterations = 0; // re-estimations done
    bool converged = false; // by tolerance, not by maxIterations
    long long gestures = 0;
    long long frames = 0;
    int flooredVariances = 0; // state-dimension pairs held at the floor in the final model
    double seconds = 0; // wall time

    // "UBM: 3 states × 60-D from 1200 gestures (4900 frames); 7 iterations, converged;
    //  log-likelihood −1.2e5 → −9.8e4; 2 variances floored; 0.4 s"
    std::string briefReport() const;
};

// Trains the UBM on `gestures` (each frames × dim features, all the same dim): initialised
// by cutting every gesture uniformly into `states` parts (frame t of T in state ⌊S t / T⌋)
// and estimating each state's Gaussian and self-loop from its parts, then Baum-Welch in log
// space over all gestures, flooring the variances after every update. Results do not
// depend on the thread count. Throws dv::Error for invalid options, no gestures, mixed
// dimensions, or a gesture with fewer frames than states (naming it); dv::Cancelled when
// `progress` says stop.
Hmm trainUbm(const std::vector<FrameMatrix> &gestures, const UbmOptions &options = {},
             const ProgressCallback &progress = {}, UbmSummary *summary = nullptr);

// Eq 6 defaults. τ weighs the UBM's mean against a gesture's own frames, in frames.
// 10 is Kaldi's MAP default for means (MapDiagGmmOptions::mean_tau = 10). It matters here
// because gestures are short: with about 4 frames a gesture has N ≈ 1.3 frames per state,
// so τ = 10 shrinks its super-feature to N/(N+τ) ≈ 12% of (μ̄ − μ), and a longer gesture's
// less; the super-feature then carries the gesture's length as well as its shape, and a
// state seen for one noisy frame does not count as much as one seen for ten.
struct MapOptions
{
    double tau = 10.0; // ≥ 0; 0 gives the data means, τ → ∞ the UBM's
    int threads = 0; // for superFeatures: 0 = one per core

    bool isValid(std::string *error) const;
};

struct MapAdaptation
{
    std::vector<double> occupancy; // N_j = Σ_t γ_t(j), per state
    std::vector<double> dataMeans; // μ̄_j = Σ_t γ_t(j) o_t / N_j, states × dim
    std::vector<double> means; // μ̂_j = (N_j μ̄_j + τ μ_j) / (N_j + τ), states × dim
    double logLikelihood = 0; // log p(O | UBM)
};

// Eq 6 for one gesture: forward-backward of `gesture` against `ubm` gives γ_t(j), then the
// MAP means. Throws dv::Error when the gesture's dimension is not the UBM's or it has
// fewer frames than states.
MapAdaptation mapAdapt(const Hmm &ubm, const FrameMatrix &gesture, double tau);

// §4.3: the super-feature of every gesture, MAP-adapted means − UBM means, the states'
// stacked (3 × 60 = 180-D for the paper's model). Row-major: gesture g's super-feature is
// result[g * states * dim ..]. Throws as mapAdapt (naming the gesture); dv::Cancelled
// when `progress` says stop.
std::vector<double> superFeatures(const Hmm &ubm, const std::vector<FrameMatrix> &gestures,
                                  const MapOptions &options = {}, const ProgressCallback &progress = {});

} // namespace dv::gestures
