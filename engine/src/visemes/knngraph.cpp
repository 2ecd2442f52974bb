#include <dv/visemes/knngraph.h>

#include "blockdistance.h"

#include <dv/core/error.h>
#include <dv/core/parallel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace dv::visemes {

bool KnnOptions::isValid(std::string *error) const
{
    auto fail = [&](const char *m) {
        if (error)
            *error = m;
        return false;
    };
    if (neighbours < 1)
        return fail("the number of neighbours must be at least 1");
    if (threads < 0)
        return fail("the thread count must not be negative");
    if (queryBlock < 1 || referenceBlock < 1)
        return fail("the block sizes must be at least 1");
    return true;
}

bool SimilarityOptions::isValid(std::string *error) const
{
    auto fail = [&](const char *m) {
        if (error)
            *error = m;
        return false;
    };
    if (neighbours < 0)
        return fail("the number of graph neighbours must not be negative");
    if (scaleNeighbour < 1)
        return fail("the scale neighbour must be at least 1");
    if (maxWeight < 1)
        return fail("the largest edge weight must be at least 1");
    return true;
}

std::string KnnGraph::briefReport() const
{
    char buf[160];
    std::snprintf(buf, sizeof buf, "kNN graph: %zu rows, %d neighbours each, exact, %.2f s", rows, neighbours,
                  seconds);
    return buf;
}

namespace {

// Row i's best `k` so far, ascending by (distance, index).
struct BoundedList
{
    double *d;
    std::int32_t *idx;
    int k;

    void offer(double dist, std::int32_t j)
    {
        if (dist > d[k - 1] || (dist == d[k - 1] && j >= idx[k - 1]))
            return;
        int p = k - 1;
        while (p > 0 && (d[p - 1] > dist || (d[p - 1] == dist && idx[p - 1] > j))) {
            d[p] = d[p - 1];
            idx[p] = idx[p - 1];
            --p;
        }
        d[p] = dist;
        idx[p] = j;
    }
};

} // namespace

KnnGraph buildKnnGraph(FeatureView features, const KnnOptions &options, const ProgressCallback &progress)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("nearest-neighbour search: " + why);
    checkFeatures(features);
    const std::size_t n = features.rows;
    const int k = options.neighbours;
    if (static_cast<std::size_t>(k) >= n)
        throw Error("nearest-neighbour search: " + std::to_string(k) + " neighbours need more than " +
                    std::to_string(n) + " gestures");
    const auto start = std::chrono::steady_clock::now();

    const detail::ConstRowMap x = detail::asMatrix(features);
    const Eigen::VectorXd norms = x.rowwise().squaredNorm();

    KnnGraph g;
    g.rows = n;
    g.neighbours = k;
    g.index.assign(n * k, std::numeric_limits<std::int32_t>::max());
    g.distance.assign(n * k, std::numeric_limits<double>::infinity());

    const Eigen::Index qb = options.queryBlock, rb = options.referenceBlock;
    const std::size_t blocks = (n + qb - 1) / qb;
    const Eigen::Index rows = static_cast<Eigen::Index>(n);
    parallelFor(
        blocks, options.threads,
        [&](std::size_t b, const std::atomic<bool> &stop) {
            const Eigen::Index q0 = static_cast<Eigen::Index>(b) * qb;
            const Eigen::Index nq = std::min(qb, rows - q0);
            Eigen::MatrixXd d2;
            for (Eigen::Index r0 = 0; r0 < rows && !stop; r0 += rb) {
                const Eigen::Index nr = std::min(rb, rows - r0);
                detail::squaredDistances(x.middleRows(q0, nq), norms.segment(q0, nq), x.middleRows(r0, nr),
                                         norms.segment(r0, nr), d2);
                for (Eigen::Index i = 0; i < nq; ++i) {
                    const std::size_t row = static_cast<std::size_t>(q0 + i);
                    BoundedList list{g.distance.data() + row * k, g.index.data() + row * k, k};
                    for (Eigen::Index j = 0; j < nr; ++j) {
                        if (r0 + j != q0 + i)
                            list.offer(d2(i, j), static_cast<std::int32_t>(r0 + j));
                    }
                }
            }
            // Recompute the kept distances directly and re-sort: the GEMM form loses digits
            // when ||a||^2 >> ||a - b||^2.
            for (Eigen::Index i = 0; i < nq; ++i) {
                const std::size_t row = static_cast<std::size_t>(q0 + i);
                std::int32_t *idx = g.index.data() + row * k;
                double *dist = g.distance.data() + row * k;
                std::vector<std::pair<double, std::int32_t>> tmp(k);
                for (int t = 0; t < k; ++t)
                    tmp[t] = {detail::distance(features.row(row), features.row(idx[t]), features.cols), idx[t]};
                std::sort(tmp.begin(), tmp.end());
                for (int t = 0; t < k; ++t) {
                    dist[t] = tmp[t].first;
                    idx[t] = tmp[t].second;
                }
            }
        },
        [&](std::size_t done) {
            return !progress || progress(static_cast<double>(done) / static_cast<double>(blocks), "nearest neighbours");
        });
    g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return g;
}

