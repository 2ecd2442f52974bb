#pragma once
// Procrustes alignment of landmark shapes (§4.1: "training meshes are normalised for
// similarity"): the similarity that best maps one shape onto another in the least-squares
// sense, and generalised Procrustes analysis of a set of shapes.

#include "dv/core/geometry.h"

#include <vector>

namespace dv::aam {

// The similarity T minimising Σ |T(from_i) - to_i|². Shapes must have the same size.
Similarity alignSimilarity(const Shape2d &from, const Shape2d &to);

struct ProcrustesResult
{
    Shape2d mean;                 // centred at the origin, unit root-mean-square radius
    std::vector<Shape2d> aligned; // each input aligned to the mean (same frame as mean)
    std::vector<Similarity> transforms; // input i -> aligned[i]
    int iterations = 0;
};

// Generalised Procrustes analysis: iteratively aligns every shape to the current mean
// until the mean changes by less than `tolerance` (RMS, in mean units).
ProcrustesResult generalizedProcrustes(const std::vector<Shape2d> &shapes, int maxIterations = 30,
                                       double tolerance = 1e-10);

// Centroid, and RMS distance of the points from it.
Point2d centroid(const Shape2d &s);
double rmsRadius(const Shape2d &s);

} // namespace dv::aam
