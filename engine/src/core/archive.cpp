#include "dv/core/archive.h"

#include "dv/core/error.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace dv {

namespace {

static_assert(std::endian::native == std::endian::little, "archives are written little-endian as they are in memory");

constexpr char kMagic[4] = {'D', 'V', 'A', 'R'};
constexpr std::uint16_t kFormat = 1;

enum FieldType : std::uint8_t { Integer = 1, Real = 2, String = 3, Reals = 4, Integers = 5, MatrixF64 = 6, MatrixF32 = 7 };

const char *typeName(std::uint8_t t)
{
    switch (t) {
    case Integer:
        return "an integer";
    case Real:
        return "a number";
    case String:
        return "a string";
    case Reals:
        return "a list of numbers";
    case Integers:
        return "a list of integers";
    case MatrixF64:
    case MatrixF32:
        return "a matrix";
    }
    return "an unknown type";
}

template<typename T>
void put(std::string &out, T v)
{
    out.append(reinterpret_cast<const char *>(&v), sizeof v);
}

void putName(std::string &out, std::string_view name, std::uint8_t type)
{
    put(out, type);
    put(out, std::uint16_t(name.size()));
    out.append(name);
}

std::uint32_t crc(std::string_view bytes)
{
    uLong c = crc32(0L, Z_NULL, 0);
    // zlib takes at most uInt bytes per call.
    for (std::size_t pos = 0; pos < bytes.size();) {
        const std::size_t n = std::min<std::size_t>(bytes.size() - pos, 1u << 30);
        c = crc32(c, reinterpret_cast<const Bytef *>(bytes.data() + pos), uInt(n));
        pos += n;
    }
    return std::uint32_t(c);
}

// A stored field name for an error message: damaged bytes are not printed as they are.
std::string quotedName(std::string_view stored)
{
    const bool printable = std::all_of(stored.begin(), stored.end(), [](char c) { return c >= 0x20 && c < 0x7f; });
    if (!printable || stored.size() > 64)
        return "a damaged field name (" + std::to_string(stored.size()) + " bytes)";
    return "\"" + std::string(stored) + "\"";
}

} // namespace

ArchiveWriter::ArchiveWriter(std::string_view kind, std::uint32_t version)
    : mKind(kind)
    , mVersion(version)
{ }

void ArchiveWriter::integer(std::string_view name, std::int64_t value)
{
    putName(mPayload, name, Integer);
    put(mPayload, value);
}

void ArchiveWriter::real(std::string_view name, double value)
{
    putName(mPayload, name, Real);
    put(mPayload, value);
}

void ArchiveWriter::string(std::string_view name, std::string_view value)
{
    putName(mPayload, name, String);
    put(mPayload, std::uint64_t(value.size()));
    mPayload.append(value);
}

void ArchiveWriter::reals(std::string_view name, const std::vector<double> &values)
{
    putName(mPayload, name, Reals);
    put(mPayload, std::uint64_t(values.size()));
    mPayload.append(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(double));
}

void ArchiveWriter::integers(std::string_view name, const std::vector<std::int64_t> &values)
{
    putName(mPayload, name, Integers);
    put(mPayload, std::uint64_t(values.size()));
    mPayload.append(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(std::int64_t));
}

void ArchiveWriter::matrix(std::string_view name, std::int64_t rows, std::int64_t cols, const double *values)
{
    putName(mPayload, name, MatrixF64);
    put(mPayload, rows);
    put(mPayload, cols);
    mPayload.append(reinterpret_cast<const char *>(values), std::size_t(rows * cols) * sizeof(double));
}

void ArchiveWriter::matrix(std::string_view name, std::int64_t rows, std::int64_t cols, const float *values)
{
    putName(mPayload, name, MatrixF32);
    put(mPayload, rows);
    put(mPayload, cols);
    mPayload.append(reinterpret_cast<const char *>(values), std::size_t(rows * cols) * sizeof(float));
}

std::string ArchiveWriter::finish() const
{
    std::string out(kMagic, sizeof kMagic);
    put(out, kFormat);
    put(out, std::uint16_t(mKind.size()));
    out.append(mKind);
    put(out, mVersion);
    put(out, std::uint64_t(mPayload.size()));
    out.append(mPayload);
    put(out, crc(out));
    return out;
}

