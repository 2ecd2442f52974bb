#include "modeldata.h"

#include "dv/aam/fitter.h"
#include "dv/aam/procrustes.h"
#include "dv/core/archive.h"
#include "dv/core/error.h"
#include "pca.h"
#include "triangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace dv::aam {

// ---------------------------------------------------------------- options

bool AamBuildOptions::isValid(std::string *error) const
{
    auto fail = [error](const char *why) {
        if (error)
            *error = why;
        return false;
    };
    if (!(shapeVariance > 0 && shapeVariance <= 1) || !(appearanceVariance > 0 && appearanceVariance <= 1))
        return fail("the variance fractions must be in (0, 1]");
    if (combinedModes < 1 || combinedModes > 200)
        return fail("the dimension of c must be between 1 and 200");
    if (referenceWidth < 24 || referenceWidth > 1000)
        return fail("the reference frame must be 24 to 1000 pixels wide");
    if (levels < 1 || levels > 4)
        return fail("the pyramid must have 1 to 4 levels");
    if (!(jawRim <= 0.5) || (jawRim < 0 && jawRim != -1))
        return fail("the jaw rim must be between 0 and 0.5 of a jaw point's distance from the mouth (or -1: "
                    "automatic)");
    return true;
}

std::string AamBuildOptions::describe() const
{
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.0f%% shape, %.0f%% appearance, c %d-D, reference %d px, %d level%s, %s",
                  shapeVariance * 100, appearanceVariance * 100, combinedModes, referenceWidth, levels,
                  levels == 1 ? "" : "s",
                  jawRim > 0    ? ("jaw rim " + std::to_string(int(std::lround(jawRim * 100))) + "%").c_str()
                  : jawRim == 0 ? "no jaw rim"
                                : "jaw rim automatic");
    return buf;
}

// ---------------------------------------------------------------- helpers

void normaliseTexture(Eigen::VectorXf &t)
{
    const float mean = t.mean();
    t.array() -= mean;
    const float sd = std::sqrt(t.squaredNorm() / float(std::max<Eigen::Index>(1, t.size())));
    if (sd > 1e-6f)
        t /= sd;
}

Shape2d AamModel::Data::toReference(const Shape2d &normalised, const Level &level) const
{
    Shape2d out;
    out.reserve(normalised.size());
    for (const Point2d &p : normalised)
        out.push_back({level.scale * p.x + level.offset.x, level.scale * p.y + level.offset.y});
    return out;
}

void AamModel::Data::setUpWarpMesh()
{
    warpTriangles = mesh.triangles;
    warpSegments = mesh.segments;
    for (const Triangle &t : rimTriangles(rim, mean)) {
        warpTriangles.push_back(t);
        warpSegments.push_back(Segment::Face);
    }
}

int AamModel::Data::pyramidLevelFor(double imageScale, const Level &level, int available)
{
    const double ratio = imageScale / std::max(1e-9, level.scale);
    const int q = ratio <= 1.0 ? 0 : int(std::floor(std::log2(ratio) + 0.5));
    return std::clamp(q, 0, std::max(0, available - 1));
}

namespace {

// Orthonormal basis of what the fitter projects out (Matthews & Baker 2004, §4.2): the
// appearance modes, the mean texture and the constant, since normalised textures differ
// from the mean only up to gain and offset. Modified Gram-Schmidt; dependent columns become 0.
Eigen::MatrixXf projectedOutBasis(const Eigen::MatrixXf &modes, const Eigen::VectorXf &mean)
{
    Eigen::MatrixXf out(mean.size(), modes.cols() + 2);
    out.leftCols(modes.cols()) = modes;
    out.col(modes.cols()) = mean;
    out.col(modes.cols() + 1).setOnes();
    for (Eigen::Index j = 0; j < out.cols(); ++j) {
        for (Eigen::Index k = 0; k < j; ++k)
            out.col(j) -= out.col(k).dot(out.col(j)) * out.col(k);
        const float norm = out.col(j).norm();
        if (norm > 1e-6f)
            out.col(j) /= norm;
        else
            out.col(j).setZero();
    }
    return out;
}

// The residual each training texture leaves against appearance models built without it,
// per segment as in the model itself: what a correct fit to a frame the model has not seen
// leaves. A frame's residual against the full model is near zero, as its own modes absorb
// it, so it says little about unseen frames.
std::vector<double> leaveOneOutResiduals(const std::vector<Eigen::VectorXf> &textures,
                                         const std::vector<std::uint8_t> &segment, double fraction)
{
    std::vector<double> residuals;
    const std::size_t n = textures.size();
    if (n < 3)
        return residuals;
    const Eigen::Index np = Eigen::Index(segment.size());
    for (std::size_t i = 0; i < n; ++i) {
        Eigen::VectorXf mean = Eigen::VectorXf::Zero(np);
        std::vector<Eigen::VectorXf> columns;
        for (std::uint8_t seg : {std::uint8_t(0), std::uint8_t(1)}) {
            std::vector<Eigen::Index> pixels;
            for (Eigen::Index k = 0; k < np; ++k)
                if (segment[std::size_t(k)] == seg)
                    pixels.push_back(k);
            std::vector<std::vector<double>> samples;
            for (std::size_t j = 0; j < n; ++j) {
                if (j == i)
                    continue;
                std::vector<double> v;
                v.reserve(pixels.size());
                for (Eigen::Index k : pixels)
                    v.push_back(textures[j](k));
                samples.push_back(std::move(v));
            }
            const Pca pca = computePca(samples, fraction);
            for (std::size_t k = 0; k < pixels.size(); ++k)
                mean(pixels[k]) = float(pca.mean[k]);
            for (const std::vector<double> &mode : pca.modes) {
                Eigen::VectorXf c = Eigen::VectorXf::Zero(np);
                for (std::size_t k = 0; k < pixels.size(); ++k)
                    c(pixels[k]) = float(mode[k]);
                columns.push_back(std::move(c));
            }
        }
        Eigen::MatrixXf modes(np, Eigen::Index(columns.size()));
        for (std::size_t c = 0; c < columns.size(); ++c)
            modes.col(Eigen::Index(c)) = columns[c];
        const Eigen::MatrixXf out = projectedOutBasis(modes, mean);
        const Eigen::VectorXf e = textures[i] - mean;
        const Eigen::VectorXf r = e - out * (out.transpose() * e);
        residuals.push_back(std::sqrt(double(r.squaredNorm()) / double(std::max<Eigen::Index>(1, np))));
    }
    return residuals;
}


std::vector<double> flatten(const Shape2d &s)
{
    std::vector<double> v;
    v.reserve(2 * s.size());
    for (const Point2d &p : s) {
        v.push_back(p.x);
        v.push_back(p.y);
    }
    return v;
}

Shape2d unflatten(const Eigen::VectorXd &v)
{
    Shape2d s(std::size_t(v.size() / 2));
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = {v(Eigen::Index(2 * i)), v(Eigen::Index(2 * i + 1))};
    return s;
}

Eigen::MatrixXd toMatrix(const std::vector<std::vector<double>> &cols, Eigen::Index rows)
{
    Eigen::MatrixXd m(rows, Eigen::Index(cols.size()));
    for (std::size_t j = 0; j < cols.size(); ++j)
        m.col(Eigen::Index(j)) = Eigen::Map<const Eigen::VectorXd>(cols[j].data(), rows);
    return m;
}

} // namespace

