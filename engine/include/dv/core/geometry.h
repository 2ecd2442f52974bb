#pragma once
// Plain 2-D geometry: points and landmark shapes in image pixels (x right, y down).

#include <vector>

namespace dv {

struct Point2d
{
    double x = 0;
    double y = 0;

    friend bool operator==(const Point2d &, const Point2d &) = default;
};

// One frame's landmarks, in the order of a landmark scheme, in image pixels.
using Shape2d = std::vector<Point2d>;

// A similarity transform x' = a x - b y + tx, y' = b x + a y + ty (scale sqrt(a²+b²),
// rotation atan2(b, a)).
struct Similarity
{
    double a = 1;
    double b = 0;
    double tx = 0;
    double ty = 0;

    Point2d apply(Point2d p) const { return {a * p.x - b * p.y + tx, b * p.x + a * p.y + ty}; }
    Shape2d apply(const Shape2d &s) const
    {
        Shape2d out;
        out.reserve(s.size());
        for (const Point2d &p : s)
            out.push_back(apply(p));
        return out;
    }
    Similarity inverse() const
    {
        const double d = a * a + b * b;
        const double ia = a / d, ib = -b / d;
        return {ia, ib, -(ia * tx - ib * ty), -(ib * tx + ia * ty)};
    }
    // this ∘ other: first other, then this.
    Similarity compose(const Similarity &o) const
    {
        return {a * o.a - b * o.b, b * o.a + a * o.b, a * o.tx - b * o.ty + tx, b * o.tx + a * o.ty + ty};
    }
};

} // namespace dv
