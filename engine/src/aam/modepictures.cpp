#include "dv/aam/modepictures.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

namespace dv::aam {

std::string modeKindName(ModeKind kind)
{
    switch (kind) {
    case ModeKind::Shape:
        return "shape";
    case ModeKind::Inner:
        return "inner";
    case ModeKind::Face:
        return "face";
    case ModeKind::Combined:
        return "combined";
    }
    return {};
}

int modeCount(const AamModel &model, ModeKind kind)
{
    switch (kind) {
    case ModeKind::Shape:
        return model.shapeModes();
    case ModeKind::Inner:
        return model.innerModes();
    case ModeKind::Face:
        return model.faceModes();
    case ModeKind::Combined:
        return model.combinedModes();
    }
    return 0;
}

double modeVariance(const AamModel &model, ModeKind kind, int mode)
{
    const std::vector<double> *v = nullptr;
    switch (kind) {
    case ModeKind::Shape:
        v = &model.shapeVariances();
        break;
    case ModeKind::Inner:
        v = &model.innerVariances();
        break;
    case ModeKind::Face:
        v = &model.faceVariances();
        break;
    case ModeKind::Combined:
        v = &model.combinedVariances();
        break;
    }
    return mode >= 0 && mode < int(v->size()) ? (*v)[std::size_t(mode)] : 0.0;
}

ModelParams modeParams(const AamModel &model, ModeKind kind, int mode, double sigmas)
{
    const double value = sigmas * std::sqrt(modeVariance(model, kind, mode));
    if (kind == ModeKind::Combined) {
        std::vector<double> c(std::size_t(model.combinedModes()), 0.0);
        if (mode >= 0 && mode < int(c.size()))
            c[std::size_t(mode)] = value;
        return model.split(c);
    }
    ModelParams p;
    std::vector<double> &target = kind == ModeKind::Shape ? p.shape : kind == ModeKind::Inner ? p.inner : p.face;
    target.assign(std::size_t(std::max(0, mode + 1)), 0.0);
    if (mode >= 0)
        target[std::size_t(mode)] = value;
    return p;
}

Image modeStrip(const AamModel &model, ModeKind kind, int mode, double sigmas, int cellWidth, int cellHeight)
{
    const int caption = 26;
    cv::Mat strip(cellHeight + caption, 3 * cellWidth, CV_8UC3, cv::Scalar(30, 30, 30));
    for (int s = -1; s <= 1; ++s) {
        const Image img = model.render(modeParams(model, kind, mode, s * sigmas), cellWidth, cellHeight);
        const cv::Mat cell(img.height, img.width, CV_8UC3, const_cast<std::uint8_t *>(img.pixels.data()));
        cell.copyTo(strip(cv::Rect((s + 1) * cellWidth, 0, cellWidth, cellHeight)));
        char text[64];
        if (s == 0)
            std::snprintf(text, sizeof text, "%s mode %d: mean", modeKindName(kind).c_str(), mode + 1);
        else
            std::snprintf(text, sizeof text, "%+g sd", s * sigmas);
        cv::putText(strip, text, cv::Point((s + 1) * cellWidth + 8, cellHeight + 18), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
    }
    Image out;
    out.width = strip.cols;
    out.height = strip.rows;
    out.channels = 3;
    out.pixels.assign(strip.data, strip.data + strip.total() * 3);
    return out;
}

} // namespace dv::aam
