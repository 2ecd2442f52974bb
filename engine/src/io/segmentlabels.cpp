#include "dv/io/segmentlabels.h"

#include "dv/core/error.h"
#include "dv/io/textcodec.h"

#include <cmath>
#include <cstdio>

namespace dv::io {

namespace {

// Collects "start end label" rows and turns them into a gap-filled tier, refusing
// overlaps and unordered rows with the line that broke the order.
class TierBuilder
{
public:
    TierBuilder(const std::string &fileName, std::string tierName)
        : mFile(fileName)
        , mName(std::move(tierName))
    { }

    void add(int line, double start, double end, std::string label, std::string_view startText,
             std::string_view endText)
    {
        if (start < 0)
            throw Error(mFile, line, "negative start time " + std::string(startText));
        if (!(end > start))
            throw Error(mFile, line,
                        "segment \"" + label + "\" ends (" + std::string(endText) + ") before or where it starts ("
                            + std::string(startText) + ")");
        if (start < mPreviousEnd - Tier::kEpsilon)
            throw Error(mFile, line,
                        "segment \"" + label + "\" starts (" + std::string(startText)
                            + ") before the previous segment ends: segments overlap or are out of order");
        mPreviousEnd = end;
        mIntervals.push_back({start, end, std::move(label)});
    }

    Tier finish()
    {
        Tier t = Tier::intervalTier(mName, 0.0, mPreviousEnd);
        t.intervals = fillGaps(std::move(mIntervals), 0.0, mPreviousEnd);
        return t;
    }

