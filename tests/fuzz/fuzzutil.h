#pragma once
// Helpers shared by the fuzz harnesses.
//
// Every harness follows one rule: refusing bad input with a dv::Error is the right answer
// and is swallowed here; any other exception escapes LLVMFuzzerTestOneInput, where libFuzzer
// (an uncaught exception aborts) and replay_main.cpp (reports it) both count it a finding.

#include "dv/core/error.h"
#include "dv/core/tier.h"

#include <cmath>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

// The harness's entry point, as libFuzzer and replay_main.cpp call it.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace dvfuzz {

inline std::string_view bytesOf(const std::uint8_t *data, std::size_t size)
{
    return size == 0 ? std::string_view() : std::string_view(reinterpret_cast<const char *>(data), size);
}

// Runs `f`; a dv::Error is the expected refusal of bad input. With DV_FUZZ_VERBOSE set
// in the environment the refusal is printed, to check that it names the file and line.
template<class F>
void refusalIsFine(F &&f)
{
    try {
        f();
    } catch (const dv::Error &e) {
        static const bool verbose = std::getenv("DV_FUZZ_VERBOSE") != nullptr;
        if (verbose)
            std::fprintf(stderr, "refused: %s\n", e.what());
    }
}

// A property every accepted input must have. A breach is a finding: it is printed and the
// process aborts, as a crash would, for libFuzzer and for the replay tests alike.
inline void require(bool ok, const char *what)
{
    if (!ok) {
        std::fprintf(stderr, "fuzz property broken: %s\n", what);
        std::abort();
    }
}

// Same labels, and every time within `tolerance` seconds (a format's time resolution).
inline bool sameTier(const dv::Tier &a, const dv::Tier &b, double tolerance)
{
    if (a.kind != b.kind || a.intervals.size() != b.intervals.size() || a.points.size() != b.points.size())
        return false;
    for (std::size_t i = 0; i < a.intervals.size(); ++i) {
        const auto &x = a.intervals[i], &y = b.intervals[i];
        if (x.label != y.label || std::abs(x.start - y.start) > tolerance || std::abs(x.end - y.end) > tolerance)
            return false;
    }
    for (std::size_t i = 0; i < a.points.size(); ++i)
        if (a.points[i].mark != b.points[i].mark || std::abs(a.points[i].time - b.points[i].time) > tolerance)
            return false;
    return true;
}

} // namespace dvfuzz
