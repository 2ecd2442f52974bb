#pragma once
// Conversions between the engine's UTF-8 std::string / std::filesystem::path and Qt's
// QString, in one place so that no code guesses at encodings.

#include <QString>

#include <filesystem>
#include <string>
#include <string_view>

namespace dv {

inline QString toQString(std::string_view utf8)
{
    return QString::fromUtf8(utf8.data(), qsizetype(utf8.size()));
}

inline QString toQString(const char *utf8)
{
    return QString::fromUtf8(utf8);
}

inline QString toQString(const std::string &utf8)
{
    return QString::fromUtf8(utf8.data(), qsizetype(utf8.size()));
}

inline QString toQString(const std::filesystem::path &path)
{
    return QString::fromStdString(path.string());
}

inline std::string toStdString(const QString &s)
{
    return s.toStdString();
}

inline std::filesystem::path toPath(const QString &s)
{
    return std::filesystem::path(s.toStdString());
}

} // namespace dv
