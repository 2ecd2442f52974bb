// The sweep over the number of visemes (§4.4, figure 5): cluster for every k of a range,
// measure Dm and Dn, scale them to 0..1 and take the knee.

#include <dv/visemes/evaluation.h>

#include "metisprocess.h"
#include "nearestforeign.h"

#include <dv/core/error.h>
#include <dv/core/parallel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <tuple>

namespace dv::visemes {

bool SweepOptions::isValid(std::string *error) const
{
    auto fail = [&](const std::string &m) {
        if (error)
            *error = m;
        return false;
    };
    if (first < 2)
        return fail("the sweep must start at 2 clusters or more (Dn needs another cluster)");
    if (last < first)
        return fail("the sweep's last k is below its first");
    if (step < 1)
        return fail("the sweep's step must be at least 1");
    if (dnNeighbours < 1)
        return fail("Dn needs at least one neighbour");
    if (threads < 0)
        return fail("the thread count must not be negative");
    std::string why;
    if (!knn.isValid(&why) || !similarity.isValid(&why) || !medoids.isValid(&why))
        return fail(why);
    GraphClusterOptions g = graph;
    g.clusters = first;
    KMeansOptions m = kmeans;
    m.clusters = first;
    if (!g.isValid(&why) || !m.isValid(&why))
        return fail(why);
    return true;
}

std::string SweepResult::briefReport() const
{
    char buf[320];
    std::snprintf(buf, sizeof buf, "sweep over %zu values of k (%d..%d) on %zu x %zu: knee k = %d (Dm knee %s, Dn knee %s); "
                  "kNN %.1f s, sweep %.1f s (of which the Dn search %.1f s)",
                  points.size(), points.empty() ? 0 : points.front().k, points.empty() ? 0 : points.back().k, rows, cols,
                  kneeK, dmKnee ? std::to_string(*dmKnee).c_str() : "-", dnKnee ? std::to_string(*dnKnee).c_str() : "-",
                  knnSeconds, sweepSeconds, dnSearchSeconds);
    std::string out = buf;
    if (!points.empty() && points.front().dnStandardError > 0)
        out += "; Dn over a sample of the gestures (standard error at the first k " +
               std::to_string(points.front().dnStandardError) + ")";
    return out;
}

SweepResult sweepClusterCounts(FeatureView features, const SweepOptions &options, const ProgressCallback &progress)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("cluster sweep: " + why);
    checkFeatures(features);
    const std::size_t n = features.rows;
    if (static_cast<std::size_t>(options.last) >= n)
        throw Error("cluster sweep: k up to " + std::to_string(options.last) + " needs more than " + std::to_string(n) +
                    " gestures");

    SweepResult result;
    result.rows = n;
    result.cols = features.cols;
    for (int k = options.first; k <= options.last; k += options.step)
        result.points.push_back({.k = k});

    // One neighbour search serves the graph (its head) and Dn (all of it).
    KnnOptions knn = options.knn;
    knn.neighbours = static_cast<int>(std::min<std::size_t>(n - 1, std::max(options.knn.neighbours, options.dnNeighbours)));
    auto shared = std::make_shared<KnnGraph>(buildKnnGraph(features, knn, [&](double f, std::string_view step) {
        return !progress || progress(0.3 * f, step);
    }));
    result.neighbours = shared;
    const KnnGraph &neighbours = *shared;
    result.knnSeconds = neighbours.seconds;
    SimilarityOptions sim = options.similarity;
    sim.neighbours = options.knn.neighbours;
    SimilarityGraph graph;
    if (options.method == ClusterMethod::Graph)
        graph = similarityGraph(neighbours, sim);

