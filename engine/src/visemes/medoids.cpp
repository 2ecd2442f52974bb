// Median gestures (§5: "each viseme is represented using the median visual gesture") and
// the goodness-of-fit measures Dm and Dn of §4.4.

#include <dv/visemes/evaluation.h>

#include "blas.h"
#include "blockdistance.h"
#include "nearestforeign.h"

#include <dv/core/error.h>
#include <dv/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <tuple>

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

std::vector<std::int32_t> dnSampleRows(std::size_t rows, std::size_t sample)
{
    std::vector<std::int32_t> all(rows);
    std::iota(all.begin(), all.end(), 0);
    if (sample == 0 || sample >= rows)
        return all;
    // Partial Fisher-Yates with a fixed generator (std::mt19937_64's sequence is fixed by
    // the standard; the bounded draw is done here, not by a library distribution).
    std::mt19937_64 rng(2012);
    for (std::size_t i = 0; i < sample; ++i) {
        const std::size_t j = i + static_cast<std::size_t>(rng() % (rows - i));
        std::swap(all[i], all[j]);
    }
    all.resize(sample);
    std::sort(all.begin(), all.end());
    return all;
}

ClusterQuality clusterQuality(FeatureView features, const std::vector<std::int32_t> &labels,
                              const std::vector<std::int32_t> &medoids, const KnnGraph *neighbours, int threads,
                              std::size_t dnSample)
{
    const std::vector<std::int32_t> rows = dnSampleRows(features.rows, dnSample);
    detail::ListedQuality listed = detail::listedQuality(features, labels, medoids, neighbours, rows);
    ClusterQuality q;
    q.dm = listed.dm;
    q.dn = listed.dn;
    q.dnRows = rows.size();
    q.dnFullSearches = listed.search.size();
    if (std::isnan(q.dn))
        return q;
    // The rows the list does not answer are searched exactly.
    std::vector<std::pair<std::int32_t, std::int32_t>> search;
    for (std::int32_t row : listed.search)
        search.emplace_back(row, 0);
    const std::vector<double> found = detail::nearestForeign(features, {labels.data()}, search, threads);
    std::vector<double> &nearest = listed.nearest;
    std::size_t s = 0;
    for (std::size_t r = 0; r < rows.size() && s < search.size(); ++r) {
        if (search[s].first == rows[r])
            nearest[r] = found[s++];
    }
    std::tie(q.dn, q.dnStandardError) = detail::dnEstimate(nearest, features.rows);
    return q;
}