void AamModel::Data::derive()
{
    const Eigen::Index n2 = Eigen::Index(2 * points);
    for (Level &L : levels) {
        L.reference = toReference(mean, L);
        // Warp basis: the similarity directions (s0, s0 turned, x, y), then the shape modes,
        // in reference pixels, orthonormalised in that order (Matthews & Baker §4.2).
        const Eigen::Index m = shapeModes.cols();
        Eigen::MatrixXd b(n2, 4 + m);
        for (int i = 0; i < points; ++i) {
            const Point2d p = L.reference[std::size_t(i)];
            b(2 * i, 0) = p.x;
            b(2 * i + 1, 0) = p.y;
            b(2 * i, 1) = -p.y;
            b(2 * i + 1, 1) = p.x;
            b(2 * i, 2) = 1;
            b(2 * i + 1, 2) = 0;
            b(2 * i, 3) = 0;
            b(2 * i + 1, 3) = 1;
        }
        b.rightCols(m) = shapeModes * L.scale;
        for (Eigen::Index j = 0; j < b.cols(); ++j) {
            for (Eigen::Index k = 0; k < j; ++k)
                b.col(j) -= b.col(k).dot(b.col(j)) * b.col(k);
            const double norm = b.col(j).norm();
            if (norm > 1e-12)
                b.col(j) /= norm;
        }
        L.basis = b;
        // The rim vertices are linear in the points (warp.h), so each direction's rim rows
        // are the rim of the direction itself.
        Eigen::MatrixXd bw(2 * Eigen::Index(points + rim.from.size() * !rim.empty()), b.cols());
        for (Eigen::Index j = 0; j < b.cols(); ++j)
            bw.col(j) = Eigen::Map<const Eigen::VectorXd>(flatten(withRim(unflatten(b.col(j)), rim)).data(), bw.rows());

        // Gradient of the mean texture over the reference frame.
        const PiecewiseAffineWarp &w = L.warp;
        const int np = w.pixelCount();
        auto value = [&](int x, int y, float fallback) {
            if (x < 0 || y < 0 || x >= w.width() || y >= w.height())
                return fallback;
            const int k = w.pixelAt(x, y);
            return k >= 0 ? L.a0(k) : fallback;
        };
        Eigen::MatrixXf sd(np, b.cols());
        for (int k = 0; k < np; ++k) {
            const auto &px = w.pixels()[std::size_t(k)];
            const float c = L.a0(k);
            const float gx = 0.5f * (value(px.x + 1, px.y, c) - value(px.x - 1, px.y, c)) *
                             ((w.pixelAt(std::min(px.x + 1, w.width() - 1), px.y) >= 0 && px.x > 0 &&
                               w.pixelAt(px.x - 1, px.y) >= 0)
                                  ? 1.0f
                                  : 2.0f);
            const float gy = 0.5f * (value(px.x, px.y + 1, c) - value(px.x, px.y - 1, c)) *
                             ((w.pixelAt(px.x, std::min(px.y + 1, w.height() - 1)) >= 0 && px.y > 0 &&
                               w.pixelAt(px.x, px.y - 1) >= 0)
                                  ? 1.0f
                                  : 2.0f);
            const Triangle &t = w.triangles()[std::size_t(px.triangle)];
            for (Eigen::Index j = 0; j < b.cols(); ++j) {
                const double dx = px.alpha * bw(2 * t[0], j) + px.beta * bw(2 * t[1], j) + px.gamma * bw(2 * t[2], j);
                const double dy =
                    px.alpha * bw(2 * t[0] + 1, j) + px.beta * bw(2 * t[1] + 1, j) + px.gamma * bw(2 * t[2] + 1, j);
                sd(k, j) = float(gx * dx + gy * dy);
            }
        }
        // What is projected out: the appearance modes, and the mean texture and the
        // constant, since normalised textures differ from the mean only up to gain and offset.
        L.out = projectedOutBasis(L.a, L.a0);
        // Project it out of the steepest-descent images, then R = H^-1 SDᵀ.
        sd -= L.out * (L.out.transpose() * sd);
        const Eigen::MatrixXd sdd = sd.cast<double>();
        const Eigen::MatrixXd h = sdd.transpose() * sdd;
        L.r = (h.ldlt().solve(sdd.transpose())).cast<float>();
        L.rRows = L.r;
    }
}

