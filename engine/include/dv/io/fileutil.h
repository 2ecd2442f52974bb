#pragma once
// Whole-file reading and safe writing, for anything the engine or its callers write.

#include <filesystem>
#include <string>
#include <string_view>

namespace dv::io {

// The whole file, as bytes. Throws dv::Error naming the path when it cannot be read.
std::string readFileBytes(const std::filesystem::path &path);

// Writes `bytes` to `path` safely: to a temporary file beside it, flushed, then renamed
// over the target, so that a failed or interrupted write leaves the old file intact.
// Throws dv::Error naming the path.
void writeFileAtomically(const std::filesystem::path &path, std::string_view bytes);

} // namespace dv::io
