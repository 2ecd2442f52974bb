// Fuzz harness: Praat TextGrids (dv::io::parseTextGrid), long and short formats, UTF-8 and
// UTF-16. What parses is written back in every format, which must not fail either.

#include "dv/io/textgrid.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace dv::io;
    dvfuzz::refusalIsFine([&] {
        const dv::TierSet tiers = parseTextGrid(dvfuzz::bytesOf(data, size), "fuzz.TextGrid");
        for (TextGridFormat format : {TextGridFormat::Long, TextGridFormat::Short})
            for (TextGridEncoding encoding : {TextGridEncoding::Utf8, TextGridEncoding::Utf16LE})
                (void)formatTextGrid(tiers, {format, encoding});
    });
    return 0;
}
