// Median gestures (§5: "each viseme is represented using the median visual gesture") and
// the goodness-of-fit measures Dm and Dn of §4.4.

#include <dv/visemes/evaluation.h>

#include "blockdistance.h"

#include <dv/core/error.h>
#include <dv/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dv::visemes {

bool MedoidOptions::isValid(std::string *error) const
{
    if (candidates < 1) {
        if (error)
            *error = "at least one medoid candidate is needed";
        return false;
    }
    return true;
}

namespace {

detail::RowMatrix gather(const detail::ConstRowMap &x, const std::vector<std::int32_t> &rows)
{
    detail::RowMatrix m(static_cast<Eigen::Index>(rows.size()), x.cols());
    for (std::size_t i = 0; i < rows.size(); ++i)
        m.row(static_cast<Eigen::Index>(i)) = x.row(rows[i]);
    return m;
}

// The member (by position in `members`) among `candidates` with the least sum of
// distances to all members; ties to the lower position.
std::size_t bestCandidate(const detail::RowMatrix &members, const std::vector<std::size_t> &candidates)
{
    const Eigen::VectorXd norms = members.rowwise().squaredNorm();
    detail::RowMatrix cand(static_cast<Eigen::Index>(candidates.size()), members.cols());
    Eigen::VectorXd candNorms(cand.rows());
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        cand.row(static_cast<Eigen::Index>(c)) = members.row(static_cast<Eigen::Index>(candidates[c]));
        candNorms[static_cast<Eigen::Index>(c)] = norms[static_cast<Eigen::Index>(candidates[c])];
    }
    Eigen::MatrixXd d2;
    detail::squaredDistances(cand, candNorms, members, norms, d2);
    std::size_t best = 0;
    double bestSum = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        d2(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(candidates[c])) = 0; // itself, exactly
        const double sum = d2.row(static_cast<Eigen::Index>(c)).cwiseSqrt().sum();
        if (sum < bestSum || (sum == bestSum && candidates[c] < candidates[best])) {
            bestSum = sum;
            best = c;
        }
    }
    return candidates[best];
}

} // namespace

std::vector<std::int32_t> clusterMedoids(FeatureView features, const Clustering &clustering,
                                         const MedoidOptions &options)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("medoids: " + why);
    if (clustering.labels.size() != features.rows)
        throw Error("medoids: " + std::to_string(clustering.labels.size()) + " labels for " +
                    std::to_string(features.rows) + " gestures");
    std::vector<std::vector<std::int32_t>> members(static_cast<std::size_t>(clustering.clusters));
    for (std::size_t i = 0; i < clustering.labels.size(); ++i) {
        const std::int32_t l = clustering.labels[i];
        if (l < 0 || l >= clustering.clusters)
            throw Error("medoids: label " + std::to_string(l) + " out of range");
        members[static_cast<std::size_t>(l)].push_back(static_cast<std::int32_t>(i));
    }
    const detail::ConstRowMap x = detail::asMatrix(features);
    std::vector<std::int32_t> medoid(members.size(), -1);
    for (std::size_t c = 0; c < members.size(); ++c) {
        const auto &rows = members[c];
        if (rows.empty())
            continue;
        const detail::RowMatrix m = gather(x, rows);
        std::vector<std::size_t> candidates;
        if (rows.size() <= options.exactLimit || rows.size() <= options.candidates) {
            candidates.resize(rows.size());
            std::iota(candidates.begin(), candidates.end(), std::size_t{0});
        } else {
            // The members nearest the centroid (see MedoidOptions).
            const Eigen::RowVectorXd mean = m.colwise().mean();
            std::vector<std::pair<double, std::size_t>> byMean(rows.size());
            for (std::size_t i = 0; i < rows.size(); ++i)
                byMean[i] = {(m.row(static_cast<Eigen::Index>(i)) - mean).squaredNorm(), i};
            std::partial_sort(byMean.begin(), byMean.begin() + static_cast<std::ptrdiff_t>(options.candidates),
                              byMean.end());
            for (std::size_t i = 0; i < options.candidates; ++i)
                candidates.push_back(byMean[i].second);
            std::sort(candidates.begin(), candidates.end());
        }
        medoid[c] = rows[bestCandidate(m, candidates)];
    }
    return medoid;
}

