// Fuzz harness: the appearance model blob a project stores (dv::aam::AamModel::deserialize,
// the public call, whatever the archive behind it). A model that loads is described and
// stored again.

#include "dv/aam/aammodel.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    dvfuzz::refusalIsFine([&] {
        const std::string_view bytes = dvfuzz::bytesOf(data, size);
        const dv::aam::AamModel model = dv::aam::AamModel::deserialize(bytes);
        (void)model.summary();
        // The archive is canonical: a model that loads stores again to the same bytes.
        dvfuzz::require(model.serialize() == bytes, "a model that loads serialises to the bytes it came from");
    });
    return 0;
}
