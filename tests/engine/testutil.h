#pragma once
// Helpers shared by the engine tests: test data paths and scratch folders.

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

#include <unistd.h>

namespace dvtest {

inline std::filesystem::path dataPath(std::string_view relative)
{
    return std::filesystem::path(DV_TEST_DATA_DIR) / relative;
}

// A fresh folder under the system's temp dir, removed with everything in it at scope exit.
class TempDir
{
public:
    TempDir()
    {
        std::random_device rd;
        mPath = std::filesystem::temp_directory_path()
            / ("dvtest-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
        std::filesystem::create_directories(mPath);
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(mPath, ec);
    }
    TempDir(const TempDir &) = delete;
    TempDir &operator=(const TempDir &) = delete;

    const std::filesystem::path &path() const { return mPath; }
    std::filesystem::path operator/(std::string_view name) const { return mPath / name; }

    std::filesystem::path write(std::string_view name, std::string_view bytes) const
    {
        const auto p = mPath / name;
        std::ofstream out(p, std::ios::binary);
        out.write(bytes.data(), std::streamsize(bytes.size()));
        return p;
    }

private:
    std::filesystem::path mPath;
};

} // namespace dvtest