    const auto start = std::chrono::steady_clock::now();
    // Each k on one thread; the values of k spread over the threads (with METIS in a child
    // process per call, see metisprocess.h). Dn is read from
    // the neighbour list where it can be; the rows whose list holds no other cluster are
    // searched afterwards for all k in one pass. (A search per k costs N^2 D each time, and
    // when clusters hold more than dnNeighbours close gestures most rows need one at small
    // k: at N = 20,000 that made the sweep take hours.)
    std::vector<std::vector<std::int32_t>> labelsOf(result.points.size()); // kept for k with searches
    std::vector<std::vector<std::int32_t>> searchOf(result.points.size());
    std::vector<std::vector<double>> nearestOf(result.points.size()); // per Dn row, -1 where searched
    const std::vector<std::int32_t> dnRows = dnSampleRows(n, options.dnSample);
    const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    parallelFor(
        result.points.size(), threads,
        [&](std::size_t p, const std::atomic<bool> &stop) {
            const auto t0 = std::chrono::steady_clock::now();
            SweepPoint &pt = result.points[p];
            Clustering c;
            if (options.method == ClusterMethod::Graph) {
                GraphClusterOptions g = options.graph;
                g.clusters = pt.k;
                // On several threads each METIS call runs in a child process of its own
                // (METIS's calls must otherwise take turns, see metisprocess.h); the same
                // partitions either way.
                c = threads > 1 ? detail::partitionGraphInChild(graph, g, &stop) : partitionGraph(graph, g);
            } else {
                KMeansOptions m = options.kmeans;
                m.clusters = pt.k;
                m.threads = 1;
                c = kmeansPlusPlus(features, m);
            }
            const std::vector<std::int32_t> medoids = clusterMedoids(features, c, options.medoids);
            detail::ListedQuality q = detail::listedQuality(features, c.labels, medoids, &neighbours, dnRows);
            pt.dm = q.dm;
            pt.dnFullSearches = q.search.size();
            pt.edgeCut = c.edgeCut;
            if (q.search.empty()) {
                std::tie(pt.dn, pt.dnStandardError) = detail::dnEstimate(q.nearest, n);
            } else {
                searchOf[p] = q.search;
                labelsOf[p] = std::move(c.labels);
                nearestOf[p] = std::move(q.nearest);
            }
            pt.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        },
        [&](std::size_t done) {
            return !progress ||
                   progress(0.3 + 0.6 * static_cast<double>(done) / static_cast<double>(result.points.size()),
                            "clustering for each k");
        });
    std::vector<const std::int32_t *> labellings;
    std::vector<std::size_t> pointOf;
    std::vector<std::pair<std::int32_t, std::int32_t>> queries;
    for (std::size_t p = 0; p < result.points.size(); ++p) {
        if (searchOf[p].empty())
            continue;
        for (std::int32_t row : searchOf[p])
            queries.emplace_back(row, static_cast<std::int32_t>(labellings.size()));
        labellings.push_back(labelsOf[p].data());
        pointOf.push_back(p);
    }
    if (!queries.empty()) {
        reportProgress(progress, 0.9, "nearest other-cluster gestures");
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<double> found = detail::nearestForeign(features, labellings, queries, options.knn.threads);
        result.dnSearchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // Each k's Dn summed in row order, as clusterQuality does.
        std::vector<std::vector<double>> foundOf(labellings.size());
        for (std::size_t q = 0; q < queries.size(); ++q)
            foundOf[static_cast<std::size_t>(queries[q].second)].push_back(found[q]);
        for (std::size_t l = 0; l < labellings.size(); ++l) {
            const std::size_t p = pointOf[l];
            std::vector<double> &nearest = nearestOf[p];
            // searchOf[p] and dnRows are both ascending, as are the queries of l.
            std::size_t s = 0;
            for (std::size_t r = 0; r < dnRows.size() && s < searchOf[p].size(); ++r) {
                if (dnRows[r] == searchOf[p][s])
                    nearest[r] = foundOf[l][s++];
            }
            std::tie(result.points[p].dn, result.points[p].dnStandardError) = detail::dnEstimate(nearest, n);
        }
    }
    result.sweepSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // Figure 5: "the errors have been scaled to the range 0...1": min-max over the sweep.
    auto scale = [&](double SweepPoint::*raw, double SweepPoint::*scaled) {
        double lo = result.points.front().*raw, hi = lo;
        for (const SweepPoint &pt : result.points) {
            lo = std::min(lo, pt.*raw);
            hi = std::max(hi, pt.*raw);
        }
        for (SweepPoint &pt : result.points)
            pt.*scaled = hi > lo ? (pt.*raw - lo) / (hi - lo) : 0.0;
    };
    scale(&SweepPoint::dm, &SweepPoint::dmScaled);
    scale(&SweepPoint::dn, &SweepPoint::dnScaled);

    std::vector<double> ks, dm, dn;
    for (const SweepPoint &pt : result.points) {
        ks.push_back(pt.k);
        dm.push_back(pt.dmScaled);
        dn.push_back(pt.dnScaled);
    }
    if (const auto i = findKnee(ks, dm))
        result.dmKnee = result.points[*i].k;
    if (const auto i = findKnee(ks, dn))
        result.dnKnee = result.points[*i].k;
    result.kneeK = result.dmKnee.value_or(result.dnKnee.value_or(result.points.front().k));
    return result;
}

} // namespace dv::visemes
