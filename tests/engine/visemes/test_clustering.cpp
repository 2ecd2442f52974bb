// The kNN similarity graph, METIS graph clustering, k-means++, medoids and Dm / Dn, each
// against an independent brute-force computation or synthetic data with known labels.

#include "metisprocess.h"
#include "visemetestdata.h"

#include <dv/core/error.h>
#include <dv/core/parallel.h>
#include <dv/visemes/clustering.h>
#include <dv/visemes/evaluation.h>
#include <dv/visemes/knngraph.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <set>

using namespace dv::visemes;
using dvtest::directDistance;

namespace {

TEST(KnnGraph, MatchesBruteForceOnRandomData)
{
    const std::size_t n = 301, d = 7;
    const auto values = dvtest::randomMatrix(n, d, 5);
    const FeatureView f{values.data(), n, d};
    KnnOptions o;
    o.neighbours = 8;
    o.threads = 2;
    o.queryBlock = 17; // blocks that do not divide n, so every edge case of the tiling runs
    o.referenceBlock = 50;
    const KnnGraph g = buildKnnGraph(f, o);
    ASSERT_EQ(g.rows, n);
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::pair<double, std::int32_t>> all;
        for (std::size_t j = 0; j < n; ++j) {
            if (j != i)
                all.push_back({directDistance(f, i, j), static_cast<std::int32_t>(j)});
        }
        std::sort(all.begin(), all.end());
        for (int t = 0; t < o.neighbours; ++t) {
            ASSERT_EQ(g.neighboursOf(i)[t], all[t].second) << "row " << i << " neighbour " << t;
            ASSERT_NEAR(g.distancesOf(i)[t], all[t].first, 1e-12);
        }
    }
}

// The screening (float or double GEMMs) must never change the answer: the exact k nearest
// by the direct distance, ties to the lower index, even far from the origin (where the
// GEMM form cancels) and with duplicated rows (exact ties).
TEST(KnnGraph, SameResultForAnyThreadCountAndManyBlocks)
{
    // The symmetric search shares every row's candidates between tasks (a lock per
    // block): with many small blocks and a long list, 1, 2 and 5 threads must agree.
    const auto b = dvtest::makeBlobs(6, 70, 12, 1.5, 77);
    KnnOptions o;
    o.neighbours = 50;
    o.queryBlock = 16;
    o.referenceBlock = 16;
    o.threads = 1;
    const KnnGraph one = buildKnnGraph(b.view(), o);
    for (int threads : {2, 5}) {
        o.threads = threads;
        const KnnGraph many = buildKnnGraph(b.view(), o);
        EXPECT_EQ(many.index, one.index) << threads << " threads";
        EXPECT_EQ(many.distance, one.distance) << threads << " threads";
    }
    // And it is the exact answer.
    const FeatureView f = b.view();
    for (std::size_t i = 0; i < f.rows; i += 37) {
        std::vector<std::pair<double, std::int32_t>> all;
        for (std::size_t j = 0; j < f.rows; ++j)
            if (j != i)
                all.emplace_back(directDistance(f, i, j), static_cast<std::int32_t>(j));
        std::sort(all.begin(), all.end());
        for (int t = 0; t < 50; ++t)
            EXPECT_EQ(one.neighboursOf(i)[t], all[static_cast<std::size_t>(t)].second) << "row " << i << ", rank " << t;
    }
}

TEST(KnnGraph, ExactWithTiesFarFromTheOrigin)
{
    const std::size_t n = 420, d = 40;
    auto values = dvtest::randomMatrix(n, d, 9);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < d; ++c)
            values[i * d + c] = 1e6 + 0.01 * values[i * d + c];
        if (i % 7 == 3) // a duplicate of the row before: every query sees exact ties
            std::copy_n(values.begin() + (i - 1) * d, d, values.begin() + i * d);
        if (i % 7 == 5) { // the row before moved by 1e-6 of the spread: near ties float cannot split
            std::copy_n(values.begin() + (i - 1) * d, d, values.begin() + i * d);
            values[i * d + i % d] += 1e-8;
        }
    }
    const FeatureView f{values.data(), n, d};
    for (const bool useFloat : {true, false}) {
        KnnOptions o;
        o.neighbours = 12;
        o.threads = 2;
        o.queryBlock = 33;
        o.referenceBlock = 64;
        o.floatScreening = useFloat;
        const KnnGraph g = buildKnnGraph(f, o);
        for (std::size_t i = 0; i < n; ++i) {
            std::vector<std::pair<double, std::int32_t>> all;
            for (std::size_t j = 0; j < n; ++j) {
                if (j != i)
                    all.push_back({directDistance(f, i, j), static_cast<std::int32_t>(j)});
            }
            std::sort(all.begin(), all.end());
            for (int t = 0; t < o.neighbours; ++t) {
                ASSERT_EQ(g.neighboursOf(i)[t], all[t].second) << "float " << useFloat << ", row " << i << " #" << t;
                ASSERT_EQ(g.distancesOf(i)[t], all[t].first) << "float " << useFloat << ", row " << i << " #" << t;
            }
        }
    }
}

