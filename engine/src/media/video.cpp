#include "dv/media/video.h"

#include "dv/core/error.h"
#include "averror.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <deque>
#include <numeric>

extern "C" {
#include <libavformat/avformat.h>
#include <libavutil/log.h>
}

namespace dv {

namespace {

using media::avError;

TimeBase fromRational(AVRational r)
{
    if (r.num <= 0 || r.den <= 0)
        return {0, 1};
    const std::int64_t g = std::gcd(std::int64_t(r.num), std::int64_t(r.den));
    return {r.num / g, r.den / g};
}

} // namespace

bool isVideoFileName(const std::filesystem::path &path)
{
    static constexpr std::array<const char *, 11> kExt{".mp4", ".m4v",  ".mov", ".avi", ".mkv", ".webm",
                                                       ".mpg", ".mpeg", ".ogv", ".wmv", ".y4m"};
    std::string e = path.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return std::any_of(kExt.begin(), kExt.end(), [&](const char *x) { return e == x; });
}

VideoInfo probeVideo(const std::filesystem::path &path)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(path.string(), 0, "no such video file");
    av_log_set_level(AV_LOG_ERROR);
    AVFormatContext *fmt = nullptr;
    int rc = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr);
    if (rc < 0)
        throw Error(path.string(), 0, "cannot be read as a video: " + avError(rc));
    struct Closer
    {
        AVFormatContext **f;
        ~Closer() { avformat_close_input(f); }
    } closer{&fmt};
    rc = avformat_find_stream_info(fmt, nullptr);
    if (rc < 0)
        throw Error(path.string(), 0, "cannot be read as a video: " + avError(rc));
    const int stream = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (stream < 0)
        throw Error(path.string(), 0, "has no video stream");
    AVStream *st = fmt->streams[stream];

    VideoInfo info;
    info.fps = fromRational(av_guess_frame_rate(fmt, st, nullptr));
    if (!info.fps.isValid())
        throw Error(path.string(), 0, "has no usable frame rate");
    // A container's stated fps like 29.97002997 is NTSC; keep exact rationals exact.
    if (info.fps.den() != 1 && info.fps.den() != 1001)
        info.fps = TimeBase::fromFps(info.fps.fps());
    info.width = st->codecpar->width;
    info.height = st->codecpar->height;
    info.codec = avcodec_get_name(st->codecpar->codec_id);
    info.hasAudio = av_find_best_stream(fmt, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0) >= 0;

    // Count frames exactly: one packet per frame for every codec we meet (the
    // container's own nb_frames is often missing or wrong, MPEG-1 has none).
    AVPacket *pkt = av_packet_alloc();
    std::int64_t count = 0;
    while (av_read_frame(fmt, pkt) >= 0) {
        if (pkt->stream_index == stream && pkt->size > 0)
            ++count;
        av_packet_unref(pkt);
    }
    av_packet_free(&pkt);
    if (count == 0)
        throw Error(path.string(), 0, "has a video stream without frames");
    info.frameCount = count;
    info.duration = info.fps.frameToSeconds(count);
    return info;
}

struct VideoReader::Impl
{
    std::filesystem::path path;
    VideoInfo info;
    cv::VideoCapture cap;
    std::int64_t last = -1; // index of the frame last grabbed; -1 when none
    double firstMsec = 0.0;

    struct Cached
    {
        std::int64_t index;
        Image image;
    };
    std::deque<Cached> cache; // most recent first
    static constexpr std::size_t kCacheSize = 12;

    void reopen()
    {
        cap.release();
        if (!cap.open(path.string(), cv::CAP_FFMPEG))
            throw Error(path.string(), 0, "cannot be opened for reading frames");
        last = -1;
    }

    // Index of the frame just grabbed, from its presentation time.
    std::int64_t indexOfGrabbed() const
    {
        const double ms = cap.get(cv::CAP_PROP_POS_MSEC) - firstMsec;
        return info.fps.nearestFrame(ms / 1000.0);
    }

    void grabForwardTo(std::int64_t target)
    {
        while (last < target) {
            if (!cap.grab())
                throw Error(path.string(), 0, "ends before frame " + std::to_string(target));
            ++last;
        }
    }

    // Leaves frame `target` as the one last grabbed, so that retrieve() returns it.
    void grab(std::int64_t target)
    {
        if (last >= 0 && target >= last && target - last <= 48) {
            grabForwardTo(target);
            return;
        }
        // Seek well before the target, then check where we landed by presentation time:
        // OpenCV's frame-number seeking lands on the wrong frame for formats like MPEG-1
        // (GRID clips: a seek to frame 0 returns frame 12).
        std::int64_t back = 16;
        for (int attempt = 0; attempt < 4; ++attempt) {
            const std::int64_t seekTo = target - back;
            if (seekTo <= 0)
                break;
            cap.set(cv::CAP_PROP_POS_FRAMES, double(seekTo));
            if (cap.grab()) {
                const std::int64_t at = indexOfGrabbed();
                if (at <= target) {
                    last = at;
                    grabForwardTo(target);
                    return;
                }
            }
            back *= 4;
        }
        // Near the start, or every seek overshot: decode from the beginning.
        reopen();
        grabForwardTo(target);
    }
};

VideoReader::VideoReader(const std::filesystem::path &path)
    : d(std::make_unique<Impl>())
{
    d->path = path;
    d->info = probeVideo(path);
    d->reopen();
    // The first frame's time is the origin of the presentation-time mapping.
    if (!d->cap.grab())
        throw Error(path.string(), 0, "no frame can be decoded");
    d->last = 0;
    d->firstMsec = d->cap.get(cv::CAP_PROP_POS_MSEC);
}

VideoReader::~VideoReader() = default;

const VideoInfo &VideoReader::info() const
{
    return d->info;
}

const std::filesystem::path &VideoReader::path() const
{
    return d->path;
}

Image VideoReader::frame(std::int64_t index)
{
    if (index < 0 || index >= d->info.frameCount)
        throw Error(d->path.string(), 0,
                    "has no frame " + std::to_string(index) + " (it has " + std::to_string(d->info.frameCount) + ")");
    for (auto it = d->cache.begin(); it != d->cache.end(); ++it) {
        if (it->index == index) {
            Impl::Cached hit = std::move(*it);
            d->cache.erase(it);
            d->cache.push_front(std::move(hit));
            return d->cache.front().image;
        }
    }
    d->grab(index);
    cv::Mat bgr;
    if (!d->cap.retrieve(bgr) || bgr.empty())
        throw Error(d->path.string(), 0, "frame " + std::to_string(index) + " cannot be decoded");
    Image img;
    img.width = bgr.cols;
    img.height = bgr.rows;
    img.channels = 3;
    img.pixels.resize(std::size_t(img.width) * std::size_t(img.height) * 3);
    cv::Mat rgb(img.height, img.width, CV_8UC3, img.pixels.data());
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    d->cache.push_front({index, img});
    if (d->cache.size() > Impl::kCacheSize)
        d->cache.pop_back();
    return img;
}

} // namespace dv
