#pragma once
// The Active Appearance Model of §4.1: a shape model (eq 1), a two-segment appearance
// model (eq 2, inner mouth and the rest, after Theobald et al. 2009), and the combined
// model of eq 3-4 whose parameters c compactly describe the lips and jaw (20-D by
// default). Built from a few annotated frames; fitted with the project-out inverse
// compositional algorithm (fitter.h).
//
// Models are immutable and cheap to copy (they share their data); serialize() gives the
// bytes the project stores.

#include "dv/aam/landmarkscheme.h"
#include "dv/aam/mesh.h"
#include "dv/core/geometry.h"
#include "dv/core/image.h"
#include "dv/core/progress.h"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace dv::aam {

struct AamBuildOptions
{
    double shapeVariance = 0.95;      // fraction of shape variance the shape modes keep
    double appearanceVariance = 0.95; // the same for each appearance segment
    int combinedModes = 20;           // dimension of c (at most the number of frames - 1)
    int referenceWidth = 120;         // width of the mean shape in the finest reference frame, pixels
    int levels = 2;                   // resolution pyramid levels for fitting (1 = none)
    // A band outside the jaw line that the appearance model covers too, so the fit sees the
    // jaw's edge and not only the skin inside it: each jaw point pushed this fraction of its
    // distance from the centre of the outer lip further out (0: none, the mesh ends at the
    // jaw line; at most 0.5). Negative: automatic, kDefaultJawRim for AamModel::build, and
    // for pipeline::buildProjectModel kDefaultJawRim from video frames only and none when
    // still images are among the training frames (see there).
    // kDefaultJawRim was chosen on the real GRID clip bbaf2n and checked on id2_vcd_swwp2s
    // (test_gridtracking; issue 12): rims of 0, 0.15, 0.25, 0.35 gave a jaw p95 of 7.76,
    // 6.68, 6.70, 6.64% of the mouth width on bbaf2n, and a lip p95 of 3.70, 3.91, 3.78, 3.72%.
    static constexpr double kDefaultJawRim = 0.35;
    double jawRim = -1;

    bool isValid(std::string *error) const;
    // One line for people: "95% shape, 95% appearance, c 20-D, reference 120 px, 2 levels,
    // jaw rim 35%".
    std::string describe() const;
};

// One annotated frame: its image and the landmarks on it (image pixels, scheme order).
struct TrainingFrame
{
    Image image;
    Shape2d shape;
};

// Parameters of a model instance.
struct ModelParams
{
    std::vector<double> shape;      // p: shape mode coordinates (normalised shape units)
    std::vector<double> inner;      // λ1: inner-mouth appearance coordinates
    std::vector<double> face;       // λ2: appearance coordinates of the rest
    std::vector<double> combined;   // c
};

class AamModel
{
public:
    AamModel() = default;
    bool isNull() const { return !d; }

    // Builds the model. Needs at least 3 frames. Throws dv::Error for bad input,
    // Cancelled when `progress` says stop.
    static AamModel build(const LandmarkScheme &scheme, const std::vector<TrainingFrame> &frames,
                          const AamBuildOptions &options, const ProgressCallback &progress = {});

    std::string serialize() const;
    // Throws dv::Error for bytes that are not a model of this version.
    static AamModel deserialize(std::string_view bytes);

    const AamBuildOptions &options() const;
    const std::string &schemeName() const;
    int pointCount() const;
    int trainingFrames() const;
    const Mesh &mesh() const;

    int shapeModes() const;
    int innerModes() const;
    int faceModes() const;
    int combinedModes() const;
    // Variance of each mode, and the total variance of the data it was built from.
    const std::vector<double> &shapeVariances() const;
    const std::vector<double> &innerVariances() const;
    const std::vector<double> &faceVariances() const;
    const std::vector<double> &combinedVariances() const;
    double shapeTotalVariance() const;
    double innerTotalVariance() const;
    double faceTotalVariance() const;
    double combinedTotalVariance() const;
    // Eq 4's weights.
    double shapeWeight() const;      // W_p
    double appearanceWeight() const; // W_λ

    // The finest reference frame: its size and the mean shape in it.
    int referenceWidth() const;
    int referenceHeight() const;
    const Shape2d &referenceShape() const;
    int referencePixels(int segment = -1) const; // -1: both segments

    // The mean shape in normalised units (centred, unit RMS radius).
    const Shape2d &meanShape() const;
    // The shape for parameters p, placed in the image by `pose` (normalised -> image).
    Shape2d shapeInstance(const std::vector<double> &p, const Similarity &pose) const;
    // Shape parameters and pose of an image shape (least squares).
    std::vector<double> shapeParams(const Shape2d &imageShape, Similarity *pose = nullptr) const;

    // Eq 3: c from (p, λ1, λ2), and back.
    std::vector<double> combine(const ModelParams &params) const;
    ModelParams split(const std::vector<double> &c) const;

    // Renders the model instance (its shape and appearance) in a frame of width x
    // height with the mean shape's mesh filling it, grey levels as RGB. For the mode
    // explorer and pictures of the modes.
    Image render(const ModelParams &params, int width, int height) const;
    // The instance placed in an image by `pose` (normalised shape -> image pixels), on a
    // flat background: an image the model explains exactly, for testing the fitter.
    Image synthesize(const ModelParams &params, const Similarity &pose, int width, int height,
                     std::uint8_t background = 40) const;

    // Fits with a larger residual than this are taken to have failed (the tracker flags them).
    double residualThreshold() const;

    // "8 shape modes (95.1%), 6 + 9 appearance modes, c 20-D, from 30 frames".
    std::string summary() const;

    // The inside (Eigen matrices per pyramid level) is internal to the aam module:
    // engine/src/aam/modeldata.h.
    struct Data;

private:
    friend const Data &modelData(const AamModel &model);
    std::shared_ptr<const Data> d;
};

} // namespace dv::aam