namespace detail {

double meanOf(const std::vector<double> &v)
{
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::pair<double, double> dnEstimate(const std::vector<double> &nearest, std::size_t population)
{
    const double mean = meanOf(nearest);
    const std::size_t s = nearest.size();
    if (s >= population || s < 2)
        return {mean, 0.0};
    double ss = 0;
    for (double v : nearest)
        ss += (v - mean) * (v - mean);
    const double variance = ss / static_cast<double>(s - 1);
    const double fpc = 1.0 - static_cast<double>(s) / static_cast<double>(population);
    return {mean, std::sqrt(variance / static_cast<double>(s) * fpc)};
}

ListedQuality listedQuality(FeatureView features, const std::vector<std::int32_t> &labels,
                            const std::vector<std::int32_t> &medoids, const KnnGraph *neighbours,
                            const std::vector<std::int32_t> &dnRows)
{
    checkFeatures(features);
    const std::size_t n = features.rows, d = features.cols;
    if (labels.size() != n)
        throw Error("cluster quality: " + std::to_string(labels.size()) + " labels for " + std::to_string(n) +
                    " gestures");
    if (neighbours && neighbours->rows != n)
        throw Error("cluster quality: the neighbour graph is of other features");
    ListedQuality q;
    bool twoClusters = false;
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t l = labels[i];
        if (l < 0 || static_cast<std::size_t>(l) >= medoids.size() || medoids[l] < 0)
            throw Error("cluster quality: gesture " + std::to_string(i) + " has no cluster medoid");
        q.dm += distance(features.row(i), features.row(medoids[l]), d);
        twoClusters = twoClusters || l != labels[0];
    }
    q.dm /= static_cast<double>(n);
    if (!twoClusters) {
        q.dn = std::numeric_limits<double>::quiet_NaN(); // no other cluster to be near
        return q;
    }
    // The first listed neighbour with another label is the nearest foreign gesture (the
    // list is sorted by distance).
    const std::size_t rows = dnRows.empty() ? n : dnRows.size();
    std::vector<double> nearest(rows, -1);
    for (std::size_t r = 0; r < rows; ++r) {
        const std::size_t i = dnRows.empty() ? r : static_cast<std::size_t>(dnRows[r]);
        nearest[r] = neighbours ? listedForeign(*neighbours, labels.data(), i) : -1;
        if (nearest[r] < 0)
            q.search.push_back(static_cast<std::int32_t>(i));
    }
    if (q.search.empty())
        q.dn = meanOf(nearest);
    q.nearest = std::move(nearest);
    return q;
}

double listedForeign(const KnnGraph &neighbours, const std::int32_t *labels, std::size_t row)
{
    const std::int32_t own = labels[row];
    for (int t = 0; t < neighbours.neighbours; ++t) {
        if (labels[neighbours.neighboursOf(row)[t]] != own)
            return neighbours.distancesOf(row)[t];
    }
    return -1;
}

std::vector<double> nearestForeign(FeatureView features, const std::vector<const std::int32_t *> &labellings,
                                   const std::vector<std::pair<std::int32_t, std::int32_t>> &queries, int threads)
{
    std::vector<double> result(queries.size(), std::numeric_limits<double>::infinity());
    if (queries.empty())
        return result;
    const std::size_t n = features.rows, d = features.cols;
    // The queries grouped by row: row r's labellings are order[begin[g]] .. order[begin[g + 1]).
    std::vector<std::size_t> order(queries.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return queries[a] < queries[b]; });
    std::vector<std::int32_t> rowsOf;
    std::vector<std::size_t> begin;
    for (std::size_t q = 0; q < order.size(); ++q) {
        if (q == 0 || queries[order[q]].first != queries[order[q - 1]].first) {
            rowsOf.push_back(queries[order[q]].first);
            begin.push_back(q);
        }
    }
    begin.push_back(order.size());

