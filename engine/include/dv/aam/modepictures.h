#pragma once
// Pictures of an appearance model's modes: each mode at -k, 0 and +k standard deviations,
// side by side with captions, for reports and `dvtool aam modes`.

#include "dv/aam/aammodel.h"
#include "dv/core/image.h"

#include <string>

namespace dv::aam {

enum class ModeKind { Shape, Inner, Face, Combined };

std::string modeKindName(ModeKind kind); // "shape", "inner", "face", "combined"
int modeCount(const AamModel &model, ModeKind kind);
double modeVariance(const AamModel &model, ModeKind kind, int mode);

// Model parameters with mode `mode` of `kind` at `sigmas` standard deviations, all else 0.
ModelParams modeParams(const AamModel &model, ModeKind kind, int mode, double sigmas);

// A strip of three renderings (each cellWidth x cellHeight) with captions.
Image modeStrip(const AamModel &model, ModeKind kind, int mode, double sigmas = 2.0, int cellWidth = 240,
                int cellHeight = 180);

} // namespace dv::aam
