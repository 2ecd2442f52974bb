// Knee detection (Kneedle) on curves with a known knee, and the sweep over k on data
// with five true clusters.

#include "visemetestdata.h"

#include <dv/core/error.h>
#include <dv/visemes/evaluation.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace dv::visemes;

namespace {

// Piecewise-linear curves with a break at x = 40 + 5 * kneeIndex (the sweep's grid),
// steep before it and shallow after: the knee is the break.
struct Curve
{
    std::vector<double> x, y;
};

Curve brokenLine(std::size_t points, std::size_t knee, double steep, double shallow, bool decreasing)
{
    Curve c;
    double y = 0;
    for (std::size_t i = 0; i < points; ++i) {
        c.x.push_back(40.0 + 5.0 * static_cast<double>(i));
        c.y.push_back(decreasing ? -y : y);
        y += i < knee ? steep : shallow;
    }
    return c;
}

TEST(Knee, FindsTheBreakOfConvexDecreasingCurves)
{
    for (std::size_t knee : {5u, 20u, 40u, 80u}) {
        const Curve c = brokenLine(113, knee, 1.0, 0.05, true);
        const auto found = findKnee(c.x, c.y);
        ASSERT_TRUE(found);
        EXPECT_NEAR(static_cast<double>(*found), static_cast<double>(knee), 1.0) << "knee at " << knee;
    }
}

TEST(Knee, FindsTheBreakOfConcaveIncreasingCurves)
{
    for (std::size_t knee : {10u, 30u, 60u}) {
        const Curve c = brokenLine(113, knee, 1.0, 0.05, false);
        const auto found = findKnee(c.x, c.y);
        ASSERT_TRUE(found);
        EXPECT_NEAR(static_cast<double>(*found), static_cast<double>(knee), 1.0) << "knee at " << knee;
    }
}

TEST(Knee, FindsTheKneeOfASmoothCurve)
{
    // y = 1/x + noise-free: Kneedle's own example family. For y = 1/x on [1, 10] sampled
    // at 0.1 the maximum of the difference curve, (1 - yn) - xn, is where
    // d/dx: 1/(x^2 (1 - 0.1)) = 1/9 -> x = sqrt(10) ... the knee of the normalised curve.
    Curve c;
    for (int i = 0; i <= 90; ++i) {
        c.x.push_back(1.0 + 0.1 * i);
        c.y.push_back(1.0 / c.x.back());
    }
    const auto found = findKnee(c.x, c.y);
    ASSERT_TRUE(found);
    // Normalised: yn = (1/x - 0.1) / 0.9, xn = (x - 1) / 9; the difference curve's slope
    // 1/(0.9 x^2) - 1/9 vanishes at x = sqrt(10) = 3.162, index 21.6.
    EXPECT_NEAR(static_cast<double>(*found), 21.6, 1.0);
}

TEST(Knee, FlatOrShortCurvesHaveNone)
{
    EXPECT_FALSE(findKnee({1, 2, 3}, {4, 4, 4}));
    EXPECT_FALSE(findKnee({1, 2}, {4, 3}));
    EXPECT_THROW(findKnee({1, 3, 2}, {4, 3, 1}), dv::Error);
}

TEST(Sweep, KneeOfFiveClustersIsNearFive)
{
    const auto b = dvtest::makeBlobs(5, 80, 20, 2.0, 11);
    SweepOptions o;
    o.first = 2;
    o.last = 16;
    o.step = 1;
    o.threads = 2;
    o.dnNeighbours = 20;
    const SweepResult graph = sweepClusterCounts(b.view(), o);
    ASSERT_EQ(graph.points.size(), 15u);
    EXPECT_NEAR(graph.kneeK, 5, 1) << graph.briefReport();
    for (const SweepPoint &p : graph.points) {
        EXPECT_GE(p.dmScaled, 0);
        EXPECT_LE(p.dmScaled, 1);
        EXPECT_GE(p.dnScaled, 0);
        EXPECT_LE(p.dnScaled, 1);
    }
    o.method = ClusterMethod::KMeans;
    const SweepResult kmeans = sweepClusterCounts(b.view(), o);
    EXPECT_NEAR(kmeans.kneeK, 5, 1) << kmeans.briefReport();
}

// The sweep finds Dn for all k in one shared search; each k's Dm and Dn must be what one
// clustering measured alone gives (with no neighbour list: every row searched).
TEST(Sweep, EachPointEqualsItsClusteringMeasuredAlone)
{
    const auto b = dvtest::makeBlobs(12, 30, 8, 1.2, 21); // blobs larger than the Dn list
    SweepOptions o;
    o.first = 2;
    o.last = 30;
    o.step = 4;
    o.threads = 2;
    o.knn.neighbours = 6;
    o.dnNeighbours = 10;
    const SweepResult r = sweepClusterCounts(b.view(), o);
    KnnOptions ko;
    ko.neighbours = 10;
    SimilarityOptions so;
    so.neighbours = 6;
    const SimilarityGraph graph = similarityGraph(buildKnnGraph(b.view(), ko), so);
    std::size_t searched = 0;
    for (const SweepPoint &p : r.points) {
        GraphClusterOptions go;
        go.clusters = p.k;
        const Clustering c = partitionGraph(graph, go);
        const ClusterQuality q = clusterQuality(b.view(), c.labels, clusterMedoids(b.view(), c), nullptr, 1);
        EXPECT_DOUBLE_EQ(p.dm, q.dm) << "k = " << p.k;
        EXPECT_DOUBLE_EQ(p.dn, q.dn) << "k = " << p.k;
        searched += p.dnFullSearches;
    }
    EXPECT_GT(searched, 100u); // the shared search did serve several k
}

// With Dn over a sample of the gestures, each k's Dn is what one clustering measured
// alone over the same sample gives, with its standard error.
TEST(Sweep, SampledDnEqualsItsClusteringMeasuredAloneOnTheSameRows)
{
    const auto b = dvtest::makeBlobs(12, 30, 8, 1.2, 21);
    SweepOptions o;
    o.first = 2;
    o.last = 30;
    o.step = 4;
    o.threads = 2;
    o.knn.neighbours = 6;
    o.dnNeighbours = 10;
    o.dnSample = 100; // of 360 gestures
    const SweepResult r = sweepClusterCounts(b.view(), o);
    KnnOptions ko;
    ko.neighbours = 10;
    SimilarityOptions so;
    so.neighbours = 6;
    const SimilarityGraph graph = similarityGraph(buildKnnGraph(b.view(), ko), so);
    for (const SweepPoint &p : r.points) {
        GraphClusterOptions go;
        go.clusters = p.k;
        const Clustering c = partitionGraph(graph, go);
        const ClusterQuality q = clusterQuality(b.view(), c.labels, clusterMedoids(b.view(), c), nullptr, 1, 100);
        EXPECT_DOUBLE_EQ(p.dm, q.dm) << "k = " << p.k;
        EXPECT_DOUBLE_EQ(p.dn, q.dn) << "k = " << p.k;
        EXPECT_DOUBLE_EQ(p.dnStandardError, q.dnStandardError) << "k = " << p.k;
        EXPECT_GT(p.dnStandardError, 0.0) << "k = " << p.k;
        EXPECT_LE(p.dnFullSearches, 100u) << "k = " << p.k;
    }
}

} // namespace
