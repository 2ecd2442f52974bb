#pragma once
// Video files: probing (exact frame rate, frame count, size) and frame-accurate reading.
//
// Frame numbers are 0-based indices in decoding order of display, at the video's own
// frame rate (GRID clips: 25 fps; the paper's corpus: 30000/1001). Reading frame N gives
// the same pixels whether the frames before it were read or not, also for formats whose
// seeking is inexact (MPEG-1): the reader seeks to a point safely before N and decodes
// forward, checking the position by presentation time.

#include "dv/core/image.h"
#include "dv/core/timebase.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace dv {

struct VideoInfo
{
    TimeBase fps = TimeBase::ntsc(); // the stream's own rate, as a rational
    std::int64_t frameCount = 0; // exact: counted, not estimated from the duration
    int width = 0;
    int height = 0;
    double duration = 0.0; // frameCount / fps
    bool hasAudio = false; // the file carries an audio stream
    std::string codec; // "mpeg1video", "h264", ...
};

// Reads the container and counts the video packets (no decoding). Throws dv::Error naming
// the path when the file is missing or holds no readable video stream.
VideoInfo probeVideo(const std::filesystem::path &path);

// True for the extensions import treats as video: .mp4 .m4v .mov .avi .mkv .webm .mpg
// .mpeg .ogv .wmv (any case).
bool isVideoFileName(const std::filesystem::path &path);

class VideoReader
{
public:
    // Opens the video; throws dv::Error naming the path if it is missing or unreadable.
    explicit VideoReader(const std::filesystem::path &path);
    ~VideoReader();
    VideoReader(const VideoReader &) = delete;
    VideoReader &operator=(const VideoReader &) = delete;

    const VideoInfo &info() const;
    const std::filesystem::path &path() const;

    // Frame `index` (0 <= index < info().frameCount) as RGB. Throws dv::Error when the
    // index is out of range or the frame cannot be decoded.
    Image frame(std::int64_t index);

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace dv
