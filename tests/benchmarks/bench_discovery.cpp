// Viseme discovery end to end at the paper's scale (issue 9): every stage of §4.2-4.4 on
// one corpus, each stage's wall time printed with its input size. The goal is the whole
// sweep (k = 40, 45, ..., 600) in under 10 minutes on 2 cores.
//
// Input: the synthetic sample corpus in its landmarks-only mode (no video is rendered or
// tracked; rendering and tracking 2,500 sentences would take hours), through a shape-only
// model: the 34 ground-truth landmarks of every frame, Procrustes-aligned to their mean,
// projected on the 20 leading principal components. So c(t) is 20-D, as the paper's AAM's,
// but it carries shape only (no appearance). Tracking noise is imitated by Gaussian noise
// on every landmark coordinate, sigma 0.4 px: the tracker's median error on the rendered
// 300-sentence sample corpus was 0.40% of the 96 px mouth width.
//
// The paper's 2,542 sentences give about 200,000 gestures because they are long (about 8
// hours in all); the sample corpus's Harvard sentences last about 3 s, so reaching that
// many gestures takes more of them: the default is 20,000 utterances.
//
// Usage: bench_discovery [UTTERANCES] [FIRST:LAST:STEP]   (default 20000 and 40:600:5)
//   stages: corpus (simulate), shape model, c(t), segment, features, UBM, super-features,
//   kNN graph, one METIS clustering (k = 150), the sweep.

#include "dv/aam/procrustes.h"
#include "dv/core/parallel.h"
#include "dv/gestures/features.h"
#include "dv/gestures/segmentation.h"
#include "dv/gestures/ubm.h"
#include "dv/sample/samplecorpus.h"
#include "dv/visemes/clustering.h"
#include "dv/visemes/evaluation.h"
#include "dv/visemes/knngraph.h"

#include <Eigen/Dense>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>

using namespace dv;

namespace {

constexpr int kModes = 20;

struct Clock
{
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    double lap()
    {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - start).count();
        start = now;
        return s;
    }
};

double total = 0;
void report(const char *stage, double seconds, const std::string &size)
{
    total += seconds;
    std::printf("%-22s %9.2f s   %s\n", stage, seconds, size.c_str());
    std::fflush(stdout);
}

Shape2d toShape(const std::array<sample::Point2, 34> &landmarks)
{
    Shape2d s;
    s.reserve(landmarks.size());
    for (const sample::Point2 &p : landmarks)
        s.push_back({p.x, p.y});
    return s;
}

} // namespace