    // Screened in float: centred and scaled by a power of two (exact, and it keeps float's
    // squares in range; the order of distances does not change). Against the direct double distance, a screened squared
    // distance errs by less than (2 D + 8) u S^2, S = |a| + |b| (centred norms), u float's
    // unit roundoff (see buildKnnGraph); doubled for safety, and a candidate is kept while
    // within twice that of the best, so that neither side's error can hide it.
    using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const ConstRowMap x = asMatrix(features);
    const Eigen::RowVectorXd mean = x.colwise().mean();
    const double spread = (x.rowwise() - mean).cwiseAbs().maxCoeff();
    const double scale = spread > 0 ? std::ldexp(1.0, -std::ilogb(spread)) : 1.0;
    const Matrix y = ((x.rowwise() - mean) * scale).cast<float>();
    const Eigen::VectorXf norms = y.rowwise().squaredNorm();
    const double maxNorm = std::sqrt(static_cast<double>(norms.maxCoeff()));
    const double unit = 2.0 * (2.0 * static_cast<double>(d) + 8.0) * (std::numeric_limits<float>::epsilon() / 2) * 2.0;
    constexpr Eigen::Index kQuery = 256, kReference = 2048;
    const Eigen::Index rows = static_cast<Eigen::Index>(n);
    const std::size_t blocks = (rowsOf.size() + kQuery - 1) / kQuery;
    parallelFor(blocks, threads, [&](std::size_t b, const std::atomic<bool> &) {
        const std::size_t g0 = b * kQuery, ng = std::min<std::size_t>(kQuery, rowsOf.size() - g0);
        Matrix qm(static_cast<Eigen::Index>(ng), y.cols());
        Eigen::VectorXf qn(static_cast<Eigen::Index>(ng));
        for (std::size_t i = 0; i < ng; ++i) {
            qm.row(static_cast<Eigen::Index>(i)) = y.row(rowsOf[g0 + i]);
            qn[static_cast<Eigen::Index>(i)] = norms[rowsOf[g0 + i]];
        }
        struct State
        {
            std::vector<const std::int32_t *> labels; // the row's labellings
            std::vector<std::int32_t> own;            // its label in each
            std::vector<double> best;       // GEMM-form squared distance of the best so far
            double worst = std::numeric_limits<double>::infinity(); // max of best
            double margin = 0;
            std::vector<std::pair<double, std::int32_t>> candidates;
        };
        std::vector<State> state(ng);
        for (std::size_t i = 0; i < ng; ++i) {
            const std::size_t g = g0 + i;
            for (std::size_t q = begin[g]; q < begin[g + 1]; ++q) {
                state[i].labels.push_back(labellings[queries[order[q]].second]);
                state[i].own.push_back(state[i].labels.back()[rowsOf[g]]);
            }
            state[i].best.assign(state[i].own.size(), std::numeric_limits<double>::infinity());
            const double s = std::sqrt(static_cast<double>(qn[static_cast<Eigen::Index>(i)])) + maxNorm;
            state[i].margin = unit * s * s;
        }
        Eigen::MatrixXf dot; // reference x query: a query's products are contiguous
        for (Eigen::Index r0 = 0; r0 < rows; r0 += kReference) {
            const Eigen::Index nr = std::min(kReference, rows - r0);
            dot.resize(nr, qm.rows());
            gemmABt(static_cast<int>(nr), static_cast<int>(qm.rows()), static_cast<int>(y.cols()), 1.0f,
                    y.row(r0).data(), static_cast<int>(y.cols()), qm.data(), static_cast<int>(qm.cols()), dot.data(),
                    static_cast<int>(nr));
            const float *rn = norms.data() + r0;
            for (std::size_t i = 0; i < ng; ++i) {
                State &st = state[i];
                const float *col = dot.col(static_cast<Eigen::Index>(i)).data();
                const float own = qn[static_cast<Eigen::Index>(i)];
                for (Eigen::Index j = 0; j < nr; ++j) {
                    const double v = static_cast<double>(own + rn[j] - 2.0f * col[j]);
                    if (v > st.worst + st.margin)
                        continue;
                    const std::int32_t row = static_cast<std::int32_t>(r0 + j);
                    bool foreign = false;
                    for (std::size_t t = 0; t < st.own.size(); ++t) {
                        if (st.labels[t][row] != st.own[t]) {
                            foreign = true;
                            st.best[t] = std::min(st.best[t], v);
                        }
                    }
                    if (!foreign)
                        continue;
                    st.candidates.emplace_back(v, row);
                    st.worst = *std::max_element(st.best.begin(), st.best.end());
                }
                if (st.candidates.size() > 4096) {
                    const double limit = st.worst + st.margin;
                    std::erase_if(st.candidates, [&](const auto &c) { return c.first > limit; });
                }
            }
        }
        for (std::size_t i = 0; i < ng; ++i) {
            State &st = state[i];
            const std::size_t g = g0 + i;
            const double limit = st.worst + st.margin;
            for (const auto &[v, row] : st.candidates) {
                if (v > limit)
                    continue;
                const double exact = distance(features.row(rowsOf[g]), features.row(row), d);
                for (std::size_t t = 0; t < st.own.size(); ++t) {
                    if (st.labels[t][row] != st.own[t])
                        result[order[begin[g] + t]] = std::min(result[order[begin[g] + t]], exact);
                }
            }
        }
    });
    return result;
}

} // namespace detail

} // namespace dv::visemes
