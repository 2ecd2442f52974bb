#include "triangulation.h"

#include "dv/core/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dv::aam {

namespace {

double cross(Point2d o, Point2d a, Point2d b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool insideTriangle(Point2d p, Point2d a, Point2d b, Point2d c)
{
    const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
    const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
    return !(neg && pos);
}

// The smallest angle of a triangle, for choosing well-shaped ears.
double minAngle(Point2d a, Point2d b, Point2d c)
{
    auto angle = [](Point2d o, Point2d p, Point2d q) {
        const double ux = p.x - o.x, uy = p.y - o.y, vx = q.x - o.x, vy = q.y - o.y;
        return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
    };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

// Ear clipping of a simple polygon (vertex indices into `s`, either orientation): always
// a valid triangulation of the polygon, whatever its shape; among the ears it takes the
// best-shaped first.
void earClip(std::vector<int> poly, const Shape2d &s, Segment seg, Mesh &mesh)
{
    double area = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Point2d p = s[std::size_t(poly[i])], q = s[std::size_t(poly[(i + 1) % poly.size()])];
        area += p.x * q.y - q.x * p.y;
    }
    if (area < 0)
        std::reverse(poly.begin(), poly.end()); // counter-clockwise in these coordinates
    while (poly.size() > 3) {
        int best = -1;
        double bestQuality = -1;
        const std::size_t n = poly.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Point2d a = s[std::size_t(poly[(i + n - 1) % n])], b = s[std::size_t(poly[i])],
                          c = s[std::size_t(poly[(i + 1) % n])];
            if (cross(a, b, c) <= 0)
                continue; // reflex or flat: not an ear
            bool empty = true;
            for (std::size_t k = 0; k < n && empty; ++k) {
                if (k == i || k == (i + 1) % n || k == (i + n - 1) % n)
                    continue;
                const Point2d p = s[std::size_t(poly[k])];
                if (insideTriangle(p, a, b, c) && !(p == a || p == b || p == c))
                    empty = false;
            }
            if (!empty)
                continue;
            const double q = minAngle(a, b, c);
            if (q > bestQuality) {
                bestQuality = q;
                best = int(i);
            }
        }
        if (best < 0) {
            // Degenerate (collinear) polygon: no strict ear. Clip the flattest corner.
            best = 0;
        }
        const std::size_t i = std::size_t(best);
        mesh.triangles.push_back({poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]});
        mesh.segments.push_back(seg);
        poly.erase(poly.begin() + std::ptrdiff_t(i));
    }
    mesh.triangles.push_back({poly[0], poly[1], poly[2]});
    mesh.segments.push_back(seg);
}

std::vector<int> join(std::vector<int> a, const std::vector<int> &b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

std::vector<int> reversed(std::vector<int> v)
{
    std::reverse(v.begin(), v.end());
    return v;
}

} // namespace

Mesh triangulate(const LandmarkScheme &scheme, const Shape2d &s)
{
    if (int(s.size()) != scheme.pointCount())
        throw Error("the shape has " + std::to_string(s.size()) + " points; the scheme " + scheme.name() + " has " +
                    std::to_string(scheme.pointCount()));
    const std::vector<int> outer = scheme.outerLip(); // 14..25, clockwise from the left corner
    const std::vector<int> inner = scheme.innerLip(); // 26..33
    const std::vector<int> jaw = scheme.jaw();
    // Chains from the left corner to the right corner.
    const std::vector<int> outerUpper(outer.begin(), outer.begin() + 7);           // 14..20
    std::vector<int> outerLower{outer[0]};                                          // 14, 25..20
    for (int k = 11; k >= 6; --k)
        outerLower.push_back(outer[std::size_t(k)]);
    const std::vector<int> innerUpper(inner.begin(), inner.begin() + 5); // 26..30
    std::vector<int> innerLower{inner[0]};                                // 26, 33..30
    for (int k = 7; k >= 4; --k)
        innerLower.push_back(inner[std::size_t(k)]);

    Mesh mesh;
    // Five simple polygons, each triangulated on its own, so no triangle crosses a contour:
    // the inner mouth, the two lips, the skin below the mouth (jaw line to lower lip) and
    // above it (upper lip up to the line between the jaw's ends).
    // inner mouth: 26..30 along the top, back along the bottom
    std::vector<int> mouth = innerUpper;
    for (int k = int(innerLower.size()) - 2; k >= 1; --k)
        mouth.push_back(innerLower[std::size_t(k)]);
    earClip(mouth, s, Segment::InnerMouth, mesh);
    earClip(join(outerUpper, reversed(innerUpper)), s, Segment::Face, mesh);
    earClip(join(outerLower, reversed(innerLower)), s, Segment::Face, mesh);
    earClip(join(jaw, reversed(outerLower)), s, Segment::Face, mesh);
    std::vector<int> top{jaw.front()};
    top.insert(top.end(), outerUpper.begin(), outerUpper.end());
    top.push_back(jaw.back());
    earClip(top, s, Segment::Face, mesh);
    // Orient every triangle the same way (counter-clockwise in image coordinates).
    for (Triangle &t : mesh.triangles) {
        const Point2d a = s[std::size_t(t[0])], b = s[std::size_t(t[1])], c = s[std::size_t(t[2])];
        if ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y) < 0)
            std::swap(t[1], t[2]);
    }
    return mesh;
}

RimSpec jawRim(const LandmarkScheme &scheme, double factor)
{
    RimSpec rim;
    const LandmarkContour *jaw = scheme.contour("jaw");
    const LandmarkContour *lip = scheme.contour("outer lip");
    if (!jaw || !lip || jaw->points.size() < 2 || lip->points.empty() || factor == 0)
        return rim;
    rim.factor = factor;
    rim.from = jaw->points;
    rim.centre = lip->points;
    return rim;
}

std::vector<Triangle> rimTriangles(const RimSpec &rim, const Shape2d &meanShape)
{
    std::vector<Triangle> out;
    if (rim.empty())
        return out;
    const int n = int(meanShape.size());
    const Shape2d s = withRim(meanShape, rim);
    for (int i = 0; i + 1 < int(rim.from.size()); ++i) {
        const int a = rim.from[std::size_t(i)], b = rim.from[std::size_t(i) + 1], ra = n + i, rb = n + i + 1;
        for (Triangle t : {Triangle{a, b, rb}, Triangle{a, rb, ra}}) {
            const Point2d p = s[std::size_t(t[0])], q = s[std::size_t(t[1])], r = s[std::size_t(t[2])];
            if (cross(p, q, r) < 0)
                std::swap(t[1], t[2]);
            out.push_back(t);
        }
    }
    return out;
}

} // namespace dv::aam
