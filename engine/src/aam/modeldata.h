#pragma once
// The inside of an AamModel (private to the engine): Eigen matrices per pyramid level.

#include "dv/aam/aammodel.h"
#include "warp.h"

#include <Eigen/Dense>

#include <cstdint>

namespace dv::aam {

struct AamModel::Data
{
    std::string scheme;
    AamBuildOptions options;
    int frames = 0;
    int points = 0;
    Mesh mesh; // over the points (what AamModel::mesh() shows)
    RimSpec rim; // the band outside the jaw line (AamBuildOptions::jawRim)
    // What the warp covers: the mesh, then the rim's triangles (in the Face segment).
    std::vector<Triangle> warpTriangles;
    std::vector<Segment> warpSegments;
    void setUpWarpMesh();

    // Shape model in normalised units (Procrustes frame): x = mean + modes p.
    Shape2d mean;
    Eigen::MatrixXd shapeModes; // 2N x m, rows x0, y0, x1, y1, ...
    std::vector<double> shapeVar;
    double shapeTotal = 0;

    // Appearance at the finest level, per segment (textures normalised to zero mean,
    // unit variance over the whole mesh).
    std::vector<double> innerVar, faceVar;
    double innerTotal = 0, faceTotal = 0;

    // Combined model (eq 3-4): b = [Wp p; Wl λ1; λ2] = bMean + Q c.
    double wp = 1, wl = 1;
    Eigen::VectorXd bMean;
    Eigen::MatrixXd q; // dim(b) x k
    std::vector<double> combinedVar;
    double combinedTotal = 0;

    struct Level
    {
        double scale = 1;       // reference pixels per normalised unit
        Point2d offset;         // reference = scale * normalised + offset
        int pyramid = 0;        // the model level (0 finest); images are sampled from the image
                                // pyramid level whose scale is nearest this reference frame's
        PiecewiseAffineWarp warp;
        std::vector<std::uint8_t> segment; // per pixel: 0 inner mouth, 1 face
        Eigen::VectorXf a0;     // mean texture (normalised)
        Eigen::MatrixXf a;      // pixels x (n1 + n2), orthonormal; inner modes first
        int n1 = 0, n2 = 0;
        // Derived when built or loaded (not stored):
        Eigen::MatrixXd basis;  // 2N x (4 + m): similarity then shape, orthonormal, reference pixels
        Eigen::MatrixXf r;      // (4 + m) x pixels: H^-1 SDᵀ (project-out steepest descent)
        // r stored by rows, so r e is a few long dot products (the fitter's per-iteration
        // product; column by column, 4 + m rows per column, it took a third of a fit).
        Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rRows;
        Eigen::MatrixXf out;    // orthonormal basis projected out: the appearance modes, the
                                // mean texture and the constant (texture normalisation makes
                                // gain and offset meaningless)
        Shape2d reference;      // the mean shape in this level's reference frame
    };
    std::vector<Level> levels; // finest first

    double residualThreshold = 0; // a fit with a larger residual is flagged

    // The image pyramid level to sample for a shape of `imageScale` image pixels per
    // normalised unit: the one whose scale is nearest the level's (anti-aliased sampling).
    static int pyramidLevelFor(double imageScale, const Level &level, int available);

    // Fills basis, r and reference of each level from the stored parts.
    void derive();
    Shape2d toReference(const Shape2d &normalised, const Level &level) const;
};

// Texture helpers shared by building and fitting.
void normaliseTexture(Eigen::VectorXf &t);

// The model's inside, for the fitter and tracker. The model must not be null.
inline const AamModel::Data &modelData(const AamModel &model)
{
    return *model.d;
}

} // namespace dv::aam
