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
#include "fuzzutil.h"

#include <zlib.h>

#include <cstring>
#include <string>

namespace {

// The input with a consistent payload length and checksum, where it has a header.
std::string repaired(const std::uint8_t *data, std::size_t size)
{
    std::string b(reinterpret_cast<const char *>(data), size);
    constexpr std::size_t kindSizeAt = 4 + 2;
    if (b.size() < kindSizeAt + 2 || b.compare(0, 4, "DVAR") != 0)
        return b;
    std::uint16_t kindSize = 0;
    std::memcpy(&kindSize, b.data() + kindSizeAt, sizeof kindSize);
    const std::size_t lengthAt = kindSizeAt + 2 + kindSize + 4;
    const std::size_t payloadAt = lengthAt + 8;
    if (b.size() < payloadAt + 4)
        return b;
    const std::uint64_t payload = b.size() - payloadAt - 4;
    std::memcpy(b.data() + lengthAt, &payload, sizeof payload);
    const uLong c = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef *>(b.data()), uInt(b.size() - 4));
    const auto stored = std::uint32_t(c);
    std::memcpy(b.data() + b.size() - 4, &stored, sizeof stored);
    return b;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string bytes = repaired(data, size);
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
