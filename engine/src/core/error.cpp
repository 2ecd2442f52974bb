#include "dv/core/error.h"

namespace dv {

namespace {

std::string located(const std::string &file, int line, const std::string &message)
{
    if (file.empty())
        return message;
    if (line <= 0)
        return file + ": " + message;
    return file + ":" + std::to_string(line) + ": " + message;
}

} // namespace

Error::Error(const std::string &message)
    : std::runtime_error(message)
    , mMessage(message)
{ }

Error::Error(std::string file, int line, const std::string &message)
    : std::runtime_error(located(file, line, message))
    , mFile(std::move(file))
    , mLine(line)
    , mMessage(message)
{ }

} // namespace dv
