#include "dv/sample/mouthmodel.h"

#include <algorithm>
#include <cmath>

namespace dv::sample {

FrameLayout FrameLayout::forSize(int width, int height)
{
    FrameLayout l;
    l.width = width;
    l.height = height;
    // The mouth takes 30% of the frame width, and the frame holds the lower face from the
    // nostrils to below the chin at any opening: the chin drops at most 0.44 widths.
    l.mouthWidth = std::min(0.30 * width, 0.40 * height);
    l.mouthCentre = {0.5 * width, 0.40 * height};
    return l;
}

Point2 FrameLayout::toImage(Point2 f, const HeadPose &pose) const
{
    const double c = std::cos(pose.rotation);
    const double s = std::sin(pose.rotation);
    const double k = mouthWidth * pose.scale;
    return {mouthCentre.x + pose.tx + k * (c * f.x - s * f.y), mouthCentre.y + pose.ty + k * (s * f.x + c * f.y)};
}

namespace {

// The rest positions of the 17 points of a full iBUG jaw line, on a squarish curve round
// the chin (a superellipse, so the face is broad at the mouth and the chin is not
// pointed). The scheme's 14 jaw points lie evenly between iBUG points 1 and 15, which
// reach up above the upper lip on both sides.
Point2 jawRest(double s)
{
    const double phi = s * 1.85;
    const double e = 2.0 / 2.6;
    const double sx = std::sin(phi), cy = std::cos(phi);
    const double x = 1.42 * (sx < 0 ? -1.0 : 1.0) * std::pow(std::abs(sx), e);
    const double y = -0.6 + 1.55 * (cy < 0 ? -1.0 : 1.0) * std::pow(std::abs(cy), e);
    return {x, y};
}

} // namespace

MouthShape mouthShape(const Articulation &a, const HeadPose &pose, const FrameLayout &layout)
{
    MouthShape m;
    const double jawDrop = 0.40 * a.jaw;
    // Lip separation on the midline: the jaw opens it, the lips may keep it shut.
    const double gap = (0.95 * jawDrop + 0.06) * a.aperture;
    m.upperTeethEdge = 0.035; // fixed to the skull
    m.lowerTeethEdge = m.upperTeethEdge + 0.01 + 0.95 * jawDrop;

    double yUI = -(0.2 * gap + 0.05 * a.upperRaise + 0.03 * a.teeth);
    double yLI = yUI + gap;
    // Lower-lip tuck: the lower lip rises to just under the upper teeth's edge.
    yLI = yLI + a.lowerTuck * ((m.upperTeethEdge - 0.035) - yLI);
    // The lips never pass through each other; keep the inner outline a simple polygon.
    yLI = std::max(yLI, yUI + 0.002);
    m.upperInner = yUI;
    m.lowerLipTop = yLI;

    const double widen = a.width >= 0 ? 0.16 * a.width : 0.36 * a.width;
    const double halfOuter = 0.5 * (1.0 + widen) * (1.0 - 0.1 * a.protrusion);
    m.mouthHalfWidth = halfOuter;
    // Protruded lips leave a small, round opening.
    const double halfInner = halfOuter * (0.82 - 0.40 * a.protrusion) * (0.85 + 0.15 * a.aperture);
    const double yCorner = 0.25 * gap + 0.05 * jawDrop;
    // Rounded, protruded lips turn out and show more of their red.
    const double hu = 0.13 + 0.08 * a.protrusion - 0.03 * std::max(0.0, a.width);
    const double hl = 0.17 + 0.09 * a.protrusion - 0.04 * std::max(0.0, a.width) - 0.06 * a.lowerTuck;
    const double yUO = yUI - hu;
    const double yLO = yLI + hl;

    // Outline curves as functions of u in [-1, 1] across the mouth.
    auto outerUpper = [&](double u) {
        // Cupid's bow: two peaks either side of a small dip on the midline.
        const double bow = 1.0 - 0.16 * std::exp(-(u * u) / (0.17 * 0.17));
        return Point2{u * halfOuter, yCorner + (yUO - yCorner) * std::pow(1.0 - u * u, 0.7) * bow};
    };
    auto outerLower = [&](double u) {
        return Point2{u * halfOuter, yCorner + (yLO - yCorner) * std::pow(1.0 - u * u, 0.6)};
    };
    // The inner corners lie between the lips on the midline, so closed lips meet along a
    // line and the lower lip never rises above the corners of the opening.
    const double yInnerCorner = std::clamp(yCorner, yUI, yLI);
    auto innerUpper = [&](double u) {
        return Point2{u * halfInner, yInnerCorner + (yUI - yInnerCorner) * std::pow(1.0 - u * u, 0.8)};
    };
    auto innerLower = [&](double u) {
        return Point2{u * halfInner, yInnerCorner + (yLI - yInnerCorner) * std::pow(1.0 - u * u, 0.8)};
    };
    auto img = [&](Point2 f) { return layout.toImage(f, pose); };

    // Landmarks, in the scheme's order.
    int k = 0;
    for (int i = 0; i < 14; ++i) {
        const double s = (1.0 + 14.0 * i / 13.0 - 8.0) / 8.0; // LandmarkScheme::ibugPosition
        Point2 p = jawRest(s);
        const double w = std::clamp((p.y + 0.45) / 1.4, 0.0, 1.0);
        p.y += 1.1 * jawDrop * w;
        m.landmarks[std::size_t(k++)] = img(p);
    }
    const double outerU[5] = {-0.62, -0.28, 0.0, 0.28, 0.62};
    m.landmarks[std::size_t(k++)] = img({-halfOuter, yCorner});
    for (double u : outerU)
        m.landmarks[std::size_t(k++)] = img(outerUpper(u));
    m.landmarks[std::size_t(k++)] = img({halfOuter, yCorner});
    for (int i = 4; i >= 0; --i)
        m.landmarks[std::size_t(k++)] = img(outerLower(outerU[i]));
    const double innerU[3] = {-0.45, 0.0, 0.45};
    m.landmarks[std::size_t(k++)] = img({-halfInner, yInnerCorner});
    for (double u : innerU)
        m.landmarks[std::size_t(k++)] = img(innerUpper(u));
    m.landmarks[std::size_t(k++)] = img({halfInner, yInnerCorner});
    for (int i = 2; i >= 0; --i)
        m.landmarks[std::size_t(k++)] = img(innerLower(innerU[i]));

    // Dense outlines.
    constexpr int kSteps = 40;
    for (int i = 0; i <= kSteps; ++i) {
        const double u = -1.0 + 2.0 * i / kSteps;
        m.outerLip.push_back(img(outerUpper(u)));
        m.upperLip.push_back(img(outerUpper(u)));
    }
    for (int i = kSteps - 1; i > 0; --i)
        m.outerLip.push_back(img(outerLower(-1.0 + 2.0 * i / kSteps)));
    // The upper lip's area runs back along the inner upper curve (out to the corners).
    for (int i = kSteps; i >= 0; --i) {
        const double u = -1.0 + 2.0 * i / kSteps;
        const double x = u * halfOuter;
        const double ui = std::clamp(x / halfInner, -1.0, 1.0);
        Point2 p = std::abs(x) <= halfInner ? innerUpper(ui) : Point2{x, yCorner + (yInnerCorner - yCorner) * (halfOuter - std::abs(x)) / std::max(1e-9, halfOuter - halfInner)};
        m.upperLip.push_back(img(p));
    }
    for (int i = 0; i <= kSteps; ++i)
        m.innerLip.push_back(img(innerUpper(-1.0 + 2.0 * i / kSteps)));
    for (int i = kSteps - 1; i > 0; --i)
        m.innerLip.push_back(img(innerLower(-1.0 + 2.0 * i / kSteps)));
    // The drawn jaw line runs on up towards the ears, out of the frame, so the neck
    // region below it has no edge of its own.
    for (int i = 0; i <= 80; ++i) {
        const double s = -1.25 + 2.5 * i / 80.0;
        Point2 p = jawRest(s);
        const double w = std::clamp((p.y + 0.45) / 1.4, 0.0, 1.0);
        p.y += 1.1 * jawDrop * w;
        m.jawLine.push_back(img(p));
    }

    // Teeth: the upper row hangs from the skull down to its edge; the lower row stands on
    // the jaw up to its edge. Both are drawn only inside the inner lip outline.
    const double tw = 0.36; // half width of the visible incisor and canine rows
    m.upperTeeth = {img({-tw, m.upperTeethEdge - 0.18}), img({tw, m.upperTeethEdge - 0.18}),
                    img({tw * 0.92, m.upperTeethEdge + 0.004}), img({0.0, m.upperTeethEdge + 0.012}),
                    img({-tw * 0.92, m.upperTeethEdge + 0.004})};
    m.lowerTeeth = {img({-tw * 0.9, m.lowerTeethEdge + 0.16}), img({tw * 0.9, m.lowerTeethEdge + 0.16}),
                    img({tw * 0.82, m.lowerTeethEdge + 0.005}), img({0.0, m.lowerTeethEdge - 0.004}),
                    img({-tw * 0.82, m.lowerTeethEdge + 0.005})};
    // Tongue: rests low in the mouth behind the lower teeth; its tip rises to the teeth.
    const double tongueRest = m.lowerTeethEdge + 0.07;
    const double tongueTop = tongueRest + a.tongue * ((yUI + 0.012) - tongueRest);
    m.tongueCentre = img({0.0, tongueTop + 0.09});
    const double k2 = layout.mouthWidth * pose.scale;
    m.tongueRadii = {k2 * (0.2 + 0.06 * a.tongue), k2 * 0.09};
    m.tongueAngle = pose.rotation;
    m.tongueFront = std::clamp((a.tongue - 0.55) / 0.35, 0.0, 1.0);
    m.teethShown = 1.0 - 0.6 * a.protrusion;
    return m;
}

} // namespace dv::sample
