// Fuzz harness: the appearance model blob a project stores (dv::aam::AamModel::deserialize,
// the public call, whatever the archive behind it). A model that loads is described and
// stored again.

#include "dv/aam/aammodel.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    dvfuzz::refusalIsFine([&] {
        const dv::aam::AamModel model = dv::aam::AamModel::deserialize(dvfuzz::bytesOf(data, size));
        (void)model.summary();
        (void)model.serialize();
    });
    return 0;
}
