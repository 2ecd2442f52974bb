#pragma once
// The k-nearest-neighbour similarity graph that graph clustering partitions (§4.3: "a
// graph-based clustering algorithm [Kar02]", CLUTO, whose graph method partitions a
// nearest-neighbour graph of the objects with a min-cut partitioner; here METIS).
//
// Distances are Euclidean between super-features (§4.3, last sentence).

#include <dv/core/progress.h>
#include <dv/visemes/features.h>

#include <cstdint>
#include <string>
#include <vector>

namespace dv::visemes {

struct KnnOptions
{
    // Neighbours kept per row (self excluded). Must be < rows.
    int neighbours = 10;
    // Worker threads for the search (0: one per core).
    int threads = 0;
    // The rows are cut into blocks of max(queryBlock, referenceBlock) rows; work item b
    // multiplies block b against blocks b, b + 1, ... (one GEMM each), and each product
    // serves both blocks' rows, since distances are symmetric.
    int queryBlock = 256;
    int referenceBlock = 2048;
    // Screen candidates with float GEMMs (twice the throughput of double) rather than
    // double; either way the result is exact (see buildKnnGraph).
    bool floatScreening = true;

    bool isValid(std::string *error) const;
};

// Exact k nearest neighbours of every row. Owned by value.
struct KnnGraph
{
    std::size_t rows = 0;
    int neighbours = 0;
    // rows x neighbours, row-major: row i's neighbours by ascending distance (ties by index).
    std::vector<std::int32_t> index;
    std::vector<double> distance; // Euclidean, same layout
    double seconds = 0;           // wall time of the search

    const std::int32_t *neighboursOf(std::size_t i) const { return index.data() + i * neighbours; }
    const double *distancesOf(std::size_t i) const { return distance.data() + i * neighbours; }
    std::string briefReport() const;
};

// Exact brute force in blocks. The rows are centred, and for each query block one GEMM per
// reference block screens every pair by ||a||^2 + ||b||^2 - 2 a.b (in float unless
// `floatScreening` is off or the values are too large for it); each row keeps every
// candidate within a rigorous bound of that form's rounding error of its k-th best, and
// only those are measured directly as sqrt(sum (a-b)^2) and sorted by (distance, index).
// So the result is the exact k nearest of the direct distances, ties to the lower index.
// Cost: N^2 D / 2 multiply-adds (the GEMMs, each block pair once) plus N^2 comparisons;
// memory: the result (12 N k bytes), the rows as floats (4 N D), every row's candidate
// list while the search runs (at most 8 (4 k + 64) bytes per row in float: 2.1 KB at
// k = 50), and threads * block^2 floats of products. Throws dv::Error on invalid options or features,
// and dv::Cancelled when `progress` says stop.
KnnGraph buildKnnGraph(FeatureView features, const KnnOptions &options, const ProgressCallback &progress = {});

struct SimilarityOptions
{
    // Use only the first `neighbours` of each row's list (0: all of them). Lets a sweep
    // keep a longer list for Dn and build the graph from its head.
    int neighbours = 0;
    // Local scale sigma_i = distance of row i to its `scaleNeighbour`-th neighbour (1-based,
    // clamped to the list's length): the self-tuning kernel of Zelnik-Manor & Perona,
    // "Self-tuning spectral clustering", NIPS 2004.
    int scaleNeighbour = 7;
    // Largest integer edge weight handed to METIS (similarity 1 maps to it); lowered
    // automatically so that the sum of all weights stays below 2^30 (METIS's idx_t is 32 bits).
    std::int32_t maxWeight = 1000;

    bool isValid(std::string *error) const;
};

// Undirected weighted graph in compressed rows, exactly METIS's xadj / adjncy / adjwgt.
struct SimilarityGraph
{
    std::vector<std::int32_t> offsets;   // vertices + 1
    std::vector<std::int32_t> adjacency; // both directions of every edge
    std::vector<std::int32_t> weights;   // >= 1, same layout as adjacency
    double weightScale = 0;              // integer weight = max(1, round(similarity * weightScale))

    std::size_t vertices() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    std::size_t edges() const { return adjacency.size() / 2; }
};

// Symmetrises the kNN relation (an edge i-j when j is among i's neighbours or i among
// j's) and weights each edge by the similarity s = exp(-d^2 / (sigma_i sigma_j)), which is
// symmetric in i and j, in (0, 1], and scaled to integers for METIS.
SimilarityGraph similarityGraph(const KnnGraph &knn, const SimilarityOptions &options);

} // namespace dv::visemes
