#pragma once
// Landmark schemes: named points, the contours they form, and (for the AAM) the
// triangulation and appearance segments. A scheme is data, not code: the default is the
// paper's 34-point lips-and-jaw scheme (§4.1, figure 3), which the sample corpus also
// uses, and which maps onto the iBUG-68 markup.
//
// Point order of the default scheme:
//   0..13   jaw line, from the subject's right (image left) round the chin: 14 points
//           evenly spaced along the iBUG jaw from point 1 to point 15, so the mesh is
//           symmetric and its top edge runs above the upper lip; the chin (iBUG 8) lies midway between points 6 and 7
//   14..25  outer lip contour, clockwise from the image-left corner; iBUG 48..59
//   26..33  inner lip contour, clockwise from the image-left corner; iBUG 60..67
// iBUG indices here are 0-based, as in the .pts files of the 300-W markup.

#include <string>
#include <vector>

namespace dv {

struct LandmarkContour
{
    std::string name;        // "jaw", "outer lip", "inner lip"
    std::vector<int> points; // indices into the scheme's points, in order
    bool closed = false;
};

class LandmarkScheme
{
public:
    // The paper's 34-point lips-and-jaw scheme.
    static const LandmarkScheme &lipsAndJaw34();

    const std::string &name() const { return mName; }
    int pointCount() const { return int(mPointNames.size()); }
    const std::string &pointName(int i) const { return mPointNames.at(std::size_t(i)); }
    const std::vector<LandmarkContour> &contours() const { return mContours; }
    const LandmarkContour *contour(const std::string &name) const;
    // Where point i lies on the iBUG-68 markup (0-based): an index, or a fraction between
    // two neighbouring indices of a contour (jaw points 1..12 lie between iBUG points),
    // or -1 where the point has no iBUG counterpart.
    double ibugPosition(int i) const { return mIbug.at(std::size_t(i)); }

    // Indices of points that name the mouth's landmarks used by measurements.
    int leftCorner() const { return 14; }       // outer lip, image left
    int rightCorner() const { return 20; }      // outer lip, image right
    int upperInnerMiddle() const { return 28; } // inner lip, upper, on the midline
    int lowerInnerMiddle() const { return 32; } // inner lip, lower, on the midline
    // The two jaw points either side of the chin (iBUG 8 lies midway between them).
    int chinLeft() const { return 6; }
    int chinRight() const { return 7; }

    std::vector<int> innerLip() const { return contour("inner lip")->points; }
    std::vector<int> outerLip() const { return contour("outer lip")->points; }
    std::vector<int> jaw() const { return contour("jaw")->points; }

private:
    std::string mName;
    std::vector<std::string> mPointNames;
    std::vector<double> mIbug;
    std::vector<LandmarkContour> mContours;
};

} // namespace dv
