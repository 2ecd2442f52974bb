#include "dv/sample/renderer.h"

#include "random.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace dv::sample {

namespace {

constexpr int kSuper = 2; // supersampling factor

// Face-frame extent of the precomputed skin texture, and its resolution.
constexpr double kTexLeft = -2.4, kTexRight = 2.4, kTexTop = -1.5, kTexBottom = 2.1;

cv::Vec3f bgr(double r, double g, double b)
{
    return {float(b / 255.0), float(g / 255.0), float(r / 255.0)};
}

std::vector<cv::Point> toPoints(const std::vector<Point2> &pts, double scale)
{
    std::vector<cv::Point> out;
    out.reserve(pts.size());
    // Fixed-point with 4 fractional bits gives sub-pixel polygon edges.
    for (const Point2 &p : pts)
        out.emplace_back(int(std::lround(p.x * scale * 16.0)), int(std::lround(p.y * scale * 16.0)));
    return out;
}

void fill(cv::Mat &mask, const std::vector<Point2> &poly, double scale)
{
    const std::vector<cv::Point> pts = toPoints(poly, scale);
    const cv::Point *data = pts.data();
    const int n = int(pts.size());
    cv::fillPoly(mask, &data, &n, 1, cv::Scalar(1.0), cv::LINE_AA, 4);
}

double smoothstep(double a, double b, double x)
{
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

} // namespace

struct MouthRenderer::Impl
{
    FrameLayout layout;
    cv::Mat skin;        // CV_32FC3 face-frame skin texture
    double texScale = 0; // texture pixels per face unit
    cv::Vec3f lipColour;
    cv::Vec3f skinTone;
    cv::Mat noise;       // CV_32FC3 noise tile, N(0, 1)
};

MouthRenderer::MouthRenderer(const FrameLayout &layout, std::uint64_t seed)
    : d(std::make_unique<Impl>())
{
    d->layout = layout;
    Random rng(seed ^ 0x5eedf00dULL);
    // Skin tones from light to medium, lips a little redder and darker than the skin.
    const double tone = rng.uniform(0.0, 1.0);
    const cv::Vec3f light = bgr(232, 190, 165), medium = bgr(176, 122, 92);
    d->skinTone = light * float(1 - tone) + medium * float(tone);
    d->lipColour = bgr(178, 92, 96) * float(1 - 0.3 * tone) + bgr(130, 62, 66) * float(0.3 * tone);

    d->texScale = 2.2 * layout.mouthWidth * kSuper / 2.0;
    const int tw = int((kTexRight - kTexLeft) * d->texScale);
    const int th = int((kTexBottom - kTexTop) * d->texScale);
    d->skin.create(th, tw, CV_32FC3);
    // Fine skin texture: smoothed noise.
    cv::Mat grain(th, tw, CV_32F);
    for (int y = 0; y < th; ++y) {
        auto *row = grain.ptr<float>(y);
        for (int x = 0; x < tw; ++x)
            row[x] = float(rng.normal());
    }
    cv::GaussianBlur(grain, grain, cv::Size(0, 0), 1.2);
    for (int y = 0; y < th; ++y) {
        auto *row = d->skin.ptr<cv::Vec3f>(y);
        const auto *g = grain.ptr<float>(y);
        const double v = kTexTop + (y + 0.5) / d->texScale;
        for (int x = 0; x < tw; ++x) {
            const double u = kTexLeft + (x + 0.5) / d->texScale;
            // The lower face as an ellipsoid lit from the front and a little above.
            const double ex = u / 2.3, ey = (v - 0.05) / 2.4;
            const double nz = std::sqrt(std::max(0.0, 1.0 - ex * ex - ey * ey));
            double shade = 0.35 + 0.65 * nz - 0.05 * std::max(0.0, v - 0.5);
            // Nasolabial folds: soft creases from the nose wings past the mouth corners.
            for (int side : {-1, 1}) {
                const double fx = side * (0.36 + 0.34 * smoothstep(-0.65, 0.15, v));
                const double dist = std::abs(u - fx);
                if (v > -0.62 && v < 0.25)
                    shade -= 0.04 * std::exp(-dist * dist / 0.004) * smoothstep(-0.62, -0.4, v) *
                             (1.0 - smoothstep(0.05, 0.25, v));
            }
            // Philtrum: a shallow groove between two ridges above the upper lip.
            if (v > -0.6 && v < -0.12) {
                const double fade = smoothstep(-0.6, -0.45, v) * (1 - smoothstep(-0.2, -0.12, v));
                shade += fade * (0.02 * std::exp(-std::pow((std::abs(u) - 0.075) / 0.03, 2)) -
                                 0.02 * std::exp(-std::pow(u / 0.04, 2)));
            }
            // Nose base at the top: columella and wings lit, nostrils dark.
            if (v < -0.5) {
                shade += 0.06 * std::exp(-std::pow(u / 0.3, 2)) * smoothstep(-0.5, -0.75, v);
                for (int side : {-1, 1}) {
                    const double nx = (u - side * 0.15) / 0.085, ny = (v + 0.66) / 0.04;
                    const double r2 = nx * nx + ny * ny;
                    shade -= 0.45 * std::exp(-r2 * r2);
                    const double wx = (u - side * 0.3) / 0.12, wy = (v + 0.7) / 0.09;
                    shade -= 0.08 * std::exp(-(wx * wx + wy * wy)) * (1 - smoothstep(-0.72, -0.6, v)) * 0.5;
                }
                shade -= 0.05 * std::exp(-std::pow((v + 0.56) / 0.025, 2)) * std::exp(-std::pow(u / 0.35, 2));
            }
            shade += 0.025 * g[x];
            row[x] = d->skinTone * float(std::clamp(shade, 0.05, 1.2));
        }
    }

    // A noise tile for the sensor: frames take it at a random offset.
    d->noise.create(256, 256, CV_32FC3);
    for (int y = 0; y < 256; ++y) {
        auto *row = d->noise.ptr<cv::Vec3f>(y);
        for (int x = 0; x < 256; ++x)
            row[x] = cv::Vec3f(float(rng.normal()), float(rng.normal()), float(rng.normal()));
    }
}

MouthRenderer::~MouthRenderer() = default;

Image MouthRenderer::render(const MouthShape &m, const HeadPose &pose, double lighting, std::uint64_t noiseSeed) const
{
    const FrameLayout &L = d->layout;
    const int W = L.width * kSuper, H = L.height * kSuper;
    const double S = kSuper;

    // 1. Skin: the face-frame texture moved with the head.
    const double k = L.mouthWidth * pose.scale * S / d->texScale;
    const double c = std::cos(pose.rotation) * k, s = std::sin(pose.rotation) * k;
    const double ox = (L.mouthCentre.x + pose.tx) * S, oy = (L.mouthCentre.y + pose.ty) * S;
    // Texture pixel (tx, ty) is face point (kTexLeft + tx / texScale, kTexTop + ty / texScale).
    const double fx0 = kTexLeft * d->texScale, fy0 = kTexTop * d->texScale;
    cv::Matx23d M(c, -s, ox + c * fx0 - s * fy0, s, c, oy + s * fx0 + c * fy0);
    cv::Mat canvas;
    cv::warpAffine(d->skin, canvas, M, cv::Size(W, H), cv::INTER_LINEAR, cv::BORDER_REPLICATE);

    // 2. Neck below the jaw line, with the shadow the chin casts.
    {
        // Everything below the jaw line (which leaves the frame at the top on both sides).
        std::vector<Point2> neck = m.jawLine;
        const double far = 4.0 * L.width;
        neck.push_back({far, m.jawLine.back().y});
        neck.push_back({far, far});
        neck.push_back({-far, far});
        neck.push_back({-far, m.jawLine.front().y});
        cv::Mat mask = cv::Mat::zeros(H, W, CV_32F);
        fill(mask, neck, S);
        // The wide shadow under the chin is smooth: blur it at a quarter of the size.
        cv::Mat small, shadow;
        cv::resize(mask, small, cv::Size(W / 4, H / 4), 0, 0, cv::INTER_AREA);
        cv::GaussianBlur(small, small, cv::Size(0, 0), 9 * S / 4);
        cv::resize(small, shadow, cv::Size(W, H), 0, 0, cv::INTER_LINEAR);
        for (int y = 0; y < H; ++y) {
            auto *px = canvas.ptr<cv::Vec3f>(y);
            const auto *a = mask.ptr<float>(y);
            const auto *b = shadow.ptr<float>(y);
            for (int x = 0; x < W; ++x) {
                if (a[x] <= 0.0f && b[x] <= 0.001f)
                    continue;
                // Neck: darker, and darkest just under the jaw.
                const float f = 1.0f - 0.18f * a[x] - 0.25f * std::min(1.0f, a[x] * (1.2f - b[x]) * 1.6f);
                px[x] *= std::clamp(f, 0.35f, 1.0f);
            }
        }
    }

    // 3. The mouth, in a region of interest round the outer lip outline.
    double minX = 1e9, minY = 1e9, maxX = -1e9, maxY = -1e9;
    for (const Point2 &p : m.outerLip) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    const double margin = 0.25 * L.mouthWidth;
    const cv::Rect roi = cv::Rect(int((minX - margin) * S), int((minY - margin) * S), int((maxX - minX + 2 * margin) * S),
                                  int((maxY - minY + 2 * margin) * S)) &
                         cv::Rect(0, 0, W, H);
    if (roi.area() > 0) {
        auto local = [&](const std::vector<Point2> &pts) {
            std::vector<Point2> out;
            out.reserve(pts.size());
            for (const Point2 &p : pts)
                out.push_back({p.x - roi.x / S, p.y - roi.y / S});
            return out;
        };
        cv::Mat view = canvas(roi);
        cv::Mat outer = cv::Mat::zeros(roi.size(), CV_32F), inner = outer.clone(), upper = outer.clone();
        cv::Mat upperTeeth = outer.clone(), lowerTeeth = outer.clone(), tongue = outer.clone();
        fill(outer, local(m.outerLip), S);
        fill(inner, local(m.innerLip), S);
        fill(upper, local(m.upperLip), S);
        fill(upperTeeth, local(m.upperTeeth), S);
        fill(lowerTeeth, local(m.lowerTeeth), S);
        {
            const Point2 tc{m.tongueCentre.x - roi.x / S, m.tongueCentre.y - roi.y / S};
            cv::ellipse(tongue, cv::Point(int(tc.x * S * 16), int(tc.y * S * 16)),
                        cv::Size(int(m.tongueRadii.x * S * 16), int(m.tongueRadii.y * S * 16)),
                        m.tongueAngle * 180.0 / M_PI, 0, 360, cv::Scalar(1.0), -1, cv::LINE_AA, 4);
        }
        // Shadow round the lips and in the mouth corners, and under the lower lip.
        cv::Mat aroundLips;
        cv::GaussianBlur(outer, aroundLips, cv::Size(0, 0), 2.5 * S);
        cv::Mat innerSoft;
        cv::GaussianBlur(inner, innerSoft, cv::Size(0, 0), 1.4 * S);
        // Image-space helpers for the shading below: the mouth's vertical axis.
        const double rc = std::cos(pose.rotation), rs = std::sin(pose.rotation);
        const double mw = L.mouthWidth * pose.scale * S;
        const Point2 centre{(m.landmarks[14].x + m.landmarks[20].x) * 0.5, (m.landmarks[14].y + m.landmarks[20].y) * 0.5};
        const double lowerMidY = (m.landmarks[32].y - roi.y / S) * S, upperMidY = (m.landmarks[28].y - roi.y / S) * S;
        const cv::Vec3f cavity = bgr(38, 14, 20), teethColour = bgr(228, 222, 205), tongueColour = bgr(190, 88, 96);
        for (int y = 0; y < roi.height; ++y) {
            auto *px = view.ptr<cv::Vec3f>(y);
            const float *o = outer.ptr<float>(y), *in = inner.ptr<float>(y), *up = upper.ptr<float>(y);
            const float *ut = upperTeeth.ptr<float>(y), *lt = lowerTeeth.ptr<float>(y), *tg = tongue.ptr<float>(y);
            const float *ar = aroundLips.ptr<float>(y), *is = innerSoft.ptr<float>(y);
            for (int x = 0; x < roi.width; ++x) {
                // Face-frame coordinates of the pixel, relative to the mouth centre.
                const double ix = (x + roi.x) / S - centre.x, iy = (y + roi.y) / S - centre.y;
                const double fu = (rc * ix + rs * iy) * S / mw, fv = (-rs * ix + rc * iy) * S / mw;
                cv::Vec3f p = px[x];
                if (ar[x] > 0.01f && o[x] < 0.99f)
                    p *= 1.0f - 0.10f * ar[x] * (1.0f - o[x]);
                if (o[x] > 0.0f) {
                    // Lips: the upper lip faces down and is darker; the lower lip catches the
                    // light and has a soft highlight; both darken towards the inside.
                    const bool onUpper = up[x] > 0.5f;
                    double shade = onUpper ? 0.78 : 1.0;
                    if (!onUpper) {
                        const double hy = (y - lowerMidY) / std::max(2.0, 0.08 * mw);
                        shade += 0.22 * std::exp(-(fu * fu) / 0.02 - (hy - 1.0) * (hy - 1.0) * 0.6);
                    } else {
                        shade += 0.08 * std::exp(-(fu * fu) / 0.01 - std::pow((y - upperMidY) / (0.1 * mw) + 1.2, 2));
                    }
                    shade -= 0.25 * is[x];
                    const double edge = std::abs(fu) / std::max(0.2, m.mouthHalfWidth);
                    const double edge2 = edge * edge;
                    shade -= 0.15 * edge2 * edge2 * edge2;
                    const cv::Vec3f lip = d->lipColour * float(std::clamp(shade, 0.3, 1.3));
                    p = p * (1.0f - o[x]) + lip * o[x];
                }
                if (in[x] > 0.0f) {
                    // The mouth: dark cavity, then lower teeth, tongue, upper teeth.
                    const double depth = std::exp(-(fu * fu) / 0.05);
                    cv::Vec3f q = cavity * float(1.0 - 0.5 * depth);
                    if (lt[x] > 0.0f) {
                        const double tv = std::clamp((fv - m.lowerTeethEdge) / 0.1, 0.0, 1.0);
                        const double gapline = std::exp(-std::pow(std::fmod(std::abs(fu) + 0.035, 0.075) - 0.0375, 2) / 2e-5);
                        const cv::Vec3f tooth = teethColour * float(0.62 - 0.25 * tv - 0.06 * gapline);
                        const float w = lt[x] * float(m.teethShown);
                        q = q * (1.0f - w) + tooth * w;
                    }
                    // Teeth and a tongue behind them; the tip of a tongue between the teeth
                    // (th) is in front of the upper row.
                    const float teethAlpha = float(m.teethShown);
                    if (tg[x] > 0.0f && m.tongueFront < 0.5f) {
                        const cv::Vec3f t = tongueColour * float(0.55 + 0.25 * std::exp(-(fu * fu) / 0.01));
                        q = q * (1.0f - tg[x]) + t * tg[x];
                    }
                    if (ut[x] > 0.0f) {
                        const double tv = std::clamp((m.upperTeethEdge - fv) / 0.12, 0.0, 1.0);
                        const double gapline = std::exp(-std::pow(std::fmod(std::abs(fu) + 0.04, 0.08) - 0.04, 2) / 2e-5);
                        const cv::Vec3f tooth = teethColour * float(0.95 - 0.35 * tv - 0.07 * gapline);
                        const float w = ut[x] * teethAlpha;
                        q = q * (1.0f - w) + tooth * w;
                    }
                    if (tg[x] > 0.0f && m.tongueFront >= 0.5f) {
                        const cv::Vec3f t = tongueColour * float(0.6 + 0.3 * std::exp(-(fu * fu) / 0.01));
                        const float w = tg[x] * float(m.tongueFront);
                        q = q * (1.0f - w) + t * w;
                    }
                    // The lips' inner edges shade what shows between them.
                    q *= float(0.55 + 0.45 * std::min(1.0f, in[x]));
                    p = p * (1.0f - in[x]) + q * in[x];
                }
                px[x] = p;
            }
        }
    }

    // 4. Light, down to the output size, sensor noise.
    canvas *= lighting;
    cv::Mat small;
    cv::resize(canvas, small, cv::Size(L.width, L.height), 0, 0, cv::INTER_AREA);
    Random rng(noiseSeed);
    const int nx = int(rng.next() % 256), ny = int(rng.next() % 256);
    Image out;
    out.width = L.width;
    out.height = L.height;
    out.channels = 3;
    out.pixels.resize(std::size_t(L.width) * std::size_t(L.height) * 3);
    constexpr float kNoise = 2.0f / 255.0f;
    for (int y = 0; y < L.height; ++y) {
        const auto *row = small.ptr<cv::Vec3f>(y);
        const auto *nrow = d->noise.ptr<cv::Vec3f>((y + ny) % 256);
        std::uint8_t *dst = out.row(y);
        for (int x = 0; x < L.width; ++x) {
            const cv::Vec3f n = nrow[(x + nx) % 256];
            for (int ch = 0; ch < 3; ++ch) {
                // BGR internally, RGB out.
                const float v = row[x][2 - ch] + kNoise * n[2 - ch];
                dst[3 * x + ch] = std::uint8_t(std::clamp(int(std::lround(v * 255.0f)), 0, 255));
            }
        }
    }
    return out;
}

} // namespace dv::sample
