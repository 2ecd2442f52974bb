#include "dv/core/error.h"
#include "dv/media/audio.h"
#include "dv/media/video.h"
#include "dv/media/videowriter.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>

using dv::Error;

namespace {

std::uint64_t hashOf(const dv::Image &img)
{
    std::uint64_t h = 1469598103934665603ULL;
    for (std::uint8_t b : img.pixels) {
        h ^= b;
        h *= 1099511628211ULL;
    }
    return h;
}

// Reads every frame in order, then again in random order from a fresh reader, and checks
// that each random read returns the same pixels as the sequential one.
void expectFrameAccurate(const std::filesystem::path &video, std::int64_t expectedFrames)
{
    std::vector<std::uint64_t> sequential;
    {
        dv::VideoReader reader(video);
        ASSERT_EQ(reader.info().frameCount, expectedFrames);
        for (std::int64_t i = 0; i < reader.info().frameCount; ++i)
            sequential.push_back(hashOf(reader.frame(i)));
    }
    // Consecutive frames differ, or the check below proves nothing.
    EXPECT_GT(std::set<std::uint64_t>(sequential.begin(), sequential.end()).size(), sequential.size() * 9 / 10);

    dv::VideoReader reader(video);
    std::vector<std::int64_t> order(sequential.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = std::int64_t(i);
    std::mt19937 rng(3);
    std::shuffle(order.begin(), order.end(), rng);
    // Include the awkward cases explicitly: frame 0 after a late frame, backwards steps.
    order.insert(order.begin(), {expectedFrames - 1, 0, 1, expectedFrames / 2, 0});
    int wrong = 0;
    for (std::int64_t n : order) {
        if (hashOf(reader.frame(n)) != sequential[std::size_t(n)])
            ++wrong;
    }
    EXPECT_EQ(wrong, 0) << "frames read out of order differ from the same frames read in order";
}

} // namespace

TEST(Video, ProbesGridClipExactly)
{
    const auto info = dv::probeVideo(dvtest::dataPath("real/video/grid-bbaf2n.mpg"));
    EXPECT_EQ(info.fps, dv::TimeBase(25, 1));
    EXPECT_EQ(info.frameCount, 75);
    EXPECT_EQ(info.width, 360);
    EXPECT_EQ(info.height, 288);
    EXPECT_DOUBLE_EQ(info.duration, 3.0);
    EXPECT_TRUE(info.hasAudio);
    EXPECT_EQ(info.codec, "mpeg1video");
}

TEST(Video, Mpeg1RandomAccessIsFrameAccurate)
{
    // OpenCV alone gets this wrong: a seek to frame 0 of these clips returns frame 12.
    expectFrameAccurate(dvtest::dataPath("real/video/grid-bbaf2n.mpg"), 75);
    expectFrameAccurate(dvtest::dataPath("real/video/grid-id2_vcd_swwp2s.mpg"), 75);
}

TEST(Video, NtscMpeg4RandomAccessIsFrameAccurate)
{
    dvtest::TempDir dir;
    const auto path = dir / "ntsc.mp4";
    const std::string cmd = "ffmpeg -nostdin -loglevel error -f lavfi -i testsrc=size=160x120:rate=30000/1001 "
                            "-frames:v 150 -c:v mpeg4 -g 24 -bf 2 -q:v 4 '"
        + path.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "ffmpeg (installed by packaging/install-deps.sh) failed: " << cmd;
    const auto info = dv::probeVideo(path);
    EXPECT_EQ(info.fps, dv::TimeBase(30000, 1001));
    EXPECT_EQ(info.frameCount, 150);
    EXPECT_FALSE(info.hasAudio);
    expectFrameAccurate(path, 150);
}

namespace {

// A moving gradient with a bright square, so that frames differ and edges exist.
dv::Image testFrame(int w, int h, int k)
{
    dv::Image img;
    img.width = w;
    img.height = h;
    img.pixels.resize(std::size_t(w) * std::size_t(h) * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t *p = img.row(y) + x * 3;
            const bool square = x >= 10 + 2 * k && x < 40 + 2 * k && y >= 20 && y < 50;
            p[0] = square ? 240 : std::uint8_t((x * 255) / w);
            p[1] = square ? 240 : std::uint8_t((y * 255) / h);
            p[2] = std::uint8_t(60 + k);
        }
    return img;
}

} // namespace

TEST(VideoWriter, WritesTheExactRateOtherReadersSee)
{
    dvtest::TempDir dir;
    for (const auto &[fps, expected] : {std::pair{dv::TimeBase(30000, 1001), "30000/1001"},
                                        std::pair{dv::TimeBase(25, 1), "25/1"},
                                        std::pair{dv::TimeBase(24000, 1001), "24000/1001"}}) {
        const auto path = dir / ("rate-" + std::to_string(fps.num()) + "-" + std::to_string(fps.den()) + ".mp4");
        dv::VideoWriterOptions o;
        o.width = 96;
        o.height = 72;
        o.fps = fps;
        {
            dv::VideoWriter w(path, o);
            for (int k = 0; k < 40; ++k)
                w.write(testFrame(o.width, o.height, k));
            w.finish();
            EXPECT_EQ(w.framesWritten(), 40);
        }
        const auto probe = dvtest::ffprobeVideoStream(path);
        ASSERT_FALSE(probe.empty()) << "ffprobe (installed by packaging/install-deps.sh) could not read " << path;
        EXPECT_EQ(probe.at("r_frame_rate"), expected) << path;
        EXPECT_EQ(probe.at("avg_frame_rate"), expected) << path;
        EXPECT_EQ(probe.at("nb_read_frames"), "40") << path;
        EXPECT_NEAR(std::stod(probe.at("duration")), 40.0 / fps.fps(), 1e-6) << path;

        // Our own reader agrees, and the pictures survive the encoder.
        dv::VideoReader r(path);
        EXPECT_EQ(r.info().fps, fps);
        ASSERT_EQ(r.info().frameCount, 40);
        for (int k : {0, 13, 39}) {
            const dv::Image back = r.frame(k), sent = testFrame(o.width, o.height, k);
            double err = 0;
            for (std::size_t i = 0; i < back.pixels.size(); ++i)
                err += std::abs(int(back.pixels[i]) - int(sent.pixels[i]));
            EXPECT_LT(err / double(back.pixels.size()), 4.0) << "mean absolute error per channel, frame " << k;
        }
    }
}

TEST(VideoWriter, SameFramesSameBytes)
{
    dvtest::TempDir dir;
    dv::VideoWriterOptions o;
    o.width = 64;
    o.height = 48;
    for (const char *name : {"a.mp4", "b.mp4"}) {
        dv::VideoWriter w(dir / name, o);
        for (int k = 0; k < 15; ++k)
            w.write(testFrame(o.width, o.height, k));
        w.finish();
    }
    std::ifstream a(dir / "a.mp4", std::ios::binary), b(dir / "b.mp4", std::ios::binary);
    const std::string ba((std::istreambuf_iterator<char>(a)), {}), bb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_GT(ba.size(), 1000u);
    EXPECT_EQ(ba, bb);
}

TEST(VideoWriter, RefusesBadOptionsAndFrames)
{
    dvtest::TempDir dir;
    dv::VideoWriterOptions o;
    o.width = 63; // odd: 4:2:0 chroma needs even sizes
    o.height = 48;
    try {
        dv::VideoWriter w(dir / "odd.mp4", o);
        FAIL();
    } catch (const Error &e) {
        EXPECT_EQ(e.file(), (dir / "odd.mp4").string());
        EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
    }
    o.width = 64;
    EXPECT_THROW(dv::VideoWriter(dir / "no" / "such" / "folder.mp4", o), Error);
    dv::VideoWriter w(dir / "ok.mp4", o);
    try {
        w.write(testFrame(32, 48, 0));
        FAIL();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("32x48"), std::string::npos) << e.what();
    }
}

