#pragma once
// Exact video time bases.
//
// A frame rate is a rational number of frames per second (29.97 fps is 30000/1001, not
// 29.97). Frame n starts at n * den / num seconds, computed from the integers every time,
// so converting back and forth never accumulates rounding error however long the video.

#include <cstdint>
#include <string>

namespace dv {

class TimeBase
{
public:
    // frames per second = num / den; both must be positive.
    constexpr TimeBase(std::int64_t num, std::int64_t den) noexcept
        : mNum(num)
        , mDen(den)
    { }

    static constexpr TimeBase ntsc() noexcept { return {30000, 1001}; }

    // The rate closest to fps, preferring the standard NTSC rates (24000/1001,
    // 30000/1001, 60000/1001) and integer rates when fps is within 1e-4 of them; otherwise
    // a rational with denominator up to 1001 chosen by continued fractions.
    static TimeBase fromFps(double fps);

    constexpr std::int64_t num() const noexcept { return mNum; }
    constexpr std::int64_t den() const noexcept { return mDen; }
    double fps() const noexcept { return double(mNum) / double(mDen); }
    bool isValid() const noexcept { return mNum > 0 && mDen > 0; }

    // Start time of frame `frame`, in seconds.
    double frameToSeconds(std::int64_t frame) const noexcept;
    // Duration of one frame, in seconds.
    double frameDuration() const noexcept { return double(mDen) / double(mNum); }

    // The frame whose display interval [start, next start) contains `seconds`. Times a
    // hair (1e-6 frame) below a frame start count as that frame, so that
    // secondsToFrame(frameToSeconds(n)) == n for every n.
    std::int64_t secondsToFrame(double seconds) const noexcept;
    // The frame whose start is nearest to `seconds`.
    std::int64_t nearestFrame(double seconds) const noexcept;
    // `seconds` moved to the nearest frame start.
    double snapToFrame(double seconds) const noexcept { return frameToSeconds(nearestFrame(seconds)); }

    // "30000/1001" or "25" for integer rates.
    std::string toString() const;
    // "29.97 fps" or "25 fps".
    std::string describe() const;

    friend constexpr bool operator==(const TimeBase &a, const TimeBase &b) noexcept
    {
        return a.mNum * b.mDen == b.mNum * a.mDen;
    }

private:
    std::int64_t mNum;
    std::int64_t mDen;
};

} // namespace dv
