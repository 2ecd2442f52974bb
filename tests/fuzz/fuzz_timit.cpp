// Fuzz harness: TIMIT .phn / .wrd files (dv::io::parseTimit), samples at 16 kHz. What
// parses is written back.

#include "dv/io/segmentlabels.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    dvfuzz::refusalIsFine([&] {
        const dv::Tier tier = dv::io::parseTimit(dvfuzz::bytesOf(data, size), "fuzz.phn", 16000, "phones");
        // What parses is written back and reads the same, to the sample.
        const dv::Tier back = dv::io::parseTimit(dv::io::formatTimit(tier, 16000), "back.phn", 16000, "phones");
        dvfuzz::require(dvfuzz::sameTier(tier, back, 0.5 / 16000), "a TIMIT file written back reads the same");
    });
    return 0;
}
