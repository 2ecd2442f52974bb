#pragma once
// Text to timed phones for the sample corpus: the sentence list, Festival (run as a
// program, without a shell) and the label file Festival made of the whole list, shipped
// with DV Studio for machines without Festival and for the landmarks-only scale mode.

#include "dv/core/progress.h"
#include "dv/sample/articulation.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dv::sample {

struct SpokenWord
{
    std::string text;
    double start = 0;
    double end = 0;
};

// A sentence as spoken: its phones (Festival's labels, TIMIT/Arpabet) and words, in
// seconds from the start of its audio.
struct SpokenSentence
{
    int index = 0; // 1-based index in the sentence list
    std::string text;
    std::vector<PhoneSegment> phones;
    std::vector<SpokenWord> words;

    double duration() const { return phones.empty() ? 0.0 : phones.back().end; }
};

// The Harvard sentences (IEEE 1969, public domain), in list order; from
// tests/data/sample/sentences.txt, built into the program.
const std::vector<std::string> &builtinSentences();

// Festival's phones and words for every built-in sentence at its default speaking rate,
// from tests/data/sample/festival-phones.txt, built into the program.
const std::vector<SpokenSentence> &shippedSpeech();

// The label file format: "S index text", then "P label end stress" per phone and
// "W word end" per word. Errors name the file and line.
std::vector<SpokenSentence> parseSpokenLabels(std::string_view text, const std::string &fileName);
std::string formatSpokenLabels(const std::vector<SpokenSentence> &sentences);

// The same sentence spoken `factor` times slower (times scaled; Festival's
// Duration_Stretch scales its durations the same way).
SpokenSentence stretched(const SpokenSentence &sentence, double factor);

struct FestivalStatus
{
    bool available = false;
    std::string program;     // the festival executable found on PATH
    std::string problem;     // why it cannot be used, for people
};

// Looks for `festival` on PATH and checks that the kal_diphone voice is installed.
FestivalStatus findFestival();

struct FestivalRequest
{
    int index = 0;
    std::string text;
    double durationStretch = 1.0;
    std::filesystem::path wav; // where to write the 16 kHz audio; empty: none
};

// Speaks each request with Festival's kal_diphone voice and the CMU lexicon, in batches,
// reporting progress between batches. Throws dv::Error with Festival's own message when
// it fails.
std::vector<SpokenSentence> runFestival(const std::vector<FestivalRequest> &requests,
                                        const ProgressCallback &progress = {});

} // namespace dv::sample
