#include "dv/core/archive.h"
#include "dv/core/error.h"

#include <gtest/gtest.h>

#include <zlib.h>

#include <cstring>

using dv::ArchiveReader;
using dv::ArchiveWriter;

namespace {

std::string sample()
{
    ArchiveWriter w("test", 3);
    w.integer("count", 42);
    w.real("weight", 0.699);
    w.string("name", "lips-and-jaw-34");
    w.reals("variances", {3.0, 2.0, 1.0});
    w.integers("triangles", {0, 1, 2, 2, 1, 3});
    const double m[6] = {1, 2, 3, 4, 5, 6};
    w.matrix("modes", 3, 2, m);
    const float f[2] = {0.5f, -0.25f};
    w.matrix("texture", 2, 1, f);
    return w.finish();
}

std::string errorOf(std::string_view bytes, std::int64_t rows = 3)
{
    try {
        ArchiveReader r(bytes, "test", 3, "the test model");
        r.integer("count");
        r.real("weight");
        r.string("name");
        r.reals("variances", 3);
        r.integers("triangles");
        r.matrix("modes", rows, 2);
        r.matrix("texture", 2, 1);
        r.finish();
    } catch (const dv::Error &e) {
        return e.what();
    }
    return {};
}

} // namespace

TEST(Archive, RoundTripsEveryFieldType)
{
    const std::string bytes = sample();
    ArchiveReader r(bytes, "test", 3, "the test model");
    EXPECT_EQ(r.integer("count", 0, 100), 42);
    EXPECT_EQ(r.real("weight"), 0.699);
    EXPECT_EQ(r.string("name"), "lips-and-jaw-34");
    EXPECT_EQ(r.reals("variances", 3), (std::vector<double>{3, 2, 1}));
    EXPECT_EQ(r.integers("triangles"), (std::vector<std::int64_t>{0, 1, 2, 2, 1, 3}));
    const auto m = r.matrix("modes", 3, 2);
    EXPECT_EQ(m.values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(r.matrix("texture").values, (std::vector<double>{0.5, -0.25}));
    EXPECT_NO_THROW(r.finish());
}

TEST(Archive, EveryTruncationIsRefused)
{
    const std::string bytes = sample();
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        const std::string e = errorOf(std::string_view(bytes).substr(0, n));
        EXPECT_FALSE(e.empty()) << "truncated to " << n << " bytes was accepted";
        if (n > 8) {
            EXPECT_NE(e.find("truncated"), std::string::npos) << n << ": " << e;
        }
    }
    EXPECT_NE(errorOf(bytes + "x").find("bytes after its end"), std::string::npos);
}

TEST(Archive, EveryFlippedBitIsRefused)
{
    const std::string bytes = sample();
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            std::string damaged = bytes;
            damaged[i] = char(damaged[i] ^ (1 << bit));
            EXPECT_FALSE(errorOf(damaged).empty()) << "byte " << i << " bit " << bit;
        }
    }
}

TEST(Archive, KindVersionAndDimensionsAreChecked)
{
    const std::string bytes = sample();
    EXPECT_THROW(ArchiveReader(bytes, "hmm", 3, "the HMM"), dv::Error);
    try {
        ArchiveReader(bytes, "test", 4, "the test model");
        FAIL();
    } catch (const dv::Error &e) {
        EXPECT_NE(std::string(e.what()).find("another version of DV Studio"), std::string::npos) << e.what();
    }
    EXPECT_NE(errorOf(bytes, 4).find("\"modes\" is 3 x 2, expected 4 x 2"), std::string::npos) << errorOf(bytes, 4);
    // Fields are read by name and in order.
    ArchiveReader r(bytes, "test", 3, "the test model");
    try {
        r.real("count");
        FAIL();
    } catch (const dv::Error &e) {
        EXPECT_NE(std::string(e.what()).find("\"count\" is an integer, expected a number"), std::string::npos)
            << e.what();
    }
    EXPECT_NE(errorOf("garbage").find("not a DV Studio model archive"), std::string::npos);
}

TEST(Archive, AbsurdSizesAllocateNothing)
{
    // A field that claims 2^40 values, in an archive whose checksum is right (as a bug in
    // a writer would make it), is refused before anything is allocated.
    ArchiveWriter w("test", 1);
    w.reals("values", {1.0});
    std::string bytes = w.finish();
    const std::size_t at = bytes.find("values") + 6;
    const std::uint64_t huge = std::uint64_t(1) << 40;
    std::memcpy(bytes.data() + at, &huge, sizeof huge);
    const std::uint32_t crc = std::uint32_t(
        crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef *>(bytes.data()), uInt(bytes.size() - 4)));
    std::memcpy(bytes.data() + bytes.size() - 4, &crc, sizeof crc);
    ArchiveReader r(bytes, "test", 1, "the test model");
    try {
        r.reals("values");
        FAIL();
    } catch (const dv::Error &e) {
        EXPECT_NE(std::string(e.what()).find("claims 1099511627776 values, more than the bytes that are left"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Archive, EmptyFieldsRoundTrip)
{
    // Empty lists and matrices with no values: an empty vector's data() is null, which
    // the reader must not hand to memcpy (UBSan's nonnull-attribute report, found by the
    // aammodel_payload fuzz harness; only the sanitizer builds, engine-asan and fuzz,
    // see it fail).
    ArchiveWriter w("test", 3);
    w.reals("none", {});
    w.integers("no integers", {});
    w.string("empty", "");
    w.matrix("no rows", 0, 5, static_cast<const double *>(nullptr));
    w.matrix("no columns", 7, 0, static_cast<const float *>(nullptr));
    const std::string bytes = w.finish();
    ArchiveReader r(bytes, "test", 3, "the test model");
    EXPECT_TRUE(r.reals("none", 0).empty());
    EXPECT_TRUE(r.integers("no integers", 0).empty());
    EXPECT_EQ(r.string("empty"), "");
    const ArchiveReader::Matrix a = r.matrix("no rows", 0, 5);
    EXPECT_EQ(a.cols, 5);
    EXPECT_TRUE(a.values.empty());
    const ArchiveReader::Matrix b = r.matrix("no columns", 7, 0);
    EXPECT_EQ(b.rows, 7);
    EXPECT_TRUE(b.values.empty());
    EXPECT_NO_THROW(r.finish());
}

TEST(Archive, DamagedFieldNamesAreNotPrinted)
{
    ArchiveWriter w("test", 3);
    w.integer(std::string_view("c\x01\xff", 3), 1);
    w.integer("second", 2);
    const std::string bytes = w.finish();
    ArchiveReader r(bytes, "test", 3, "the test model");
    try {
        r.integer("count");
        FAIL() << "a wrong field name was accepted";
    } catch (const dv::Error &e) {
        EXPECT_STREQ(e.what(), "the test model is damaged: expected the field \"count\", found a damaged field name "
                               "(3 bytes)");
    }
    ArchiveReader r2(bytes, "test", 3, "the test model");
    r2.integer(std::string_view("c\x01\xff", 3));
    try {
        r2.integer("count");
        FAIL() << "a wrong field name was accepted";
    } catch (const dv::Error &e) {
        EXPECT_STREQ(e.what(), "the test model is damaged: expected the field \"count\", found \"second\"");
    }
}