TEST(KnnGraph, SimilarityGraphIsSymmetricAndHoldsEveryNeighbour)
{
    const std::size_t n = 200, d = 5;
    const auto values = dvtest::randomMatrix(n, d, 9);
    const FeatureView f{values.data(), n, d};
    KnnOptions o;
    o.neighbours = 6;
    const KnnGraph knn = buildKnnGraph(f, o);
    const SimilarityGraph g = similarityGraph(knn, {});
    ASSERT_EQ(g.vertices(), n);
    std::map<std::pair<int, int>, int> w;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::int32_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
            ASSERT_NE(g.adjacency[e], static_cast<std::int32_t>(i)) << "self loop";
            ASSERT_GE(g.weights[e], 1);
            ASSERT_LE(g.weights[e], 1000);
            ASSERT_TRUE(w.emplace(std::pair{static_cast<int>(i), g.adjacency[e]}, g.weights[e]).second) << "duplicate";
        }
    }
    for (const auto &[e, weight] : w) {
        const auto back = w.find({e.second, e.first});
        ASSERT_NE(back, w.end()) << e.first << "-" << e.second << " has no reverse";
        EXPECT_EQ(back->second, weight);
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (int t = 0; t < knn.neighbours; ++t)
            EXPECT_TRUE(w.count({static_cast<int>(i), knn.neighboursOf(i)[t]})) << i;
    }
    EXPECT_EQ(w.size(), 2 * g.edges());
}

// Thresholds calibrated with the DISABLED_ test below on seeds 1001..1020 (the checked
// seed, 7, is not among them): METIS found every blob on all 20 (ARI 1.0); greedy k-means++
// on 19, and on one merged two blobs and split another (ARI 0.834), a local minimum.
constexpr double kMetisMinAri = 0.95;
constexpr double kKMeansMinAri = 0.80;
constexpr int kBlobClusters = 8, kBlobSize = 60;
constexpr std::size_t kBlobDims = 30;

double metisAri(std::uint64_t seed)
{
    const auto b = dvtest::makeBlobs(kBlobClusters, kBlobSize, kBlobDims, 3.0, seed);
    KnnOptions ko;
    ko.neighbours = 10;
    const auto graph = similarityGraph(buildKnnGraph(b.view(), ko), {});
    GraphClusterOptions go;
    go.clusters = kBlobClusters;
    return dvtest::adjustedRandIndex(partitionGraph(graph, go).labels, b.truth);
}

double kmeansAri(std::uint64_t seed)
{
    const auto b = dvtest::makeBlobs(kBlobClusters, kBlobSize, kBlobDims, 3.0, seed);
    KMeansOptions o;
    o.clusters = kBlobClusters;
    o.seed = seed;
    return dvtest::adjustedRandIndex(kmeansPlusPlus(b.view(), o).labels, b.truth);
}

TEST(GraphClustering, DISABLED_CalibrateBlobThresholds)
{
    double mm = 1, mk = 1;
    for (std::uint64_t s = 1001; s <= 1020; ++s) {
        const double m = metisAri(s), k = kmeansAri(s);
        std::printf("seed %llu: METIS ARI %.4f, k-means++ ARI %.4f\n", static_cast<unsigned long long>(s), m, k);
        mm = std::min(mm, m);
        mk = std::min(mk, k);
    }
    std::printf("minimum: METIS %.4f, k-means++ %.4f\n", mm, mk);
}

TEST(GraphClustering, MetisRecoversGaussianBlobs)
{
    EXPECT_GE(metisAri(7), kMetisMinAri);
}

