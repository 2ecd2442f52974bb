// The sample corpus's speed. Run: bench_sample [--benchmark_filter=...]
//
// BM_RenderFrame/W/H: one frame rendered (skin, neck, lips, teeth, tongue, noise), one thread.
// BM_SimulateSentence: articulation, head motion and landmarks of one sentence (about 90
//   frames), what landmarks-only mode does per sentence before writing its files.
// BM_LandmarksOnlyCorpus/N: the whole landmarks-only generator for N sentences, files
//   included, on all cores (the paper's corpus size is 2542).
// BM_VideoCorpus/N: the whole generator with video for N sentences, without Festival.

#include "dv/sample/renderer.h"
#include "dv/sample/samplecorpus.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include <unistd.h>

namespace {

using namespace dv::sample;

void BM_RenderFrame(benchmark::State &state)
{
    const FrameLayout layout = FrameLayout::forSize(int(state.range(0)), int(state.range(1)));
    const MouthRenderer renderer(layout, 1);
    const auto plans = planUtterances(1, 1);
    const UtteranceMotion m = simulate(plans[0], layout);
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(renderer.render(m.shapes[k], m.pose[k], m.lighting[k], k));
        k = (k + 1) % m.shapes.size();
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()));
    state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_SimulateSentence(benchmark::State &state)
{
    const FrameLayout layout = FrameLayout::forSize(320, 240);
    const auto plans = planUtterances(64, 2);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(simulate(plans[i], layout));
        i = (i + 1) % plans.size();
    }
    state.counters["sentences/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateSentence)->Unit(benchmark::kMillisecond);

std::filesystem::path scratch(const char *name)
{
    const auto p = std::filesystem::temp_directory_path() / (std::string("dvbench-") + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    return p;
}

void BM_LandmarksOnlyCorpus(benchmark::State &state)
{
    const auto dir = scratch("landmarks");
    for (auto _ : state) {
        SampleCorpusOptions o;
        o.outDir = dir;
        o.sentences = int(state.range(0));
        o.landmarksOnly = true;
        benchmark::DoNotOptimize(generateSampleCorpus(o));
    }
    std::filesystem::remove_all(dir);
    state.counters["sentences/s"] =
        benchmark::Counter(double(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LandmarksOnlyCorpus)->Arg(100)->Arg(2542)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_VideoCorpus(benchmark::State &state)
{
    const auto dir = scratch("video");
    std::int64_t frames = 0;
    for (auto _ : state) {
        SampleCorpusOptions o;
        o.outDir = dir;
        o.sentences = int(state.range(0));
        o.speech = SpeechSource::Shipped;
        frames += generateSampleCorpus(o).frames;
    }
    std::filesystem::remove_all(dir);
    state.counters["frames/s"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
    state.counters["sentences/s"] =
        benchmark::Counter(double(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VideoCorpus)->Arg(100)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

} // namespace

BENCHMARK_MAIN();
