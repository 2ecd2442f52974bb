// A damaged appearance model is refused with a clear error, never used: truncated,
// bit-flipped, and well-formed archives whose dimensions disagree.

#include "dv/aam/aammodel.h"
#include "dv/aam/landmarkscheme.h"
#include "dv/core/error.h"
#include "dv/sample/renderer.h"
#include "dv/sample/samplecorpus.h"

#include <gtest/gtest.h>

#include <zlib.h>

#include <cstring>
#include <random>

using dv::Error;
using dv::aam::AamModel;

namespace {

const std::string &modelBytes()
{
    static const std::string bytes = [] {
        const auto layout = dv::sample::FrameLayout::forSize(160, 120);
        const dv::sample::MouthRenderer renderer(layout, 9);
        std::vector<dv::aam::TrainingFrame> frames;
        for (const auto &plan : dv::sample::planUtterances(3, 11)) {
            const auto motion = dv::sample::simulate(plan, layout);
            for (std::size_t k = 3; k < motion.shapes.size(); k += 9)
                frames.push_back({renderer.render(motion.shapes[k], motion.pose[k], motion.lighting[k], k),
                                  dv::Shape2d(motion.shapes[k].landmarks.begin(), motion.shapes[k].landmarks.end())});
        }
        dv::aam::AamBuildOptions o;
        o.referenceWidth = 64;
        o.combinedModes = 5;
        return AamModel::build(dv::LandmarkScheme::lipsAndJaw34(), frames, o).serialize();
    }();
    return bytes;
}

std::string errorOf(std::string_view bytes)
{
    try {
        AamModel::deserialize(bytes);
    } catch (const Error &e) {
        return e.what();
    }
    return {};
}

// Sets the int64 just after field `name`'s header (a matrix's row count) and fixes the
// checksum, as a buggy writer would: only the dimension checks stand in the way.
std::string withRows(std::string bytes, const std::string &name, std::int64_t rows)
{
    // The field header is its type, the name's length (u16) and the name.
    const std::uint16_t length = std::uint16_t(name.size());
    const std::string key = std::string(reinterpret_cast<const char *>(&length), 2) + name;
    const std::size_t at = bytes.find(key);
    EXPECT_NE(at, std::string::npos) << name;
    std::memcpy(bytes.data() + at + key.size(), &rows, sizeof rows);
    const std::uint32_t crc = std::uint32_t(
        crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef *>(bytes.data()), uInt(bytes.size() - 4)));
    std::memcpy(bytes.data() + bytes.size() - 4, &crc, sizeof crc);
    return bytes;
}

} // namespace

TEST(ModelArchive, RoundTripsBitForBit)
{
    const std::string &bytes = modelBytes();
    EXPECT_EQ(errorOf(bytes), "");
    EXPECT_EQ(AamModel::deserialize(bytes).serialize(), bytes);
}

TEST(ModelArchive, TruncatedModelsAreRefused)
{
    const std::string &bytes = modelBytes();
    // Every length in the header, then lengths spread over the whole blob.
    for (std::size_t n = 0; n < bytes.size(); n += n < 64 ? 1 : bytes.size() / 97 + 1) {
        const std::string e = errorOf(std::string_view(bytes).substr(0, n));
        ASSERT_FALSE(e.empty()) << "a model truncated to " << n << " of " << bytes.size() << " bytes was accepted";
        if (n >= 4)
            EXPECT_NE(e.find("the stored appearance model is damaged: it is truncated"), std::string::npos) << e;
    }
}

TEST(ModelArchive, BitFlippedModelsAreRefused)
{
    const std::string &bytes = modelBytes();
    std::mt19937 rng(7);
    for (int i = 0; i < 400; ++i) {
        std::string damaged = bytes;
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng);
        damaged[at] = char(damaged[at] ^ (1 << (i % 8)));
        const std::string e = errorOf(damaged);
        ASSERT_FALSE(e.empty()) << "a flipped bit at byte " << at << " was accepted";
        if (at >= 4)
            EXPECT_NE(e.find("the stored appearance model"), std::string::npos) << e;
    }
}

TEST(ModelArchive, WrongDimensionsAreRefused)
{
    const std::string &bytes = modelBytes();
    EXPECT_NE(errorOf(withRows(bytes, "shape modes", 66)).find("\"shape modes\" is 66 x"), std::string::npos)
        << errorOf(withRows(bytes, "shape modes", 66));
    EXPECT_NE(errorOf(withRows(bytes, "combined modes", 3)).find("\"combined modes\" is 3 x"), std::string::npos)
        << errorOf(withRows(bytes, "combined modes", 3));
    EXPECT_NE(errorOf(withRows(bytes, "level mean texture", 10)).find("\"level mean texture\" is 10 x 1"),
              std::string::npos)
        << errorOf(withRows(bytes, "level mean texture", 10));
    EXPECT_NE(errorOf(withRows(bytes, "shape modes", std::int64_t(1) << 50)).find("more than the bytes that are left"),
              std::string::npos);
    EXPECT_NE(errorOf("not a model").find("not a DV Studio model archive"), std::string::npos);
    EXPECT_NE(errorOf(std::string("DVAAM001\x03\0\0\0abc", 15)).find("built by an older DV Studio"), std::string::npos);
}
