// Viseme discovery's clustering at scale (issue 9: a whole sweep at N = 200,000 gestures,
// D = 180, under 10 minutes on 2 cores). Synthetic super-features: 300 Gaussian centres in
// 180-D (N(0, 1.5^2) per dimension) with unit noise, so that the kNN graph, METIS and the
// Dn searches meet structure like clustered gestures, not uniform noise.
//
// Run: bench_visemes [--benchmark_filter=...]; the size comes from DV_BENCH_ROWS (default
// 20000) so that the full size is one environment variable away:
//   DV_BENCH_ROWS=200000 bench_visemes --benchmark_filter=Knn
//
// BM_KnnGraph: exact 10-NN (and the 50-NN list a sweep keeps for Dn) over all rows, 2 threads.
// BM_MetisCluster: one METIS k-way partition of the 10-NN similarity graph into 40, 150 and 600
// parts.
// BM_KMeans: greedy k-means++ with k = 150, 2 threads.
// BM_Sweep: the graph method for k = 40, 45, ..., 600: METIS, medoids, Dm and Dn per k
// (DV_BENCH_SWEEP=first:last:step for another range), each k's time printed.

#include "dv/visemes/clustering.h"
#include "dv/visemes/evaluation.h"
#include "dv/visemes/knngraph.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>

using namespace dv::visemes;

namespace {

constexpr std::size_t kDims = 180;

std::size_t rows()
{
    const char *env = std::getenv("DV_BENCH_ROWS");
    return env ? std::strtoull(env, nullptr, 10) : 20000;
}

const std::vector<double> &features()
{
    static const std::vector<double> values = [] {
        const std::size_t n = rows();
        std::mt19937_64 rng(2012);
        std::normal_distribution<double> normal;
        std::vector<double> centres(300 * kDims);
        for (double &c : centres)
            c = 1.5 * normal(rng);
        std::vector<double> v(n * kDims);
        std::uniform_int_distribution<int> which(0, 299);
        for (std::size_t i = 0; i < n; ++i) {
            const int c = which(rng);
            for (std::size_t d = 0; d < kDims; ++d)
                v[i * kDims + d] = centres[c * kDims + d] + normal(rng);
        }
        std::printf("synthetic super-features: N = %zu, D = %zu\n", n, kDims);
        return v;
    }();
    return values;
}

FeatureView view()
{
    return {features().data(), features().size() / kDims, kDims};
}

void label(benchmark::State &state)
{
    state.counters["N"] = static_cast<double>(view().rows);
    state.counters["D"] = static_cast<double>(kDims);
}

void BM_KnnGraph(benchmark::State &state)
{
    KnnOptions o;
    o.neighbours = static_cast<int>(state.range(0));
    o.threads = 2;
    for (auto _ : state)
        benchmark::DoNotOptimize(buildKnnGraph(view(), o));
    label(state);
}

const SimilarityGraph &graph()
{
    static const SimilarityGraph g = [] {
        KnnOptions o;
        o.threads = 2;
        return similarityGraph(buildKnnGraph(view(), o), {});
    }();
    return g;
}

void BM_MetisCluster(benchmark::State &state)
{
    const SimilarityGraph &g = graph();
    GraphClusterOptions o;
    o.clusters = static_cast<int>(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(partitionGraph(g, o));
    label(state);
    state.counters["edges"] = static_cast<double>(g.edges());
}

void BM_Medoids(benchmark::State &state)
{
    GraphClusterOptions o;
    o.clusters = static_cast<int>(state.range(0));
    const Clustering c = partitionGraph(graph(), o);
    for (auto _ : state)
        benchmark::DoNotOptimize(clusterMedoids(view(), c));
    label(state);
}

void BM_KMeans(benchmark::State &state)
{
    KMeansOptions o;
    o.clusters = 150;
    o.threads = 2;
    int iterations = 0;
    for (auto _ : state)
        iterations = kmeansPlusPlus(view(), o).iterations;
    label(state);
    state.counters["iterations"] = iterations;
}

void BM_Sweep(benchmark::State &state)
{
    SweepOptions o;
    o.threads = 2;
    o.knn.threads = 2;
    // DV_BENCH_SWEEP=first:last:step narrows the range (default the paper's 40:600:5).
    if (const char *env = std::getenv("DV_BENCH_SWEEP"))
        std::sscanf(env, "%d:%d:%d", &o.first, &o.last, &o.step);
    for (auto _ : state) {
        const SweepResult r = sweepClusterCounts(view(), o);
        for (const SweepPoint &p : r.points)
            std::printf("  k = %3d: %7.2f s, Dn full searches %6zu, Dm %.4f, Dn %.4f\n", p.k, p.seconds, p.dnFullSearches,
                        p.dm, p.dn);
        std::size_t searched = 0;
        for (const SweepPoint &p : r.points)
            searched += p.dnFullSearches;
        std::printf("%s; Dn full searches %zu over all k (%zu at k=40)\n", r.briefReport().c_str(), searched,
                    r.points.front().dnFullSearches);
        state.counters["knn_s"] = r.knnSeconds;
        state.counters["per_k_s"] = r.sweepSeconds;
        state.counters["knee"] = r.kneeK;
    }
    label(state);
}

BENCHMARK(BM_KnnGraph)->Arg(10)->Arg(50)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_MetisCluster)->Arg(40)->Arg(150)->Arg(600)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_Medoids)->Arg(40)->Arg(150)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_KMeans)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_Sweep)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
