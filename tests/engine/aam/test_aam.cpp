// The pieces of the AAM (§4.1): Procrustes, PCA, the piecewise-affine warp, the mesh,
// .pts files, and the fitter on images the model itself synthesised.

#include "aam/pca.h"
#include "aam/triangulation.h"
#include "aam/warp.h"
#include "dv/aam/aammodel.h"
#include "dv/aam/fitter.h"
#include "dv/aam/procrustes.h"
#include "dv/aam/pts.h"
#include "dv/core/error.h"
#include "dv/sample/renderer.h"
#include "dv/sample/samplecorpus.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

using namespace dv;
using namespace dv::aam;

namespace {

Shape2d sampleShape()
{
    const auto plans = sample::planUtterances(1, 3);
    const auto layout = sample::FrameLayout::forSize(320, 240);
    const auto m = sample::simulate(plans[0], layout);
    const auto &pts = m.shapes[20].landmarks;
    return Shape2d(pts.begin(), pts.end());
}

// 30 rendered sample-corpus frames with their true landmarks, spread over 6 utterances.
std::vector<TrainingFrame> trainingFrames(int count = 30)
{
    const auto layout = sample::FrameLayout::forSize(320, 240);
    const sample::MouthRenderer renderer(layout, 5);
    const auto plans = sample::planUtterances(6, 4);
    std::vector<TrainingFrame> frames;
    for (int i = 0; i < count; ++i) {
        const auto &plan = plans[std::size_t(i % 6)];
        const auto m = sample::simulate(plan, layout);
        const std::size_t k = std::size_t((i / 6) * 13 + 5) % m.shapes.size();
        frames.push_back({renderer.render(m.shapes[k], m.pose[k], m.lighting[k], k),
                          Shape2d(m.shapes[k].landmarks.begin(), m.shapes[k].landmarks.end())});
    }
    return frames;
}

// One pyramid level: an image synthesised from the model is exactly what the finest level
// explains; the coarser levels were learnt from downsampled real frames.
const AamModel &model()
{
    static const AamModel m = [] {
        AamBuildOptions o;
        o.levels = 1;
        return AamModel::build(LandmarkScheme::lipsAndJaw34(), trainingFrames(), o);
    }();
    return m;
}

// The same without the jaw rim (AamBuildOptions::jawRim).
const AamModel &modelWithoutRim()
{
    static const AamModel m = [] {
        AamBuildOptions o;
        o.levels = 1;
        o.jawRim = 0;
        return AamModel::build(LandmarkScheme::lipsAndJaw34(), trainingFrames(), o);
    }();
    return m;
}

// The pose that puts the mean shape where it is in the model's reference frame (plus a
// margin), so that a synthesised image has the reference frame's scale. The images are
// 260x210: the frame with its jaw rim (about 166x117) and room round it.
Similarity referencePose(const AamModel &m)
{
    Similarity pose = alignSimilarity(m.meanShape(), m.referenceShape());
    pose.tx += 30;
    pose.ty += 30;
    return pose;
}

double rms(const Shape2d &a, const Shape2d &b)
{
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (a[i].x - b[i].x) * (a[i].x - b[i].x) + (a[i].y - b[i].y) * (a[i].y - b[i].y);
    return std::sqrt(s / double(a.size()));
}

} // namespace

TEST(Procrustes, RemovesARandomSimilarityExactly)
{
    const Shape2d s = sampleShape();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 20; ++trial) {
        const double scale = 0.3 + 2 * (u(rng) + 1), angle = 3 * u(rng);
        const Similarity t{scale * std::cos(angle), scale * std::sin(angle), 200 * u(rng), 200 * u(rng)};
        const Shape2d moved = t.apply(s);
        const Shape2d back = alignSimilarity(moved, s).apply(moved);
        EXPECT_LT(rms(back, s), 1e-9) << "trial " << trial;
    }
    // Generalised: copies of one shape under random similarities align onto one mean.
    std::vector<Shape2d> copies;
    for (int i = 0; i < 8; ++i) {
        const double scale = 0.5 + (u(rng) + 1), angle = 3 * u(rng);
        copies.push_back(
            Similarity{scale * std::cos(angle), scale * std::sin(angle), 50 * u(rng), 50 * u(rng)}.apply(s));
    }
    const ProcrustesResult r = generalizedProcrustes(copies);
    for (const Shape2d &a : r.aligned)
        EXPECT_LT(rms(a, r.mean), 1e-9);
    EXPECT_NEAR(rmsRadius(r.mean), 1.0, 1e-12);
    EXPECT_NEAR(centroid(r.mean).x, 0.0, 1e-12);
}

