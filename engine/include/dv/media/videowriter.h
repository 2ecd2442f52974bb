#pragma once
// Writing video files with an exact frame rate.
//
// The stream's time base is the frame rate's inverse (1001/30000 for NTSC), so another
// program reading the file (ffprobe, a video editor) finds the rate that was asked for:
// r_frame_rate=30000/1001, not the 2997/100 a floating-point fps gives. Encoding is
// single-threaded and bit-exact, so the same frames always make the same bytes.

#include "dv/core/image.h"
#include "dv/core/timebase.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace dv {

struct VideoWriterOptions
{
    int width = 0; // pixels; both even (4:2:0 chroma)
    int height = 0;
    TimeBase fps = TimeBase::ntsc();
    // MPEG-4 Part 2 quantiser, 1 (best) to 31; 2 keeps a rendered face's edges crisp.
    int quantiser = 2;
    int keyframeInterval = 12; // frames between intra frames

    // False, with a readable reason in *why, when a field is out of range.
    bool isValid(std::string *why) const;
};

// Writes an MPEG-4 (Part 2) video stream into the container its extension names (.mp4,
// .mov, .avi, .mkv). Frames are RGB Images of the options' size.
class VideoWriter
{
public:
    // Creates the file. Throws dv::Error naming the path when the options are invalid or
    // the file or encoder cannot be opened.
    VideoWriter(const std::filesystem::path &path, const VideoWriterOptions &options);
    // Finishes the file if finish() was not called; errors there are swallowed (call
    // finish() to see them).
    ~VideoWriter();
    VideoWriter(const VideoWriter &) = delete;
    VideoWriter &operator=(const VideoWriter &) = delete;

    // Appends one frame, shown at framesWritten() / fps seconds. Throws dv::Error when the
    // image is not RGB of the stated size or the encoder fails.
    void write(const Image &rgb);
    // Flushes the encoder and writes the container's index. Throws dv::Error on failure.
    void finish();

    std::int64_t framesWritten() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace dv
