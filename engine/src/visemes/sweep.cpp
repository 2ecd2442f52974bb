// The sweep over the number of visemes (§4.4, figure 5): cluster for every k of a range,
// measure Dm and Dn, scale them to 0..1 and take the knee.

#include <dv/visemes/evaluation.h>

#include <dv/core/error.h>
#include <dv/core/parallel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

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
    char buf[256];
    std::snprintf(buf, sizeof buf, "sweep over %zu values of k (%d..%d) on %zu x %zu: knee k = %d (Dm knee %s, Dn knee %s); "
                  "kNN %.1f s, sweep %.1f s",
                  points.size(), points.empty() ? 0 : points.front().k, points.empty() ? 0 : points.back().k, rows, cols,
                  kneeK, dmKnee ? std::to_string(*dmKnee).c_str() : "-", dnKnee ? std::to_string(*dnKnee).c_str() : "-",
                  knnSeconds, sweepSeconds);
    return buf;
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
    const KnnGraph neighbours = buildKnnGraph(features, knn, [&](double f, std::string_view step) {
        return !progress || progress(0.3 * f, step);
    });
    result.knnSeconds = neighbours.seconds;
    SimilarityOptions sim = options.similarity;
    sim.neighbours = options.knn.neighbours;
    SimilarityGraph graph;
    if (options.method == ClusterMethod::Graph)
        graph = similarityGraph(neighbours, sim);

    const auto start = std::chrono::steady_clock::now();
    // Each k on one thread; the values of k spread over the threads (METIS is safe to run
    // concurrently, see partitionGraph).
    parallelFor(
        result.points.size(), options.threads,
        [&](std::size_t p, const std::atomic<bool> &) {
            const auto t0 = std::chrono::steady_clock::now();
            SweepPoint &pt = result.points[p];
            Clustering c;
            if (options.method == ClusterMethod::Graph) {
                GraphClusterOptions g = options.graph;
                g.clusters = pt.k;
                c = partitionGraph(graph, g);
            } else {
                KMeansOptions m = options.kmeans;
                m.clusters = pt.k;
                m.threads = 1;
                c = kmeansPlusPlus(features, m);
            }
            const std::vector<std::int32_t> medoids = clusterMedoids(features, c, options.medoids);
            const ClusterQuality q = clusterQuality(features, c.labels, medoids, &neighbours, 1);
            pt.dm = q.dm;
            pt.dn = q.dn;
            pt.dnFullSearches = q.dnFullSearches;
            pt.edgeCut = c.edgeCut;
            pt.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        },
        [&](std::size_t done) {
            return !progress ||
                   progress(0.3 + 0.7 * static_cast<double>(done) / static_cast<double>(result.points.size()),
                            "clustering for each k");
        });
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
