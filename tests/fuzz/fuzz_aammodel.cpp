// Fuzz harness: the appearance model blob a project stores (dv::aam::AamModel::deserialize,
// the public call, whatever the archive behind it). A model that loads is described and
// stored again.

#include "dv/aam/aammodel.h"
#include "dv/core/archive.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    dvfuzz::refusalIsFine([&] {
        const std::string_view bytes = dvfuzz::bytesOf(data, size);
        const dv::aam::AamModel model = dv::aam::AamModel::deserialize(bytes);
        (void)model.summary();
        // The archive is canonical: a model that loads stores again to the same bytes; one of
        // an older layout (version 1: no jaw rim) stores in the current one, which loads and
        // stores again to the same bytes.
        const std::string again = model.serialize();
        if (again != bytes) {
            const dv::ArchiveReader header(bytes, "aam", 1, 2, "the model");
            dvfuzz::require(header.version() < 2, "a model that loads serialises to the bytes it came from");
            dvfuzz::require(dv::aam::AamModel::deserialize(again).serialize() == again,
                            "an older model, stored again, loads and stores to the same bytes");
        }
    });
    return 0;
}
