#include "dv/aam/procrustes.h"

#include "dv/core/error.h"

#include <cmath>

namespace dv::aam {

Point2d centroid(const Shape2d &s)
{
    Point2d c;
    for (const Point2d &p : s) {
        c.x += p.x;
        c.y += p.y;
    }
    const double n = double(std::max<std::size_t>(1, s.size()));
    return {c.x / n, c.y / n};
}

double rmsRadius(const Shape2d &s)
{
    const Point2d c = centroid(s);
    double sum = 0;
    for (const Point2d &p : s)
        sum += (p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y);
    return std::sqrt(sum / double(std::max<std::size_t>(1, s.size())));
}

Similarity alignSimilarity(const Shape2d &from, const Shape2d &to)
{
    if (from.size() != to.size() || from.empty())
        throw Error("cannot align shapes of " + std::to_string(from.size()) + " and " + std::to_string(to.size()) +
                    " points");
    // Centre both; the optimal rotation-scale (a, b) is then closed form.
    const Point2d cf = centroid(from), ct = centroid(to);
    double sxx = 0, sxy = 0, norm = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        const double fx = from[i].x - cf.x, fy = from[i].y - cf.y;
        const double tx = to[i].x - ct.x, ty = to[i].y - ct.y;
        sxx += fx * tx + fy * ty;
        sxy += fx * ty - fy * tx;
        norm += fx * fx + fy * fy;
    }
    if (norm <= 0)
        throw Error("cannot align a shape whose points all coincide");
    Similarity t;
    t.a = sxx / norm;
    t.b = sxy / norm;
    t.tx = ct.x - (t.a * cf.x - t.b * cf.y);
    t.ty = ct.y - (t.b * cf.x + t.a * cf.y);
    return t;
}

ProcrustesResult generalizedProcrustes(const std::vector<Shape2d> &shapes, int maxIterations, double tolerance)
{
    if (shapes.empty())
        throw Error("no shapes to align");
    ProcrustesResult r;
    // Start from the first shape, centred and of unit size.
    auto normalise = [](Shape2d s) {
        const Point2d c = centroid(s);
        const double k = rmsRadius(s);
        for (Point2d &p : s) {
            p.x = (p.x - c.x) / k;
            p.y = (p.y - c.y) / k;
        }
        return s;
    };
    // Every shape aligned onto the current mean.
    auto alignAll = [&] {
        r.aligned.clear();
        r.transforms.clear();
        for (const Shape2d &s : shapes) {
            const Similarity t = alignSimilarity(s, r.mean);
            r.transforms.push_back(t);
            r.aligned.push_back(t.apply(s));
        }
    };
    r.mean = normalise(shapes.front());
    const Shape2d reference = r.mean; // fixes the mean's orientation
    for (r.iterations = 1; r.iterations <= maxIterations; ++r.iterations) {
        alignAll();
        Shape2d next(r.mean.size());
        for (const Shape2d &s : r.aligned) {
            for (std::size_t i = 0; i < s.size(); ++i) {
                next[i].x += s[i].x;
                next[i].y += s[i].y;
            }
        }
        for (Point2d &p : next) {
            p.x /= double(shapes.size());
            p.y /= double(shapes.size());
        }
        // Keep the mean centred, unit-sized and oriented like the first shape.
        next = alignSimilarity(next, reference).apply(next);
        next = normalise(next);
        double change = 0;
        for (std::size_t i = 0; i < next.size(); ++i)
            change += (next[i].x - r.mean[i].x) * (next[i].x - r.mean[i].x) + (next[i].y - r.mean[i].y) * (next[i].y - r.mean[i].y);
        r.mean = next;
        if (std::sqrt(change / double(next.size())) < tolerance)
            break;
    }
    alignAll(); // to the converged mean
    return r;
}

} // namespace dv::aam
