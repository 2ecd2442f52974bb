#pragma once
// Progress reporting and cancellation for long engine operations.

#include <functional>
#include <string_view>

namespace dv {

// Called from the thread doing the work with the fraction done (0..1) and a short
// description of the current step. Returning false asks the operation to stop as soon as
// it safely can; it then throws dv::Cancelled having kept everything already committed.
using ProgressCallback = std::function<bool(double fraction, std::string_view step)>;

// Thrown when a ProgressCallback asked to stop.
struct Cancelled
{ };

// Calls `progress` if set and throws Cancelled if it says stop.
inline void reportProgress(const ProgressCallback &progress, double fraction, std::string_view step)
{
    if (progress && !progress(fraction, step))
        throw Cancelled{};
}

} // namespace dv
