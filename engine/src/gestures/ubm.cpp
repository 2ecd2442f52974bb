// §4.3: the universal background model (eq 5 with one Gaussian per state), trained by
// Baum-Welch as HTK's HERest does, and MAP adaptation of its means per gesture (eq 6).

#include "dv/gestures/ubm.h"

#include "forwardbackward.h"

#include "dv/core/error.h"
#include "dv/core/parallel.h"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace dv::gestures {

namespace {

// Transition probabilities are kept within [kMinProb, 1 − kMinProb]: a self-loop of 0
// (every training gesture exactly as long as the model) would make any longer gesture
// impossible. Clamping is the constrained maximum of the M-step's concave objective, so EM
// still never lowers the likelihood.
constexpr double kMinProb = 1e-4;
// Variances never fall below this, even where a feature is constant over all data.
constexpr double kMinVariance = 1e-10;
// Work is cut into at most this many chunks, each with its own accumulators, summed in
// chunk order: the result is the same whatever the number of threads.
constexpr std::size_t kMaxChunks = 256;

using Array = Eigen::ArrayXd;
using ConstMap = Eigen::Map<const Eigen::ArrayXd>;

// Sufficient statistics of one E-step: per state the occupancy Σγ, Σγ(o − shift) and
// Σγ(o − shift)²; `shift` (the global mean) keeps the variance sums from cancelling.
struct Accumulator
{
    Accumulator(int states, int dim)
        : occupancy(states, 0.0)
        , sum(std::size_t(states), Array::Zero(dim))
        , squares(std::size_t(states), Array::Zero(dim))
    { }
    void add(const Accumulator &o)
    {
        logLikelihood += o.logLikelihood;
        sequences += o.sequences;
        for (std::size_t j = 0; j < occupancy.size(); ++j) {
            occupancy[j] += o.occupancy[j];
            sum[j] += o.sum[j];
            squares[j] += o.squares[j];
        }
    }
    double logLikelihood = 0;
    double sequences = 0;
    std::vector<double> occupancy;
    std::vector<Array> sum;
    std::vector<Array> squares;
};

struct Chunks
{
    explicit Chunks(std::size_t items)
        : count(std::min(items, kMaxChunks))
        , size(count == 0 ? 0 : (items + count - 1) / count)
        , items(items)
    { }
    std::size_t begin(std::size_t c) const { return std::min(items, c * size); }
    std::size_t end(std::size_t c) const { return std::min(items, (c + 1) * size); }
    std::size_t count, size, items;
};

// Runs work(chunk) for every chunk, on threads when there is more than one chunk; reports
// progress as from + span × (chunks done / chunks).
void forChunks(const Chunks &chunks, int threads, const std::function<void(std::size_t)> &work,
               const ProgressCallback &progress, double from, double span, std::string_view step)
{
    if (chunks.count <= 1 || threads == 1) {
        for (std::size_t c = 0; c < chunks.count; ++c) {
            reportProgress(progress, from + span * double(c) / double(chunks.count), step);
            work(c);
        }
        return;
    }
    // One report before the threads start, so that every pass reports at least once
    // however fast it runs (the polls below come only every ~30 ms).
    reportProgress(progress, from, step);
    parallelFor(
        chunks.count, threads, [&](std::size_t c, const std::atomic<bool> &) { work(c); },
        [&](std::size_t done) {
            return !progress || progress(from + span * double(done) / double(chunks.count), step);
        });
}

void checkGestures(const std::vector<FrameMatrix> &gestures, int states, int dim, const char *what)
{
    for (std::size_t g = 0; g < gestures.size(); ++g) {
        if (gestures[g].dim != dim)
            throw Error(std::string(what) + ": gesture " + std::to_string(g) + " has " + std::to_string(gestures[g].dim)
                        + "-D features, the model " + std::to_string(dim) + "-D");
        if (gestures[g].frames < states)
            throw Error(std::string(what) + ": gesture " + std::to_string(g) + " has "
                        + std::to_string(gestures[g].frames) + " frames, fewer than the model's "
                        + std::to_string(states) + " states (segment with a minimum length of at least that)");
    }
}

// The M-step (HTK Book §8.7): means and variances from the accumulators, variances floored;
// self-loops from the occupancies. Without skips every path through a sequence leaves each
// state exactly once, so the expected number of self-transitions of state j is its
// occupancy minus one per sequence, and a_jj = (N_j − R) / N_j.
Hmm reestimate(const Accumulator &acc, const Array &shift, const Array &floor, int *floored)
{
    const int S = int(acc.occupancy.size());
    const int D = int(shift.size());
    std::vector<double> means(std::size_t(S) * std::size_t(D)), variances(means.size());
    std::vector<double> selfLoop(std::size_t(S), 0.0);
    int nFloored = 0;
    for (int j = 0; j < S; ++j) {
        const double n = acc.occupancy[std::size_t(j)];
        const Array mean = acc.sum[std::size_t(j)] / n;
        Array var = acc.squares[std::size_t(j)] / n - mean.square();
        for (int d = 0; d < D; ++d) {
            if (var[d] < floor[d]) {
                var[d] = floor[d];
                ++nFloored;
            }
        }
        for (int d = 0; d < D; ++d) {
            means[std::size_t(j) * std::size_t(D) + std::size_t(d)] = mean[d] + shift[d];
            variances[std::size_t(j) * std::size_t(D) + std::size_t(d)] = var[d];
        }
        selfLoop[std::size_t(j)] = std::clamp((n - acc.sequences) / n, kMinProb, 1 - kMinProb);
    }
    if (floored)
        *floored = nFloored;
    return Hmm(S, D, std::move(means), std::move(variances), std::move(selfLoop));
}

double seconds(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

bool UbmOptions::isValid(std::string *error) const
{
    auto fail = [&](const std::string &why) {
        if (error)
            *error = why;
        return false;
    };
    if (states < 1 || states > 16)
        return fail("the background model needs 1 to 16 states");
    if (!(varianceFloor >= 0 && varianceFloor <= 1))
        return fail("the variance floor is a fraction of the global variance, between 0 and 1");
    if (maxIterations < 0 || maxIterations > 10000)
        return fail("the number of Baum-Welch iterations must be between 0 and 10000");
    if (!(tolerance >= 0) || !std::isfinite(tolerance))
        return fail("the convergence tolerance must be a non-negative number");
    if (threads < 0)
        return fail("the number of threads cannot be negative");
    return true;
}

std::string UbmSummary::briefReport() const
{
    std::ostringstream s;
    s << "UBM from " << gestures << " gestures (" << frames << " frames); " << iterations << " iterations, "
      << (converged ? "converged" : "stopped at the limit");
    if (!logLikelihoods.empty())
        s << "; log-likelihood " << std::setprecision(6) << logLikelihoods.front() << " -> " << logLikelihoods.back();
    s << "; " << flooredVariances << " variances floored; " << std::fixed << std::setprecision(2) << seconds << " s";
    return s.str();
}

Hmm trainUbm(const std::vector<FrameMatrix> &gestures, const UbmOptions &options, const ProgressCallback &progress,
             UbmSummary *summary)
{
    const auto started = std::chrono::steady_clock::now();
    std::string why;
    if (!options.isValid(&why))
        throw Error("background model training: " + why);
    if (gestures.empty())
        throw Error("background model training: there are no gestures to train on");
    const int S = options.states;
    const int D = gestures.front().dim;
    if (D < 1)
        throw Error("background model training: the gestures have no features");
    checkGestures(gestures, S, D, "background model training");

    // Global mean and variance: the shift for the accumulators and the variance floor.
    long long frames = 0;
    Array globalSum = Array::Zero(D);
    for (const FrameMatrix &g : gestures) {
        for (int t = 0; t < g.frames; ++t)
            globalSum += ConstMap(g.row(t), D);
        frames += g.frames;
    }
    const Array shift = globalSum / double(frames);
    Array globalVar = Array::Zero(D);
    for (const FrameMatrix &g : gestures)
        for (int t = 0; t < g.frames; ++t)
            globalVar += (ConstMap(g.row(t), D) - shift).square();
    globalVar /= double(frames);
    const Array floor = (options.varianceFloor * globalVar).max(kMinVariance);

    // Initialisation by uniform segmentation: frame t of T in state ⌊S t / T⌋.
    Accumulator init(S, D);
    init.sequences = double(gestures.size());
    for (const FrameMatrix &g : gestures) {
        for (int t = 0; t < g.frames; ++t) {
            const std::size_t j = std::size_t((long long)S * t / g.frames);
            const Array x = ConstMap(g.row(t), D) - shift;
            init.occupancy[j] += 1;
            init.sum[j] += x;
            init.squares[j] += x.square();
        }
    }
    int floored = 0;
    Hmm model = reestimate(init, shift, floor, &floored);

    const Chunks chunks(gestures.size());
    UbmSummary sum;
    sum.gestures = (long long)gestures.size();
    sum.frames = frames;
    const double steps = double(options.maxIterations) + 1;
    for (int iteration = 0;; ++iteration) {
        // E-step: forward-backward of every gesture against the current model.
        std::vector<Accumulator> parts(chunks.count, Accumulator(S, D));
        forChunks(
            chunks, options.threads,
            [&](std::size_t c) {
                Accumulator &acc = parts[c];
                detail::ForwardBackwardWork work;
                std::vector<double> gamma;
                for (std::size_t g = chunks.begin(c); g < chunks.end(c); ++g) {
                    const FrameMatrix &o = gestures[g];
                    acc.logLikelihood += detail::forwardBackward(model, o, gamma, work);
                    acc.sequences += 1;
                    for (int t = 0; t < o.frames; ++t) {
                        const Array x = ConstMap(o.row(t), D) - shift;
                        const Array x2 = x.square();
                        for (int j = 0; j < S; ++j) {
                            const double w = gamma[std::size_t(t) * std::size_t(S) + std::size_t(j)];
                            if (w == 0)
                                continue;
                            acc.occupancy[std::size_t(j)] += w;
                            acc.sum[std::size_t(j)] += w * x;
                            acc.squares[std::size_t(j)] += w * x2;
                        }
                    }
                }
            },
            progress, double(iteration) / steps, 1.0 / steps, "training the gesture background model");
        Accumulator total(S, D);
        for (const Accumulator &p : parts)
            total.add(p);
        sum.logLikelihoods.push_back(total.logLikelihood);

        const std::size_t n = sum.logLikelihoods.size();
        if (n >= 2) {
            const double previous = sum.logLikelihoods[n - 2];
            if (std::abs(total.logLikelihood - previous) <= options.tolerance * std::abs(previous)) {
                sum.converged = true;
                break;
            }
        }
        if (iteration == options.maxIterations)
            break;
        // M-step.
        model = reestimate(total, shift, floor, &floored);
        sum.iterations = iteration + 1;
    }
    sum.flooredVariances = floored;
    sum.seconds = seconds(started);
    if (summary)
        *summary = std::move(sum);
    return model;
}

bool MapOptions::isValid(std::string *error) const
{
    if (!(tau >= 0) || std::isnan(tau)) {
        if (error)
            *error = "the MAP weight τ must be a non-negative number";
        return false;
    }
    if (threads < 0) {
        if (error)
            *error = "the number of threads cannot be negative";
        return false;
    }
    return true;
}

namespace {

// Eq 6 into `out` (states × dim adapted means); fills occupancy and data means if asked.
double adapt(const Hmm &ubm, const FrameMatrix &o, double tau, detail::ForwardBackwardWork &work,
             std::vector<double> &gamma, double *out, std::vector<double> *occupancy, double *dataMeans)
{
    const int S = ubm.states(), D = ubm.dim();
    const double logP = detail::forwardBackward(ubm, o, gamma, work);
    for (int j = 0; j < S; ++j) {
        double n = 0;
        Array first = Array::Zero(D);
        for (int t = 0; t < o.frames; ++t) {
            const double w = gamma[std::size_t(t) * std::size_t(S) + std::size_t(j)];
            n += w;
            first += w * ConstMap(o.row(t), D);
        }
        const ConstMap mu(ubm.mean(j), D);
        Eigen::Map<Array> adapted(out + std::size_t(j) * std::size_t(D), D);
        // Every path visits every state (no skips), so n ≥ 1 and τ = 0 is well defined; with
        // τ = ∞ the UBM's mean is returned as it is.
        if (std::isinf(tau))
            adapted = mu;
        else
            adapted = (first + tau * mu) / (n + tau);
        if (occupancy)
            (*occupancy)[std::size_t(j)] = n;
        if (dataMeans)
            Eigen::Map<Array>(dataMeans + std::size_t(j) * std::size_t(D), D) = first / n;
    }
    return logP;
}

} // namespace

MapAdaptation mapAdapt(const Hmm &ubm, const FrameMatrix &gesture, double tau)
{
    MapOptions o;
    o.tau = tau;
    std::string why;
    if (!o.isValid(&why))
        throw Error("MAP adaptation: " + why);
    checkGestures({gesture}, ubm.states(), ubm.dim(), "MAP adaptation");
    MapAdaptation r;
    const std::size_t n = std::size_t(ubm.states()) * std::size_t(ubm.dim());
    r.occupancy.resize(std::size_t(ubm.states()));
    r.dataMeans.resize(n);
    r.means.resize(n);
    detail::ForwardBackwardWork work;
    std::vector<double> gamma;
    r.logLikelihood = adapt(ubm, gesture, tau, work, gamma, r.means.data(), &r.occupancy, r.dataMeans.data());
    return r;
}

std::vector<double> superFeatures(const Hmm &ubm, const std::vector<FrameMatrix> &gestures, const MapOptions &options,
                                  const ProgressCallback &progress)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("super-features: " + why);
    checkGestures(gestures, ubm.states(), ubm.dim(), "super-features");
    const std::size_t width = std::size_t(ubm.states()) * std::size_t(ubm.dim());
    std::vector<double> out(gestures.size() * width);
    const Chunks chunks(gestures.size());
    forChunks(
        chunks, options.threads,
        [&](std::size_t c) {
            detail::ForwardBackwardWork work;
            std::vector<double> gamma;
            for (std::size_t g = chunks.begin(c); g < chunks.end(c); ++g) {
                double *row = out.data() + g * width;
                adapt(ubm, gestures[g], options.tau, work, gamma, row, nullptr, nullptr);
                // §4.3: "the vector difference between the UBM mean vectors and the MAP
                // adapted mean vectors".
                for (std::size_t k = 0; k < width; ++k)
                    row[k] -= ubm.means()[k];
            }
        },
        progress, 0.0, 1.0, "computing super-features");
    return out;
}

} // namespace dv::gestures
