#pragma once
// Partitioning gestures into k dynamic visemes (§4.3): the graph method (a min-cut
// k-way partition of the kNN similarity graph by METIS, standing in for CLUTO [Kar02]) and
// k-means++ as the baseline the paper compares against ("more visually appealing clusters
// than simple k-means").

#include <dv/core/progress.h>
#include <dv/visemes/features.h>
#include <dv/visemes/knngraph.h>

#include <cstdint>
#include <string>
#include <vector>

namespace dv::visemes {

// A hard assignment of N gestures to `clusters` visemes. Owned by value.
struct Clustering
{
    int clusters = 0;
    std::vector<std::int32_t> labels; // per gesture, in [0, clusters)
    std::string method;               // "metis-kway", "metis-recursive" or "kmeans++"
    std::int64_t edgeCut = -1;        // METIS: total weight of cut edges; -1 otherwise
    double inertia = -1;              // k-means: sum of squared distances to the centroids
    int iterations = 0;               // k-means: Lloyd iterations run

    std::vector<std::int64_t> sizes() const;
};

struct GraphClusterOptions
{
    int clusters = 150; // the paper's knee (§4.4)
    // METIS_PartGraphKway (multilevel k-way, the default) or METIS_PartGraphRecursive.
    bool recursive = false;
    // Load imbalance allowed: the largest part may weigh `imbalance` times the mean
    // (METIS_OPTION_UFACTOR = 1000 (imbalance - 1)). METIS's own k-way default, 1.03,
    // forces visemes of nearly equal size, which speech does not have (some gestures are
    // far more common than others): on the 300-sentence sample corpus Dm then saw-toothed
    // over k (its total variation was 20 times its range over the paper's sweep, and the
    // knee fell wherever a tooth did). 1.5 gave the smoothest Dm of 1.03, 1.2, 1.5, 2 and 3
    // (total variation 1.2 times the range); 3 lets min-cut split off small pieces and
    // merged Gaussian blobs that 1.5 keeps apart (tests/engine/visemes, calibration seeds).
    double imbalance = 1.5;
    // METIS_OPTION_NCUTS: partitions computed, the best kept.
    int cuts = 1;
    // METIS_OPTION_SEED: same seed and graph, same partition.
    std::int32_t seed = 1;

    bool isValid(std::string *error) const;
};

// Partitions the graph with METIS. Deterministic for a given seed. Safe to call from several
// threads, but the METIS calls themselves run one at a time (a process-wide lock):
// concurrent calls were found to change each other's partitions, so Debian's METIS 5.1
// shares some state between threads. Throws dv::Error on invalid options or a METIS error.
Clustering partitionGraph(const SimilarityGraph &graph, const GraphClusterOptions &options);

struct KMeansOptions
{
    int clusters = 150;
    std::uint64_t seed = 1;
    int maxIterations = 100;
    // Candidates per seeding step of greedy k-means++ (0: 2 + ln k).
    int trials = 0;
    // Stop when no label changes or the inertia improves by less than this fraction.
    double tolerance = 1e-6;
    int threads = 0; // assignment step (0: one per core)

    bool isValid(std::string *error) const;
};

// Greedy k-means++ seeding (Arthur & Vassilvitskii, "k-means++: the advantages of careful
// seeding", SODA 2007; several D^2-sampled candidates per step, the best kept) and Lloyd
// iterations. Deterministic for a seed: sums are taken in a
// fixed order whatever the thread count. An emptied cluster is re-seeded with the row
// farthest from its centroid. Cost: seeding k trials N D, each iteration N k D (GEMM).
Clustering kmeansPlusPlus(FeatureView features, const KMeansOptions &options, const ProgressCallback &progress = {});

} // namespace dv::visemes
