#pragma once
// Each viseme's median gesture (§5: "each viseme is represented using the median visual
// gesture"), the goodness-of-fit measures Dm and Dn of §4.4 and figure 5, the sweep over k,
// and the knee that chooses k.

#include <dv/core/progress.h>
#include <dv/visemes/clustering.h>
#include <dv/visemes/features.h>
#include <dv/visemes/knngraph.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dv::visemes {

struct MedoidOptions
{
    // Clusters up to this size get the exact medoid: all member-to-member distances
    // (n^2 D, one GEMM). Larger ones: the exact sum of distances for each of the
    // `candidates` members nearest the cluster's centroid, the best kept (candidates n D).
    // That is exact whenever the medoid is among those candidates, which for a unimodal
    // cluster it almost always is (the medoid lies near the geometric median, which lies
    // near the mean); it is the usual shortcut of CLARA-style k-medoids.
    std::size_t exactLimit = 2048;
    std::size_t candidates = 64;

    bool isValid(std::string *error) const;
};

// The medoid ("median gesture") of every cluster: the member minimising the sum of
// Euclidean distances to the other members, ties to the lower row. -1 for an empty cluster.
std::vector<std::int32_t> clusterMedoids(FeatureView features, const Clustering &clustering,
                                         const MedoidOptions &options = {});

// §4.4's measures for one clustering, unscaled (Euclidean distance units).
struct ClusterQuality
{
    // Mean over gestures of the distance to the own cluster's medoid. (§4.4 says "mean
    // distance"; figure 5's caption says "mean squared difference": we follow the text.)
    double dm = 0;
    // Mean over gestures of the distance to the nearest gesture of another cluster.
    double dn = 0;
    // Gestures whose nearest foreign gesture was not in the neighbour list and needed a
    // full search.
    std::size_t dnFullSearches = 0;
    // Gestures Dn was averaged over: all of them, or a sample (see dnSample); and the
    // standard error of Dn as an estimate of the mean over all gestures (0 when exact).
    std::size_t dnRows = 0;
    double dnStandardError = 0;
};

// The rows Dn is averaged over: all N when `sample` is 0 or at least N, else `sample`
// rows drawn uniformly without replacement (a fixed seed: the same N and sample give the
// same rows), ascending. Dn is a mean over gestures, so a sample estimates it with a
// standard error of sd / sqrt(sample) (times the finite-population factor); the exact
// nearest-foreign search costs N D per sampled row, against N^2 D for all of them.
std::vector<std::int32_t> dnSampleRows(std::size_t rows, std::size_t sample);

// Dn is read from `neighbours` (a kNN graph of the same features, any length): the first
// listed neighbour with another label is the nearest foreign gesture. Rows whose whole
// list shares their label are searched exactly against every row (blocked GEMM). With
// `neighbours` null every row is searched that way (N^2 D). Exact either way, over all
// rows or, with `dnSample` > 0 and below N, over dnSampleRows(N, dnSample). Dm is always
// over all rows.
ClusterQuality clusterQuality(FeatureView features, const std::vector<std::int32_t> &labels,
                              const std::vector<std::int32_t> &medoids, const KnnGraph *neighbours = nullptr,
                              int threads = 0, std::size_t dnSample = 0);

// Kneedle (Satopää, Albrecht, Irwin & Raghavan, "Finding a 'Kneedle' in a Haystack:
// Detecting Knee Points in System Behavior", ICDCS Workshops 2011), offline: x and y are
// normalised to 0..1 and turned so the curve is concave increasing (a decreasing convex
// curve like Dm(k) becomes 1 - y), the difference curve y - x is formed, and the knee is
// the first local maximum of it after which the difference falls below
// max - sensitivity * mean step of x before the next local maximum rises. If no local
// maximum qualifies, the global maximum of the difference curve. x must be increasing.
struct KneeOptions
{
    enum class Shape { Auto, ConvexDecreasing, ConcaveIncreasing, ConvexIncreasing, ConcaveDecreasing };
    Shape shape = Shape::Auto; // Auto: decreasing if y falls overall, convex if below its chord
    double sensitivity = 1.0;  // the paper's S; 1 is its recommended offline value
};
// The index of the knee in x, or nullopt for fewer than 3 points or a flat curve.
std::optional<std::size_t> findKnee(const std::vector<double> &x, const std::vector<double> &y,
                                    const KneeOptions &options = {});

enum class ClusterMethod { Graph, KMeans };

struct SweepOptions
{
    // k = first, first + step, ..., <= last (the paper: 40, 45, ..., 600).
    int first = 40;
    int last = 600;
    int step = 5;
    ClusterMethod method = ClusterMethod::Graph;
    KnnOptions knn;               // the graph's neighbours (knn.neighbours) and search threads
    SimilarityOptions similarity; // its weights
    GraphClusterOptions graph;    // clusters is set per k
    KMeansOptions kmeans;         // clusters is set per k
    MedoidOptions medoids;
    // Neighbours kept for Dn (the list is searched once, for the graph too; at least
    // knn.neighbours). Longer lists mean fewer full searches at small k.
    int dnNeighbours = 50;
    // Dn over at most this many gestures (dnSampleRows; 0: all). At the paper's 200,000
    // gestures the exact search for all of them cost as much again as the kNN graph; over
    // 20,000 the standard error is about 0.7% of Dn's spread over gestures, and the same
    // rows serve every k, so the curve's shape is not blurred by sampling noise from k to k.
    std::size_t dnSample = 20000;
    // Values of k run at once (each single-threaded inside; 0: one per core).
    int threads = 0;

    bool isValid(std::string *error) const;
};

struct SweepPoint
{
    int k = 0;
    double dm = 0, dn = 0;             // ClusterQuality, unscaled
    double dmScaled = 0, dnScaled = 0; // min-max scaled over the sweep to 0..1, as figure 5
    std::size_t dnFullSearches = 0;
    double dnStandardError = 0; // 0 when Dn is over all gestures (see dnSample)
    std::int64_t edgeCut = -1;
    // Clustering, medoids, Dm and Dn from the neighbour list for this k (one thread); the
    // search for the rows the list does not answer is shared by all k (dnSearchSeconds).
    double seconds = 0;
};

struct SweepResult
{
    std::vector<SweepPoint> points; // ascending k
    // The chosen k: the Kneedle knee of Dm(k) (the curve that says when more visemes stop
    // paying; Dn's knee, reported beside it, says when they start splitting neighbours).
    int kneeK = 0;
    std::optional<int> dmKnee, dnKnee;
    double knnSeconds = 0, sweepSeconds = 0;
    // Of sweepSeconds: the one pass that finds, for every k at once, the nearest gesture of
    // another cluster for the rows whose neighbour list holds none.
    double dnSearchSeconds = 0;
    std::size_t rows = 0, cols = 0;
    // The sweep's neighbour lists (max(knn.neighbours, dnNeighbours) per row), shared, so
    // that clustering the same features at the chosen k need not search them again
    // (pipeline::ClusterProjectOptions::neighbours).
    std::shared_ptr<const KnnGraph> neighbours;

    std::string briefReport() const;
};

// Clusters the features for every k of the range and measures each (§4.4, figure 5).
// Reports progress per k; throws dv::Cancelled when told to stop, dv::Error on bad options.
SweepResult sweepClusterCounts(FeatureView features, const SweepOptions &options,
                               const ProgressCallback &progress = {});

} // namespace dv::visemes
