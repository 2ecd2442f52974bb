#include "dv/io/textgrid.h"

#include "dv/core/error.h"
#include "dv/io/textcodec.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dv::io {

namespace {

// Praat's text format is a stream of values (numbers, "strings", <flags>) with optional
// "key =" labels, comments after '!' and "[n]" item numbers. Long and short format differ
// only in those labels, so one tokenizer that skips the known labels reads both.
struct Token
{
    enum Type { Number, String, Flag, End } type = End;
    std::string text; // string contents with "" undoubled, or the raw number / flag
    double number = 0;
    int line = 0;
};

class Tokenizer
{
public:
    Tokenizer(std::string_view text, const std::string &fileName)
        : mText(text)
        , mFile(fileName)
    { }

    // Bytes not read yet.
    std::size_t remaining() const { return mText.size() - mPos; }

    Token next()
    {
        for (;;) {
            skipSpace();
            if (mPos >= mText.size())
                return Token{Token::End, {}, 0, mLine};
            const char c = mText[mPos];
            if (c == '!') {
                skipLine();
            } else if (c == '"') {
                return readString();
            } else if (c == '<') {
                return readFlag();
            } else if (c == '[') {
                skipBracket();
            } else if (c == '=' || c == ':') {
                ++mPos;
            } else if (isNumberStart(c)) {
                return readNumber();
            } else if (isWordChar(c)) {
                readWord();
            } else {
                fail(mLine, std::string("unexpected character '") + c + "'");
            }
        }
    }

    [[noreturn]] void fail(int line, const std::string &message) const { throw Error(mFile, line, message); }
    const std::string &fileName() const { return mFile; }

private:
    static bool isNumberStart(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }
    static bool isWordChar(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '?' || c == '_'; }

    void skipSpace()
    {
        while (mPos < mText.size()) {
            const char c = mText[mPos];
            if (c == '\n')
                ++mLine;
            else if (c != ' ' && c != '\t' && c != '\r')
                break;
            ++mPos;
        }
    }

    void skipLine()
    {
        while (mPos < mText.size() && mText[mPos] != '\n')
            ++mPos;
    }

    void skipBracket()
    {
        const int line = mLine;
        const std::size_t close = mText.find(']', mPos);
        if (close == std::string_view::npos || mText.substr(mPos, close - mPos).find('\n') != std::string_view::npos)
            fail(line, "'[' without a closing ']' on the same line");
        mPos = close + 1;
    }

    Token readString()
    {
        const int startLine = mLine;
        ++mPos; // opening quote
        std::string out;
        for (;;) {
            if (mPos >= mText.size())
                fail(startLine, "text in quotes is not closed before the end of the file (the file is truncated?)");
            const char c = mText[mPos++];
            if (c == '"') {
                if (mPos < mText.size() && mText[mPos] == '"') {
                    out += '"'; // a doubled quote stands for one quote
                    ++mPos;
                    continue;
                }
                break;
            }
            if (c == '\n')
                ++mLine;
            out += c;
        }
        // Labels written on Windows keep "\r\n" inside multi-line text; store '\n'.
        std::string cleaned;
        cleaned.reserve(out.size());
        for (std::size_t i = 0; i < out.size(); ++i) {
            if (out[i] == '\r' && i + 1 < out.size() && out[i + 1] == '\n')
                continue;
            cleaned += out[i];
        }
        return Token{Token::String, std::move(cleaned), 0, startLine};
    }

    Token readFlag()
    {
        const std::size_t close = mText.find('>', mPos);
        if (close == std::string_view::npos)
            fail(mLine, "'<' without a closing '>'");
        Token t{Token::Flag, std::string(mText.substr(mPos, close - mPos + 1)), 0, mLine};
        mPos = close + 1;
        return t;
    }

    Token readNumber()
    {
        const std::size_t start = mPos;
        while (mPos < mText.size()) {
            const char c = mText[mPos];
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '!' || c == '"')
                break;
            ++mPos;
        }
        const std::string_view raw = mText.substr(start, mPos - start);
        double v = 0;
        if (!parseNumber(raw, &v)) {
            std::string hint;
            if (raw.find(',') != std::string_view::npos)
                hint = " (use a point, not a comma, as the decimal separator)";
            fail(mLine, "\"" + std::string(raw) + "\" is not a number" + hint);
        }
        return Token{Token::Number, std::string(raw), v, mLine};
    }

