// Fuzz harness: HTK master label files (dv::io::parseHtkMlf), with and without HTS
// central-phone reduction. What parses is written back.

#include "dv/io/segmentlabels.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace dv::io;
    const std::string_view bytes = dvfuzz::bytesOf(data, size);
    for (bool central : {false, true}) {
        dvfuzz::refusalIsFine([&] {
            HtkReadOptions options;
            options.centralPhone = central;
            const auto entries = parseHtkMlf(bytes, "fuzz.mlf", options);
            // Written back (phones already reduced) and read without reduction: the same
            // files, labels and times, to HTK's 100 ns unit.
            HtkReadOptions plain;
            plain.centralPhone = false;
            const auto back = parseHtkMlf(formatHtkMlf(entries), "back.mlf", plain);
            dvfuzz::require(back.size() == entries.size(), "an MLF written back has the same files");
            for (std::size_t i = 0; i < entries.size(); ++i)
                dvfuzz::require(back[i].pattern == entries[i].pattern && dvfuzz::sameTier(entries[i].tier, back[i].tier, 1e-7),
                                "an MLF written back reads the same");
        });
    }
    return 0;
}
