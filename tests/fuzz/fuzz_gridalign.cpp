// Fuzz harness: GRID corpus .align files, read as readLabelFile reads them: HTK-style
// lines in units of 1/25000 s, one "words" tier. What parses is written back.

#include "dv/io/segmentlabels.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace dv::io;
    dvfuzz::refusalIsFine([&] {
        HtkReadOptions options;
        options.unitsPerSecond = 25000;
        options.tierName = "words";
        const dv::Tier tier = parseHtkLab(dvfuzz::bytesOf(data, size), "fuzz.align", options);
        // What parses is written back and reads the same, to the 25 kHz unit.
        const dv::Tier back = parseHtkLab(formatHtkLab(tier, 25000), "back.align", options);
        dvfuzz::require(dvfuzz::sameTier(tier, back, 0.5 / 25000), "a GRID align file written back reads the same");
    });
    return 0;
}
