#pragma once
// Audio: decoding WAV / FLAC files or a video's own audio track to floating point
// samples (through FFmpeg's libraries), writing WAV, and waveform peaks for display.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace dv {

struct AudioBuffer
{
    int sampleRate = 0;
    int channels = 0;
    std::vector<float> samples; // interleaved, in [-1, 1]

    std::int64_t frameCount() const { return channels > 0 ? std::int64_t(samples.size()) / channels : 0; }
    double duration() const { return sampleRate > 0 ? double(frameCount()) / sampleRate : 0.0; }
    bool isEmpty() const { return samples.empty(); }
};

struct AudioReadOptions
{
    bool mono = true; // mix down to one channel
    int sampleRate = 0; // resample to this rate; 0 keeps the file's rate
};

// Decodes the first audio stream of `path` (a WAV, FLAC, ... file or a video with sound).
// Throws dv::Error naming the path when it is missing or has no decodable audio.
AudioBuffer readAudio(const std::filesystem::path &path, const AudioReadOptions &options = {});

// True when the file has an audio stream that can be decoded.
bool hasAudioStream(const std::filesystem::path &path);

// Writes 16-bit PCM WAV. Throws dv::Error naming the path on failure.
void writeWav(const std::filesystem::path &path, const AudioBuffer &audio);

// True for .wav .flac .ogg .mp3 .m4a .aiff (any case).
bool isAudioFileName(const std::filesystem::path &path);

// A WAV or FLAC file beside `video` with the same base name, or empty.
std::filesystem::path companionAudio(const std::filesystem::path &video);

// Min/max envelope of a mono signal: bucket i covers samples
// [i * samplesPerBucket, (i+1) * samplesPerBucket).
struct WaveformPeaks
{
    int samplesPerBucket = 0;
    std::vector<float> minimum;
    std::vector<float> maximum;
};

// Peaks at 64, 512 and 4096 samples per bucket (mixing channels), so a view at any zoom
// draws from the finest level that has at least one bucket per pixel.
std::vector<WaveformPeaks> waveformPyramid(const AudioBuffer &audio);

} // namespace dv
