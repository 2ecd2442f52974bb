#pragma once
// The mesh of a landmark scheme, as other modules and the ui see it: triangles over the
// scheme's points (indices into the shape) and the appearance segment of each triangle
// (§4.1: a multi-segment AAM models the inner mouth apart from the rest).

#include <array>
#include <vector>

namespace dv::aam {

using Triangle = std::array<int, 3>;

enum class Segment { InnerMouth = 0, Face = 1 };

struct Mesh
{
    std::vector<Triangle> triangles;
    std::vector<Segment> segments; // per triangle
};

} // namespace dv::aam
