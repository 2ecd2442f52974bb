#include <dv/visemes/knngraph.h>

#include "blas.h"
#include "blockdistance.h"

#include <dv/core/error.h>
#include <dv/core/parallel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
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

// One query row's candidates: every row whose screened squared distance (GEMM form, in
// Scalar) lies within `margin` of the k-th smallest screened so far. `margin` is twice a
// rigorous bound of the screening's error against the direct double distance, so no row
// of the exact k nearest is ever dropped.
// Kept as (screened value in Scalar, row): 8 bytes in float, and every row's list lives
// for the whole search.
template<typename Scalar>
struct Candidates
{
    std::vector<std::pair<Scalar, std::int32_t>> kept;
    double limit = std::numeric_limits<double>::infinity();
    double margin = 0;
    int k = 0;

    // Keeps every candidate within `margin` of the k-th smallest; a list that grew far past
    // `capacity` before its first prune gives the memory back.
    void prune(std::size_t capacity)
    {
        if (kept.size() < static_cast<std::size_t>(k))
            return;
        std::nth_element(kept.begin(), kept.begin() + (k - 1), kept.end());
        limit = static_cast<double>(kept[static_cast<std::size_t>(k - 1)].first) + margin;
        std::erase_if(kept, [&](const auto &c) { return static_cast<double>(c.first) > limit; });
        if (kept.capacity() > 2 * capacity) {
            std::vector<std::pair<Scalar, std::int32_t>> smaller;
            smaller.reserve(capacity);
            smaller.assign(kept.begin(), kept.end());
            kept.swap(smaller);
        }
    }
};

// Rows screened per branch-free test in the scans below.
constexpr Eigen::Index kScanChunk = 64;

// The smallest Scalar >= limit, so that v <= atLeast(limit) holds whenever double(v) <= limit.
template<typename Scalar>
Scalar atLeast(double limit)
{
    Scalar s = static_cast<Scalar>(limit);
    if (static_cast<double>(s) < limit)
        s = std::nextafter(s, std::numeric_limits<Scalar>::infinity());
    return s;
}