SimilarityGraph similarityGraph(const KnnGraph &knn, const SimilarityOptions &options)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("similarity graph: " + why);
    const std::size_t n = knn.rows;
    const int k = options.neighbours == 0 ? knn.neighbours : std::min(options.neighbours, knn.neighbours);
    if (n == 0 || k == 0)
        throw Error("similarity graph: the neighbour graph is empty");

    // sigma_i: distance to the scaleNeighbour-th neighbour (Zelnik-Manor & Perona 2004). A
    // row with duplicates can have sigma 0; it borrows the smallest positive sigma.
    const int s = std::min(options.scaleNeighbour, k) - 1;
    std::vector<double> sigma(n);
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        sigma[i] = knn.distancesOf(i)[s];
        if (sigma[i] > 0)
            smallest = std::min(smallest, sigma[i]);
    }
    if (!std::isfinite(smallest))
        smallest = 1;
    for (double &v : sigma)
        v = v > 0 ? v : smallest;

    // The union of the directed kNN relations, each undirected edge once as (low, high).
    struct Edge
    {
        std::int32_t a, b;
        double d;
    };
    std::vector<Edge> edges;
    edges.reserve(n * k);
    for (std::size_t i = 0; i < n; ++i) {
        for (int t = 0; t < k; ++t) {
            const std::int32_t j = knn.neighboursOf(i)[t];
            const auto a = static_cast<std::int32_t>(std::min<std::size_t>(i, j));
            const auto b = static_cast<std::int32_t>(std::max<std::size_t>(i, j));
            edges.push_back({a, b, knn.distancesOf(i)[t]});
        }
    }
    std::sort(edges.begin(), edges.end(), [](const Edge &l, const Edge &r) { return l.a != r.a ? l.a < r.a : l.b < r.b; });
    edges.erase(std::unique(edges.begin(), edges.end(), [](const Edge &l, const Edge &r) { return l.a == r.a && l.b == r.b; }),
                edges.end());

    const std::uint64_t entries = 2 * static_cast<std::uint64_t>(edges.size());
    constexpr std::uint64_t kWeightBudget = 1ull << 30;
    if (entries >= kWeightBudget)
        throw Error("similarity graph: " + std::to_string(entries) +
                    " adjacency entries do not fit METIS's 32-bit indices; use fewer neighbours");
    SimilarityGraph g;
    g.weightScale = static_cast<double>(std::min<std::uint64_t>(options.maxWeight, kWeightBudget / entries));

    std::vector<std::int32_t> degree(n, 0);
    for (const Edge &e : edges) {
        ++degree[e.a];
        ++degree[e.b];
    }
    g.offsets.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        g.offsets[i + 1] = g.offsets[i] + degree[i];
    g.adjacency.resize(entries);
    g.weights.resize(entries);
    std::vector<std::int32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
    for (const Edge &e : edges) {
        const double sim = std::exp(-e.d * e.d / (sigma[e.a] * sigma[e.b]));
        const auto w = static_cast<std::int32_t>(std::max(1.0, std::round(sim * g.weightScale)));
        g.adjacency[fill[e.a]] = e.b;
        g.weights[fill[e.a]++] = w;
        g.adjacency[fill[e.b]] = e.a;
        g.weights[fill[e.b]++] = w;
    }
    // Rows are ascending by neighbour: edges are sorted by (a, b), so b's list receives its
    // lower neighbours in order before its higher ones.
    return g;
}

} // namespace dv::visemes