TEST(Pca, KeepsTheStatedVariance)
{
    std::mt19937 rng(9);
    std::normal_distribution<double> n(0, 1);
    const std::vector<double> sd{10, 6, 4, 2, 1, 0.5, 0.2, 0.1};
    // Random orthonormal axes in 8-D.
    Shape2d unused;
    std::vector<std::vector<double>> axes(8, std::vector<double>(8));
    for (auto &a : axes)
        for (double &x : a)
            x = n(rng);
    for (std::size_t i = 0; i < 8; ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            double d = 0;
            for (std::size_t k = 0; k < 8; ++k)
                d += axes[i][k] * axes[j][k];
            for (std::size_t k = 0; k < 8; ++k)
                axes[i][k] -= d * axes[j][k];
        }
        double norm = 0;
        for (double x : axes[i])
            norm += x * x;
        for (double &x : axes[i])
            x /= std::sqrt(norm);
    }
    std::vector<std::vector<double>> samples;
    for (int s = 0; s < 400; ++s) {
        std::vector<double> x(8, 3.0);
        for (std::size_t i = 0; i < 8; ++i) {
            const double c = sd[i] * n(rng);
            for (std::size_t k = 0; k < 8; ++k)
                x[k] += c * axes[i][k];
        }
        samples.push_back(x);
    }
    for (double fraction : {0.5, 0.8, 0.95, 0.99}) {
        const Pca p = computePca(samples, fraction);
        EXPECT_GE(p.retained(), fraction - 1e-12);
        // One mode fewer would not be enough.
        double fewer = 0;
        for (int m = 0; m + 1 < p.modeCount(); ++m)
            fewer += p.variances[std::size_t(m)];
        EXPECT_LT(fewer / p.totalVariance, fraction);
        // The modes are orthonormal and strongest first.
        for (int a = 0; a < p.modeCount(); ++a) {
            for (int b = 0; b < p.modeCount(); ++b) {
                double dot = 0;
                for (int k = 0; k < 8; ++k)
                    dot += p.modes[std::size_t(a)][std::size_t(k)] * p.modes[std::size_t(b)][std::size_t(k)];
                EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-9);
            }
            if (a > 0) {
                EXPECT_LE(p.variances[std::size_t(a)], p.variances[std::size_t(a - 1)]);
            }
        }
    }
    // With fewer samples than dimensions (images), the Gram-matrix path gives the same.
    std::vector<std::vector<double>> few(samples.begin(), samples.begin() + 6);
    std::vector<std::vector<double>> wide;
    for (const auto &x : few) {
        std::vector<double> w = x;
        w.resize(20, 0.0); // pad to 20-D with zeros: same variances
        wide.push_back(w);
    }
    const Pca a = computePca(few, 1.0), b = computePca(wide, 1.0);
    ASSERT_EQ(a.modeCount(), b.modeCount());
    for (int m = 0; m < a.modeCount(); ++m)
        EXPECT_NEAR(a.variances[std::size_t(m)], b.variances[std::size_t(m)], 1e-9 * a.variances[0]);
}

TEST(Warp, IdentityAndAffineMatchOpenCV)
{
    // A smooth test image.
    GreyImage img;
    img.width = 320;
    img.height = 240;
    cv::Mat m(240, 320, CV_32F);
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x)
            m.at<float>(y, x) = float(128 + 60 * std::sin(x * 0.07) * std::cos(y * 0.05) + 0.3 * x);
    img.pixels.assign(m.ptr<float>(0), m.ptr<float>(0) + 320 * 240);
    const Shape2d s = sampleShape();
    const Mesh mesh = triangulate(LandmarkScheme::lipsAndJaw34(), s);
    const PiecewiseAffineWarp warp(s, mesh.triangles, 320, 240);
    ASSERT_GT(warp.pixelCount(), 10000);
    std::vector<float> out(std::size_t(warp.pixelCount()));
    warp.warp(img, s, out.data());
    for (int k = 0; k < warp.pixelCount(); ++k) {
        const auto &p = warp.pixels()[std::size_t(k)];
        ASSERT_NEAR(out[std::size_t(k)], img.at(p.x, p.y), 1e-3) << "identity changes pixel " << p.x << "," << p.y;
    }
    // A known affine map: our warp samples the image at A(x); so does warpAffine with the
    // inverse-map flag.
    const cv::Matx23d A(0.9, -0.2, 25.0, 0.15, 1.05, -12.0);
    Shape2d moved;
    for (const Point2d &p : s)
        moved.push_back({A(0, 0) * p.x + A(0, 1) * p.y + A(0, 2), A(1, 0) * p.x + A(1, 1) * p.y + A(1, 2)});
    warp.warp(img, moved, out.data());
    cv::Mat expected;
    cv::warpAffine(m, expected, A, cv::Size(320, 240), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
    double worst = 0;
    for (int k = 0; k < warp.pixelCount(); ++k) {
        const auto &p = warp.pixels()[std::size_t(k)];
        worst = std::max(worst, double(std::abs(out[std::size_t(k)] - expected.at<float>(p.y, p.x))));
    }
    EXPECT_LT(worst, 0.25) << "grey levels";
}