    void readWord()
    {
        const std::size_t start = mPos;
        while (mPos < mText.size() && isWordChar(mText[mPos]))
            ++mPos;
        const std::string_view word = mText.substr(start, mPos - start);
        // The labels Praat writes in the long format and in the file header.
        static constexpr std::array<std::string_view, 16> kLabels{
            "File", "type",      "Object", "class", "xmin",   "xmax", "tiers?", "size",
            "item", "intervals", "points", "text",  "number", "mark", "name",   "tiers"};
        for (std::string_view label : kLabels) {
            if (word == label)
                return;
        }
        fail(mLine,
             "unexpected \"" + std::string(word)
                 + "\" where a number, a text in quotes or a label "
                   "such as \"xmin =\" was expected");
    }

    std::string_view mText;
    std::string mFile;
    std::size_t mPos = 0;
    int mLine = 1;
};

class Parser
{
public:
    Parser(std::string_view text, const std::string &fileName)
        : mTok(text, fileName)
    { }

    TierSet parse()
    {
        const Token fileType = expect(Token::String, "the file type \"ooTextFile\"");
        bool legacyShort = false;
        if (fileType.text == "ooTextFile short") {
            legacyShort = true;
        } else if (fileType.text == "ooBinaryFile") {
            mTok.fail(fileType.line,
                      "binary TextGrid files are not supported; in Praat use "
                      "\"Save as text file\" and import that");
        } else if (fileType.text != "ooTextFile") {
            mTok.fail(fileType.line,
                      "file type is \"" + fileType.text + "\", not \"ooTextFile\": not a Praat text file");
        }
        const Token objectClass = expect(Token::String, "the object class \"TextGrid\"");
        if (objectClass.text != "TextGrid")
            mTok.fail(objectClass.line,
                      "the Praat object in this file is a \"" + objectClass.text + "\", not a \"TextGrid\"");
        (void)legacyShort; // the rest of the legacy short format is the short format

        TierSet set;
        set.xmin = number("the start time of the TextGrid (xmin)");
        set.xmax = number("the end time of the TextGrid (xmax)");
        if (set.xmax < set.xmin)
            mTok.fail(mLast.line,
                      "the TextGrid ends (xmax = " + formatNumber(set.xmax)
                          + ") before it starts (xmin = " + formatNumber(set.xmin) + ")");
        const Token exists = expect(Token::Flag, "<exists> or <absent>");
        if (exists.text == "<absent>")
            return set;
        if (exists.text != "<exists>")
            mTok.fail(exists.line, "expected <exists> or <absent>, found " + exists.text);
        const long long tierCount = count("the number of tiers (size)");
        for (long long i = 0; i < tierCount; ++i)
            set.tiers.push_back(tier(int(i + 1), int(tierCount)));
        const Token extra = mTok.next();
        if (extra.type != Token::End)
            mTok.fail(extra.line,
                      "unexpected data after the last of the " + std::to_string(tierCount)
                          + " tiers the header announced");
        return set;
    }

private:
    Token expect(Token::Type type, const std::string &what)
    {
        Token t = mTok.next();
        if (t.type == Token::End)
            mTok.fail(mLast.line ? mLast.line : 1,
                      "the file ends where " + what + " was expected (the file is truncated)");
        if (t.type != type) {
            const std::string found = t.type == Token::String ? "the text \"" + t.text + "\"" : "\"" + t.text + "\"";
            mTok.fail(t.line, "expected " + what + ", found " + found);
        }
        mLast = t;
        return t;
    }

    double number(const std::string &what) { return expect(Token::Number, what).number; }

    long long count(const std::string &what)
    {
        const Token t = expect(Token::Number, what);
        long long n = 0;
        if (!parseInteger(t.text, &n) || n < 0)
            mTok.fail(t.line, "expected a whole number for " + what + ", found \"" + t.text + "\"");
        return n;
    }

