#pragma once
// Landmark files in the .pts format of the iBUG 300-W markup:
//   version: 1
//   n_points: 68
//   {
//   x y
//   ...
//   }
// The scheme's own files have the same layout with its number of points. iBUG-68 files
// convert to the 34-point lips-and-jaw scheme by taking the jaw from
// point 1 to point 15 (resampled to 14 even steps) and the lips, points 48..67.

#include "dv/aam/landmarkscheme.h"
#include "dv/core/geometry.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace dv::aam {

// Reads any .pts file. Throws dv::Error naming the file and line.
Shape2d readPts(const std::filesystem::path &path);
Shape2d parsePts(std::string_view text, const std::string &fileName);

std::string formatPts(const Shape2d &shape);
void writePts(const std::filesystem::path &path, const Shape2d &shape);

// Reads a .pts file into `scheme`'s points: files with the scheme's number of points are
// taken as they are; iBUG-68 files are mapped. Anything else is refused.
Shape2d readPtsForScheme(const std::filesystem::path &path, const LandmarkScheme &scheme);
Shape2d fromIbug68(const Shape2d &ibug, const LandmarkScheme &scheme);

} // namespace dv::aam