// ---------------------------------------------------------------- build

AamModel AamModel::build(const LandmarkScheme &scheme, const std::vector<TrainingFrame> &frames,
                         const AamBuildOptions &options, const ProgressCallback &progress)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error(why);
    if (frames.size() < 3)
        throw Error("an appearance model needs at least 3 annotated frames; there are " + std::to_string(frames.size()));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (int(frames[i].shape.size()) != scheme.pointCount())
            throw Error("annotated frame " + std::to_string(i + 1) + " has " + std::to_string(frames[i].shape.size()) +
                        " points; the scheme " + scheme.name() + " has " + std::to_string(scheme.pointCount()));
        if (frames[i].image.isNull())
            throw Error("annotated frame " + std::to_string(i + 1) + " has no image");
    }
    auto d = std::make_shared<Data>();
    d->scheme = scheme.name();
    d->options = options;
    if (d->options.jawRim < 0)
        d->options.jawRim = AamBuildOptions::kDefaultJawRim;
    d->frames = int(frames.size());
    d->points = scheme.pointCount();
    reportProgress(progress, 0.02, "aligning shapes");

    // Shape model (eq 1).
    std::vector<Shape2d> shapes;
    for (const TrainingFrame &f : frames)
        shapes.push_back(f.shape);
    const ProcrustesResult procrustes = generalizedProcrustes(shapes);
    d->mean = procrustes.mean;
    std::vector<std::vector<double>> shapeSamples;
    for (const Shape2d &s : procrustes.aligned)
        shapeSamples.push_back(flatten(s));
    const Pca shapePca = computePca(shapeSamples, options.shapeVariance);
    d->shapeModes = toMatrix(shapePca.modes, Eigen::Index(2 * d->points));
    d->shapeVar = shapePca.variances;
    d->shapeTotal = shapePca.totalVariance;
    d->mesh = triangulate(scheme, d->mean);
    d->rim = jawRim(scheme, d->options.jawRim);
    d->setUpWarpMesh();

    // Reference frames, finest first: the mean shape is referenceWidth pixels wide, and the
    // frame holds it and its rim.
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    for (const Point2d &p : withRim(d->mean, d->rim)) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    double meanMinX = 1e9, meanMaxX = -1e9, meanMinY = 1e9;
    for (const Point2d &p : d->mean) {
        meanMinX = std::min(meanMinX, p.x);
        meanMaxX = std::max(meanMaxX, p.x);
        meanMinY = std::min(meanMinY, p.y);
    }
    for (int l = 0; l < options.levels; ++l) {
        Data::Level L;
        L.pyramid = l;
        L.scale = options.referenceWidth / std::pow(2.0, l) / (meanMaxX - meanMinX);
        // The mean shape 2 pixels in from the top left, as without a rim, moved right and
        // down by whole pixels to make room for the rim: the mesh lies on the pixel grid as
        // it would without one (a nearly closed mean inner mouth covers few pixel centres).
        L.offset = {2.0 - L.scale * meanMinX + std::ceil(L.scale * (meanMinX - minX) - 1e-9),
                    2.0 - L.scale * meanMinY + std::ceil(L.scale * (meanMinY - minY) - 1e-9)};
        const int w = int(std::ceil(L.scale * maxX + L.offset.x + 2));
        const int h = int(std::ceil(L.scale * maxY + L.offset.y + 2));
        L.warp = PiecewiseAffineWarp(d->toReference(d->mean, L), d->warpTriangles, w, h, SIZE_MAX, d->rim);
        for (const auto &px : L.warp.pixels())
            L.segment.push_back(std::uint8_t(d->warpSegments[std::size_t(px.triangle)]));
        d->levels.push_back(std::move(L));
    }

    // Appearance (eq 2), per level and segment.
    std::vector<std::vector<Eigen::VectorXf>> textures(d->levels.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
        reportProgress(progress, 0.05 + 0.6 * double(i) / double(frames.size()), "sampling appearance");
        const std::vector<GreyImage> pyramid = greyPyramid(frames[i].image);
        const Similarity pose = alignSimilarity(d->mean, frames[i].shape);
        const double imageScale = std::hypot(pose.a, pose.b);
        for (std::size_t l = 0; l < d->levels.size(); ++l) {
            const Data::Level &L = d->levels[l];
            const int q = Data::pyramidLevelFor(imageScale, L, int(pyramid.size()));
            const double f = std::pow(0.5, q);
            Shape2d s = frames[i].shape;
            for (Point2d &p : s) {
                p.x *= f;
                p.y *= f;
            }
            Eigen::VectorXf t(L.warp.pixelCount());
            L.warp.warp(pyramid[std::size_t(q)], s, t.data());
            normaliseTexture(t);
            textures[l].push_back(std::move(t));
        }
    }
    std::vector<std::vector<double>> innerParams(frames.size()), faceParams(frames.size());
    for (std::size_t l = 0; l < d->levels.size(); ++l) {
        reportProgress(progress, 0.7 + 0.1 * double(l) / double(d->levels.size()), "appearance models");
        Data::Level &L = d->levels[l];
        const int np = L.warp.pixelCount();
        std::vector<Pca> segPca;
        for (std::uint8_t seg : {std::uint8_t(0), std::uint8_t(1)}) {
            std::vector<std::vector<double>> samples;
            for (const Eigen::VectorXf &t : textures[l]) {
                std::vector<double> v;
                for (int k = 0; k < np; ++k)
                    if (L.segment[std::size_t(k)] == seg)
                        v.push_back(t(k));
                samples.push_back(std::move(v));
            }
            if (samples.front().empty())
                throw Error("the mean shape's inner mouth covers no pixel of the reference frame; annotate frames with "
                            "the mouth open too");
            segPca.push_back(computePca(samples, options.appearanceVariance));
        }
        L.n1 = segPca[0].modeCount();
        L.n2 = segPca[1].modeCount();
        L.a0 = Eigen::VectorXf(np);
        L.a = Eigen::MatrixXf::Zero(np, L.n1 + L.n2);
        int k0 = 0, k1 = 0;
        for (int k = 0; k < np; ++k) {
            if (L.segment[std::size_t(k)] == 0) {
                L.a0(k) = float(segPca[0].mean[std::size_t(k0)]);
                for (int m = 0; m < L.n1; ++m)
                    L.a(k, m) = float(segPca[0].modes[std::size_t(m)][std::size_t(k0)]);
                ++k0;
            } else {
                L.a0(k) = float(segPca[1].mean[std::size_t(k1)]);
                for (int m = 0; m < L.n2; ++m)
                    L.a(k, L.n1 + m) = float(segPca[1].modes[std::size_t(m)][std::size_t(k1)]);
                ++k1;
            }
        }
        if (l == 0) {
            d->innerVar = segPca[0].variances;
            d->faceVar = segPca[1].variances;
            d->innerTotal = segPca[0].totalVariance;
            d->faceTotal = segPca[1].totalVariance;
            for (std::size_t i = 0; i < frames.size(); ++i) {
                const Eigen::VectorXf e = textures[0][i] - L.a0;
                const Eigen::VectorXf lambda = L.a.transpose() * e;
                innerParams[i].assign(lambda.data(), lambda.data() + L.n1);
                faceParams[i].assign(lambda.data() + L.n1, lambda.data() + L.n1 + L.n2);
            }
        }
    }

    // Combined model (eq 3) with the weights of eq 4.
    reportProgress(progress, 0.85, "combined model");
    auto sum = [](const std::vector<double> &v) {
        double s = 0;
        for (double x : v)
            s += x;
        return s;
    };
    const double varP = sum(d->shapeVar), varL1 = sum(d->innerVar), varL2 = sum(d->faceVar);
    d->wp = varP > 0 ? std::sqrt(varL2 / varP) : 1.0;
    d->wl = varL1 > 0 ? std::sqrt(varL2 / varL1) : 1.0;
    std::vector<std::vector<double>> bs;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        std::vector<double> b;
        for (double p : shapePca.project(shapeSamples[i]))
            b.push_back(d->wp * p);
        for (double l1 : innerParams[i])
            b.push_back(d->wl * l1);
        for (double l2 : faceParams[i])
            b.push_back(l2);
        bs.push_back(std::move(b));
    }
    const Pca combined = computePca(bs, 1.0, options.combinedModes);
    d->bMean = Eigen::Map<const Eigen::VectorXd>(combined.mean.data(), Eigen::Index(combined.mean.size()));
    d->q = toMatrix(combined.modes, Eigen::Index(combined.mean.size()));
    d->combinedVar = combined.variances;
    d->combinedTotal = combined.totalVariance;

    reportProgress(progress, 0.9, "steepest-descent images");
    d->derive();

    // The residual a good fit to an unseen frame has: leave-one-out over the training
    // frames (with the frames' own residuals as the floor for tiny training sets).
    AamModel model;
    model.d = d;
    std::vector<double> residuals = leaveOneOutResiduals(textures[0], d->levels.front().segment, options.appearanceVariance);
    if (residuals.empty()) {
        for (const TrainingFrame &f : frames)
            residuals.push_back(evaluate(model, greyPyramid(f.image), f.shape).residual);
    }
    std::sort(residuals.begin(), residuals.end());
    const double median = residuals[residuals.size() / 2];
    // Twice the 90th percentile, calibrated with the tracker's outlier factor on sample
    // corpora of seeds 1-16 (test_tracking's CalibrateFlagFactors; test_tracking checks it
    // on seed 21): over 7933 tracked frames with 87 failed fits (a point off by more than
    // 5% of the mouth width), 2.0 flags 39% of the failures and 2.9% of the frames (at most
    // 8.2% in any corpus), every frame off by more than 9% among them; 1.5 (with the
    // previous 2.5 MADs) flagged 34% and 5.1%, 1.75 flags 48% and 8.6% but up to 21% of a
    // corpus. The residual does not tell most fits 5-9% off from good ones.
    const double kThresholdFactor = 2.0;
    d->residualThreshold = kThresholdFactor * std::max(median, residuals[std::size_t(0.9 * double(residuals.size() - 1))]);
    reportProgress(progress, 1.0, "done");
    return model;
}

