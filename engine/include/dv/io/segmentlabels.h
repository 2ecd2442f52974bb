#pragma once
// Line-oriented phone/word label formats: TIMIT .phn/.wrd, HTK .lab and .mlf, Festival
// segment files (utt.save.segs) and GRID .align files.
//
// Each reader returns one interval tier (gaps filled with empty intervals, see tier.h) and
// throws dv::Error naming the file and line of any problem; each writer leaves out
// empty-label intervals, which those formats cannot express as anything but gaps.

#include "dv/core/tier.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dv::io {

// ---- TIMIT: "start end label" with start/end in samples (16 kHz in TIMIT itself).
Tier parseTimit(std::string_view bytes, const std::string &fileName, double sampleRate = 16000,
                std::string tierName = "phones");
Tier readTimit(const std::filesystem::path &path, double sampleRate = 16000, std::string tierName = "phones");
std::string formatTimit(const Tier &tier, double sampleRate = 16000);
void writeTimit(const std::filesystem::path &path, const Tier &tier, double sampleRate = 16000);

// ---- HTK label files: "start end label [score] [aux...]" in 100 ns units. Extra columns
// (scores, auxiliary levels) are read past; "///" alternatives after the first are ignored.
// HTS full-context labels ("x^y-ao+th=er@...") can be reduced to their central phone.
struct HtkReadOptions
{
    double unitsPerSecond = 1e7; // HTK: 100 ns. GRID .align: 25000.
    bool centralPhone = false; // reduce HTS full-context labels to the phone between - and +
    std::string tierName = "phones";
};
Tier parseHtkLab(std::string_view bytes, const std::string &fileName, const HtkReadOptions &options = {});
Tier readHtkLab(const std::filesystem::path &path, const HtkReadOptions &options = {});
std::string formatHtkLab(const Tier &tier, double unitsPerSecond = 1e7);
void writeHtkLab(const std::filesystem::path &path, const Tier &tier, double unitsPerSecond = 1e7);

// True when `label` is an HTS full-context label; *phone receives its central phone.
bool htsCentralPhone(std::string_view label, std::string *phone);

// ---- HTK master label files: "#!MLF!#", then per utterance a quoted pattern line, its
// label lines and a line with a single ".".
struct MlfEntry
{
    std::string pattern; // as written: "*/sa1.lab"
    std::string name; // the pattern's base name without extension: "sa1"
    Tier tier;
};
std::vector<MlfEntry> parseHtkMlf(std::string_view bytes, const std::string &fileName,
                                  const HtkReadOptions &options = {});
std::vector<MlfEntry> readHtkMlf(const std::filesystem::path &path, const HtkReadOptions &options = {});
std::string formatHtkMlf(const std::vector<MlfEntry> &entries, double unitsPerSecond = 1e7);
void writeHtkMlf(const std::filesystem::path &path, const std::vector<MlfEntry> &entries, double unitsPerSecond = 1e7);

// ---- Festival segment files (utt.save.segs / ESPS xlabel): an optional header ending in a
// line "#", then "end_time colour label" per segment, in seconds.
Tier parseFestivalSegs(std::string_view bytes, const std::string &fileName, std::string tierName = "phones");
Tier readFestivalSegs(const std::filesystem::path &path, std::string tierName = "phones");
std::string formatFestivalSegs(const Tier &tier);
void writeFestivalSegs(const std::filesystem::path &path, const Tier &tier);

// ---- Orthographic transcripts (MFA's .lab / .txt beside the audio): the words of the
// file, whitespace-separated, on any number of lines.
std::vector<std::string> readTranscript(const std::filesystem::path &path);
// True when the HTK-style file at `bytes` holds no times at all, i.e. is a transcript.
bool looksLikeTranscript(std::string_view bytes);

} // namespace dv::io
