// Gesture discovery's engine stages at paper scale. Run: bench_gestures [--benchmark_filter=...]
//
// Input: synthetic trajectories, not tracked video: N utterances of 320 frames of 20-D c
// (the paper: 2,542 sentences, ≈ 8 hours ≈ 860k frames at 29.97 fps, §3), each moving
// through random targets 3 to 6 frames apart along eased paths with a little noise, as
// the articulators move between targets in §4.2; a few frames per utterance are flagged.
// The argument is N: 250 (80,000 frames) and 2,500 (800,000 frames, about 200,000
// gestures, the paper's scale). Each stage runs once per size on all cores; the counters
// give the input sizes. BM_Ubm runs Baum-Welch to convergence (tolerance 1e-4, at most 20
// iterations) and reports the iterations.

#include "dv/gestures/features.h"
#include "dv/gestures/segmentation.h"
#include "dv/gestures/ubm.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

namespace {

using namespace dv::gestures;

constexpr int kFrames = 320;
constexpr int kDim = 20;

struct Corpus
{
    std::vector<FrameMatrix> c;
    std::vector<std::vector<bool>> flagged;
    std::vector<Segmentation> segmentations;
    std::vector<FrameMatrix> features; // every gesture's
    Hmm ubm;
};

FrameMatrix trajectory(std::mt19937 &rng, std::vector<bool> &flagged)
{
    std::normal_distribution<double> n(0, 1);
    std::uniform_int_distribution<int> gap(3, 6), burst(0, 40);
    FrameMatrix c(kFrames, kDim);
    std::vector<double> from(kDim), to(kDim);
    for (double &v : to)
        v = n(rng);
    int start = 0;
    while (start < kFrames - 1) {
        from = to;
        for (double &v : to)
            v = n(rng);
        const int end = std::min(kFrames - 1, start + gap(rng));
        for (int t = start; t <= end; ++t) {
            const double w = 0.5 * (1 - std::cos(std::numbers::pi * double(t - start) / double(end - start)));
            for (int d = 0; d < kDim; ++d)
                c.at(t, d) = (1 - w) * from[std::size_t(d)] + w * to[std::size_t(d)] + 0.01 * n(rng);
        }
        start = end;
    }
    flagged.assign(kFrames, false);
    if (burst(rng) < 10) { // a quarter of the utterances have a short failed stretch
        const int at = 20 + burst(rng) * 6;
        for (int t = at; t < at + 3; ++t)
            flagged[std::size_t(t)] = true;
    }
    return c;
}

Corpus &corpus(int utterances)
{
    static std::map<int, Corpus> made;
    Corpus &k = made[utterances];
    if (k.c.empty()) {
        std::mt19937 rng(static_cast<std::uint32_t>(utterances));
        for (int u = 0; u < utterances; ++u) {
            std::vector<bool> f;
            k.c.push_back(trajectory(rng, f));
            k.flagged.push_back(std::move(f));
        }
    }
    return k;
}

void counters(benchmark::State &state, const Corpus &k)
{
    state.counters["utterances"] = double(k.c.size());
    state.counters["frames"] = double(k.c.size()) * kFrames;
    state.counters["dim"] = kDim;
    state.counters["gestures"] = double(k.features.size());
}

void BM_Segment(benchmark::State &state)
{
    Corpus &k = corpus(int(state.range(0)));
    for (auto _ : state) {
        k.segmentations.clear();
        for (std::size_t u = 0; u < k.c.size(); ++u)
            k.segmentations.push_back(segment(k.c[u], k.flagged[u], dv::TimeBase::ntsc()));
    }
    std::size_t gestures = 0;
    for (const Segmentation &s : k.segmentations)
        gestures += s.gestures.size();
    counters(state, k);
    state.counters["gestures"] = double(gestures);
    state.counters["mean frames"] = double(k.c.size()) * kFrames / double(gestures);
}

void BM_Features(benchmark::State &state)
{
    Corpus &k = corpus(int(state.range(0)));
    if (k.segmentations.empty())
        for (std::size_t u = 0; u < k.c.size(); ++u)
            k.segmentations.push_back(segment(k.c[u], k.flagged[u], dv::TimeBase::ntsc()));
    for (auto _ : state) {
        k.features.clear();
        for (const Segmentation &s : k.segmentations)
            for (FrameMatrix &f : gestureFeatures(s.trajectory, s.gestures))
                k.features.push_back(std::move(f));
    }
    counters(state, k);
}

void BM_Ubm(benchmark::State &state)
{
    Corpus &k = corpus(int(state.range(0)));
    UbmSummary summary;
    for (auto _ : state)
        k.ubm = trainUbm(k.features, {}, {}, &summary);
    counters(state, k);
    state.counters["iterations"] = summary.iterations;
    state.counters["s/iteration"] = summary.seconds / double(summary.iterations + 1);
    state.SetLabel(summary.briefReport());
}

void BM_SuperFeatures(benchmark::State &state)
{
    Corpus &k = corpus(int(state.range(0)));
    std::vector<double> sf;
    for (auto _ : state) {
        sf = superFeatures(k.ubm, k.features);
        benchmark::DoNotOptimize(sf.data());
    }
    counters(state, k);
    state.counters["super-feature dim"] = k.features.empty() ? 0 : double(sf.size()) / double(k.features.size());
}

// In this order: each stage uses the previous one's result for the same size.
BENCHMARK(BM_Segment)->Arg(250)->Arg(2500)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Features)->Arg(250)->Arg(2500)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_Ubm)->Arg(250)->Arg(2500)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_SuperFeatures)->Arg(250)->Arg(2500)->Iterations(1)->Unit(benchmark::kSecond);

} // namespace

BENCHMARK_MAIN();