TEST(GraphClustering, SameSeedSamePartition)
{
    const auto b = dvtest::makeBlobs(4, 40, 10, 1.0, 3); // overlapping, so the seed matters
    const auto graph = similarityGraph(buildKnnGraph(b.view(), {}), {});
    GraphClusterOptions go;
    go.clusters = 6;
    EXPECT_EQ(partitionGraph(graph, go).labels, partitionGraph(graph, go).labels);
    go.recursive = true;
    const Clustering r = partitionGraph(graph, go);
    EXPECT_EQ(r.method, "metis-recursive");
    EXPECT_EQ(*std::max_element(r.labels.begin(), r.labels.end()), 5);
}

// The sweep runs several k at once; each partition must be the one a lone call gives.
TEST(GraphClustering, ConcurrentPartitionsEqualSerialOnes)
{
    const auto b = dvtest::makeBlobs(60, 40, 20, 1.0, 5);
    const auto graph = similarityGraph(buildKnnGraph(b.view(), {}), {});
    std::vector<int> ks;
    for (int k = 20; k <= 100; k += 5)
        ks.push_back(k);
    std::vector<std::vector<std::int32_t>> serial(ks.size()), concurrent(ks.size());
    for (std::size_t p = 0; p < ks.size(); ++p) {
        GraphClusterOptions go;
        go.clusters = ks[p];
        serial[p] = partitionGraph(graph, go).labels;
    }
    for (int round = 0; round < 3; ++round) {
        dv::parallelFor(ks.size(), 2, [&](std::size_t p, const std::atomic<bool> &) {
            GraphClusterOptions go;
            go.clusters = ks[p];
            concurrent[p] = partitionGraph(graph, go).labels;
        });
        for (std::size_t p = 0; p < ks.size(); ++p)
            EXPECT_EQ(concurrent[p], serial[p]) << "k = " << ks[p] << ", round " << round;
    }
}

TEST(GraphClustering, ChildProcessesGiveTheInProcessPartitions)
{
    // The sweep runs METIS for several k at once, each call in a forked child
    // (metisprocess.h): concurrently, the partitions must equal the serial in-process ones.
    const auto b = dvtest::makeBlobs(60, 40, 20, 1.0, 5);
    const auto graph = similarityGraph(buildKnnGraph(b.view(), {}), {});
    std::vector<int> ks;
    for (int k = 20; k <= 100; k += 10)
        ks.push_back(k);
    std::vector<dv::visemes::Clustering> serial(ks.size()), child(ks.size());
    for (std::size_t p = 0; p < ks.size(); ++p) {
        GraphClusterOptions go;
        go.clusters = ks[p];
        serial[p] = partitionGraph(graph, go);
    }
    dv::parallelFor(ks.size(), 2, [&](std::size_t p, const std::atomic<bool> &stop) {
        GraphClusterOptions go;
        go.clusters = ks[p];
        child[p] = dv::visemes::detail::partitionGraphInChild(graph, go, &stop);
    });
    for (std::size_t p = 0; p < ks.size(); ++p) {
        EXPECT_EQ(child[p].labels, serial[p].labels) << "k = " << ks[p];
        EXPECT_EQ(child[p].edgeCut, serial[p].edgeCut) << "k = " << ks[p];
        EXPECT_EQ(child[p].method, "metis-kway");
    }
    // Errors come back as from partitionGraph.
    GraphClusterOptions tooMany;
    tooMany.clusters = static_cast<int>(graph.vertices()) + 1;
    EXPECT_THROW(dv::visemes::detail::partitionGraphInChild(graph, tooMany), dv::Error);
}

TEST(GraphClustering, StoppingKillsTheMetisProcess)
{
    const auto b = dvtest::makeBlobs(60, 40, 20, 1.0, 5);
    const auto graph = similarityGraph(buildKnnGraph(b.view(), {}), {});
    GraphClusterOptions go;
    go.clusters = 50;
    const std::atomic<bool> stop{true};
    EXPECT_THROW(dv::visemes::detail::partitionGraphInChild(graph, go, &stop), dv::Cancelled);
}

TEST(GraphClustering, RefusesMoreClustersThanGestures)
{
    const auto b = dvtest::makeBlobs(2, 10, 3, 1.0, 3);
    const auto graph = similarityGraph(buildKnnGraph(b.view(), {}), {});
    GraphClusterOptions go;
    go.clusters = 21;
    EXPECT_THROW(partitionGraph(graph, go), dv::Error);
}

TEST(KMeans, RecoversGaussianBlobs)
{
    EXPECT_GE(kmeansAri(7), kKMeansMinAri);
}

