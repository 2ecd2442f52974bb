// Fuzz harness: TIMIT .phn / .wrd files (dv::io::parseTimit), samples at 16 kHz. What
// parses is written back.

#include "dv/io/segmentlabels.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    dvfuzz::refusalIsFine([&] {
        const dv::Tier tier = dv::io::parseTimit(dvfuzz::bytesOf(data, size), "fuzz.phn", 16000, "phones");
        (void)dv::io::formatTimit(tier, 16000);
    });
    return 0;
}