    Tier tier(int index, int total)
    {
        const std::string which = "tier " + std::to_string(index);
        const Token cls = expect(Token::String, "the class of " + which + " (\"IntervalTier\" or \"TextTier\")");
        Tier t;
        if (cls.text == "IntervalTier")
            t.kind = TierKind::Interval;
        else if (cls.text == "TextTier" || cls.text == "PointTier")
            t.kind = TierKind::Point;
        else
            mTok.fail(cls.line, which + " has class \"" + cls.text + "\"; expected \"IntervalTier\" or \"TextTier\"");
        t.name = expect(Token::String, "the name of " + which).text;
        const std::string named = "tier \"" + t.name + "\"";
        t.xmin = number("the start time of " + named);
        t.xmax = number("the end time of " + named);
        const int rangeLine = mLast.line;
        if (t.xmax < t.xmin)
            mTok.fail(rangeLine, named + " ends before it starts");
        const long long n
            = count("the number of " + std::string(t.isInterval() ? "intervals" : "points") + " in " + named);
        (void)total;
        if (t.isInterval())
            readIntervals(t, n, named);
        else
            readPoints(t, n, named);
        return t;
    }

    // Reads the next value of an item, turning an early end of file into a message that
    // says how far the block got.
    Token itemValue(Token::Type type, const std::string &what, long long done, long long total,
                    const std::string &named, const char *items)
    {
        Token t = mTok.next();
        if (t.type == Token::End)
            mTok.fail(mLast.line,
                      named + " ends after " + std::to_string(done) + " of its " + std::to_string(total) + " " + items
                          + " (the file is truncated)");
        if (t.type != type) {
            const std::string found = t.type == Token::String ? "the text \"" + t.text + "\"" : "\"" + t.text + "\"";
            mTok.fail(t.line, "expected " + what + ", found " + found);
        }
        mLast = t;
        return t;
    }

    void readIntervals(Tier &t, long long n, const std::string &named)
    {
        std::vector<Interval> raw;
        // The count comes from the file: reserve no more than the rest of the file can hold
        // (three tokens of at least one byte per interval), so that a damaged count runs
        // into the truncation message below instead of an enormous allocation.
        raw.reserve(std::size_t(std::min<long long>(n, (long long)(mTok.remaining() / 3) + 1)));
        double previousEnd = t.xmin;
        for (long long i = 0; i < n; ++i) {
            const std::string which = "interval " + std::to_string(i + 1) + " of " + named;
            const Token s = itemValue(Token::Number, "the start time of " + which, i, n, named, "intervals");
            const Token e = itemValue(Token::Number, "the end time of " + which, i, n, named, "intervals");
            const Token text = itemValue(Token::String, "the text of " + which, i, n, named, "intervals");
            if (!(e.number > s.number))
                mTok.fail(e.line, which + " ends (" + e.text + ") before or where it starts (" + s.text + ")");
            if (s.number < previousEnd - Tier::kEpsilon) {
                if (i == 0)
                    mTok.fail(s.line,
                              which + " starts (" + s.text + ") before the tier does (" + formatNumber(t.xmin) + ")");
                mTok.fail(s.line,
                          which + " starts at " + s.text + ", before the previous interval ends at "
                              + formatNumber(previousEnd) + ": intervals overlap or are out of order");
            }
            if (e.number > t.xmax + Tier::kEpsilon)
                mTok.fail(e.line, which + " ends (" + e.text + ") after the tier does (" + formatNumber(t.xmax) + ")");
            previousEnd = e.number;
            raw.push_back({s.number, e.number, text.text});
        }
        t.intervals = fillGaps(std::move(raw), t.xmin, t.xmax);
    }

    void readPoints(Tier &t, long long n, const std::string &named)
    {
        double previous = -HUGE_VAL;
        for (long long i = 0; i < n; ++i) {
            const std::string which = "point " + std::to_string(i + 1) + " of " + named;
            const Token time = itemValue(Token::Number, "the time of " + which, i, n, named, "points");
            const Token mark = itemValue(Token::String, "the mark of " + which, i, n, named, "points");
            if (!(time.number > previous))
                mTok.fail(time.line, which + " (at " + time.text + ") is not after the point before it");
            previous = time.number;
            t.points.push_back({time.number, mark.text});
        }
    }