TEST(KMeans, ResultIsALloydFixedPoint)
{
    // Overlapping blobs, so the seeding alone is far from converged: at the end every row
    // is nearest to the mean of its own cluster, and the inertia is the one of those means.
    const auto b = dvtest::makeBlobs(4, 100, 8, 0.7, 12);
    const FeatureView f = b.view();
    KMeansOptions o; // default tolerance
    o.clusters = 6;
    o.maxIterations = 1000;
    const Clustering c = kmeansPlusPlus(f, o);
    std::vector<std::vector<double>> mean(6, std::vector<double>(f.cols, 0.0));
    std::vector<int> count(6, 0);
    for (std::size_t i = 0; i < f.rows; ++i) {
        ++count[c.labels[i]];
        for (std::size_t d = 0; d < f.cols; ++d)
            mean[c.labels[i]][d] += f.row(i)[d];
    }
    double inertia = 0;
    for (std::size_t i = 0; i < f.rows; ++i) {
        auto sq = [&](int k) {
            double s = 0;
            for (std::size_t d = 0; d < f.cols; ++d)
                s += std::pow(f.row(i)[d] - mean[k][d] / count[k], 2);
            return s;
        };
        for (int k = 0; k < 6; ++k)
            ASSERT_LE(sq(c.labels[i]), sq(k) + 1e-9) << "row " << i << " is nearer to cluster " << k;
        inertia += sq(c.labels[i]);
    }
    EXPECT_NEAR(c.inertia, inertia, 1e-9 * inertia);
    EXPECT_GT(c.iterations, 1);
}

TEST(KMeans, DeterministicForASeedWhateverTheThreads)
{
    const auto b = dvtest::makeBlobs(5, 300, 12, 1.0, 4);
    KMeansOptions o;
    o.clusters = 9;
    o.seed = 77;
    o.threads = 1;
    const Clustering one = kmeansPlusPlus(b.view(), o);
    o.threads = 2;
    const Clustering two = kmeansPlusPlus(b.view(), o);
    EXPECT_EQ(one.labels, two.labels);
    EXPECT_EQ(one.inertia, two.inertia);
}

std::size_t bruteMedoid(const FeatureView &f, const std::vector<std::int32_t> &labels, int c)
{
    std::size_t best = 0;
    double bestSum = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < f.rows; ++i) {
        if (labels[i] != c)
            continue;
        double s = 0;
        for (std::size_t j = 0; j < f.rows; ++j)
            s += labels[j] == c ? directDistance(f, i, j) : 0;
        if (s < bestSum) {
            bestSum = s;
            best = i;
        }
    }
    return best;
}

double sumTo(const FeatureView &f, const std::vector<std::int32_t> &labels, std::size_t m)
{
    double s = 0;
    for (std::size_t j = 0; j < f.rows; ++j)
        s += labels[j] == labels[m] ? directDistance(f, m, j) : 0;
    return s;
}

TEST(Medoids, EqualBruteForce)
{
    const auto b = dvtest::makeBlobs(4, 75, 9, 1.5, 21);
    Clustering c;
    c.clusters = 5; // one more than the blobs: cluster 4 stays empty
    c.labels = b.truth;
    const auto medoids = clusterMedoids(b.view(), c);
    ASSERT_EQ(medoids.size(), 5u);
    for (int k = 0; k < 4; ++k)
        EXPECT_EQ(static_cast<std::size_t>(medoids[k]), bruteMedoid(b.view(), b.truth, k)) << "cluster " << k;
    EXPECT_EQ(medoids[4], -1);

    // The large-cluster path (candidates nearest the centroid) on the same clusters: within
    // 0.5% of the optimal sum of distances.
    MedoidOptions o;
    o.exactLimit = 10;
    o.candidates = 16;
    const auto approx = clusterMedoids(b.view(), c, o);
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(b.truth[approx[k]], k);
        EXPECT_LE(sumTo(b.view(), b.truth, approx[k]), 1.005 * sumTo(b.view(), b.truth, medoids[k])) << k;
    }
}

TEST(Medoids, AreMediansNotMeans)
{
    // On a line, {0, 1, 2, 3, 100}: the sum of distances is least at 2 (102), while the
    // sum of squares is least at the row nearest the mean 21.2, which is 3. A second
    // cluster {50, 51} has a tie, broken to the lower row.
    const std::vector<double> v = {3, 100, 50, 0, 2, 51, 1};
    const FeatureView f{v.data(), v.size(), 1};
    Clustering c;
    c.clusters = 2;
    c.labels = {0, 0, 1, 0, 0, 1, 0};
    const auto m = clusterMedoids(f, c);
    EXPECT_EQ(m[0], 4);
    EXPECT_EQ(m[1], 2);
}