ClusterQuality clusterQuality(FeatureView features, const std::vector<std::int32_t> &labels,
                              const std::vector<std::int32_t> &medoids, const KnnGraph *neighbours, int threads)
{
    checkFeatures(features);
    const std::size_t n = features.rows, d = features.cols;
    if (labels.size() != n)
        throw Error("cluster quality: " + std::to_string(labels.size()) + " labels for " + std::to_string(n) +
                    " gestures");
    if (neighbours && neighbours->rows != n)
        throw Error("cluster quality: the neighbour graph is of other features");
    ClusterQuality q;
    bool twoClusters = false;
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t l = labels[i];
        if (l < 0 || static_cast<std::size_t>(l) >= medoids.size() || medoids[l] < 0)
            throw Error("cluster quality: gesture " + std::to_string(i) + " has no cluster medoid");
        q.dm += detail::distance(features.row(i), features.row(medoids[l]), d);
        twoClusters = twoClusters || l != labels[0];
    }
    q.dm /= static_cast<double>(n);
    if (!twoClusters) {
        q.dn = std::numeric_limits<double>::quiet_NaN(); // no other cluster to be near
        return q;
    }

    // Dn: the first listed neighbour with another label is the nearest foreign gesture
    // (the list is sorted by distance); the others are searched exactly.
    std::vector<double> nearest(n, -1);
    std::vector<std::int32_t> search;
    for (std::size_t i = 0; i < n; ++i) {
        if (neighbours) {
            for (int t = 0; t < neighbours->neighbours; ++t) {
                if (labels[neighbours->neighboursOf(i)[t]] != labels[i]) {
                    nearest[i] = neighbours->distancesOf(i)[t];
                    break;
                }
            }
        }
        if (nearest[i] < 0)
            search.push_back(static_cast<std::int32_t>(i));
    }
    q.dnFullSearches = search.size();
    if (!search.empty()) {
        const detail::ConstRowMap x = detail::asMatrix(features);
        const Eigen::VectorXd norms = x.rowwise().squaredNorm();
        constexpr Eigen::Index kQuery = 256, kReference = 2048;
        const Eigen::Index rows = static_cast<Eigen::Index>(n);
        const std::size_t blocks = (search.size() + kQuery - 1) / kQuery;
        parallelFor(blocks, threads, [&](std::size_t b, const std::atomic<bool> &) {
            const std::size_t s0 = b * kQuery, ns = std::min<std::size_t>(kQuery, search.size() - s0);
            const std::vector<std::int32_t> qs(search.begin() + static_cast<std::ptrdiff_t>(s0),
                                               search.begin() + static_cast<std::ptrdiff_t>(s0 + ns));
            const detail::RowMatrix qm = gather(x, qs);
            Eigen::VectorXd qn(static_cast<Eigen::Index>(ns));
            for (std::size_t i = 0; i < ns; ++i)
                qn[static_cast<Eigen::Index>(i)] = norms[qs[i]];
            std::vector<double> best(ns, std::numeric_limits<double>::infinity());
            std::vector<std::int32_t> arg(ns, -1);
            Eigen::MatrixXd d2;
            for (Eigen::Index r0 = 0; r0 < rows; r0 += kReference) {
                const Eigen::Index nr = std::min(kReference, rows - r0);
                detail::squaredDistances(qm, qn, x.middleRows(r0, nr), norms.segment(r0, nr), d2);
                for (std::size_t i = 0; i < ns; ++i) {
                    const std::int32_t own = labels[qs[i]];
                    for (Eigen::Index j = 0; j < nr; ++j) {
                        if (labels[r0 + j] != own && d2(static_cast<Eigen::Index>(i), j) < best[i]) {
                            best[i] = d2(static_cast<Eigen::Index>(i), j);
                            arg[i] = static_cast<std::int32_t>(r0 + j);
                        }
                    }
                }
            }
            for (std::size_t i = 0; i < ns; ++i)
                nearest[qs[i]] = detail::distance(features.row(qs[i]), features.row(arg[i]), d);
        });
    }
    q.dn = std::accumulate(nearest.begin(), nearest.end(), 0.0) / static_cast<double>(n);
    return q;
}

} // namespace dv::visemes
