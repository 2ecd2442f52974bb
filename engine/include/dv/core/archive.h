#pragma once
// One binary archive format for every model the project stores: AAMs now, and HMMs,
// clusterings and rig mappings later. An archive is
//
//     "DVAR" | format u16 | kind (string) | kind version u32 | payload length u64 |
//     payload | CRC-32 of everything before it
//
// and the payload is a sequence of named, typed fields (integers, reals, strings, real
// arrays, matrices with their dimensions). Little-endian throughout.
//
// Reading checks everything before it trusts it: the magic, the format, the kind and its
// version, the length, the checksum (a flipped bit or a truncated blob is refused before
// any field is read), then each field's name and type in order, and the dimensions the
// caller expects. Sizes are checked against the bytes that are left before anything is
// allocated. Every failure is a dv::Error that says what is wrong, in terms of `what`
// (for people: "the appearance model"), never an assertion or undefined behaviour.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dv {

class ArchiveWriter
{
public:
    // `kind` names the model ("aam", "hmm", ...); `version` is that kind's own layout
    // version, bumped whenever its fields change.
    ArchiveWriter(std::string_view kind, std::uint32_t version);

    void integer(std::string_view name, std::int64_t value);
    void real(std::string_view name, double value);
    void string(std::string_view name, std::string_view value);
    void reals(std::string_view name, const std::vector<double> &values);
    void integers(std::string_view name, const std::vector<std::int64_t> &values);
    // Column-major rows x cols values, in double or single precision.
    void matrix(std::string_view name, std::int64_t rows, std::int64_t cols, const double *values);
    void matrix(std::string_view name, std::int64_t rows, std::int64_t cols, const float *values);

    // The finished archive (header, payload and checksum).
    std::string finish() const;

private:
    std::string mKind;
    std::uint32_t mVersion;
    std::string mPayload;
};

class ArchiveReader
{
public:
    // Checks the header, length and checksum. Throws dv::Error when the bytes are not an
    // archive, are truncated or damaged, or hold another kind or a version other than
    // `version` ("built by another version of DV Studio; build it again").
    ArchiveReader(std::string_view bytes, std::string_view kind, std::uint32_t version, std::string what);
    // The same for a reader of several layouts: any version in [oldest, newest] is accepted,
    // and version() says which one the bytes hold, so the caller reads its fields.
    ArchiveReader(std::string_view bytes, std::string_view kind, std::uint32_t oldest, std::uint32_t newest,
                  std::string what);

    // The kind's layout version the bytes were written with.
    std::uint32_t version() const { return mVersion; }

    // Each reads the next field, which must have this name and type. Throws otherwise.
    std::int64_t integer(std::string_view name);
    // An integer within [min, max].
    std::int64_t integer(std::string_view name, std::int64_t min, std::int64_t max);
    double real(std::string_view name); // finite
    std::string string(std::string_view name);
    // `expectedSize` < 0: any size.
    std::vector<double> reals(std::string_view name, std::int64_t expectedSize = -1);
    std::vector<std::int64_t> integers(std::string_view name, std::int64_t expectedSize = -1);

    struct Matrix
    {
        std::int64_t rows = 0;
        std::int64_t cols = 0;
        std::vector<double> values; // column-major
    };
    // `rows` or `cols` < 0: any. Values must be finite.
    Matrix matrix(std::string_view name, std::int64_t rows = -1, std::int64_t cols = -1);

    // The payload bytes not read yet: what the fields still to come can hold at most, for
    // bounding what a caller builds from the fields read so far.
    std::size_t bytesLeft() const { return mPayload.size() - mPos; }

    // Throws unless every field has been read (a longer payload than the reader expects
    // is damage too).
    void finish() const;

    // "<what> is damaged: <detail>", as a dv::Error; for the caller's own consistency checks.
    [[noreturn]] void fail(const std::string &detail) const;

private:
    // Reads a field header; returns its stored type.
    std::uint8_t expectField(std::string_view name, std::uint8_t type);
    void read(void *out, std::size_t n);
    std::uint64_t count(std::size_t elementSize);

    std::string_view mPayload;
    std::size_t mPos = 0;
    std::string mWhat;
    std::uint32_t mVersion = 0;
};

} // namespace dv
