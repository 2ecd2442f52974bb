// Graph clustering through METIS 5 (§4.3; the paper used CLUTO's graph method [Kar02],
// which partitions a nearest-neighbour graph with a min-cut partitioner of the same family).

#include <dv/visemes/clustering.h>

#include <dv/core/error.h>

#include <metis.h>

#include <cmath>
#include <mutex>
#include <limits>
#include <type_traits>

namespace dv::visemes {

static_assert(std::is_same_v<idx_t, std::int32_t> || std::is_same_v<idx_t, std::int64_t>,
              "METIS's idx_t is a 32- or 64-bit integer");

std::vector<std::int64_t> Clustering::sizes() const
{
    std::vector<std::int64_t> s(static_cast<std::size_t>(clusters), 0);
    for (std::int32_t l : labels)
        ++s[static_cast<std::size_t>(l)];
    return s;
}

bool GraphClusterOptions::isValid(std::string *error) const
{
    auto fail = [&](const char *m) {
        if (error)
            *error = m;
        return false;
    };
    if (clusters < 1)
        return fail("the number of clusters must be at least 1");
    if (!(imbalance >= 1.001 && imbalance <= 100))
        return fail("the imbalance must lie in 1.001 ... 100");
    if (cuts < 1)
        return fail("the number of cuts must be at least 1");
    if (seed < 0)
        return fail("the seed must not be negative");
    return true;
}

Clustering partitionGraph(const SimilarityGraph &graph, const GraphClusterOptions &options)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("graph clustering: " + why);
    const std::size_t n = graph.vertices();
    if (n == 0)
        throw Error("graph clustering: the graph is empty");
    if (static_cast<std::size_t>(options.clusters) > n)
        throw Error("graph clustering: " + std::to_string(options.clusters) + " clusters need at least as many gestures (" +
                    std::to_string(n) + ")");

    Clustering c;
    c.clusters = options.clusters;
    c.method = options.recursive ? "metis-recursive" : "metis-kway";
    c.labels.assign(n, 0);
    if (options.clusters == 1) {
        c.edgeCut = 0;
        return c;
    }

    // METIS takes non-const pointers but does not write the graph.
    std::vector<idx_t> xadj(graph.offsets.begin(), graph.offsets.end());
    std::vector<idx_t> adjncy(graph.adjacency.begin(), graph.adjacency.end());
    std::vector<idx_t> adjwgt(graph.weights.begin(), graph.weights.end());
    std::vector<idx_t> part(n);
    idx_t nvtxs = static_cast<idx_t>(n), ncon = 1, nparts = options.clusters, edgecut = 0;

    idx_t opts[METIS_NOPTIONS];
    METIS_SetDefaultOptions(opts);
    opts[METIS_OPTION_OBJTYPE] = METIS_OBJTYPE_CUT; // min edge cut, as CLUTO's graph method
    opts[METIS_OPTION_NUMBERING] = 0;
    opts[METIS_OPTION_SEED] = options.seed;
    opts[METIS_OPTION_NCUTS] = options.cuts;
    opts[METIS_OPTION_UFACTOR] = static_cast<idx_t>(std::lround(1000.0 * (options.imbalance - 1.0)));

    // One METIS call at a time: two at once on different threads give other partitions
    // than either alone (tests/engine/visemes: ConcurrentPartitionsEqualSerialOnes), so
    // some state of Debian's METIS 5.1 / GKlib is shared between threads after all.
    static std::mutex metisMutex;
    std::lock_guard<std::mutex> lock(metisMutex);
    const int rc = options.recursive
                       ? METIS_PartGraphRecursive(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr,
                                                  adjwgt.data(), &nparts, nullptr, nullptr, opts, &edgecut, part.data())
                       : METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, adjwgt.data(),
                                             &nparts, nullptr, nullptr, opts, &edgecut, part.data());
    if (rc != METIS_OK)
        throw Error(std::string("graph clustering: METIS failed (") +
                    (rc == METIS_ERROR_INPUT    ? "invalid input"
                     : rc == METIS_ERROR_MEMORY ? "out of memory"
                                                : "error") +
                    ")");
    for (std::size_t i = 0; i < n; ++i) {
        if (part[i] < 0 || part[i] >= nparts)
            throw Error("graph clustering: METIS returned an out-of-range part");
        c.labels[i] = static_cast<std::int32_t>(part[i]);
    }
    c.edgeCut = edgecut;
    return c;
}

} // namespace dv::visemes
