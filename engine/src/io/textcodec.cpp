#include "dv/io/textcodec.h"

#include "dv/core/error.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace dv::io {

std::string readFileBytes(const std::filesystem::path &path)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(path.string(), 0, "no such file");
    if (std::filesystem::is_directory(path, ec))
        throw Error(path.string(), 0, "is a folder, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path.string(), 0, std::string("cannot be opened: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad())
        throw Error(path.string(), 0, "read error");
    return ss.str();
}

void writeFileAtomically(const std::filesystem::path &path, std::string_view bytes)
{
    const std::filesystem::path tmp = path.string() + ".tmp-dvwrite";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw Error(path.string(), 0, std::string("cannot be written: ") + std::strerror(errno));
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            const std::string reason = std::strerror(errno);
            ::close(fd);
            ::unlink(tmp.c_str());
            throw Error(path.string(), 0, "cannot be written: " + reason);
        }
        done += std::size_t(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(tmp.c_str());
        throw Error(path.string(), 0, "cannot be written: " + reason);
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(tmp.c_str());
        throw Error(path.string(), 0, "cannot be replaced: " + reason);
    }
}

namespace {

void appendUtf8(std::string &out, char32_t cp)
{
    if (cp < 0x80) {
        out += char(cp);
    } else if (cp < 0x800) {
        out += char(0xC0 | (cp >> 6));
        out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += char(0xE0 | (cp >> 12));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    } else {
        out += char(0xF0 | (cp >> 18));
        out += char(0x80 | ((cp >> 12) & 0x3F));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    }
}

std::string decodeUtf16(std::string_view bytes, bool bigEndian, const std::string &fileName)
{
    if (bytes.size() % 2 != 0)
        throw Error(fileName, 0, "UTF-16 text with an odd number of bytes (the file is truncated)");
    std::string out;
    out.reserve(bytes.size() / 2);
    int line = 1;
    auto unit = [&](std::size_t i) {
        const auto a = static_cast<unsigned char>(bytes[i]);
        const auto b = static_cast<unsigned char>(bytes[i + 1]);
        return bigEndian ? char16_t((a << 8) | b) : char16_t((b << 8) | a);
    };
    for (std::size_t i = 0; i < bytes.size(); i += 2) {
        const char16_t u = unit(i);
        if (u >= 0xD800 && u <= 0xDBFF) {
            if (i + 2 >= bytes.size())
                throw Error(fileName, line, "UTF-16 text ends inside a surrogate pair (the file is truncated)");
            const char16_t low = unit(i + 2);
            if (low < 0xDC00 || low > 0xDFFF)
                throw Error(fileName, line, "invalid UTF-16: a high surrogate without its low half");
            appendUtf8(out, 0x10000 + ((char32_t(u) - 0xD800) << 10) + (char32_t(low) - 0xDC00));
            i += 2;
        } else if (u >= 0xDC00 && u <= 0xDFFF) {
            throw Error(fileName, line, "invalid UTF-16: a low surrogate without its high half");
        } else {
            if (u == u'\n')
                ++line;
            appendUtf8(out, u);
        }
    }
    return out;
}

// Returns the offset of the first byte that is not part of valid UTF-8, or npos.
std::size_t firstInvalidUtf8(std::string_view s)
{
    std::size_t i = 0;
    const std::size_t n = s.size();
    while (i < n) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            ++i;
            continue;
        }
        int len = 0;
        char32_t min = 0;
        if ((c & 0xE0) == 0xC0) {
            len = 2;
            min = 0x80;
        } else if ((c & 0xF0) == 0xE0) {
            len = 3;
            min = 0x800;
        } else if ((c & 0xF8) == 0xF0) {
            len = 4;
            min = 0x10000;
        } else {
            return i;
        }
        if (i + std::size_t(len) > n)
            return i;
        char32_t cp = c & (0x7F >> len);
        for (int k = 1; k < len; ++k) {
            const auto cc = static_cast<unsigned char>(s[i + std::size_t(k)]);
            if ((cc & 0xC0) != 0x80)
                return i;
            cp = (cp << 6) | (cc & 0x3F);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
            return i;
        i += std::size_t(len);
    }
    return std::string_view::npos;
}

} // namespace

