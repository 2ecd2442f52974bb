// Fuzz harness: Festival segment files (dv::io::parseFestivalSegs). What parses is
// written back.

#include "dv/io/segmentlabels.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    dvfuzz::refusalIsFine([&] {
        const dv::Tier tier = dv::io::parseFestivalSegs(dvfuzz::bytesOf(data, size), "fuzz.segs", "phones");
        (void)dv::io::formatFestivalSegs(tier);
    });
    return 0;
}