// ---------------------------------------------------------------- accessors

const AamBuildOptions &AamModel::options() const { return d->options; }
const std::string &AamModel::schemeName() const { return d->scheme; }
int AamModel::pointCount() const { return d->points; }
int AamModel::trainingFrames() const { return d->frames; }
const Mesh &AamModel::mesh() const { return d->mesh; }
int AamModel::shapeModes() const { return int(d->shapeModes.cols()); }
int AamModel::innerModes() const { return d->levels.front().n1; }
int AamModel::faceModes() const { return d->levels.front().n2; }
int AamModel::combinedModes() const { return int(d->q.cols()); }
const std::vector<double> &AamModel::shapeVariances() const { return d->shapeVar; }
const std::vector<double> &AamModel::innerVariances() const { return d->innerVar; }
const std::vector<double> &AamModel::faceVariances() const { return d->faceVar; }
const std::vector<double> &AamModel::combinedVariances() const { return d->combinedVar; }
double AamModel::shapeTotalVariance() const { return d->shapeTotal; }
double AamModel::innerTotalVariance() const { return d->innerTotal; }
double AamModel::faceTotalVariance() const { return d->faceTotal; }
double AamModel::combinedTotalVariance() const { return d->combinedTotal; }
double AamModel::shapeWeight() const { return d->wp; }
double AamModel::appearanceWeight() const { return d->wl; }
int AamModel::referenceWidth() const { return d->levels.front().warp.width(); }
double AamModel::residualThreshold() const { return d->residualThreshold; }
int AamModel::referenceHeight() const { return d->levels.front().warp.height(); }
const Shape2d &AamModel::referenceShape() const { return d->levels.front().reference; }
const Shape2d &AamModel::meanShape() const { return d->mean; }