template<typename Scalar>
void searchKnn(FeatureView features, const KnnOptions &options, KnnGraph &g, const ProgressCallback &progress)
{
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
    const std::size_t n = features.rows, dims = features.cols;
    const int k = options.neighbours;
    // Centred (distances do not change; the GEMM form loses less to cancellation), in Scalar.
    const detail::ConstRowMap x = detail::asMatrix(features);
    const Eigen::RowVectorXd mean = x.colwise().mean();
    const Matrix y = (x.rowwise() - mean).template cast<Scalar>();
    const Vector norms = y.rowwise().squaredNorm();
    const double maxNorm = std::sqrt(static_cast<double>(norms.maxCoeff()));
    // Against the direct double distance of the original rows, a screened squared distance
    // errs by less than (2 D + 8) u S^2, S = |a| + |b| (centred norms), u the unit roundoff
    // of Scalar: rounding the centred rows (2 u S^2) plus a GEMM-form dot product of length
    // D and its norms and sums in Scalar ((D + 4) u S^2 at most); doubled for safety. The
    // margin is twice that: one bound for each side of a comparison.
    const double u = std::numeric_limits<Scalar>::epsilon() / 2;
    const double errorPerS2 = 2.0 * (2.0 * static_cast<double>(dims) + 8.0) * u;

    // Every row's candidates live for the whole search: the distance matrix is symmetric,
    // so each pair of blocks (b, c), c >= b, is multiplied once and serves both the rows of
    // b (against c) and the rows of c (against b). Rows of block b are touched by the task
    // of b and by every earlier task, so each block's candidates have a lock. The kept set
    // does not depend on the order candidates arrive in (every row within the margin of
    // the k-th best is kept), so the result is the same for any thread count.
    std::vector<Candidates<Scalar>> cand(n);
    const std::size_t pruneAt = static_cast<std::size_t>(4 * k + 64);
    for (std::size_t i = 0; i < n; ++i) {
        const double sq = std::sqrt(static_cast<double>(norms[static_cast<Eigen::Index>(i)])) + maxNorm;
        cand[i].margin = 2.0 * errorPerS2 * sq * sq;
        cand[i].k = k;
    }
    const Eigen::Index bs = std::max<Eigen::Index>(options.referenceBlock, options.queryBlock);
    const Eigen::Index rows = static_cast<Eigen::Index>(n);
    const std::size_t blocks = static_cast<std::size_t>((rows + bs - 1) / bs);
    std::vector<std::mutex> locks(blocks);
    // Offers the screened values of one column of a dot block to the rows r0 .. r0 + nr.
    auto offer = [&](Candidates<Scalar> &c, std::int32_t row, Scalar v) {
        if (c.kept.capacity() == 0)
            c.kept.reserve(pruneAt);
        c.kept.emplace_back(v, row);
    };
    parallelFor(
        blocks, options.threads,
        [&](std::size_t b, const std::atomic<bool> &stop) {
            const Eigen::Index q0 = static_cast<Eigen::Index>(b) * bs;
            const Eigen::Index nq = std::min(bs, rows - q0);
            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> dot; // reference x query
            std::vector<Scalar> coarseLimits; // the reference rows' limits, rounded up to Scalar
            for (std::size_t cb = b; cb < blocks && !stop; ++cb) {
                const Eigen::Index r0 = static_cast<Eigen::Index>(cb) * bs;
                const Eigen::Index nr = std::min(bs, rows - r0);
                dot.resize(nr, nq);
                detail::gemmABt(static_cast<int>(nr), static_cast<int>(nq), static_cast<int>(dims), Scalar(1),
                                y.row(r0).data(), static_cast<int>(y.cols()), y.row(q0).data(),
                                static_cast<int>(y.cols()), dot.data(), static_cast<int>(nr));
                const Scalar *rn = norms.data() + r0;
                // The rows of b against the rows of cb.
                {
                    std::lock_guard<std::mutex> lock(locks[b]);
                    for (Eigen::Index i = 0; i < nq; ++i) {
                        Candidates<Scalar> &c = cand[static_cast<std::size_t>(q0 + i)];
                        const Scalar *col = dot.col(i).data();
                        const Scalar qn = norms[q0 + i];
                        const std::int32_t self = static_cast<std::int32_t>(q0 + i);
                        const double limit = c.limit;
                        const Scalar coarse = atLeast<Scalar>(limit);
                        for (Eigen::Index j0 = 0; j0 < nr; j0 += kScanChunk) {
                            const Eigen::Index j1 = std::min<Eigen::Index>(nr, j0 + kScanChunk);
                            // Most chunks hold no candidate once the limit has settled: a
                            // branch-free test first (it vectorises), then the chunk's rows.
                            bool any = false;
                            for (Eigen::Index j = j0; j < j1; ++j)
                                any |= qn + rn[j] - Scalar(2) * col[j] <= coarse;
                            if (!any)
                                continue;
                            for (Eigen::Index j = j0; j < j1; ++j) {
                                const Scalar v = qn + rn[j] - Scalar(2) * col[j];
                                if (static_cast<double>(v) <= limit) {
                                    const std::int32_t row = static_cast<std::int32_t>(r0 + j);
                                    if (row != self)
                                        offer(c, row, v);
                                }
                            }
                        }
                        if (c.kept.size() >= pruneAt || !std::isfinite(c.limit))
                            c.prune(pruneAt);
                    }
                }
                if (cb == b)
                    continue;
                // The rows of cb against the rows of b: the same products, read across.
                std::lock_guard<std::mutex> lock(locks[cb]);
                coarseLimits.resize(static_cast<std::size_t>(nr));
                for (Eigen::Index j = 0; j < nr; ++j)
                    coarseLimits[static_cast<std::size_t>(j)] = atLeast<Scalar>(cand[static_cast<std::size_t>(r0 + j)].limit);
                for (Eigen::Index i = 0; i < nq; ++i) {
                    const Scalar *col = dot.col(i).data();
                    const Scalar qn = norms[q0 + i];
                    const std::int32_t row = static_cast<std::int32_t>(q0 + i);
                    for (Eigen::Index j0 = 0; j0 < nr; j0 += kScanChunk) {
                        const Eigen::Index j1 = std::min<Eigen::Index>(nr, j0 + kScanChunk);
                        bool any = false;
                        for (Eigen::Index j = j0; j < j1; ++j)
                            any |= qn + rn[j] - Scalar(2) * col[j] <= coarseLimits[static_cast<std::size_t>(j)];
                        if (!any)
                            continue;
                        for (Eigen::Index j = j0; j < j1; ++j) {
                            Candidates<Scalar> &c = cand[static_cast<std::size_t>(r0 + j)];
                            const Scalar v = qn + rn[j] - Scalar(2) * col[j];
                            if (static_cast<double>(v) <= c.limit) {
                                offer(c, row, v);
                                if (c.kept.size() >= pruneAt) {
                                    c.prune(pruneAt);
                                    coarseLimits[static_cast<std::size_t>(j)] = atLeast<Scalar>(c.limit);
                                }
                            }
                        }
                    }
                }
                for (Eigen::Index j = 0; j < nr; ++j) {
                    Candidates<Scalar> &c = cand[static_cast<std::size_t>(r0 + j)];
                    if (!std::isfinite(c.limit))
                        c.prune(pruneAt);
                }
            }
        },
        [&](std::size_t done) {
            // Task b multiplies blocks - b pairs: the first tasks are the long ones.
            const double all = 0.5 * static_cast<double>(blocks) * static_cast<double>(blocks + 1);
            const double d = static_cast<double>(done);
            const double pairs = d * static_cast<double>(blocks) - 0.5 * d * (d - 1);
            return !progress || progress(0.95 * pairs / all, "nearest neighbours");
        });
    // The kept rows measured directly, sorted by (distance, index); the first k.
    parallelFor(n, options.threads, [&](std::size_t row, const std::atomic<bool> &) {
        Candidates<Scalar> &c = cand[row];
        c.prune(pruneAt);
        std::vector<std::pair<double, std::int32_t>> exact;
        exact.reserve(c.kept.size());
        for (const auto &[v, j] : c.kept)
            exact.emplace_back(detail::distance(features.row(row), features.row(j), dims), j);
        std::partial_sort(exact.begin(), exact.begin() + k, exact.end());
        for (int t = 0; t < k; ++t) {
            g.distance[row * k + t] = exact[t].first;
            g.index[row * k + t] = exact[t].second;
        }
        std::vector<std::pair<Scalar, std::int32_t>>().swap(c.kept);
    });
}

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

    KnnGraph g;
    g.rows = n;
    g.neighbours = k;
    g.index.assign(n * k, std::numeric_limits<std::int32_t>::max());
    g.distance.assign(n * k, std::numeric_limits<double>::infinity());
    // Screening in float is twice as fast; double when the centred values would overflow
    // float's squares or when asked.
    const detail::ConstRowMap x = detail::asMatrix(features);
    const double spread = (x.rowwise() - x.colwise().mean()).cwiseAbs().maxCoeff();
    if (options.floatScreening && spread * spread * static_cast<double>(features.cols) < 1e30)
        searchKnn<float>(features, options, g, progress);
    else
        searchKnn<double>(features, options, g, progress);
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
