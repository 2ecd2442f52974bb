#pragma once
// dv::Error: the one exception type the engine throws for problems a user can act on
// (a malformed file, a missing video, a project locked by another process).
//
// Errors that come from a file carry the file and, where known, the 1-based line, so that
// what() reads like a compiler diagnostic: "phones.TextGrid:12: expected a number ...".
// Programming errors (broken invariants) are not dv::Error; they are assertions.

#include <stdexcept>
#include <string>

namespace dv {

class Error : public std::runtime_error
{
public:
    explicit Error(const std::string &message);
    Error(std::string file, int line, const std::string &message);

    // The file the problem is in, or empty.
    const std::string &file() const noexcept { return mFile; }
    // 1-based line in file(), or 0 when the problem is not tied to a line.
    int line() const noexcept { return mLine; }
    // The message without the "file:line: " prefix.
    const std::string &message() const noexcept { return mMessage; }

private:
    std::string mFile;
    int mLine = 0;
    std::string mMessage;
};

} // namespace dv
