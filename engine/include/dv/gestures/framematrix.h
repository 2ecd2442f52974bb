#pragma once
// A sequence of equal-length vectors, one per video frame: an utterance's AAM parameters
// c(t) (§4.1), or a gesture's features [c, Δc, ΔΔc] (§4.3). Plain data so that the public
// API of the gestures module needs no matrix library.

#include <cstddef>
#include <vector>

namespace dv::gestures {

struct FrameMatrix
{
    int frames = 0;
    int dim = 0;
    std::vector<double> values; // row-major: frame t is values[t * dim .. t * dim + dim)

    FrameMatrix() = default;
    FrameMatrix(int frames_, int dim_)
        : frames(frames_)
        , dim(dim_)
        , values(std::size_t(frames_) * std::size_t(dim_), 0.0)
    { }

    // Frames from per-frame vectors (e.g. StoredTrackFrame::params); every vector must have
    // the same size, else dv::Error.
    static FrameMatrix fromRows(const std::vector<std::vector<double>> &rows);

    double *row(int t) { return values.data() + std::size_t(t) * std::size_t(dim); }
    const double *row(int t) const { return values.data() + std::size_t(t) * std::size_t(dim); }
    double &at(int t, int d) { return values[std::size_t(t) * std::size_t(dim) + std::size_t(d)]; }
    double at(int t, int d) const { return values[std::size_t(t) * std::size_t(dim) + std::size_t(d)]; }

    // Frames [start, end) as a new matrix.
    FrameMatrix slice(int start, int end) const;

    friend bool operator==(const FrameMatrix &, const FrameMatrix &) = default;
};

} // namespace dv::gestures