int AamModel::referencePixels(int segment) const
{
    const auto &seg = d->levels.front().segment;
    if (segment < 0)
        return int(seg.size());
    return int(std::count(seg.begin(), seg.end(), std::uint8_t(segment)));
}

Shape2d AamModel::shapeInstance(const std::vector<double> &p, const Similarity &pose) const
{
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(flatten(d->mean).data(), 2 * d->points);
    for (std::size_t m = 0; m < std::min<std::size_t>(p.size(), std::size_t(d->shapeModes.cols())); ++m)
        x += p[m] * d->shapeModes.col(Eigen::Index(m));
    return pose.apply(unflatten(x));
}

std::vector<double> AamModel::shapeParams(const Shape2d &imageShape, Similarity *pose) const
{
    const Similarity toModel = alignSimilarity(imageShape, d->mean);
    const Shape2d aligned = toModel.apply(imageShape);
    const std::vector<double> v = flatten(aligned);
    const std::vector<double> m = flatten(d->mean);
    Eigen::VectorXd diff(2 * d->points);
    for (Eigen::Index i = 0; i < diff.size(); ++i)
        diff(i) = v[std::size_t(i)] - m[std::size_t(i)];
    const Eigen::VectorXd p = d->shapeModes.transpose() * diff;
    if (pose)
        *pose = toModel.inverse();
    return {p.data(), p.data() + p.size()};
}

std::vector<double> AamModel::combine(const ModelParams &params) const
{
    Eigen::VectorXd b(d->bMean.size());
    Eigen::Index k = 0;
    for (int i = 0; i < shapeModes(); ++i)
        b(k++) = d->wp * (i < int(params.shape.size()) ? params.shape[std::size_t(i)] : 0.0);
    for (int i = 0; i < innerModes(); ++i)
        b(k++) = d->wl * (i < int(params.inner.size()) ? params.inner[std::size_t(i)] : 0.0);
    for (int i = 0; i < faceModes(); ++i)
        b(k++) = i < int(params.face.size()) ? params.face[std::size_t(i)] : 0.0;
    const Eigen::VectorXd c = d->q.transpose() * (b - d->bMean);
    return {c.data(), c.data() + c.size()};
}

ModelParams AamModel::split(const std::vector<double> &c) const
{
    Eigen::VectorXd cv = Eigen::VectorXd::Zero(d->q.cols());
    for (Eigen::Index i = 0; i < std::min<Eigen::Index>(cv.size(), Eigen::Index(c.size())); ++i)
        cv(i) = c[std::size_t(i)];
    const Eigen::VectorXd b = d->bMean + d->q * cv;
    ModelParams p;
    Eigen::Index k = 0;
    for (int i = 0; i < shapeModes(); ++i)
        p.shape.push_back(b(k++) / d->wp);
    for (int i = 0; i < innerModes(); ++i)
        p.inner.push_back(b(k++) / d->wl);
    for (int i = 0; i < faceModes(); ++i)
        p.face.push_back(b(k++));
    p.combined = c;
    return p;
}

Image AamModel::render(const ModelParams &params, int width, int height) const
{
    const Data::Level &L = d->levels.front();
    // Placed so that the mean shape's mesh fills the frame.
    const double sx = (width - 8.0) / double(L.warp.width() - 4), sy = (height - 8.0) / double(L.warp.height() - 4);
    const double k = std::min(sx, sy);
    Similarity pose;
    pose.a = k * L.scale;
    const double ox = (width - k * (L.warp.width() - 4)) / 2.0, oy = (height - k * (L.warp.height() - 4)) / 2.0;
    pose.tx = ox + k * (L.offset.x - 2.0);
    pose.ty = oy + k * (L.offset.y - 2.0);
    return synthesize(params, pose, width, height, 40);
}