ArchiveReader::ArchiveReader(std::string_view bytes, std::string_view kind, std::uint32_t version, std::string what)
    : ArchiveReader(bytes, kind, version, version, std::move(what))
{ }

ArchiveReader::ArchiveReader(std::string_view bytes, std::string_view kind, std::uint32_t oldest, std::uint32_t newest,
                             std::string what)
    : mWhat(std::move(what))
{
    std::size_t pos = 0;
    auto take = [&](void *out, std::size_t n) {
        if (bytes.size() - pos < n)
            fail("it is truncated (" + std::to_string(bytes.size()) + " bytes)");
        std::memcpy(out, bytes.data() + pos, n);
        pos += n;
    };
    char magic[4];
    if (bytes.size() < sizeof magic || std::memcmp(bytes.data(), kMagic, sizeof magic) != 0)
        throw Error(mWhat + " is not a DV Studio model archive");
    take(magic, sizeof magic);
    std::uint16_t format = 0, kindSize = 0;
    take(&format, sizeof format);
    if (format != kFormat)
        throw Error(mWhat + " uses archive format " + std::to_string(format) + "; this DV Studio reads format "
                    + std::to_string(kFormat) + "; build it again");
    take(&kindSize, sizeof kindSize);
    std::string storedKind(kindSize, '\0');
    take(storedKind.data(), kindSize);
    std::uint32_t storedVersion = 0;
    take(&storedVersion, sizeof storedVersion);
    std::uint64_t payload = 0;
    take(&payload, sizeof payload);
    if (payload > bytes.size() - pos || bytes.size() - pos - payload != sizeof(std::uint32_t))
        fail("it is truncated or has bytes after its end (" + std::to_string(bytes.size()) + " bytes, the header says "
             + std::to_string(pos + payload + 4) + ")");
    std::uint32_t stored = 0;
    std::memcpy(&stored, bytes.data() + pos + payload, sizeof stored);
    if (crc(bytes.substr(0, pos + payload)) != stored)
        fail("its checksum does not match its contents");
    // Only now that the bytes are known to be what was written does the kind count.
    if (storedKind != kind)
        throw Error(mWhat + " holds a \"" + storedKind + "\" model, not \"" + std::string(kind) + "\"");
    if (storedVersion < oldest || storedVersion > newest)
        throw Error(
            mWhat + " was built by another version of DV Studio (layout " + std::to_string(storedVersion)
            + ", this one reads "
            + (oldest == newest ? std::to_string(newest) : std::to_string(oldest) + " to " + std::to_string(newest))
            + "); build it again");
    mVersion = storedVersion;
    mPayload = bytes.substr(pos, payload);
}

void ArchiveReader::fail(const std::string &detail) const
{
    throw Error(mWhat + " is damaged: " + detail);
}

void ArchiveReader::read(void *out, std::size_t n)
{
    if (mPayload.size() - mPos < n)
        fail("a field runs past the end");
    if (n == 0)
        return; // `out` may be an empty vector's data(), null: memcpy must not see it
    std::memcpy(out, mPayload.data() + mPos, n);
    mPos += n;
}

std::uint8_t ArchiveReader::expectField(std::string_view name, std::uint8_t type)
{
    std::uint8_t t = 0;
    std::uint16_t n = 0;
    if (mPos == mPayload.size())
        fail("it ends before the field \"" + std::string(name) + "\"");
    read(&t, sizeof t);
    read(&n, sizeof n);
    if (mPayload.size() - mPos < n)
        fail("a field name runs past the end");
    const std::string_view stored = mPayload.substr(mPos, n);
    mPos += n;
    if (stored != name)
        fail("expected the field \"" + std::string(name) + "\", found " + quotedName(stored));
    const bool matrices = (type == MatrixF64 || type == MatrixF32) && (t == MatrixF64 || t == MatrixF32);
    if (t != type && !matrices)
        fail("the field \"" + std::string(name) + "\" is " + typeName(t) + ", expected " + typeName(type));
    return t;
}

std::uint64_t ArchiveReader::count(std::size_t elementSize)
{
    std::uint64_t n = 0;
    read(&n, sizeof n);
    if (n > (mPayload.size() - mPos) / elementSize)
        fail("a field claims " + std::to_string(n) + " values, more than the bytes that are left");
    return n;
}

