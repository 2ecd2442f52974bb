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
            (void)formatHtkMlf(entries);
        });
    }
    return 0;
}
