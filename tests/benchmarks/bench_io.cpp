// Label parsing and frame access. Run: bench_io [--benchmark_filter=...]
//
// BM_TextGridParse/N: a TextGrid with two tiers of N intervals each, parsed from memory.
// BM_FrameSequential vs BM_FrameRandom: the GRID clip (75 frames, 360x288, MPEG-1) read in
// order vs in shuffled order; the ratio is the price of exact seeking in MPEG-1.

#include "dv/io/textgrid.h"
#include "dv/media/video.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <random>

namespace {

std::string makeTextGrid(int n)
{
    dv::TierSet set;
    dv::Tier words = dv::Tier::intervalTier("words", 0, 0);
    dv::Tier phones = dv::Tier::intervalTier("phones", 0, 0);
    double t = 0;
    for (int i = 0; i < n; ++i) {
        words.intervals.push_back({t, t + 0.0731, "word" + std::to_string(i)});
        phones.intervals.push_back({t, t + 0.0731, "AH0"});
        t += 0.0731;
    }
    words.xmax = phones.xmax = set.xmax = t;
    set.tiers = {words, phones};
    return dv::io::formatTextGrid(set);
}

void BM_TextGridParse(benchmark::State &state)
{
    const std::string text = makeTextGrid(int(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(dv::io::parseTextGrid(text, "bench.TextGrid"));
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(text.size()));
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0) * 2);
}
BENCHMARK(BM_TextGridParse)->Arg(100)->Arg(10000);

const std::filesystem::path kGrid = std::filesystem::path(DV_TEST_DATA_DIR) / "real/video/grid-bbaf2n.mpg";

void BM_FrameSequential(benchmark::State &state)
{
    for (auto _ : state) {
        dv::VideoReader reader(kGrid);
        for (std::int64_t i = 0; i < reader.info().frameCount; ++i)
            benchmark::DoNotOptimize(reader.frame(i));
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * 75);
}
BENCHMARK(BM_FrameSequential)->Unit(benchmark::kMillisecond);

void BM_FrameRandom(benchmark::State &state)
{
    std::vector<std::int64_t> order(75);
    for (int i = 0; i < 75; ++i)
        order[std::size_t(i)] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937(1));
    for (auto _ : state) {
        dv::VideoReader reader(kGrid);
        for (std::int64_t i : order)
            benchmark::DoNotOptimize(reader.frame(i));
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * 75);
}
BENCHMARK(BM_FrameRandom)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
