// Fuzz harness: the fields of the appearance model archive, behind its checksum.
//
// fuzz_aammodel feeds the bytes to dv::aam::AamModel::deserialize as they are, so the
// archive's CRC-32 (dv/core/archive.h) refuses almost every mutation before a field is
// read. This one repairs the header first: the payload length is set to what the input
// holds and the checksum is recomputed, so mutations reach the field reader, the
// dimension checks of AamModel::deserialize and the model derived from what they let
// through. The archive layout (dv/core/archive.h, engine/src/core/archive.cpp):
//
//     "DVAR" | format u16 | kind size u16 | kind | kind version u32 | payload length u64 |
//     payload | CRC-32 (zlib's) of everything before it
//
// little-endian. An input too short to hold that header, or not starting with "DVAR", is
// passed on unchanged (the header checks fuzz_aammodel covers). The seeds are the same
// models as fuzz_aammodel's (corpus/aammodel/, see CMakeLists.txt).

#include "dv/aam/aammodel.h"
#include "archiverepair.h"
#include "fuzzutil.h"


extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string bytes = dvfuzz::repairedArchive(data, size);
    dvfuzz::refusalIsFine([&] {
        const dv::aam::AamModel model = dv::aam::AamModel::deserialize(bytes);
        (void)model.summary();
        // The reader takes a matrix in double or single precision whatever the writer uses
        // for it (archive.h), so a mutated type byte can make bytes that load but are not
        // what the writer makes; what it writes must load and store again unchanged.
        const std::string stored = model.serialize();
        if (stored != bytes)
            dvfuzz::require(dv::aam::AamModel::deserialize(stored).serialize() == stored,
                            "a model that loads stores again to bytes that load and store unchanged");
    });
    return 0;
}
