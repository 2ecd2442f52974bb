#pragma once
// Text decoding and number formatting shared by the label readers and writers.

#include "dv/io/fileutil.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dv::io {

enum class Encoding { Utf8, Utf8Bom, Utf16LE, Utf16BE };


// Decodes file bytes to UTF-8: a UTF-8 or UTF-16 (LE/BE) byte-order mark is honoured;
// without one the bytes must be valid UTF-8. A NUL byte in the first bytes without a BOM is
// taken as BOM-less UTF-16 and refused with advice. Errors name `fileName` and the line of
// the first bad byte.
std::string decodeText(std::string_view bytes, const std::string &fileName, Encoding *detected = nullptr);

// UTF-8 to the given encoding (with BOM for Utf8Bom and UTF-16).
std::string encodeText(std::string_view utf8, Encoding encoding);

// Shortest decimal text that reads back as exactly `value` ("0.1", "1.358685", "2e-05").
std::string formatNumber(double value);

// Parses a whole token as a decimal number (sign, digits, point, exponent). Returns false
// for anything else, including "1.2.3", "0,5", "nan", "inf" and "" .
bool parseNumber(std::string_view token, double *value);
bool parseInteger(std::string_view token, long long *value);

// 1-based line number of byte offset `offset` in `text` (counts '\n').
int lineOfOffset(std::string_view text, std::size_t offset);

// Splits into lines, dropping a trailing '\r' from each (CRLF files).
std::vector<std::string_view> splitLines(std::string_view text);

// Whitespace-separated fields of a line.
std::vector<std::string_view> splitFields(std::string_view line);

std::string_view trim(std::string_view s);

} // namespace dv::io