Image AamModel::synthesize(const ModelParams &params, const Similarity &pose, int width, int height,
                           std::uint8_t background) const
{
    const Data::Level &L = d->levels.front();
    // The instance's texture in the reference frame.
    Eigen::VectorXf t = L.a0;
    for (int m = 0; m < L.n1 && m < int(params.inner.size()); ++m)
        t += float(params.inner[std::size_t(m)]) * L.a.col(m);
    for (int m = 0; m < L.n2 && m < int(params.face.size()); ++m)
        t += float(params.face[std::size_t(m)]) * L.a.col(L.n1 + m);
    const Shape2d shape = withRim(shapeInstance(params.shape, pose), d->rim); // with the jaw rim
    const Shape2d &reference = L.warp.reference();
    // Grey levels round mid grey, scaled so that no texel clips.
    const double gain = std::min(40.0, 120.0 / std::max(1e-6f, t.cwiseAbs().maxCoeff()));
    Image out;
    out.width = width;
    out.height = height;
    out.channels = 3;
    out.pixels.assign(std::size_t(width) * std::size_t(height) * 3, background);
    // Inverse mapping per triangle: each output pixel inside the instance's triangle takes
    // the texture at the same barycentric position in the reference triangle (bilinear
    // between mesh pixels).
    auto texel = [&](double rx, double ry) {
        const int x0 = int(std::floor(rx)), y0 = int(std::floor(ry));
        const double fx = rx - x0, fy = ry - y0;
        double sum = 0, weight = 0;
        for (int dy = 0; dy <= 1; ++dy) {
            for (int dx = 0; dx <= 1; ++dx) {
                const int x = x0 + dx, y = y0 + dy;
                if (x < 0 || y < 0 || x >= L.warp.width() || y >= L.warp.height())
                    continue;
                const int idx = L.warp.pixelAt(x, y);
                if (idx < 0)
                    continue;
                const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
                sum += w * double(t(idx));
                weight += w;
            }
        }
        if (weight > 1e-9)
            return sum / weight;
        // Outside the mesh (the rim): the nearest mesh pixel within a few pixels.
        for (int r = 1; r <= 4; ++r)
            for (int dy = -r; dy <= r; ++dy)
                for (int dx = -r; dx <= r; ++dx) {
                    const int x = int(std::lround(rx)) + dx, y = int(std::lround(ry)) + dy;
                    if (x >= 0 && y >= 0 && x < L.warp.width() && y < L.warp.height() && L.warp.pixelAt(x, y) >= 0)
                        return double(t(L.warp.pixelAt(x, y)));
                }
        return 0.0;
    };
    // Two passes: pixels inside the mesh first, then a rim of two pixels round it with the
    // texture carried on from the nearest triangle, so that sampling the image between
    // pixels at the mesh's edge finds texture, not background.
    std::vector<std::uint8_t> written(std::size_t(width) * std::size_t(height), 0);
    for (const double slack : {0.0, 2.5}) {
        for (const Triangle &tri : d->warpTriangles) {
            const Point2d a = shape[std::size_t(tri[0])], b = shape[std::size_t(tri[1])], c = shape[std::size_t(tri[2])];
            const Point2d ra = reference[std::size_t(tri[0])], rb = reference[std::size_t(tri[1])],
                          rc = reference[std::size_t(tri[2])];
            const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
            if (std::abs(det) < 1e-9)
                continue;
            const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}) - slack)));
            const int x1 = std::min(width - 1, int(std::ceil(std::max({a.x, b.x, c.x}) + slack)));
            const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}) - slack)));
            const int y1 = std::min(height - 1, int(std::ceil(std::max({a.y, b.y, c.y}) + slack)));
            // Barycentric slack equivalent to `slack` pixels for this triangle's size.
            const double size = std::max({std::hypot(b.x - a.x, b.y - a.y), std::hypot(c.x - b.x, c.y - b.y),
                                          std::hypot(a.x - c.x, a.y - c.y), 1.0});
            const double tolerance = slack > 0 ? 2.0 * slack / size : 1e-9;
            for (int y = y0; y <= y1; ++y) {
                for (int x = x0; x <= x1; ++x) {
                    std::uint8_t &done = written[std::size_t(y) * std::size_t(width) + std::size_t(x)];
                    if (done)
                        continue;
                    double beta = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det;
                    double gamma = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
                    double alpha = 1 - beta - gamma;
                    if (alpha < -tolerance || beta < -tolerance || gamma < -tolerance)
                        continue;
                    const double v =
                        texel(alpha * ra.x + beta * rb.x + gamma * rc.x, alpha * ra.y + beta * rb.y + gamma * rc.y);
                    const auto g = std::uint8_t(std::clamp(128.0 + gain * v, 0.0, 255.0));
                    std::uint8_t *dst = out.row(y) + 3 * x;
                    dst[0] = dst[1] = dst[2] = g;
                    done = 1;
                }
            }
        }
    }
    return out;
}

std::string AamModel::summary() const
{
    auto pct = [](const std::vector<double> &v, double total) {
        double s = 0;
        for (double x : v)
            s += x;
        return total > 0 ? 100.0 * s / total : 100.0;
    };
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "%d shape modes (%.1f%% of the shape variance), %d + %d appearance modes (inner mouth %.1f%%, "
                  "face %.1f%%), c %d-D, reference frame %dx%d with %d pixels, from %d annotated frames",
                  shapeModes(), pct(d->shapeVar, d->shapeTotal), innerModes(), faceModes(),
                  pct(d->innerVar, d->innerTotal), pct(d->faceVar, d->faceTotal), combinedModes(), referenceWidth(),
                  referenceHeight(), referencePixels(), d->frames);
    return buf;
}

// ---------------------------------------------------------------- serialisation

namespace {

// Layout version of the "aam" archive; bump it whenever the fields below change.
// 2: the jaw rim (issue 12); a version-1 model has none.
constexpr std::uint32_t kArchiveVersion = 2;

void putMatrix(ArchiveWriter &w, std::string_view name, const Eigen::MatrixXd &m)
{
    w.matrix(name, m.rows(), m.cols(), m.data());
}

void putMatrix(ArchiveWriter &w, std::string_view name, const Eigen::MatrixXf &m)
{
    w.matrix(name, m.rows(), m.cols(), m.data());
}

Eigen::MatrixXd getMatrix(ArchiveReader &r, std::string_view name, std::int64_t rows, std::int64_t cols)
{
    const ArchiveReader::Matrix m = r.matrix(name, rows, cols);
    return Eigen::Map<const Eigen::MatrixXd>(m.values.data(), Eigen::Index(m.rows), Eigen::Index(m.cols));
}

// A matrix the model keeps in single precision. The archive takes either precision for any
// matrix, so a double beyond float's range must be refused here, not become infinite.
Eigen::MatrixXf getFloatMatrix(ArchiveReader &r, std::string_view name, std::int64_t rows, std::int64_t cols)
{
    const Eigen::MatrixXd m = getMatrix(r, name, rows, cols);
    if (m.size() > 0 && m.cwiseAbs().maxCoeff() > double(std::numeric_limits<float>::max()))
        r.fail("\"" + std::string(name) + "\" holds a value beyond single precision");
    return m.cast<float>();
}

} // namespace