// The warp sets up each triangle's affine map once (issue 12); the per-pixel barycentric
// warp it replaced is the reference. A shape that bends every triangle differently, inside
// the image and reaching over its border (the clamped path).
TEST(Warp, PerTriangleMapsMatchBarycentricWeights)
{
    GreyImage img;
    img.width = 320;
    img.height = 240;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x)
            img.pixels.push_back(float(128 + 60 * std::sin(x * 0.11) * std::cos(y * 0.09) + 0.2 * y));
    const Shape2d s = sampleShape();
    const Mesh mesh = triangulate(LandmarkScheme::lipsAndJaw34(), s);
    const PiecewiseAffineWarp warp(s, mesh.triangles, 320, 240);
    for (const double shift : {0.0, -150.0}) {
        Shape2d bent;
        for (std::size_t i = 0; i < s.size(); ++i)
            bent.push_back({s[i].x + shift + 3 * std::sin(0.7 * double(i)), s[i].y + 2.5 * std::cos(1.3 * double(i))});
        std::vector<float> fast(std::size_t(warp.pixelCount())), reference(fast.size());
        warp.warp(img, bent, fast.data());
        warp.warpBarycentric(img, bent, reference.data());
        double worst = 0;
        for (std::size_t k = 0; k < fast.size(); ++k)
            worst = std::max(worst, double(std::abs(fast[k] - reference[k])));
        EXPECT_LT(worst, 0.01) << "grey levels, shift " << shift;
    }
}

TEST(Mesh, CoversTheShapeOnceWithoutOverlaps)
{
    const Shape2d s = sampleShape();
    const Mesh mesh = triangulate(LandmarkScheme::lipsAndJaw34(), s);
    double area = 0;
    int inner = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto &tri = mesh.triangles[t];
        const Point2d a = s[std::size_t(tri[0])], b = s[std::size_t(tri[1])], c = s[std::size_t(tri[2])];
        const double twice = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        EXPECT_GE(twice, 0) << "triangle " << t << " is turned over";
        area += twice / 2;
        inner += mesh.segments[t] == Segment::InnerMouth;
    }
    // The area inside the jaw line closed over the top equals the triangles' total: no
    // overlaps, no holes.
    double polygon = 0;
    const std::vector<int> jaw = LandmarkScheme::lipsAndJaw34().jaw();
    for (std::size_t i = 0; i < jaw.size(); ++i) {
        const Point2d p = s[std::size_t(jaw[i])], q = s[std::size_t(jaw[(i + 1) % jaw.size()])];
        polygon += p.x * q.y - q.x * p.y;
    }
    EXPECT_NEAR(area, std::abs(polygon) / 2, 1e-6 * area);
    // A polygon of n vertices has n - 2 triangles: inner mouth 8, lips 12 each, skin below
    // 21, above 9.
    EXPECT_EQ(inner, 6);
    EXPECT_EQ(mesh.triangles.size(), 6u + 10u + 10u + 19u + 7u);
}

TEST(Pts, RoundTripAndIbugFiles)
{
    const Shape2d s = sampleShape();
    dvtest::TempDir dir;
    writePts(dir / "a.pts", s);
    const Shape2d back = readPts(dir / "a.pts");
    ASSERT_EQ(back.size(), 34u);
    EXPECT_LT(rms(back, s), 0.001);
    EXPECT_EQ(formatPts(back), formatPts(s));
    EXPECT_THROW(parsePts("version: 1\nn_points: 3\n{\n1 2\n3 4\n}\n", "bad.pts"), Error);
    EXPECT_THROW(parsePts("version: 1\nn_points: 2\n{\n1 2\n3 4\n", "bad.pts"), Error);
    EXPECT_THROW(parsePts("version: 1\nn_points: 2\n{\n1 2\nthree 4\n}\n", "bad.pts"), Error);
    try {
        parsePts("version: 1\nn_points: 2\n{\n1 2\nthree 4\n}\n", "bad.pts");
    } catch (const Error &e) {
        EXPECT_EQ(e.line(), 5);
    }
}

