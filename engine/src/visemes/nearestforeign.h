#pragma once
// Dn's exhaustive part (§4.4): for rows whose neighbour list holds no gesture of another
// cluster, the distance to the nearest one, found by one blocked GEMM pass over all rows
// that serves any number of labellings at once (the sweep hands it every k together, so
// that the N^2 D pass is paid once per sweep, not once per k).

#include <dv/visemes/features.h>
#include <dv/visemes/knngraph.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace dv::visemes::detail {

// The distance to the first gesture of `row`'s neighbour list whose label differs from
// the row's (the list is ascending, so it is the nearest foreign gesture), or -1 if none.
double listedForeign(const KnnGraph &neighbours, const std::int32_t *labels, std::size_t row);

// Dm over all rows, and Dn over `dnRows` (ascending; empty: all rows) as far as the
// neighbour list (may be null) answers it: `search` holds, in ascending order, the rows
// of dnRows it does not answer; dn is their mean only when none remain, NaN when all rows
// share one label (no other cluster to be near).
struct ListedQuality
{
    double dm = 0, dn = 0;
    std::vector<std::int32_t> search;
    std::vector<double> nearest; // per Dn row: the listed distance, or -1 for a row of search
};
ListedQuality listedQuality(FeatureView features, const std::vector<std::int32_t> &labels,
                            const std::vector<std::int32_t> &medoids, const KnnGraph *neighbours,
                            const std::vector<std::int32_t> &dnRows = {});

// Dn's mean over `nearest` (one value per Dn row) and its standard error as an estimate
// of the mean over all `population` rows (0 when nearest covers them all).
std::pair<double, double> dnEstimate(const std::vector<double> &nearest, std::size_t population);

// The mean, summed in order.
double meanOf(const std::vector<double> &v);

// labellings[l] points to one label per row of `features`. For every query (row, l) the
// exact distance sqrt(sum (a-b)^2) from the row to the nearest row whose label in
// labelling l differs from the row's own; +infinity if there is none. Candidates are
// screened with the GEMM form ||a||^2 + ||b||^2 - 2 a.b, keeping every row within a
// rigorous bound of its rounding error of the best so far, so the screening loses no
// candidate; only the kept ones are measured directly. Cost: (distinct rows) N D.
std::vector<double> nearestForeign(FeatureView features, const std::vector<const std::int32_t *> &labellings,
                                   const std::vector<std::pair<std::int32_t, std::int32_t>> &queries, int threads);

} // namespace dv::visemes::detail
