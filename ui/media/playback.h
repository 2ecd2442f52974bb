#pragma once
// Playback of one utterance: frame-accurate video frames, the audio for the waveform and
// for the speakers, and the play head.
//
// While playing, the position follows the audio device's clock when there is one (so the
// picture keeps step with the sound), else a monotonic timer. Tests switch to a manual
// clock and advance time themselves, so no test waits on the wall clock.

#include "dv/core/timebase.h"
#include "dv/media/audio.h"

#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QString>

#include <memory>

class QAudioSink;
class QBuffer;
class QTimer;

namespace dv {

class VideoReader;
struct Utterance;

class Playback : public QObject
{
    Q_OBJECT

public:
    explicit Playback(QObject *parent = nullptr);
    ~Playback() override;

    // Opens the utterance's video and audio (from its audio file, or the video's own
    // track). What cannot be opened is reported through mediaError; the rest works.
    void load(const Utterance &utterance);
    void unload();

    bool hasVideo() const { return mVideo != nullptr; }
    bool hasAudio() const { return !mAudio.isEmpty(); }
    // The utterance's sound, mono, at its own rate.
    const AudioBuffer &audio() const { return mAudio; }
    TimeBase fps() const { return mFps; }
    double duration() const { return mDuration; }

    // The frame shown at `seconds` (null image without video).
    QImage frameAt(double seconds);
    std::int64_t frameIndexAt(double seconds) const;

    double position() const { return mPosition; }
    bool isPlaying() const { return mPlaying; }
    double playEnd() const { return mPlayEnd; }

    // Plays [from, to) and stops at `to`; to <= from plays to the end.
    void play(double from, double to = -1);
    void pause();
    void seek(double seconds);

    // Manual clock for tests: play() starts no audio output, and time moves only through
    // advance().
    void setManualClock(bool manual) { mManualClock = manual; }
    void advance(double seconds);

    // Empty when sound works; otherwise why playback is silent, for the status bar.
    QString audioStatus() const { return mAudioStatus; }

signals:
    void positionChanged(double seconds);
    void frameChanged(const QImage &image, std::int64_t frame);
    void playingChanged(bool playing);
    void mediaError(const QString &message);

private:
    void tick();
    void setPosition(double seconds);
    void startAudio(double from, double to);
    void stopAudio();

    std::unique_ptr<VideoReader> mVideo;
    AudioBuffer mAudio;
    TimeBase mFps = TimeBase::ntsc();
    double mDuration = 0;
    std::int64_t mShownFrame = -1;

    double mPosition = 0;
    bool mPlaying = false;
    double mPlayStart = 0;
    double mPlayEnd = 0;
    bool mManualClock = false;
    double mManualElapsed = 0;
    QElapsedTimer mElapsed;
    QTimer *mTimer;

    QAudioSink *mSink = nullptr;
    QBuffer *mSinkBuffer = nullptr;
    QString mAudioStatus;
};

} // namespace dv
