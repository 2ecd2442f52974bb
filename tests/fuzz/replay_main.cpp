// The replay driver for fuzz harnesses built without libFuzzer (DV_FUZZ_ENGINE=replay):
//   fuzz_<name> <file or folder>...
// runs every regular file given, and every regular file inside the folders given (not
// recursively, in name order), once through LLVMFuzzerTestOneInput. A folder that does not
// exist is skipped, so a harness without regressions yet needs no special case.
//
// Exit status 0 when all inputs ran. A crash or sanitizer report ends the process as it
// would under libFuzzer; an exception escaping the harness (which lets only dv::Error
// through as the expected answer) is reported with the input's name and fails the run.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace {

std::vector<std::filesystem::path> inputsOf(const std::filesystem::path &arg)
{
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_regular_file(arg, ec)) {
        files.push_back(arg);
    } else if (std::filesystem::is_directory(arg, ec)) {
        for (const auto &entry : std::filesystem::directory_iterator(arg, ec))
            if (entry.is_regular_file(ec))
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
    } else {
        std::printf("replay: %s does not exist; skipped\n", arg.string().c_str());
    }
    return files;
}

} // namespace

int main(int argc, char **argv)
{
    int ran = 0;
    for (int i = 1; i < argc; ++i) {
        for (const auto &file : inputsOf(argv[i])) {
            std::ifstream in(file, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            if (!in && !in.eof()) {
                std::fprintf(stderr, "replay: cannot read %s\n", file.string().c_str());
                return 2;
            }
            // Printed before the run, so the input that crashes is the last one named.
            std::printf("replay: %s (%zu bytes)\n", file.string().c_str(), bytes.size());
            std::fflush(stdout);
            try {
                // A copy of exactly the input's size, so ASan sees any read past its end.
                std::vector<std::uint8_t> copy(bytes.begin(), bytes.end());
                LLVMFuzzerTestOneInput(copy.data(), copy.size());
            } catch (const std::exception &e) {
                std::fprintf(stderr, "replay: FINDING: %s: uncaught exception: %s\n", file.string().c_str(), e.what());
                return 1;
            } catch (...) {
                std::fprintf(stderr, "replay: FINDING: %s: uncaught exception of unknown type\n", file.string().c_str());
                return 1;
            }
            ++ran;
        }
    }
    std::printf("replay: %d inputs ran cleanly\n", ran);
    if (ran == 0) {
        std::fprintf(stderr, "replay: no inputs found\n");
        return 2;
    }
    return 0;
}