TEST(ClusterQuality, DmAndDnEqualANaiveComputation)
{
    const auto b = dvtest::makeBlobs(3, 50, 6, 0.8, 33); // overlapping, so Dn is not trivial
    const FeatureView f = b.view();
    Clustering c;
    c.clusters = 3;
    c.labels = b.truth;
    const auto medoids = clusterMedoids(f, c);

    double dm = 0, dn = 0;
    for (std::size_t i = 0; i < f.rows; ++i) {
        dm += directDistance(f, i, medoids[b.truth[i]]);
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < f.rows; ++j) {
            if (b.truth[j] != b.truth[i])
                nearest = std::min(nearest, directDistance(f, i, j));
        }
        dn += nearest;
    }
    dm /= f.rows;
    dn /= f.rows;

    const ClusterQuality full = clusterQuality(f, b.truth, medoids, nullptr, 2);
    EXPECT_NEAR(full.dm, dm, 1e-12 * dm);
    EXPECT_NEAR(full.dn, dn, 1e-9 * dn);
    EXPECT_EQ(full.dnFullSearches, f.rows);

    // From a short neighbour list: most rows read Dn from it, the rest are searched.
    KnnOptions ko;
    ko.neighbours = 4;
    const KnnGraph knn = buildKnnGraph(f, ko);
    const ClusterQuality listed = clusterQuality(f, b.truth, medoids, &knn, 2);
    EXPECT_NEAR(listed.dn, dn, 1e-9 * dn);
    EXPECT_GT(listed.dnFullSearches, 0u);
    EXPECT_LT(listed.dnFullSearches, f.rows);
}

TEST(ClusterQuality, SampledDnIsTheNaiveMeanOverTheSample)
{
    const auto b = dvtest::makeBlobs(4, 60, 6, 0.9, 41);
    const FeatureView f = b.view();
    Clustering c;
    c.clusters = 4;
    c.labels = b.truth;
    const auto medoids = clusterMedoids(f, c);

    const std::vector<std::int32_t> rows = dnSampleRows(f.rows, 50);
    ASSERT_EQ(rows.size(), 50u);
    EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
    EXPECT_EQ(std::set<std::int32_t>(rows.begin(), rows.end()).size(), rows.size());
    EXPECT_EQ(dnSampleRows(f.rows, 50), rows); // the same rows every time
    EXPECT_EQ(dnSampleRows(f.rows, 0).size(), f.rows);
    EXPECT_EQ(dnSampleRows(f.rows, f.rows + 5).size(), f.rows);

    std::vector<double> nearest;
    for (std::int32_t i : rows) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < f.rows; ++j) {
            if (b.truth[j] != b.truth[static_cast<std::size_t>(i)])
                best = std::min(best, directDistance(f, static_cast<std::size_t>(i), j));
        }
        nearest.push_back(best);
    }
    const double mean = std::accumulate(nearest.begin(), nearest.end(), 0.0) / 50.0;
    double ss = 0;
    for (double v : nearest)
        ss += (v - mean) * (v - mean);
    const double se = std::sqrt(ss / 49.0 / 50.0 * (1.0 - 50.0 / static_cast<double>(f.rows)));

    KnnOptions ko;
    ko.neighbours = 4;
    const KnnGraph knn = buildKnnGraph(f, ko);
    for (const KnnGraph *list : {static_cast<const KnnGraph *>(nullptr), &knn}) {
        const ClusterQuality q = clusterQuality(f, b.truth, medoids, list, 2, 50);
        EXPECT_NEAR(q.dn, mean, 1e-9 * mean);
        EXPECT_NEAR(q.dnStandardError, se, 1e-9 * se);
        EXPECT_EQ(q.dnRows, 50u);
        EXPECT_LE(q.dnFullSearches, 50u);
    }
    // And it estimates the mean over all rows: within 3 standard errors of it.
    const ClusterQuality all = clusterQuality(f, b.truth, medoids, &knn, 2);
    EXPECT_EQ(all.dnRows, f.rows);
    EXPECT_EQ(all.dnStandardError, 0.0);
    EXPECT_NEAR(mean, all.dn, 3 * se);
}

} // namespace
