#include "dv/gestures/framematrix.h"

#include "dv/core/error.h"

#include <algorithm>
#include <cassert>

namespace dv::gestures {

FrameMatrix FrameMatrix::fromRows(const std::vector<std::vector<double>> &rows)
{
    if (rows.empty())
        return {};
    FrameMatrix m(int(rows.size()), int(rows.front().size()));
    for (int t = 0; t < m.frames; ++t) {
        const auto &r = rows[std::size_t(t)];
        if (int(r.size()) != m.dim)
            throw Error("frame " + std::to_string(t) + " has " + std::to_string(r.size()) + " parameters, frame 0 has "
                        + std::to_string(m.dim));
        std::copy(r.begin(), r.end(), m.row(t));
    }
    return m;
}

FrameMatrix FrameMatrix::slice(int start, int end) const
{
    assert(0 <= start && start <= end && end <= frames);
    FrameMatrix m(end - start, dim);
    std::copy(row(start), row(start) + std::size_t(end - start) * std::size_t(dim), m.values.begin());
    return m;
}

} // namespace dv::gestures