    Tokenizer mTok;
    Token mLast;
};

std::string quoted(const std::string &s)
{
    std::string out = "\"";
    for (char c : s) {
        if (c == '"')
            out += "\"\"";
        else
            out += c;
    }
    out += '"';
    return out;
}

} // namespace

TierSet parseTextGrid(std::string_view bytes, const std::string &fileName)
{
    const std::string text = decodeText(bytes, fileName);
    return Parser(text, fileName).parse();
}

TierSet readTextGrid(const std::filesystem::path &path)
{
    return parseTextGrid(readFileBytes(path), path.string());
}

std::string formatTextGrid(const TierSet &set, const TextGridWriteOptions &options)
{
    std::string o;
    o += "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n";
    const bool longFormat = options.format == TextGridFormat::Long;
    auto num = [](double v) { return formatNumber(v); };
    if (longFormat) {
        o += "xmin = " + num(set.xmin) + " \n";
        o += "xmax = " + num(set.xmax) + " \n";
        if (set.tiers.empty()) {
            o += "tiers? <absent> \n";
        } else {
            o += "tiers? <exists> \n";
            o += "size = " + std::to_string(set.tiers.size()) + " \n";
            o += "item []: \n";
        }
        for (std::size_t i = 0; i < set.tiers.size(); ++i) {
            const Tier &t = set.tiers[i];
            o += "    item [" + std::to_string(i + 1) + "]:\n";
            o += std::string("        class = ") + (t.isInterval() ? "\"IntervalTier\"" : "\"TextTier\"") + " \n";
            o += "        name = " + quoted(t.name) + " \n";
            o += "        xmin = " + num(t.xmin) + " \n";
            o += "        xmax = " + num(t.xmax) + " \n";
            if (t.isInterval()) {
                o += "        intervals: size = " + std::to_string(t.intervals.size()) + " \n";
                for (std::size_t k = 0; k < t.intervals.size(); ++k) {
                    const Interval &iv = t.intervals[k];
                    o += "        intervals [" + std::to_string(k + 1) + "]:\n";
                    o += "            xmin = " + num(iv.start) + " \n";
                    o += "            xmax = " + num(iv.end) + " \n";
                    o += "            text = " + quoted(iv.label) + " \n";
                }
            } else {
                o += "        points: size = " + std::to_string(t.points.size()) + " \n";
                for (std::size_t k = 0; k < t.points.size(); ++k) {
                    const Point &p = t.points[k];
                    o += "        points [" + std::to_string(k + 1) + "]:\n";
                    o += "            number = " + num(p.time) + " \n";
                    o += "            mark = " + quoted(p.mark) + " \n";
                }
            }
        }
    } else {
        o += num(set.xmin) + "\n" + num(set.xmax) + "\n";
        if (set.tiers.empty()) {
            o += "<absent>\n";
        } else {
            o += "<exists>\n" + std::to_string(set.tiers.size()) + "\n";
        }
        for (const Tier &t : set.tiers) {
            o += t.isInterval() ? "\"IntervalTier\"\n" : "\"TextTier\"\n";
            o += quoted(t.name) + "\n" + num(t.xmin) + "\n" + num(t.xmax) + "\n";
            if (t.isInterval()) {
                o += std::to_string(t.intervals.size()) + "\n";
                for (const Interval &iv : t.intervals)
                    o += num(iv.start) + "\n" + num(iv.end) + "\n" + quoted(iv.label) + "\n";
            } else {
                o += std::to_string(t.points.size()) + "\n";
                for (const Point &p : t.points)
                    o += num(p.time) + "\n" + quoted(p.mark) + "\n";
            }
        }
    }
    switch (options.encoding) {
    case TextGridEncoding::Utf8:
        return o;
    case TextGridEncoding::Utf16BE:
        return encodeText(o, Encoding::Utf16BE);
    case TextGridEncoding::Utf16LE:
        return encodeText(o, Encoding::Utf16LE);
    }
    return o;
}

void writeTextGrid(const std::filesystem::path &path, const TierSet &tiers, const TextGridWriteOptions &options)
{
    writeFileAtomically(path, formatTextGrid(tiers, options));
}

} // namespace dv::io
