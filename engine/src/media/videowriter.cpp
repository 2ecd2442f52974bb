#include "dv/media/videowriter.h"

#include "dv/core/error.h"
#include "averror.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

namespace dv {

using media::avError;

bool VideoWriterOptions::isValid(std::string *why) const
{
    auto fail = [&](const char *m) {
        if (why)
            *why = m;
        return false;
    };
    if (width <= 0 || height <= 0 || width % 2 || height % 2)
        return fail("video width and height must be positive and even");
    if (!fps.isValid() || fps.num() > 1000000 || fps.den() > 1000000)
        return fail("video frame rate must be a positive rational");
    if (quantiser < 1 || quantiser > 31)
        return fail("MPEG-4 quantiser must be between 1 and 31");
    if (keyframeInterval < 1)
        return fail("keyframe interval must be at least 1 frame");
    return true;
}

struct VideoWriter::Impl
{
    std::string path;
    VideoWriterOptions options;
    AVFormatContext *format = nullptr;
    AVCodecContext *codec = nullptr;
    AVStream *stream = nullptr;
    AVFrame *frame = nullptr;
    AVPacket *packet = nullptr;
    std::int64_t written = 0;
    bool headerWritten = false;
    bool finished = false;
    cv::Mat yuv;

    ~Impl()
    {
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (format) {
            if (format->pb)
                avio_closep(&format->pb);
            avformat_free_context(format);
        }
    }

    [[noreturn]] void fail(const std::string &what, int rc) const
    {
        throw Error(path, 0, "cannot be written: " + what + (rc < 0 ? " (" + avError(rc) + ")" : std::string()));
    }

    // Sends `f` (nullptr: flush) and writes every packet the encoder has ready.
    void encode(const AVFrame *f)
    {
        int rc = avcodec_send_frame(codec, f);
        if (rc < 0)
            fail("the MPEG-4 encoder refused a frame", rc);
        for (;;) {
            rc = avcodec_receive_packet(codec, packet);
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF)
                return;
            if (rc < 0)
                fail("the MPEG-4 encoder failed", rc);
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            rc = av_interleaved_write_frame(format, packet);
            if (rc < 0)
                fail("writing a packet failed", rc);
        }
    }
};

VideoWriter::VideoWriter(const std::filesystem::path &path, const VideoWriterOptions &options)
    : d(std::make_unique<Impl>())
{
    d->path = path.string();
    d->options = options;
    std::string why;
    if (!options.isValid(&why))
        throw Error(d->path, 0, why);

    int rc = avformat_alloc_output_context2(&d->format, nullptr, nullptr, d->path.c_str());
    if (rc < 0 || !d->format)
        d->fail("no container format for this file name", rc);
    // No encoder version strings in the file: the same frames give the same bytes.
    d->format->flags |= AVFMT_FLAG_BITEXACT;

    const AVCodec *encoder = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (!encoder)
        d->fail("this FFmpeg has no MPEG-4 encoder", 0);
    d->stream = avformat_new_stream(d->format, nullptr);
    d->codec = avcodec_alloc_context3(encoder);
    d->frame = av_frame_alloc();
    d->packet = av_packet_alloc();
    if (!d->stream || !d->codec || !d->frame || !d->packet)
        d->fail("out of memory", AVERROR(ENOMEM));

    // The time base is one frame: 1001/30000 s for NTSC. The container keeps it (or a
    // multiple), so readers derive r_frame_rate = 30000/1001 exactly.
    const AVRational tick{int(options.fps.den()), int(options.fps.num())};
    d->codec->codec_id = AV_CODEC_ID_MPEG4;
    d->codec->width = options.width;
    d->codec->height = options.height;
    d->codec->pix_fmt = AV_PIX_FMT_YUV420P;
    d->codec->time_base = tick;
    d->codec->framerate = AVRational{int(options.fps.num()), int(options.fps.den())};
    d->codec->gop_size = options.keyframeInterval;
    d->codec->max_b_frames = 0;
    d->codec->thread_count = 1;
    d->codec->flags |= AV_CODEC_FLAG_QSCALE | AV_CODEC_FLAG_BITEXACT;
    d->codec->global_quality = FF_QP2LAMBDA * options.quantiser;
    if (d->format->oformat->flags & AVFMT_GLOBALHEADER)
        d->codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    rc = avcodec_open2(d->codec, encoder, nullptr);
    if (rc < 0)
        d->fail("the MPEG-4 encoder cannot be opened", rc);
    rc = avcodec_parameters_from_context(d->stream->codecpar, d->codec);
    if (rc < 0)
        d->fail("the stream parameters cannot be set", rc);
    d->stream->time_base = tick;
    d->stream->avg_frame_rate = d->codec->framerate;
    d->stream->r_frame_rate = d->codec->framerate;

    d->frame->format = AV_PIX_FMT_YUV420P;
    d->frame->width = options.width;
    d->frame->height = options.height;
    rc = av_frame_get_buffer(d->frame, 0);
    if (rc < 0)
        d->fail("no memory for a frame", rc);

    rc = avio_open(&d->format->pb, d->path.c_str(), AVIO_FLAG_WRITE);
    if (rc < 0)
        d->fail("the file cannot be created", rc);
    rc = avformat_write_header(d->format, nullptr);
    if (rc < 0)
        d->fail("the container header cannot be written", rc);
    d->headerWritten = true;
}