    bool empty() const { return mIntervals.empty(); }

private:
    std::string mFile;
    std::string mName;
    std::vector<Interval> mIntervals;
    double mPreviousEnd = 0.0;
};

long long integerField(std::string_view field, const std::string &file, int line, const char *what)
{
    long long v = 0;
    if (!parseInteger(field, &v)) {
        double d = 0;
        if (parseNumber(field, &d))
            throw Error(file, line,
                        std::string(what) + " \"" + std::string(field)
                            + "\" is not a whole number of units (this format counts in whole units)");
        throw Error(file, line, std::string(what) + " \"" + std::string(field) + "\" is not a number");
    }
    return v;
}

std::string joinFrom(const std::vector<std::string_view> &fields, std::size_t from)
{
    std::string out;
    for (std::size_t i = from; i < fields.size(); ++i) {
        if (!out.empty())
            out += ' ';
        out += fields[i];
    }
    return out;
}

void checkLabelWritable(const std::string &label, const char *format)
{
    for (char c : label) {
        if (c == '\n')
            throw Error(std::string("a label with a line break (\"") + label + "\") cannot be written to " + format);
    }
}

} // namespace

// ---------------------------------------------------------------- TIMIT

Tier parseTimit(std::string_view bytes, const std::string &fileName, double sampleRate, std::string tierName)
{
    if (!(sampleRate > 0))
        throw Error(fileName, 0, "the sample rate must be positive");
    const std::string text = decodeText(bytes, fileName);
    TierBuilder builder(fileName, std::move(tierName));
    int lineNo = 0;
    for (std::string_view line : splitLines(text)) {
        ++lineNo;
        const auto fields = splitFields(line);
        if (fields.empty())
            continue;
        if (fields.size() < 3)
            throw Error(fileName, lineNo,
                        "expected \"start end label\" (sample numbers and a label), found \"" + std::string(trim(line))
                            + "\"");
        const long long s = integerField(fields[0], fileName, lineNo, "start sample");
        const long long e = integerField(fields[1], fileName, lineNo, "end sample");
        builder.add(lineNo, double(s) / sampleRate, double(e) / sampleRate, joinFrom(fields, 2), fields[0], fields[1]);
    }
    if (builder.empty())
        throw Error(fileName, 0, "holds no segments");
    return builder.finish();
}

Tier readTimit(const std::filesystem::path &path, double sampleRate, std::string tierName)
{
    return parseTimit(readFileBytes(path), path.string(), sampleRate, std::move(tierName));
}

std::string formatTimit(const Tier &tier, double sampleRate)
{
    std::string out;
    for (const Interval &iv : tier.intervals) {
        if (iv.label.empty())
            continue;
        checkLabelWritable(iv.label, "a TIMIT file");
        out += std::to_string(std::llround(iv.start * sampleRate)) + ' '
            + std::to_string(std::llround(iv.end * sampleRate)) + ' ' + iv.label + '\n';
    }
    return out;
}

void writeTimit(const std::filesystem::path &path, const Tier &tier, double sampleRate)
{
    writeFileAtomically(path, formatTimit(tier, sampleRate));
}

// ---------------------------------------------------------------- HTK

bool htsCentralPhone(std::string_view label, std::string *phone)
{
    // p1^p2-p3+p4=p5@...: the central phone sits between the first '-' after '^' and '+'.
    const std::size_t caret = label.find('^');
    if (caret == std::string_view::npos)
        return false;
    const std::size_t minus = label.find('-', caret + 1);
    if (minus == std::string_view::npos)
        return false;
    const std::size_t plus = label.find('+', minus + 1);
    if (plus == std::string_view::npos || plus == minus + 1)
        return false;
    const std::size_t equals = label.find('=', plus + 1);
    if (equals == std::string_view::npos)
        return false;
    if (phone)
        *phone = std::string(label.substr(minus + 1, plus - minus - 1));
    return true;
}

namespace {

enum class HtkLine { Blank, Segment, Alternative };

// Parses one HTK label line into the builder. A line "///" starts an alternative
// transcription, which callers skip: the first alternative is the labels.
HtkLine htkLine(std::string_view line, int lineNo, const std::string &fileName, const HtkReadOptions &options,
                TierBuilder &builder)
{
    const auto fields = splitFields(line);
    if (fields.empty())
        return HtkLine::Blank;
    if (fields.size() == 1 && fields[0] == "///")
        return HtkLine::Alternative;
    const std::string unit = options.unitsPerSecond == 1e7 ? "100 ns units" : "whole time units";
    if (fields.size() < 3)
        throw Error(fileName, lineNo,
                    "expected \"start end label\" with times in " + unit + ", found \"" + std::string(trim(line))
                        + "\"");
    const long long s = integerField(fields[0], fileName, lineNo, "start time");
    const long long e = integerField(fields[1], fileName, lineNo, "end time");
    std::string label(fields[2]);
    if (options.centralPhone) {
        std::string phone;
        if (htsCentralPhone(label, &phone))
            label = phone;
    }
    builder.add(lineNo, double(s) / options.unitsPerSecond, double(e) / options.unitsPerSecond, std::move(label),
                fields[0], fields[1]);
    return HtkLine::Segment;
}

std::string htkLines(const Tier &tier, double unitsPerSecond)
{
    std::string out;
    for (const Interval &iv : tier.intervals) {
        if (iv.label.empty())
            continue;
        checkLabelWritable(iv.label, "an HTK label file");
        if (iv.label.find(' ') != std::string::npos || iv.label == ".")
            throw Error("the label \"" + iv.label
                        + "\" cannot be written to an HTK label file "
                          "(labels there cannot contain spaces or be a single \".\")");
        out += std::to_string(std::llround(iv.start * unitsPerSecond)) + ' '
            + std::to_string(std::llround(iv.end * unitsPerSecond)) + ' ' + iv.label + '\n';
    }
    return out;
}

} // namespace

bool looksLikeTranscript(std::string_view bytes)
{
    std::string text;
    try {
        text = decodeText(bytes, {});
    } catch (const Error &) {
        return false;
    }
    for (std::string_view line : splitLines(text)) {
        const auto fields = splitFields(line);
        if (fields.empty())
            continue;
        long long v = 0;
        if (fields.size() >= 3 && parseInteger(fields[0], &v) && parseInteger(fields[1], &v))
            return false;
    }
    return !trim(text).empty();
}

Tier parseHtkLab(std::string_view bytes, const std::string &fileName, const HtkReadOptions &options)
{
    if (!(options.unitsPerSecond > 0))
        throw Error(fileName, 0, "the time unit must be positive");
    if (looksLikeTranscript(bytes))
        throw Error(fileName, 1,
                    "holds words without times: this is a transcript (as the Montreal Forced "
                    "Aligner reads), not an HTK label file with times");
    const std::string text = decodeText(bytes, fileName);
    TierBuilder builder(fileName, options.tierName);
    int lineNo = 0;
    for (std::string_view line : splitLines(text)) {
        ++lineNo;
        if (htkLine(line, lineNo, fileName, options, builder) == HtkLine::Alternative)
            break;
    }
    if (builder.empty())
        throw Error(fileName, 0, "holds no segments");
    return builder.finish();
}

Tier readHtkLab(const std::filesystem::path &path, const HtkReadOptions &options)
{
    return parseHtkLab(readFileBytes(path), path.string(), options);
}

std::string formatHtkLab(const Tier &tier, double unitsPerSecond)
{
    return htkLines(tier, unitsPerSecond);
}

void writeHtkLab(const std::filesystem::path &path, const Tier &tier, double unitsPerSecond)
{
    writeFileAtomically(path, formatHtkLab(tier, unitsPerSecond));
}

std::vector<MlfEntry> parseHtkMlf(std::string_view bytes, const std::string &fileName, const HtkReadOptions &options)
{
    const std::string text = decodeText(bytes, fileName);
    const auto lines = splitLines(text);
    std::size_t i = 0;
    while (i < lines.size() && trim(lines[i]).empty())
        ++i;
    if (i >= lines.size() || trim(lines[i]) != "#!MLF!#")
        throw Error(fileName, int(i + 1), "a master label file must start with the line #!MLF!#");
    ++i;
    std::vector<MlfEntry> entries;
    while (i < lines.size()) {
        const std::string_view patternLine = trim(lines[i]);
        const int patternLineNo = int(i + 1);
        ++i;
        if (patternLine.empty())
            continue;
        if (patternLine.size() < 2 || patternLine.front() != '"')
            throw Error(fileName, patternLineNo,
                        "expected a quoted file pattern such as \"*/sa1.lab\", found \"" + std::string(patternLine)
                            + "\"");
        const std::size_t close = patternLine.find('"', 1);
        if (close == std::string_view::npos)
            throw Error(fileName, patternLineNo, "the file pattern's closing quote is missing");
        const std::string_view rest = trim(patternLine.substr(close + 1));
        if (rest == "->" || rest.starts_with("->") || rest.starts_with("=>"))
            throw Error(fileName, patternLineNo,
                        "sub-directory references (-> and =>) are not supported; list the labels in the file");
        MlfEntry entry;
        entry.pattern = std::string(patternLine.substr(0, close + 1));
        std::string base(patternLine.substr(1, close - 1));
        if (const std::size_t slash = base.find_last_of("/\\"); slash != std::string::npos)
            base = base.substr(slash + 1);
        if (const std::size_t dot = base.find_last_of('.'); dot != std::string::npos)
            base = base.substr(0, dot);
        entry.name = base;
        TierBuilder builder(fileName, options.tierName);
        bool closed = false;
        bool alternative = false;
        while (i < lines.size()) {
            const std::string_view line = trim(lines[i]);
            const int lineNo = int(i + 1);
            ++i;
            if (line == ".") {
                closed = true;
                break;
            }
            if (!line.empty() && line.front() == '"')
                throw Error(fileName, lineNo,
                            "the labels of " + entry.pattern + " are not closed by a line holding a single \".\"");
            if (alternative)
                continue;
            if (htkLine(line, lineNo, fileName, options, builder) == HtkLine::Alternative)
                alternative = true;
        }
        if (!closed)
            throw Error(fileName, int(lines.size()),
                        "the file ends inside the labels of " + entry.pattern
                            + " (no closing \".\" line; the file is truncated?)");
        if (builder.empty())
            throw Error(fileName, patternLineNo, entry.pattern + " has no labels");
        entry.tier = builder.finish();
        entries.push_back(std::move(entry));
    }
    if (entries.empty())
        throw Error(fileName, 0, "holds no label entries");
    return entries;
}

std::vector<MlfEntry> readHtkMlf(const std::filesystem::path &path, const HtkReadOptions &options)
{
    return parseHtkMlf(readFileBytes(path), path.string(), options);
}

std::string formatHtkMlf(const std::vector<MlfEntry> &entries, double unitsPerSecond)
{
    std::string out = "#!MLF!#\n";
    for (const MlfEntry &e : entries) {
        out += e.pattern.empty() ? "\"*/" + e.name + ".lab\"\n" : e.pattern + "\n";
        out += htkLines(e.tier, unitsPerSecond);
        out += ".\n";
    }
    return out;
}

void writeHtkMlf(const std::filesystem::path &path, const std::vector<MlfEntry> &entries, double unitsPerSecond)
{
    writeFileAtomically(path, formatHtkMlf(entries, unitsPerSecond));
}

// ---------------------------------------------------------------- Festival

Tier parseFestivalSegs(std::string_view bytes, const std::string &fileName, std::string tierName)
{
    const std::string text = decodeText(bytes, fileName);
    const auto lines = splitLines(text);
    std::size_t i = 0;
    // The header (separator, nfields, ...) ends at a line "#". Files without a header are
    // accepted when their first line already looks like a segment.
    bool hasHeader = false;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        if (trim(lines[k]) == "#") {
            hasHeader = true;
            i = k + 1;
            break;
        }
    }
    if (!hasHeader) {
        double d = 0;
        const auto first = lines.empty() ? std::vector<std::string_view>{} : splitFields(lines[0]);
        if (first.empty() || !parseNumber(first[0], &d))
            throw Error(fileName, 1,
                        "not a Festival segment file: no header ending in a line \"#\" and no segment "
                        "\"end_time colour label\" on the first line");
    }
    TierBuilder builder(fileName, std::move(tierName));
    double previousEnd = 0.0;
    std::string previousText = "0";
    for (; i < lines.size(); ++i) {
        const int lineNo = int(i + 1);
        const auto fields = splitFields(lines[i]);
        if (fields.empty())
            continue;
        double end = 0;
        if (!parseNumber(fields[0], &end))
            throw Error(fileName, lineNo, "the end time \"" + std::string(fields[0]) + "\" is not a number");
        if (fields.size() < 3) {
            if (fields.size() == 2)
                throw Error(fileName, lineNo, "expected \"end_time colour label\", found only two fields");
            throw Error(fileName, lineNo, "expected \"end_time colour label\", found only the time");
        }
        double colour = 0;
        if (!parseNumber(fields[1], &colour))
            throw Error(fileName, lineNo, "the colour field \"" + std::string(fields[1]) + "\" is not a number");
        if (end <= previousEnd + Tier::kEpsilon && end <= 0.0) {
            // A zero-length first segment (some tools write "0 100 pau" as a start marker).
            previousText = std::string(fields[0]);
            continue;
        }
        builder.add(lineNo, previousEnd, end, joinFrom(fields, 2), previousText, fields[0]);
        previousEnd = end;
        previousText = std::string(fields[0]);
    }
    if (builder.empty())
        throw Error(fileName, 0, "holds no segments");
    return builder.finish();
}

Tier readFestivalSegs(const std::filesystem::path &path, std::string tierName)
{
    return parseFestivalSegs(readFileBytes(path), path.string(), std::move(tierName));
}

std::string formatFestivalSegs(const Tier &tier)
{
    std::string out = "separator ;\nnfields 1\n#\n";
    // Festival segments are contiguous from 0: a gap or an empty label becomes a pause
    // segment of its own only if it has a label, so empty intervals merge into "pau".
    for (const Interval &iv : tier.intervals) {
        checkLabelWritable(iv.label, "a Festival segment file");
        out += formatNumber(iv.end) + " 100 " + (iv.label.empty() ? std::string("pau") : iv.label) + '\n';
    }
    return out;
}

void writeFestivalSegs(const std::filesystem::path &path, const Tier &tier)
{
    writeFileAtomically(path, formatFestivalSegs(tier));
}

std::vector<std::string> readTranscript(const std::filesystem::path &path)
{
    const std::string text = decodeText(readFileBytes(path), path.string());
    std::vector<std::string> words;
    for (std::string_view line : splitLines(text)) {
        for (std::string_view w : splitFields(line))
            words.emplace_back(w);
    }
    return words;
}

} // namespace dv::io