std::string AamModel::serialize() const
{
    ArchiveWriter w("aam", kArchiveVersion);
    w.string("scheme", d->scheme);
    w.real("shape variance kept", d->options.shapeVariance);
    w.real("appearance variance kept", d->options.appearanceVariance);
    w.integer("combined modes asked", d->options.combinedModes);
    w.integer("reference width", d->options.referenceWidth);
    w.integer("pyramid levels asked", d->options.levels);
    w.integer("training frames", d->frames);
    w.integer("points", d->points);
    std::vector<std::int64_t> triangles, segments;
    for (std::size_t t = 0; t < d->mesh.triangles.size(); ++t) {
        triangles.insert(triangles.end(), d->mesh.triangles[t].begin(), d->mesh.triangles[t].end());
        segments.push_back(int(d->mesh.segments[t]));
    }
    w.integers("triangles", triangles);
    w.integers("segments", segments);
    w.real("jaw rim", d->rim.factor);
    w.integers("jaw rim points", std::vector<std::int64_t>(d->rim.from.begin(), d->rim.from.end()));
    w.integers("jaw rim centre", std::vector<std::int64_t>(d->rim.centre.begin(), d->rim.centre.end()));
    std::vector<double> mean;
    for (const Point2d &p : d->mean) {
        mean.push_back(p.x);
        mean.push_back(p.y);
    }
    w.reals("mean shape", mean);
    putMatrix(w, "shape modes", d->shapeModes);
    w.reals("shape variances", d->shapeVar);
    w.real("shape total variance", d->shapeTotal);
    w.reals("inner variances", d->innerVar);
    w.reals("face variances", d->faceVar);
    w.real("inner total variance", d->innerTotal);
    w.real("face total variance", d->faceTotal);
    w.real("shape weight", d->wp);
    w.real("appearance weight", d->wl);
    putMatrix(w, "b mean", Eigen::MatrixXd(d->bMean));
    putMatrix(w, "combined modes", d->q);
    w.reals("combined variances", d->combinedVar);
    w.real("combined total variance", d->combinedTotal);
    w.real("residual threshold", d->residualThreshold);
    w.integer("levels", std::int64_t(d->levels.size()));
    for (const Data::Level &L : d->levels) {
        w.real("level scale", L.scale);
        w.real("level offset x", L.offset.x);
        w.real("level offset y", L.offset.y);
        w.integer("level pyramid", L.pyramid);
        w.integer("level width", L.warp.width());
        w.integer("level height", L.warp.height());
        w.integer("level inner modes", L.n1);
        w.integer("level face modes", L.n2);
        putMatrix(w, "level mean texture", Eigen::MatrixXf(L.a0));
        putMatrix(w, "level appearance modes", L.a);
    }
    return w.finish();
}