VideoWriter::~VideoWriter()
{
    if (d && d->headerWritten && !d->finished) {
        try {
            finish();
        } catch (const Error &) {
            // The destructor cannot report; callers that care call finish().
        }
    }
}

void VideoWriter::write(const Image &rgb)
{
    if (d->finished)
        throw Error(d->path, 0, "cannot be written: the video was already finished");
    if (rgb.channels != 3 || rgb.width != d->options.width || rgb.height != d->options.height
        || rgb.pixels.size() != std::size_t(rgb.width) * std::size_t(rgb.height) * 3)
        throw Error(d->path, 0,
                    "cannot be written: a frame is " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height)
                        + " with " + std::to_string(rgb.channels) + " channel(s), the video is "
                        + std::to_string(d->options.width) + "x" + std::to_string(d->options.height) + " RGB");
    int rc = av_frame_make_writable(d->frame);
    if (rc < 0)
        d->fail("no memory for a frame", rc);
    // BT.601 studio-range Y'CbCr, the convention MPEG-4 Part 2 decoders assume by default.
    const cv::Mat in(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t *>(rgb.pixels.data()));
    cv::cvtColor(in, d->yuv, cv::COLOR_RGB2YUV_I420);
    const int w = rgb.width, h = rgb.height;
    const std::uint8_t *src = d->yuv.ptr<std::uint8_t>(0);
    for (int y = 0; y < h; ++y)
        std::memcpy(d->frame->data[0] + std::ptrdiff_t(y) * d->frame->linesize[0], src + std::ptrdiff_t(y) * w,
                    std::size_t(w));
    src += std::ptrdiff_t(w) * h;
    for (int plane = 1; plane <= 2; ++plane) {
        for (int y = 0; y < h / 2; ++y)
            std::memcpy(d->frame->data[plane] + std::ptrdiff_t(y) * d->frame->linesize[plane],
                        src + std::ptrdiff_t(y) * (w / 2), std::size_t(w / 2));
        src += std::ptrdiff_t(w / 2) * (h / 2);
    }
    d->frame->pts = d->written;
    d->encode(d->frame);
    ++d->written;
}

void VideoWriter::finish()
{
    if (d->finished)
        return;
    d->finished = true;
    d->encode(nullptr);
    const int rc = av_write_trailer(d->format);
    if (rc < 0)
        d->fail("the container index cannot be written", rc);
    avio_closep(&d->format->pb);
}

std::int64_t VideoWriter::framesWritten() const
{
    return d->written;
}

} // namespace dv
