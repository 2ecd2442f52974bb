#include "dv/media/audio.h"

#include "dv/core/error.h"
#include "dv/io/textcodec.h"
#include "averror.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
}

namespace dv {

namespace {

using media::avError;

struct FormatContext
{
    AVFormatContext *ctx = nullptr;
    ~FormatContext() { avformat_close_input(&ctx); }
};
struct CodecContext
{
    AVCodecContext *ctx = nullptr;
    ~CodecContext() { avcodec_free_context(&ctx); }
};
struct Resampler
{
    SwrContext *ctx = nullptr;
    ~Resampler() { swr_free(&ctx); }
};
struct Packet
{
    AVPacket *pkt = av_packet_alloc();
    ~Packet() { av_packet_free(&pkt); }
};
struct Frame
{
    AVFrame *frame = av_frame_alloc();
    ~Frame() { av_frame_free(&frame); }
};

std::string lowerExtension(const std::filesystem::path &p)
{
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

} // namespace

bool isAudioFileName(const std::filesystem::path &path)
{
    static constexpr std::array<const char *, 7> kExt{".wav", ".flac", ".ogg", ".mp3", ".m4a", ".aiff", ".aif"};
    const std::string e = lowerExtension(path);
    return std::any_of(kExt.begin(), kExt.end(), [&](const char *x) { return e == x; });
}

std::filesystem::path companionAudio(const std::filesystem::path &video)
{
    for (const char *ext : {".wav", ".WAV", ".flac", ".FLAC"}) {
        std::filesystem::path candidate = video;
        candidate.replace_extension(ext);
        std::error_code ec;
        if (candidate != video && std::filesystem::is_regular_file(candidate, ec))
            return candidate;
    }
    return {};
}

bool hasAudioStream(const std::filesystem::path &path)
{
    FormatContext fmt;
    if (avformat_open_input(&fmt.ctx, path.c_str(), nullptr, nullptr) < 0)
        return false;
    if (avformat_find_stream_info(fmt.ctx, nullptr) < 0)
        return false;
    return av_find_best_stream(fmt.ctx, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0) >= 0;
}

AudioBuffer readAudio(const std::filesystem::path &path, const AudioReadOptions &options)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(path.string(), 0, "no such audio or video file");
    av_log_set_level(AV_LOG_ERROR);
    FormatContext fmt;
    int rc = avformat_open_input(&fmt.ctx, path.c_str(), nullptr, nullptr);
    if (rc < 0)
        throw Error(path.string(), 0, "cannot be read as audio: " + avError(rc));
    rc = avformat_find_stream_info(fmt.ctx, nullptr);
    if (rc < 0)
        throw Error(path.string(), 0, "cannot be read as audio: " + avError(rc));
    const AVCodec *codec = nullptr;
    const int stream = av_find_best_stream(fmt.ctx, AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
    if (stream < 0 || !codec)
        throw Error(path.string(), 0, "has no audio track");
    CodecContext dec;
    dec.ctx = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(dec.ctx, fmt.ctx->streams[stream]->codecpar);
    rc = avcodec_open2(dec.ctx, codec, nullptr);
    if (rc < 0)
        throw Error(path.string(), 0, "its audio cannot be decoded: " + avError(rc));

    const int inRate = dec.ctx->sample_rate;
    const int outRate = options.sampleRate > 0 ? options.sampleRate : inRate;
    AVChannelLayout inLayout;
    if (dec.ctx->ch_layout.order == AV_CHANNEL_ORDER_UNSPEC || dec.ctx->ch_layout.nb_channels == 0)
        av_channel_layout_default(&inLayout, std::max(1, dec.ctx->ch_layout.nb_channels));
    else
        av_channel_layout_copy(&inLayout, &dec.ctx->ch_layout);
    const int outChannels = options.mono ? 1 : inLayout.nb_channels;
    AVChannelLayout outLayout;
    av_channel_layout_default(&outLayout, outChannels);

    Resampler swr;
    rc = swr_alloc_set_opts2(&swr.ctx, &outLayout, AV_SAMPLE_FMT_FLT, outRate, &inLayout, dec.ctx->sample_fmt, inRate,
                             0, nullptr);
    av_channel_layout_uninit(&inLayout);
    av_channel_layout_uninit(&outLayout);
    if (rc < 0 || swr_init(swr.ctx) < 0)
        throw Error(path.string(), 0, "its audio cannot be converted: " + avError(rc));

    AudioBuffer out;
    out.sampleRate = outRate;
    out.channels = outChannels;
    Packet packet;
    Frame frame;
    auto drain = [&] {
        for (;;) {
            const int r = avcodec_receive_frame(dec.ctx, frame.frame);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF)
                return;
            if (r < 0)
                throw Error(path.string(), 0, "audio decoding failed: " + avError(r));
            const int maxOut = int(swr_get_out_samples(swr.ctx, frame.frame->nb_samples));
            const std::size_t base = out.samples.size();
            out.samples.resize(base + std::size_t(maxOut) * std::size_t(outChannels));
            auto *dst = reinterpret_cast<std::uint8_t *>(out.samples.data() + base);
            const int got
                = swr_convert(swr.ctx, &dst, maxOut, const_cast<const std::uint8_t **>(frame.frame->extended_data),
                              frame.frame->nb_samples);
            if (got < 0)
                throw Error(path.string(), 0, "audio conversion failed: " + avError(got));
            out.samples.resize(base + std::size_t(got) * std::size_t(outChannels));
            av_frame_unref(frame.frame);
        }
    };
    while (av_read_frame(fmt.ctx, packet.pkt) >= 0) {
        if (packet.pkt->stream_index == stream) {
            rc = avcodec_send_packet(dec.ctx, packet.pkt);
            if (rc < 0 && rc != AVERROR(EAGAIN) && rc != AVERROR_INVALIDDATA)
                throw Error(path.string(), 0, "audio decoding failed: " + avError(rc));
            drain();
        }
        av_packet_unref(packet.pkt);
    }
    avcodec_send_packet(dec.ctx, nullptr);
    drain();
    // What the resampler still holds.
    for (;;) {
        const int maxOut = 4096;
        const std::size_t base = out.samples.size();
        out.samples.resize(base + std::size_t(maxOut) * std::size_t(outChannels));
        auto *dst = reinterpret_cast<std::uint8_t *>(out.samples.data() + base);
        const int got = swr_convert(swr.ctx, &dst, maxOut, nullptr, 0);
        out.samples.resize(base + std::size_t(std::max(got, 0)) * std::size_t(outChannels));
        if (got <= 0)
            break;
    }
    if (out.samples.empty())
        throw Error(path.string(), 0, "its audio track holds no samples");
    return out;
}

void writeWav(const std::filesystem::path &path, const AudioBuffer &audio)
{
    if (audio.channels <= 0 || audio.sampleRate <= 0)
        throw Error(path.string(), 0, "cannot write audio without channels or sample rate");
    const std::uint32_t dataBytes = std::uint32_t(audio.samples.size() * 2);
    std::string bytes;
    bytes.reserve(44 + dataBytes);
    auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i)
            bytes += char((v >> (8 * i)) & 0xFF);
    };
    auto u16 = [&](std::uint16_t v) {
        bytes += char(v & 0xFF);
        bytes += char(v >> 8);
    };
    bytes += "RIFF";
    u32(36 + dataBytes);
    bytes += "WAVEfmt ";
    u32(16);
    u16(1); // PCM
    u16(std::uint16_t(audio.channels));
    u32(std::uint32_t(audio.sampleRate));
    u32(std::uint32_t(audio.sampleRate * audio.channels * 2));
    u16(std::uint16_t(audio.channels * 2));
    u16(16);
    bytes += "data";
    u32(dataBytes);
    for (float s : audio.samples) {
        const long v = std::lround(std::clamp(s, -1.0f, 1.0f) * 32767.0f);
        u16(std::uint16_t(std::int16_t(v)));
    }
    io::writeFileAtomically(path, bytes);
}

std::vector<WaveformPeaks> waveformPyramid(const AudioBuffer &audio)
{
    std::vector<WaveformPeaks> levels;
    const int ch = std::max(1, audio.channels);
    const std::int64_t n = audio.frameCount();
    for (int spb : {64, 512, 4096}) {
        WaveformPeaks p;
        p.samplesPerBucket = spb;
        const std::int64_t buckets = (n + spb - 1) / spb;
        p.minimum.assign(std::size_t(buckets), 0.0f);
        p.maximum.assign(std::size_t(buckets), 0.0f);
        for (std::int64_t b = 0; b < buckets; ++b) {
            float lo = 1.0f, hi = -1.0f;
            const std::int64_t end = std::min(n, (b + 1) * spb);
            for (std::int64_t i = b * spb; i < end; ++i) {
                float v = 0;
                for (int c = 0; c < ch; ++c)
                    v += audio.samples[std::size_t(i * ch + c)];
                v /= float(ch);
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
            p.minimum[std::size_t(b)] = lo;
            p.maximum[std::size_t(b)] = hi;
        }
        levels.push_back(std::move(p));
    }
    return levels;
}

} // namespace dv
