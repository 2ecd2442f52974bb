#include <dv/visemes/clustering.h>

#include "blockdistance.h"

#include <dv/core/error.h>
#include <dv/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace dv::visemes {

bool KMeansOptions::isValid(std::string *error) const
{
    auto fail = [&](const char *m) {
        if (error)
            *error = m;
        return false;
    };
    if (clusters < 1)
        return fail("the number of clusters must be at least 1");
    if (maxIterations < 1)
        return fail("at least one iteration is needed");
    if (trials < 0)
        return fail("the number of seeding trials must not be negative");
    if (!(tolerance >= 0))
        return fail("the tolerance must not be negative");
    if (threads < 0)
        return fail("the thread count must not be negative");
    return true;
}

namespace {

constexpr Eigen::Index kBlock = 1024;

// Nearest centroid of every row (ties to the lower centroid) and its squared distance.
void assign(const detail::ConstRowMap &x, const Eigen::VectorXd &norms, const detail::RowMatrix &centroids,
            std::vector<std::int32_t> &labels, std::vector<double> &best, int threads)
{
    const Eigen::VectorXd cn = centroids.rowwise().squaredNorm();
    const Eigen::Index n = x.rows();
    const std::size_t blocks = static_cast<std::size_t>((n + kBlock - 1) / kBlock);
    parallelFor(blocks, threads, [&](std::size_t b, const std::atomic<bool> &) {
        const Eigen::Index r0 = static_cast<Eigen::Index>(b) * kBlock, nr = std::min(kBlock, n - r0);
        Eigen::MatrixXd d2;
        detail::squaredDistances(x.middleRows(r0, nr), norms.segment(r0, nr), centroids, cn, d2);
        for (Eigen::Index i = 0; i < nr; ++i) {
            Eigen::Index arg = 0;
            best[r0 + i] = d2.row(i).minCoeff(&arg);
            labels[r0 + i] = static_cast<std::int32_t>(arg);
        }
    });
}

} // namespace

Clustering kmeansPlusPlus(FeatureView features, const KMeansOptions &options, const ProgressCallback &progress)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("k-means: " + why);
    checkFeatures(features);
    const std::size_t n = features.rows, d = features.cols;
    const int k = options.clusters;
    if (static_cast<std::size_t>(k) > n)
        throw Error("k-means: " + std::to_string(k) + " clusters need at least as many gestures (" + std::to_string(n) +
                    ")");
    const detail::ConstRowMap x = detail::asMatrix(features);
    const Eigen::VectorXd norms = x.rowwise().squaredNorm();
    std::mt19937_64 rng(options.seed);

    // Greedy k-means++ seeding: the first centre uniformly; then, at each step, `trials`
    // candidates drawn with probability proportional to the squared distance to the
    // nearest centre chosen so far, keeping the one that lowers the potential (the sum of
    // those squared distances) most. Plain k-means++ (one candidate) often puts two centres
    // in one of several well-separated blobs in 180-D, where the D^2 weights of a covered
    // blob are not small enough; 2 + ln k candidates is scikit-learn's choice.
    const int trials = options.trials > 0 ? options.trials : 2 + static_cast<int>(std::log(static_cast<double>(k)));
    detail::RowMatrix centroids(k, static_cast<Eigen::Index>(d));
    std::vector<double> nearest(n, std::numeric_limits<double>::infinity()), tryNearest(n), bestNearest(n);
    auto squared = [&](std::size_t i, std::size_t j) {
        const double t = detail::distance(features.row(i), features.row(j), d);
        return t * t;
    };
    std::size_t pick = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    double total = 0;
    for (std::size_t i = 0; i < n; ++i)
        total += (nearest[i] = squared(i, pick));
    centroids.row(0) = x.row(static_cast<Eigen::Index>(pick));
    for (int c = 1; c < k; ++c) {
        double bestTotal = std::numeric_limits<double>::infinity();
        for (int t = 0; t < trials; ++t) {
            std::size_t cand = (pick + 1) % n; // all rows covered exactly: any row will do
            if (total > 0) {
                double u = std::uniform_real_distribution<double>(0, total)(rng);
                cand = n - 1;
                for (std::size_t i = 0; i < n; ++i) {
                    u -= nearest[i];
                    if (u < 0 && nearest[i] > 0) {
                        cand = i;
                        break;
                    }
                }
            }
            double candTotal = 0;
            for (std::size_t i = 0; i < n; ++i)
                candTotal += (tryNearest[i] = std::min(nearest[i], squared(i, cand)));
            if (candTotal < bestTotal) {
                bestTotal = candTotal;
                pick = cand;
                bestNearest.swap(tryNearest);
            }
        }
        nearest.swap(bestNearest);
        total = bestTotal;
        centroids.row(c) = x.row(static_cast<Eigen::Index>(pick));
        reportProgress(progress, 0.1 * (c + 1) / k, "k-means++ seeding");
    }

    Clustering result;
    result.clusters = k;
    result.method = "kmeans++";
    result.labels.assign(n, -1);
    std::vector<std::int32_t> labels(n, 0);
    std::vector<double> best(n, 0);
    double previous = std::numeric_limits<double>::infinity();
    for (int it = 0; it < options.maxIterations; ++it) {
        assign(x, norms, centroids, labels, best, options.threads);
        double inertia = 0;
        for (double b : best)
            inertia += b;
        const bool changed = labels != result.labels;
        result.labels = labels;
        result.inertia = inertia;
        result.iterations = it + 1;
        if (!changed || (std::isfinite(previous) && previous - inertia <= options.tolerance * previous))
            break;
        previous = inertia;
        // Update step, summed in row order so the result does not depend on threads.
        centroids.setZero();
        std::vector<std::int64_t> count(k, 0);
        for (std::size_t i = 0; i < n; ++i) {
            centroids.row(labels[i]) += x.row(static_cast<Eigen::Index>(i));
            ++count[labels[i]];
        }
        for (int c = 0; c < k; ++c) {
            if (count[c] > 0) {
                centroids.row(c) /= static_cast<double>(count[c]);
                continue;
            }
            // An empty cluster takes the row farthest from its own centroid.
            const auto far = static_cast<std::size_t>(std::max_element(best.begin(), best.end()) - best.begin());
            centroids.row(c) = x.row(static_cast<Eigen::Index>(far));
            best[far] = 0;
        }
        reportProgress(progress, 0.1 + 0.9 * (it + 1) / options.maxIterations, "k-means iterations");
    }
    return result;
}

} // namespace dv::visemes
