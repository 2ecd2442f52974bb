// Fuzz harness: HTK label files (dv::io::parseHtkLab), plain and with HTS full-context
// labels reduced to their central phone (what readLabelFile does for .lab), plus the
// transcript sniffing the importer applies to .lab files.

#include "dv/io/segmentlabels.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace dv::io;
    const std::string_view bytes = dvfuzz::bytesOf(data, size);
    (void)looksLikeTranscript(bytes);
    for (bool central : {false, true}) {
        dvfuzz::refusalIsFine([&] {
            HtkReadOptions options;
            options.centralPhone = central;
            const dv::Tier tier = parseHtkLab(bytes, "fuzz.lab", options);
            (void)formatHtkLab(tier);
        });
    }
    return 0;
}