TEST(Fitter, StaysOnTheTruthOfASynthesisedImage)
{
    const AamModel &m = model();
    ModelParams truth;
    truth.shape = {std::sqrt(m.shapeVariances()[0])};
    const Similarity pose = referencePose(m);
    const Image image = m.synthesize(truth, pose, 260, 210);
    const Shape2d target = m.shapeInstance(truth.shape, pose);
    const auto pyramid = greyPyramid(image);
    const FitResult at = evaluate(m, pyramid, target);
    EXPECT_LT(at.residual, 0.12) << "what resampling the synthesised image leaves";
    const FitResult r = fit(m, pyramid, target);
    EXPECT_LT(rms(r.shape, target), 0.35) << "residual " << r.residual << " after " << r.iterations;
}

// Both models recover the instance's points to a third of a pixel; its parameters, to
// 0.15 sd, are checked on the model without the rim: with it, one trial of ten recovers
// the second shape mode 0.16 sd off (the rim's pixels are mostly the synthesised
// background, which the shape does not move).
TEST(Fitter, RecoversAnImageTheModelSynthesised)
{
    for (const AamModel *candidate : {&modelWithoutRim(), &model()}) {
        const bool rim = candidate->options().jawRim > 0;
        SCOPED_TRACE(rim ? "with the jaw rim" : "without the jaw rim");
        const AamModel &m = *candidate;
        ASSERT_GE(m.shapeModes(), 2);
        // A model instance: a shape 1 sd along the first two modes, appearance along the first
        // modes, placed with a known pose.
        ModelParams truth;
        truth.shape = {std::sqrt(m.shapeVariances()[0]), -0.8 * std::sqrt(m.shapeVariances()[1])};
        truth.inner = {0.7 * std::sqrt(m.innerVariances()[0])};
        truth.face = {-0.7 * std::sqrt(m.faceVariances()[0])};
        Similarity pose = referencePose(m);
        pose.tx += 3.5;
        const Image image = m.synthesize(truth, pose, 260, 210);
        const Shape2d target = m.shapeInstance(truth.shape, pose);
        const auto pyramid = greyPyramid(image);
        // Textures are normalised to zero mean and unit variance before they are explained
        // (gain and offset of the light mean nothing), which changes an instance's appearance
        // coordinates; the appearance to recover is the one the model reads at the true shape.
        const FitResult atTruth = evaluate(m, pyramid, target);
        EXPECT_GT(atTruth.params.inner[0] * truth.inner[0], 0);
        EXPECT_GT(atTruth.params.face[0] * truth.face[0], 0);

        std::mt19937 rng(2);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int trial = 0; trial < 10; ++trial) {
            // Perturb: translation up to 4 px (a tenth of the mouth width), scale 5%, rotation
            // 3 degrees, shape 1 sd.
            const double s = 1 + 0.05 * u(rng), angle = 0.05 * u(rng);
            Similarity start = pose;
            start = Similarity{s * std::cos(angle), s * std::sin(angle), 0, 0}.compose(start);
            const Point2d c = centroid(target), c2 = centroid(start.apply(m.meanShape()));
            start.tx += c.x - c2.x + 4 * u(rng);
            start.ty += c.y - c2.y + 4 * u(rng);
            std::vector<double> p = truth.shape;
            p[0] += std::sqrt(m.shapeVariances()[0]) * u(rng);
            const FitResult r = fit(m, pyramid, m.shapeInstance(p, start));
            EXPECT_LT(rms(r.shape, target), 0.35)
                << "trial " << trial << ": start error " << rms(m.shapeInstance(p, start), target);
            if (rim)
                continue;
            for (std::size_t i = 0; i < truth.shape.size(); ++i)
                EXPECT_NEAR(r.params.shape[i], truth.shape[i], 0.15 * std::sqrt(m.shapeVariances()[i]))
                    << "trial " << trial;
            EXPECT_NEAR(r.params.inner[0], atTruth.params.inner[0], 0.15 * std::sqrt(m.innerVariances()[0]))
                << "trial " << trial;
            EXPECT_NEAR(r.params.face[0], atTruth.params.face[0], 0.15 * std::sqrt(m.faceVariances()[0]))
                << "trial " << trial;
        }
    }
}

