#pragma once
// Internal to the aam module.
// The mesh of a landmark scheme: a triangulation of its mean shape that respects the
// contours (no triangle crosses the inner or outer lip line), and the appearance segment
// of each triangle (§4.1: a multi-segment AAM models the inner mouth apart from the rest).

#include "dv/aam/landmarkscheme.h"
#include "dv/aam/mesh.h"
#include "dv/core/geometry.h"
#include "warp.h"

#include <vector>

namespace dv::aam {

// Triangulates `meanShape` (any frame: image or reference) of `scheme`: the inner mouth as
// a strip between the upper and lower inner lip, each lip as a band between its outer and
// inner contour, and the skin between the outer lip and the jaw (closed over the top by
// the line between the jaw's two ends) by merging the two rings by angle round the mouth.
Mesh triangulate(const LandmarkScheme &scheme, const Shape2d &meanShape);

// The band outside the jaw line (issue 12): each jaw point pushed away from the centre of
// the outer lip by `factor` of its distance from it. Empty for a scheme without a jaw or
// outer lip, or a factor of 0.
RimSpec jawRim(const LandmarkScheme &scheme, double factor);

// The band's triangles between the contour and its rim vertices (N + i for an N-point
// shape), two per pair of neighbouring contour points, oriented as triangulate()'s are on
// `meanShape` (the N points, any frame).
std::vector<Triangle> rimTriangles(const RimSpec &rim, const Shape2d &meanShape);

} // namespace dv::aam