std::string decodeText(std::string_view bytes, const std::string &fileName, Encoding *detected)
{
    auto set = [detected](Encoding e) {
        if (detected)
            *detected = e;
    };
    if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xFE
        && static_cast<unsigned char>(bytes[1]) == 0xFF) {
        set(Encoding::Utf16BE);
        return decodeUtf16(bytes.substr(2), true, fileName);
    }
    if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xFF
        && static_cast<unsigned char>(bytes[1]) == 0xFE) {
        set(Encoding::Utf16LE);
        return decodeUtf16(bytes.substr(2), false, fileName);
    }
    Encoding enc = Encoding::Utf8;
    if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF") {
        bytes.remove_prefix(3);
        enc = Encoding::Utf8Bom;
    }
    const std::size_t nul = bytes.substr(0, 512).find('\0');
    if (nul != std::string_view::npos)
        throw Error(fileName, lineOfOffset(bytes, nul),
                    "contains NUL bytes: this looks like UTF-16 text without a byte-order mark "
                    "or a binary file; save it as UTF-8 or as UTF-16 with a byte-order mark");
    const std::size_t bad = firstInvalidUtf8(bytes);
    if (bad != std::string_view::npos) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(bytes[bad]));
        throw Error(fileName, lineOfOffset(bytes, bad),
                    std::string("is not valid UTF-8 (byte ") + hex
                        + "); re-save the file as UTF-8, or as UTF-16 with a byte-order mark");
    }
    set(enc);
    return std::string(bytes);
}

std::string encodeText(std::string_view utf8, Encoding encoding)
{
    if (encoding == Encoding::Utf8)
        return std::string(utf8);
    if (encoding == Encoding::Utf8Bom)
        return "\xEF\xBB\xBF" + std::string(utf8);
    const bool be = encoding == Encoding::Utf16BE;
    std::string out;
    out.reserve(utf8.size() * 2 + 2);
    auto put = [&](char16_t u) {
        if (be) {
            out += char(u >> 8);
            out += char(u & 0xFF);
        } else {
            out += char(u & 0xFF);
            out += char(u >> 8);
        }
    };
    put(0xFEFF);
    for (std::size_t i = 0; i < utf8.size();) {
        const auto c = static_cast<unsigned char>(utf8[i]);
        char32_t cp;
        int len;
        if (c < 0x80) {
            cp = c;
            len = 1;
        } else if ((c & 0xE0) == 0xC0) {
            cp = c & 0x1F;
            len = 2;
        } else if ((c & 0xF0) == 0xE0) {
            cp = c & 0x0F;
            len = 3;
        } else {
            cp = c & 0x07;
            len = 4;
        }
        for (int k = 1; k < len && i + std::size_t(k) < utf8.size(); ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + std::size_t(k)]) & 0x3F);
        i += std::size_t(len);
        if (cp >= 0x10000) {
            cp -= 0x10000;
            put(char16_t(0xD800 + (cp >> 10)));
            put(char16_t(0xDC00 + (cp & 0x3FF)));
        } else {
            put(char16_t(cp));
        }
    }
    return out;
}

std::string formatNumber(double value)
{
    if (value == 0.0)
        return "0"; // also for -0.0
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, res.ptr);
}

bool parseNumber(std::string_view token, double *value)
{
    if (token.empty())
        return false;
    // from_chars rejects a leading '+', which some writers emit.
    if (token.front() == '+')
        token.remove_prefix(1);
    // Only plain decimal syntax: digits, one point, optional exponent.
    for (char c : token) {
        if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == 'e' || c == 'E' || c == '+'))
            return false;
    }
    double v = 0;
    const auto res = std::from_chars(token.data(), token.data() + token.size(), v);
    if (res.ec != std::errc() || res.ptr != token.data() + token.size() || !std::isfinite(v))
        return false;
    *value = v;
    return true;
}

bool parseInteger(std::string_view token, long long *value)
{
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    long long v = 0;
    const auto res = std::from_chars(token.data(), token.data() + token.size(), v);
    if (token.empty() || res.ec != std::errc() || res.ptr != token.data() + token.size())
        return false;
    *value = v;
    return true;
}

int lineOfOffset(std::string_view text, std::size_t offset)
{
    offset = std::min(offset, text.size());
    int line = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n')
            ++line;
    }
    return line;
}

std::vector<std::string_view> splitLines(std::string_view text)
{
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        lines.push_back(line);
        if (end == text.size())
            break;
        start = end + 1;
    }
    // A final newline does not start another line.
    if (!lines.empty() && lines.back().empty() && !text.empty() && text.back() == '\n')
        lines.pop_back();
    return lines;
}

std::vector<std::string_view> splitFields(std::string_view line)
{
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t')
            ++i;
        if (i > start)
            fields.push_back(line.substr(start, i - start));
    }
    return fields;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

} // namespace dv::io