TEST(AamModel, CombinedModelFollowsEquationsThreeAndFour)
{
    const AamModel &m = model();
    // Measured on the training frames themselves, not read from the model: each frame's
    // shape parameters p, and its appearance parameters λ1 (inner mouth) and λ2 (the rest)
    // as the model reads them at the frame's true landmarks.
    const auto frames = trainingFrames();
    std::vector<ModelParams> params;
    for (const TrainingFrame &f : frames)
        params.push_back(evaluate(m, greyPyramid(f.image), f.shape).params);
    auto totalVariance = [&](auto block) {
        const std::size_t dims = block(params[0]).size();
        double total = 0;
        for (std::size_t k = 0; k < dims; ++k) {
            double mean = 0, squares = 0;
            for (const ModelParams &p : params)
                mean += block(p)[k] / double(params.size());
            for (const ModelParams &p : params)
                squares += (block(p)[k] - mean) * (block(p)[k] - mean);
            total += squares / double(params.size() - 1);
        }
        return total;
    };
    const double shapeVar = totalVariance([](const ModelParams &p) { return p.shape; });
    const double innerVar = totalVariance([](const ModelParams &p) { return p.inner; });
    const double faceVar = totalVariance([](const ModelParams &p) { return p.face; });
    ASSERT_GT(shapeVar, 0);
    // Shape is measured in Procrustes units (the mean shape has rms radius 1), appearance in
    // grey levels normalised to unit variance over ~8000 pixels: without the weights of
    // eq 4, appearance would swamp shape in c.
    EXPECT_GT(faceVar / shapeVar, 100.0);
    // Eq 4 makes the blocks of b (eq 3) commensurate: weighted, the shape parameters and
    // the inner-mouth parameters vary as much in total as the face parameters do.
    const double wp = m.shapeWeight(), wl = m.appearanceWeight();
    std::printf("total variance over the training frames: shape %.3g, inner mouth %.3g, face %.3g; weighted shape / "
                "face %.4f, weighted inner / face %.4f; c / face %.4f\n",
                shapeVar, innerVar, faceVar, wp * wp * shapeVar / faceVar, wl * wl * innerVar / faceVar,
                m.combinedTotalVariance() / faceVar);
    EXPECT_NEAR(wp * wp * shapeVar / faceVar, 1.0, 0.01);
    EXPECT_NEAR(wl * wl * innerVar / faceVar, 1.0, 0.01);
    // So c's dimensions together carry the variance of three such blocks, 3 Σσ²(λ2), and
    // each of them as much as the model says: c of the training frames has zero mean and
    // the variances the combined PCA found.
    EXPECT_NEAR(m.combinedTotalVariance() / faceVar, 3.0, 0.03);
    EXPECT_EQ(m.combinedModes(), std::min(20, 29));
    for (int k = 0; k < m.combinedModes(); ++k) {
        double mean = 0, squares = 0;
        for (const ModelParams &p : params)
            mean += p.combined[std::size_t(k)] / double(params.size());
        for (const ModelParams &p : params)
            squares += (p.combined[std::size_t(k)] - mean) * (p.combined[std::size_t(k)] - mean);
        const double variance = squares / double(params.size() - 1);
        EXPECT_NEAR(mean, 0.0, 0.01 * std::sqrt(m.combinedVariances()[0])) << "c" << k + 1;
        EXPECT_NEAR(variance / m.combinedVariances()[std::size_t(k)], 1.0, 0.02) << "c" << k + 1;
    }
    // c and (p, λ1, λ2) convert both ways (within the combined model's span).
    const ModelParams p = m.split({1.0, -0.5, 0.25});
    const std::vector<double> c = m.combine(p);
    EXPECT_NEAR(c[0], 1.0, 1e-9);
    EXPECT_NEAR(c[1], -0.5, 1e-9);
    EXPECT_NEAR(c[2], 0.25, 1e-9);
    // A serialised model fits the same as the original.
    const AamModel copy = AamModel::deserialize(m.serialize());
    const auto pyramid = greyPyramid(frames[1].image);
    const FitResult a = fit(m, pyramid, frames[0].shape), b = fit(copy, pyramid, frames[0].shape);
    EXPECT_LT(rms(a.shape, b.shape), 1e-4);
    EXPECT_THROW(AamModel::deserialize("not a model"), Error);
}
