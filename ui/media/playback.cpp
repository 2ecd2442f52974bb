#include "playback.h"

#include "dv/core/error.h"
#include "dv/core/utterance.h"
#include "dv/media/video.h"
#include "dv/plugin/qtconvert.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSink>
#include <QBuffer>
#include <QMediaDevices>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace dv {

Playback::Playback(QObject *parent)
    : QObject(parent)
    , mTimer(new QTimer(this))
{
    mTimer->setInterval(15);
    mTimer->setTimerType(Qt::PreciseTimer);
    connect(mTimer, &QTimer::timeout, this, &Playback::tick);
}

Playback::~Playback()
{
    stopAudio();
}

void Playback::load(const Utterance &u)
{
    unload();
    mFps = u.fps;
    mDuration = u.duration;
    if (!u.videoPath.empty()) {
        try {
            mVideo = std::make_unique<VideoReader>(u.videoPath);
        } catch (const Error &e) {
            emit mediaError(toQString(e.what()));
        }
    }
    const std::string audioSource = !u.audioPath.empty() ? u.audioPath : u.videoPath;
    if (!audioSource.empty()) {
        try {
            mAudio = readAudio(audioSource);
        } catch (const Error &e) {
            // A video without a sound track is normal; a missing audio file is not.
            if (!u.audioPath.empty() || (mVideo && mVideo->info().hasAudio))
                emit mediaError(toQString(e.what()));
        }
    }
    setPosition(0);
}

void Playback::unload()
{
    pause();
    mVideo.reset();
    mAudio = {};
    mShownFrame = -1;
    mPosition = 0;
}

std::int64_t Playback::frameIndexAt(double seconds) const
{
    const std::int64_t last = mVideo ? mVideo->info().frameCount - 1 : mFps.secondsToFrame(mDuration);
    return std::clamp<std::int64_t>(mFps.secondsToFrame(seconds), 0, std::max<std::int64_t>(0, last));
}

QImage Playback::frameAt(double seconds)
{
    if (!mVideo)
        return {};
    try {
        const Image img = mVideo->frame(frameIndexAt(seconds));
        const QImage view(img.pixels.data(), img.width, img.height, img.width * 3, QImage::Format_RGB888);
        return view.copy();
    } catch (const Error &e) {
        emit mediaError(toQString(e.what()));
        return {};
    }
}

void Playback::setPosition(double seconds)
{
    mPosition = std::clamp(seconds, 0.0, std::max(0.0, mDuration));
    emit positionChanged(mPosition);
    const std::int64_t frame = frameIndexAt(mPosition);
    if (mVideo && frame != mShownFrame) {
        mShownFrame = frame;
        emit frameChanged(frameAt(mPosition), frame);
    }
}

void Playback::play(double from, double to)
{
    pause();
    mPlayStart = std::clamp(from, 0.0, mDuration);
    mPlayEnd = to > from ? std::min(to, mDuration) : mDuration;
    if (mPlayEnd - mPlayStart <= 0)
        return;
    mPlaying = true;
    mManualElapsed = 0;
    mElapsed.start();
    setPosition(mPlayStart);
    if (!mManualClock) {
        startAudio(mPlayStart, mPlayEnd);
        mTimer->start();
    }
    emit playingChanged(true);
}

void Playback::pause()
{
    if (!mPlaying)
        return;
    mPlaying = false;
    mTimer->stop();
    stopAudio();
    emit playingChanged(false);
}

void Playback::seek(double seconds)
{
    const bool wasPlaying = mPlaying;
    const double end = mPlayEnd;
    if (wasPlaying)
        play(seconds, end);
    else
        setPosition(seconds);
}

void Playback::advance(double seconds)
{
    mManualElapsed += seconds;
    tick();
}

void Playback::tick()
{
    if (!mPlaying)
        return;
    double elapsed;
    if (mManualClock)
        elapsed = mManualElapsed;
    else if (mSink)
        elapsed = double(mSink->processedUSecs()) / 1e6;
    else
        elapsed = double(mElapsed.nsecsElapsed()) / 1e9;
    const double t = mPlayStart + elapsed;
    if (t >= mPlayEnd) {
        setPosition(mPlayEnd);
        pause();
        return;
    }
    setPosition(t);
}

void Playback::startAudio(double from, double to)
{
    stopAudio();
    if (mAudio.isEmpty())
        return;
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    if (device.isNull()) {
        mAudioStatus = tr("No audio output device: playing without sound");
        return;
    }
    QAudioFormat format;
    format.setSampleRate(mAudio.sampleRate);
    format.setChannelCount(1);
    format.setSampleFormat(QAudioFormat::Int16);
    if (!device.isFormatSupported(format)) {
        format = device.preferredFormat();
        format.setSampleFormat(QAudioFormat::Int16);
    }
    const int outRate = format.sampleRate();
    const int outChannels = std::max(1, format.channelCount());
    const std::int64_t first = std::int64_t(from * mAudio.sampleRate);
    const std::int64_t last = std::min<std::int64_t>(mAudio.frameCount(), std::int64_t(to * mAudio.sampleRate));
    const std::int64_t outFrames = std::int64_t(double(last - first) * outRate / mAudio.sampleRate);
    QByteArray pcm(qsizetype(outFrames * outChannels * 2), Qt::Uninitialized);
    auto *dst = reinterpret_cast<qint16 *>(pcm.data());
    for (std::int64_t i = 0; i < outFrames; ++i) {
        // Linear interpolation when the device wants another rate.
        const double src = double(first) + double(i) * mAudio.sampleRate / outRate;
        const auto i0 = std::int64_t(src);
        const double f = src - double(i0);
        const float a = mAudio.samples[std::size_t(std::min(i0, mAudio.frameCount() - 1))];
        const float b = mAudio.samples[std::size_t(std::min(i0 + 1, mAudio.frameCount() - 1))];
        const auto v = qint16(std::lround(std::clamp(double(a) + f * double(b - a), -1.0, 1.0) * 32767));
        for (int c = 0; c < outChannels; ++c)
            dst[i * outChannels + c] = v;
    }
    mSinkBuffer = new QBuffer(this);
    mSinkBuffer->setData(pcm);
    mSinkBuffer->open(QIODevice::ReadOnly);
    mSink = new QAudioSink(device, format, this);
    mSink->start(mSinkBuffer);
    if (mSink->error() != QAudio::NoError) {
        mAudioStatus = tr("The audio device refused to play (%1): playing without sound").arg(device.description());
        stopAudio();
        return;
    }
    mAudioStatus.clear();
}

void Playback::stopAudio()
{
    if (mSink) {
        mSink->stop();
        delete mSink;
        mSink = nullptr;
    }
    delete mSinkBuffer;
    mSinkBuffer = nullptr;
}

} // namespace dv