TEST(Video, MissingOrBrokenVideosAreNamed)
{
    dvtest::TempDir dir;
    const auto missing = dir / "no" / "such.mp4";
    try {
        dv::VideoReader r(missing);
        FAIL();
    } catch (const Error &e) {
        EXPECT_EQ(e.file(), missing.string());
        EXPECT_NE(std::string(e.what()).find("no such video file"), std::string::npos) << e.what();
    }
    const auto junk = dir.write("junk.mp4", std::string(4000, 'x'));
    try {
        dv::probeVideo(junk);
        FAIL();
    } catch (const Error &e) {
        EXPECT_EQ(e.file(), junk.string());
        EXPECT_NE(std::string(e.what()).find("cannot be read as a video"), std::string::npos) << e.what();
    }
    dv::VideoReader r(dvtest::dataPath("real/video/grid-bbaf2n.mpg"));
    EXPECT_THROW(r.frame(75), Error);
    EXPECT_THROW(r.frame(-1), Error);
}

TEST(Audio, DecodesTheVideosOwnTrack)
{
    const auto a = dv::readAudio(dvtest::dataPath("real/video/grid-bbaf2n.mpg"));
    EXPECT_EQ(a.sampleRate, 44100);
    EXPECT_EQ(a.channels, 1);
    EXPECT_NEAR(a.duration(), 3.0, 0.06);
    float peak = 0;
    for (float s : a.samples)
        peak = std::max(peak, std::abs(s));
    EXPECT_GT(peak, 0.05f) << "a speaker's voice, not silence";
}

