#pragma once
// For harnesses that fuzz what lies behind a model archive's checksum (dv/core/archive.h):
// the input with its payload length set to what it holds and its CRC-32 recomputed, so
// that mutations reach the fields instead of being refused at the checksum. The layout:
//
//     "DVAR" | format u16 | kind size u16 | kind | kind version u32 | payload length u64 |
//     payload | CRC-32 (zlib's) of everything before it
//
// little-endian. An input too short for that header, or not starting with "DVAR", is
// returned unchanged. Link ZLIB::ZLIB.

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <string>

namespace dvfuzz {

// The input with a consistent payload length and checksum, where it has a header.
inline std::string repairedArchive(const std::uint8_t *data, std::size_t size)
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


} // namespace dvfuzz