int main(int argc, char **argv)
{
    const int utterances = argc > 1 ? std::atoi(argv[1]) : 20000;
    visemes::SweepOptions sweep;
    if (argc > 2)
        std::sscanf(argv[2], "%d:%d:%d", &sweep.first, &sweep.last, &sweep.step);
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    std::printf("viseme discovery end to end: %d synthetic utterances (sample corpus, landmarks only, shape-only "
                "model, landmark noise 0.4 px), %d threads\n\n",
                utterances, cores);
    Clock clock;

    // ---- the corpus: the sample corpus's ground-truth motion, no rendering
    const std::vector<sample::UtterancePlan> plans = sample::planUtterances(utterances, 1);
    const sample::FrameLayout layout = sample::FrameLayout::forSize(320, 240);
    std::vector<std::vector<Shape2d>> shapes(plans.size());
    parallelFor(plans.size(), 0, [&](std::size_t u, const std::atomic<bool> &) {
        const sample::UtteranceMotion motion = sample::simulate(plans[u], layout);
        std::mt19937_64 rng(plans[u].seed);
        std::normal_distribution<double> noise(0.0, 0.4);
        for (const sample::MouthShape &m : motion.shapes) {
            shapes[u].push_back(toShape(m.landmarks));
            for (Point2d &p : shapes[u].back()) {
                p.x += noise(rng);
                p.y += noise(rng);
            }
        }
    });
    std::size_t frames = 0;
    for (const auto &s : shapes)
        frames += s.size();
    report("corpus (simulate)", clock.lap(),
           std::to_string(utterances) + " utterances, " + std::to_string(frames) + " frames (" +
               std::to_string(static_cast<int>(static_cast<double>(frames) / 29.97 / 60)) + " min at 29.97 fps)");

    // ---- the shape-only model: mean by Procrustes over a sample of frames, then PCA
    std::vector<Shape2d> sampleShapes;
    for (std::size_t u = 0; u < shapes.size(); ++u)
        for (std::size_t t = 0; t < shapes[u].size(); t += 50)
            sampleShapes.push_back(shapes[u][t]);
    const aam::ProcrustesResult gpa = aam::generalizedProcrustes(sampleShapes);
    const int dims = 2 * static_cast<int>(gpa.mean.size());
    auto flat = [&](const Shape2d &s) {
        const Shape2d a = aam::alignSimilarity(s, gpa.mean).apply(s);
        Eigen::VectorXd v(dims);
        for (std::size_t i = 0; i < a.size(); ++i) {
            v[2 * i] = a[i].x - gpa.mean[i].x;
            v[2 * i + 1] = a[i].y - gpa.mean[i].y;
        }
        return v;
    };
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(dims, dims);
    for (const Shape2d &s : sampleShapes) {
        const Eigen::VectorXd v = flat(s);
        cov.noalias() += v * v.transpose();
    }
    cov /= static_cast<double>(sampleShapes.size());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
    const Eigen::MatrixXd modes = eig.eigenvectors().rightCols(kModes).rowwise().reverse(); // leading first
    const double kept = eig.eigenvalues().tail(kModes).sum() / eig.eigenvalues().sum();
    report("shape model", clock.lap(),
           std::to_string(sampleShapes.size()) + " frames sampled, " + std::to_string(kModes) + " modes (" +
               std::to_string(static_cast<int>(1000 * kept) / 10.0).substr(0, 5) + "% of the variance)");

    std::vector<gestures::FrameMatrix> c(plans.size());
    parallelFor(plans.size(), 0, [&](std::size_t u, const std::atomic<bool> &) {
        c[u] = gestures::FrameMatrix(static_cast<int>(shapes[u].size()), kModes);
        for (int t = 0; t < c[u].frames; ++t) {
            const Eigen::VectorXd p = modes.transpose() * flat(shapes[u][static_cast<std::size_t>(t)]);
            for (int d = 0; d < kModes; ++d)
                c[u].at(t, d) = p[d];
        }
    });
    shapes.clear();
    report("c(t)", clock.lap(), std::to_string(frames) + " frames x " + std::to_string(kModes));

    // ---- §4.2 segmentation
    std::vector<gestures::Segmentation> seg(c.size());
    parallelFor(c.size(), 0, [&](std::size_t u, const std::atomic<bool> &) {
        seg[u] = gestures::segment(c[u], std::vector<bool>(static_cast<std::size_t>(c[u].frames), false),
                                   TimeBase::ntsc());
    });
    std::size_t count = 0;
    for (const auto &s : seg)
        count += s.gestures.size();
    char buf[200];
    std::snprintf(buf, sizeof buf, "%zu gestures, mean %.2f frames", count,
                  static_cast<double>(frames) / static_cast<double>(count));
    report("segment", clock.lap(), buf);

    // ---- §4.3 features, UBM, super-features
    std::vector<gestures::FrameMatrix> features;
    features.reserve(count);
    for (const auto &s : seg)
        for (gestures::FrameMatrix &f : gestures::gestureFeatures(s.trajectory, s.gestures))
            features.push_back(std::move(f));
    seg.clear();
    report("features [c, dc, ddc]", clock.lap(), std::to_string(features.size()) + " gestures x " +
                                                     std::to_string(features.front().dim));
    gestures::UbmSummary ubmSummary;
    const gestures::Hmm ubm = gestures::trainUbm(features, {}, {}, &ubmSummary);
    report("UBM (Baum-Welch)", clock.lap(), ubmSummary.briefReport());
    const std::vector<double> sf = gestures::superFeatures(ubm, features);
    const std::size_t sfDim = sf.size() / features.size();
    features.clear();
    report("super-features (MAP)", clock.lap(), std::to_string(count) + " x " + std::to_string(sfDim));
    const visemes::FeatureView view{sf.data(), count, sfDim};

    // ---- §4.3-4.4 clustering: the graph, one partition, the sweep
    visemes::KnnOptions knn;
    const visemes::KnnGraph graphKnn = visemes::buildKnnGraph(view, knn);
    const visemes::SimilarityGraph graph = visemes::similarityGraph(graphKnn, {});
    report("kNN graph (10-NN)", clock.lap(),
           std::to_string(count) + " rows, " + std::to_string(graph.edges()) + " edges");
    visemes::GraphClusterOptions one;
    one.clusters = 150;
    const visemes::Clustering clustering = visemes::partitionGraph(graph, one);
    const std::vector<std::int32_t> medoids = visemes::clusterMedoids(view, clustering);
    const visemes::ClusterQuality quality = visemes::clusterQuality(view, clustering.labels, medoids, &graphKnn, 0, sweep.dnSample);
    std::snprintf(buf, sizeof buf, "k = 150: Dm %.4f, Dn %.4f +- %.4f over %zu gestures (METIS, medoids, Dm, Dn)",
                  quality.dm, quality.dn, quality.dnStandardError, quality.dnRows);
    report("one clustering", clock.lap(), buf);

    const visemes::SweepResult r = visemes::sweepClusterCounts(view, sweep);
    std::snprintf(buf, sizeof buf, "%zu values of k (%d..%d): kNN (50-NN) %.1f s, per k %.1f s, Dn search %.1f s; knee %d",
                  r.points.size(), sweep.first, sweep.last, r.knnSeconds, r.sweepSeconds - r.dnSearchSeconds,
                  r.dnSearchSeconds, r.kneeK);
    const double sweepSeconds = clock.lap();
    report("sweep", sweepSeconds, buf);
    std::printf("\ntotal %.1f s; the sweep alone %.1f s (goal: under 600 s on 2 cores)\n", total, sweepSeconds);
    return 0;
}