TEST(Audio, ReadsWavExactlyAndResamples)
{
    const auto path = dvtest::dataPath("real/labels/praatio-mary.wav");
    const auto a = dv::readAudio(path);
    EXPECT_EQ(a.sampleRate, 48000);
    // 16-bit mono: the data chunk's bytes / 2 samples.
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const auto data = bytes.find("data");
    ASSERT_NE(data, std::string::npos);
    const std::uint32_t size = std::uint32_t(std::uint8_t(bytes[data + 4]))
        | std::uint32_t(std::uint8_t(bytes[data + 5])) << 8 | std::uint32_t(std::uint8_t(bytes[data + 6])) << 16
        | std::uint32_t(std::uint8_t(bytes[data + 7])) << 24;
    EXPECT_EQ(a.frameCount(), std::int64_t(size / 2));
    // The first sample, decoded by hand.
    const auto first = std::int16_t(std::uint16_t(std::uint8_t(bytes[data + 8]) | std::uint8_t(bytes[data + 9]) << 8));
    EXPECT_NEAR(a.samples[0], first / 32768.0, 1e-6);

    dv::AudioReadOptions o;
    o.sampleRate = 16000;
    const auto r = dv::readAudio(path, o);
    EXPECT_EQ(r.sampleRate, 16000);
    EXPECT_NEAR(r.duration(), a.duration(), 0.01);
}

TEST(Audio, WavRoundTripAndPeaks)
{
    dv::AudioBuffer tone;
    tone.sampleRate = 16000;
    tone.channels = 1;
    for (int i = 0; i < 16000; ++i)
        tone.samples.push_back(0.5f * float(std::sin(2 * M_PI * 440 * i / 16000.0)));
    dvtest::TempDir dir;
    dv::writeWav(dir / "t.wav", tone);
    const auto back = dv::readAudio(dir / "t.wav");
    ASSERT_EQ(back.frameCount(), 16000);
    for (int i = 0; i < 16000; i += 97)
        EXPECT_NEAR(back.samples[std::size_t(i)], tone.samples[std::size_t(i)], 1.0 / 32767);
    const auto pyramid = dv::waveformPyramid(back);
    ASSERT_EQ(pyramid.size(), 3u);
    EXPECT_EQ(pyramid[0].samplesPerBucket, 64);
    EXPECT_EQ(pyramid[0].maximum.size(), 250u);
    EXPECT_NEAR(pyramid[2].maximum[1], 0.5, 0.01);
    EXPECT_NEAR(pyramid[2].minimum[1], -0.5, 0.01);
    EXPECT_EQ(dv::companionAudio(dir / "t.mp4"), dir / "t.wav");
}

TEST(Audio, MissingFileIsNamed)
{
    try {
        dv::readAudio("/nonexistent/voice.wav");
        FAIL();
    } catch (const Error &e) {
        EXPECT_EQ(e.file(), "/nonexistent/voice.wav");
    }
}