AamModel AamModel::deserialize(std::string_view bytes)
{
    // Every size is checked against the others before anything is built from it, so a
    // damaged model is refused here and never reaches Eigen or the fitter.
    if (bytes.starts_with("DVAAM"))
        throw Error("the stored appearance model was built by an older DV Studio (before model archives, with "
                    "other flag thresholds); build it again");
    ArchiveReader r(bytes, "aam", 1, kArchiveVersion, "the stored appearance model");
    auto d = std::make_shared<Data>();
    d->scheme = r.string("scheme");
    d->options.shapeVariance = r.real("shape variance kept");
    d->options.appearanceVariance = r.real("appearance variance kept");
    d->options.combinedModes = int(r.integer("combined modes asked", 1, 1000));
    d->options.referenceWidth = int(r.integer("reference width", 8, 4096));
    d->options.levels = int(r.integer("pyramid levels asked", 1, 8));
    d->frames = int(r.integer("training frames", 3, 1 << 24));
    d->points = int(r.integer("points", 3, 10000));
    // build() refuses invalid options, so a model never holds any; the reference width
    // bounds the frames below.
    if (std::string why; !d->options.isValid(&why))
        r.fail("its build options are invalid (" + why + ")");
    const auto triangles = r.integers("triangles");
    const auto segments = r.integers("segments", std::int64_t(triangles.size() / 3));
    if (triangles.empty() || triangles.size() % 3 != 0)
        r.fail("the mesh has " + std::to_string(triangles.size()) + " triangle corners");
    for (std::size_t t = 0; t < segments.size(); ++t) {
        Triangle tri;
        for (int k = 0; k < 3; ++k) {
            const std::int64_t v = triangles[3 * t + std::size_t(k)];
            if (v < 0 || v >= d->points)
                r.fail("triangle " + std::to_string(t) + " names point " + std::to_string(v) + " of "
                       + std::to_string(d->points));
            tri[std::size_t(k)] = int(v);
        }
        if (segments[t] != 0 && segments[t] != 1)
            r.fail("triangle " + std::to_string(t) + " is in segment " + std::to_string(segments[t]));
        d->mesh.triangles.push_back(tri);
        d->mesh.segments.push_back(Segment(segments[t]));
    }
    d->options.jawRim = 0;
    if (r.version() >= 2) {
        const double rim = r.real("jaw rim");
        const auto from = r.integers("jaw rim points"), centre = r.integers("jaw rim centre");
        if (!(rim >= 0 && rim <= 0.5) || (rim > 0 && (from.size() < 2 || centre.empty())))
            r.fail("its jaw rim (" + std::to_string(rim) + ", " + std::to_string(from.size()) + " points) is invalid");
        for (const auto *list : {&from, &centre})
            for (std::int64_t v : *list) {
                if (v < 0 || v >= d->points)
                    r.fail("its jaw rim names point " + std::to_string(v) + " of " + std::to_string(d->points));
            }
        d->options.jawRim = rim;
        if (rim > 0) {
            d->rim.factor = rim;
            d->rim.from.assign(from.begin(), from.end());
            d->rim.centre.assign(centre.begin(), centre.end());
        }
    }
    const std::vector<double> mean = r.reals("mean shape", 2 * std::int64_t(d->points));
    for (std::size_t i = 0; i + 1 < mean.size(); i += 2)
        d->mean.push_back({mean[i], mean[i + 1]});
    d->shapeModes = getMatrix(r, "shape modes", 2 * std::int64_t(d->points), -1);
    const std::int64_t m = d->shapeModes.cols();
    // Orthonormal columns of 2N rows (derive() works with 2N x (4 + m) and pixels x (4 + m)).
    if (m > 2 * std::int64_t(d->points))
        r.fail("it has " + std::to_string(m) + " shape modes for " + std::to_string(2 * d->points) + " coordinates");
    d->shapeVar = r.reals("shape variances", m);
    d->shapeTotal = r.real("shape total variance");
    d->innerVar = r.reals("inner variances");
    d->faceVar = r.reals("face variances");
    d->innerTotal = r.real("inner total variance");
    d->faceTotal = r.real("face total variance");
    d->wp = r.real("shape weight");
    d->wl = r.real("appearance weight");
    // Eq 3: b = [Wp p; Wl λ1; λ2], so dim(b) = shape modes + inner modes + face modes.
    const std::int64_t dimB = m + std::int64_t(d->innerVar.size()) + std::int64_t(d->faceVar.size());
    d->bMean = getMatrix(r, "b mean", dimB, 1).col(0);
    d->q = getMatrix(r, "combined modes", dimB, -1);
    d->combinedVar = r.reals("combined variances", d->q.cols());
    d->combinedTotal = r.real("combined total variance");
    d->residualThreshold = r.real("residual threshold");
    const std::int64_t levels = r.integer("levels", 1, 8);
    if (levels != d->options.levels)
        r.fail("it has " + std::to_string(levels) + " pyramid levels, built with " + std::to_string(d->options.levels));
    d->setUpWarpMesh();
    for (std::int64_t l = 0; l < levels; ++l) {
        Data::Level L;
        L.scale = r.real("level scale");
        L.offset.x = r.real("level offset x");
        L.offset.y = r.real("level offset y");
        L.pyramid = int(r.integer("level pyramid", 0, 16));
        const int w = int(r.integer("level width", 1, 8192)), h = int(r.integer("level height", 1, 8192));
        L.n1 = int(r.integer("level inner modes", 0, 10000));
        L.n2 = int(r.integer("level face modes", 0, 10000));
        if (l == 0 && (L.n1 != int(d->innerVar.size()) || L.n2 != int(d->faceVar.size())))
            r.fail("the finest level has " + std::to_string(L.n1) + " + " + std::to_string(L.n2)
                   + " appearance modes, the model " + std::to_string(d->innerVar.size()) + " + "
                   + std::to_string(d->faceVar.size()));
        if (!(L.scale > 0))
            r.fail("level " + std::to_string(l) + " has scale " + std::to_string(L.scale));
        // The mean shape must lie inside the level's reference frame, or the warp's pixel
        // tables would index outside it.
        const Shape2d reference = d->toReference(d->mean, L);
        double maxX = -1, maxY = -1;
        for (const Point2d &p : withRim(reference, d->rim)) {
            if (!(p.x >= -1 && p.y >= -1 && p.x <= w && p.y <= h))
                r.fail("level " + std::to_string(l) + "'s mean shape lies outside its " + std::to_string(w) + "x"
                       + std::to_string(h) + " reference frame");
            maxX = std::max(maxX, p.x);
            maxY = std::max(maxY, p.y);
        }
        // build() makes each frame the extent of the mean shape and its rim (the mean shape
        // is the reference width wide, the rim at most doubles that), plus a margin of 2
        // pixels on each side; a larger frame is damage (and its pixel
        // table would be allocated for nothing).
        if (w > 2 * d->options.referenceWidth + 5 || w > maxX + 4 || h > maxY + 4)
            r.fail("level " + std::to_string(l) + "'s " + std::to_string(w) + "x" + std::to_string(h)
                   + " reference frame is larger than its mean shape (reference width "
                   + std::to_string(d->options.referenceWidth) + ")");
        // Each pixel has at least a float of mean texture in the bytes that follow, so a mesh
        // that covers more pixels than those can hold is refused before the warp stores them.
        try {
            L.warp = PiecewiseAffineWarp(reference, d->warpTriangles, w, h, r.bytesLeft() / sizeof(float), d->rim);
        } catch (const Error &e) {
            r.fail("level " + std::to_string(l) + ": " + e.what() + ", more than its textures hold");
        }
        std::int64_t innerPixels = 0;
        for (const auto &px : L.warp.pixels()) {
            L.segment.push_back(std::uint8_t(d->warpSegments[std::size_t(px.triangle)]));
            innerPixels += L.segment.back() == 0;
        }
        const std::int64_t pixels = L.warp.pixelCount();
        // build() refuses a mesh whose inner mouth or face covers no pixel, and each segment's
        // modes are orthonormal over its pixels, so there are no more of them than pixels.
        if (innerPixels == 0 || innerPixels == pixels || L.n1 > innerPixels || L.n2 > pixels - innerPixels)
            r.fail("level " + std::to_string(l) + " has " + std::to_string(L.n1) + " + " + std::to_string(L.n2)
                   + " appearance modes over " + std::to_string(innerPixels) + " + "
                   + std::to_string(pixels - innerPixels) + " pixels");
        L.a0 = getFloatMatrix(r, "level mean texture", pixels, 1).col(0);
        L.a = getFloatMatrix(r, "level appearance modes", pixels, L.n1 + L.n2);
        d->levels.push_back(std::move(L));
    }
    r.finish();
    d->derive();
    AamModel model;
    model.d = d;
    return model;
}

} // namespace dv::aam