std::int64_t ArchiveReader::integer(std::string_view name)
{
    expectField(name, Integer);
    std::int64_t v = 0;
    read(&v, sizeof v);
    return v;
}

std::int64_t ArchiveReader::integer(std::string_view name, std::int64_t min, std::int64_t max)
{
    const std::int64_t v = integer(name);
    if (v < min || v > max)
        fail("\"" + std::string(name) + "\" is " + std::to_string(v) + ", outside " + std::to_string(min) + ".."
             + std::to_string(max));
    return v;
}

double ArchiveReader::real(std::string_view name)
{
    expectField(name, Real);
    double v = 0;
    read(&v, sizeof v);
    if (!std::isfinite(v))
        fail("\"" + std::string(name) + "\" is not a finite number");
    return v;
}

std::string ArchiveReader::string(std::string_view name)
{
    expectField(name, String);
    std::string s(count(1), '\0');
    read(s.data(), s.size());
    return s;
}

std::vector<double> ArchiveReader::reals(std::string_view name, std::int64_t expectedSize)
{
    expectField(name, Reals);
    const std::uint64_t n = count(sizeof(double));
    if (expectedSize >= 0 && n != std::uint64_t(expectedSize))
        fail("\"" + std::string(name) + "\" has " + std::to_string(n) + " values, expected "
             + std::to_string(expectedSize));
    std::vector<double> v(n);
    read(v.data(), n * sizeof(double));
    for (double x : v)
        if (!std::isfinite(x))
            fail("\"" + std::string(name) + "\" holds a value that is not a finite number");
    return v;
}

std::vector<std::int64_t> ArchiveReader::integers(std::string_view name, std::int64_t expectedSize)
{
    expectField(name, Integers);
    const std::uint64_t n = count(sizeof(std::int64_t));
    if (expectedSize >= 0 && n != std::uint64_t(expectedSize))
        fail("\"" + std::string(name) + "\" has " + std::to_string(n) + " values, expected "
             + std::to_string(expectedSize));
    std::vector<std::int64_t> v(n);
    read(v.data(), n * sizeof(std::int64_t));
    return v;
}

ArchiveReader::Matrix ArchiveReader::matrix(std::string_view name, std::int64_t rows, std::int64_t cols)
{
    // Stored in double or single precision; read as doubles either way.
    const std::uint8_t type = expectField(name, MatrixF64);
    Matrix m;
    read(&m.rows, sizeof m.rows);
    read(&m.cols, sizeof m.cols);
    const std::size_t element = type == MatrixF32 ? sizeof(float) : sizeof(double);
    const std::size_t left = (mPayload.size() - mPos) / element;
    if (m.rows < 0 || m.cols < 0 || (m.cols > 0 && std::uint64_t(m.rows) > left / std::uint64_t(m.cols)))
        fail("\"" + std::string(name) + "\" claims " + std::to_string(m.rows) + " x " + std::to_string(m.cols)
             + " values, more than the bytes that are left");
    if ((rows >= 0 && m.rows != rows) || (cols >= 0 && m.cols != cols))
        fail("\"" + std::string(name) + "\" is " + std::to_string(m.rows) + " x " + std::to_string(m.cols)
             + ", expected " + (rows >= 0 ? std::to_string(rows) : std::string("any")) + " x "
             + (cols >= 0 ? std::to_string(cols) : std::string("any")));
    const std::size_t n = std::size_t(m.rows * m.cols);
    m.values.resize(n);
    if (type == MatrixF32) {
        std::vector<float> f(n);
        read(f.data(), n * sizeof(float));
        for (std::size_t i = 0; i < n; ++i)
            m.values[i] = f[i];
    } else {
        read(m.values.data(), n * sizeof(double));
    }
    for (double x : m.values)
        if (!std::isfinite(x))
            fail("\"" + std::string(name) + "\" holds a value that is not a finite number");
    return m;
}

void ArchiveReader::finish() const
{
    if (mPos != mPayload.size())
        fail(std::to_string(mPayload.size() - mPos) + " bytes are left after the last field");
}

} // namespace dv
