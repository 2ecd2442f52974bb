// A damaged appearance model is refused with a clear error, never used: truncated,
// bit-flipped, and well-formed archives whose dimensions disagree.

#include "dv/aam/aammodel.h"
#include "dv/aam/landmarkscheme.h"
#include "dv/core/error.h"
#include "dv/sample/renderer.h"
#include "dv/sample/samplecorpus.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <functional>
#include <random>
#include <string>
#include <vector>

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
        if (n >= 4) {
            EXPECT_NE(e.find("the stored appearance model is damaged: it is truncated"), std::string::npos) << e;
        }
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
        if (at >= 4) {
            EXPECT_NE(e.find("the stored appearance model"), std::string::npos) << e;
        }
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

// ---------------------------------------------------------------- consistent archives, inconsistent models
//
// Archives edited field by field and given a valid length and checksum again, as the
// aammodel_payload fuzz harness does: every field is well formed, but the model they make
// disagrees with what build() makes.

namespace {

struct Field
{
    std::uint8_t type = 0;
    std::string name;
    std::string data; // everything after the name
};

struct Fields
{
    std::string header; // magic, format, kind and version: all before the payload length
    std::vector<Field> fields;

    Field &at(const std::string &name, int occurrence = 0)
    {
        for (Field &f : fields)
            if (f.name == name && occurrence-- == 0)
                return f;
        ADD_FAILURE() << "no field " << name;
        return fields.front();
    }
    std::string bytes() const
    {
        std::string payload;
        for (const Field &f : fields) {
            payload += char(f.type);
            const std::uint16_t n = std::uint16_t(f.name.size());
            payload.append(reinterpret_cast<const char *>(&n), 2);
            payload += f.name + f.data;
        }
        std::string out = header;
        const std::uint64_t length = payload.size();
        out.append(reinterpret_cast<const char *>(&length), 8);
        out += payload;
        const std::uint32_t crc =
            std::uint32_t(crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef *>(out.data()), uInt(out.size())));
        out.append(reinterpret_cast<const char *>(&crc), 4);
        return out;
    }
};

template<typename T>
T valueAt(const std::string &s, std::size_t at)
{
    T v;
    std::memcpy(&v, s.data() + at, sizeof v);
    return v;
}

template<typename T>
std::string bytesOf(const std::vector<T> &v)
{
    return std::string(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(T));
}

template<typename T>
std::string bytesOf(T v)
{
    return std::string(reinterpret_cast<const char *>(&v), sizeof v);
}

// The archive's layout (dv/core/archive.h), read without the reader under test.
Fields fieldsOf(const std::string &bytes)
{
    Fields f;
    const std::size_t lengthAt = 4 + 2 + 2 + valueAt<std::uint16_t>(bytes, 6) + 4;
    f.header = bytes.substr(0, lengthAt);
    std::size_t pos = lengthAt + 8;
    const std::size_t end = bytes.size() - 4;
    while (pos < end) {
        Field field;
        field.type = std::uint8_t(bytes[pos]);
        const std::uint16_t n = valueAt<std::uint16_t>(bytes, pos + 1);
        field.name = bytes.substr(pos + 3, n);
        pos += 3 + n;
        std::size_t size = 8; // integer, real
        if (field.type == 3)
            size = 8 + valueAt<std::uint64_t>(bytes, pos);
        else if (field.type == 4 || field.type == 5)
            size = 8 + 8 * valueAt<std::uint64_t>(bytes, pos);
        else if (field.type == 6 || field.type == 7)
            size = 16 + std::size_t(valueAt<std::int64_t>(bytes, pos) * valueAt<std::int64_t>(bytes, pos + 8))
                            * (field.type == 6 ? 8 : 4);
        field.data = bytes.substr(pos, size);
        pos += size;
        f.fields.push_back(std::move(field));
    }
    EXPECT_EQ(pos, end);
    return f;
}

// A matrix field's dimensions and values, as doubles.
struct Matrix
{
    std::int64_t rows, cols;
    std::vector<double> values;
};

Matrix matrixOf(const Field &f)
{
    Matrix m{valueAt<std::int64_t>(f.data, 0), valueAt<std::int64_t>(f.data, 8), {}};
    for (std::int64_t i = 0; i < m.rows * m.cols; ++i)
        m.values.push_back(f.type == 6 ? valueAt<double>(f.data, 16 + 8 * std::size_t(i))
                                       : double(valueAt<float>(f.data, 16 + 4 * std::size_t(i))));
    return m;
}

void setMatrix(Field &f, const Matrix &m, bool asDouble)
{
    f.type = asDouble ? 6 : 7;
    f.data = bytesOf(m.rows) + bytesOf(m.cols);
    for (double x : m.values)
        f.data += asDouble ? bytesOf(x) : bytesOf(float(x));
}

std::vector<double> realsOf(const Field &f)
{
    std::vector<double> v(valueAt<std::uint64_t>(f.data, 0));
    std::memcpy(v.data(), f.data.data() + 8, v.size() * sizeof(double));
    return v;
}

void setReals(Field &f, const std::vector<double> &v)
{
    f.data = bytesOf(std::uint64_t(v.size())) + bytesOf(v);
}

std::string edited(const std::function<void(Fields &)> &edit)
{
    Fields f = fieldsOf(modelBytes());
    edit(f);
    return f.bytes();
}

} // namespace

TEST(ModelArchive, FieldEditorRoundTrips)
{
    EXPECT_EQ(edited([](Fields &) {}), modelBytes());
}

TEST(ModelArchive, InvalidBuildOptionsAreRefused)
{
    // Within the field's own range (8..4096), outside what build() accepts (24..1000).
    const std::string e = errorOf(edited([](Fields &f) { f.at("reference width").data = bytesOf(std::int64_t(2000)); }));
    EXPECT_NE(e.find("its build options are invalid (the reference frame must be 24 to 1000 pixels wide)"),
              std::string::npos)
        << e;
    const std::string levels =
        errorOf(edited([](Fields &f) { f.at("pyramid levels asked").data = bytesOf(std::int64_t(1)); }));
    EXPECT_NE(levels.find("it has 2 pyramid levels, built with 1"), std::string::npos) << levels;
}

TEST(ModelArchive, FrameLargerThanItsMeanShapeIsRefused)
{
    // A wider or taller frame keeps the mean shape inside it, but its pixel table would be
    // allocated for nothing: 8192 x 8192 is 256 MB per level.
    for (const char *field : {"level width", "level height"}) {
        const std::string e = errorOf(edited([&](Fields &f) { f.at(field, 1).data = bytesOf(std::int64_t(8192)); }));
        EXPECT_NE(e.find("level 1's "), std::string::npos) << e;
        EXPECT_NE(e.find(" reference frame is larger than its mean shape (reference width 64)"), std::string::npos) << e;
    }
}

TEST(ModelArchive, MeshCoveringMorePixelsThanTheTexturesHoldIsRefused)
{
    // Level 1 without appearance modes and with its scale doubled: its mesh covers about
    // four times the pixels its mean texture has, refused before the warp stores them.
    const std::string e = errorOf(edited([](Fields &f) {
        const double scale = valueAt<double>(f.at("level scale", 1).data, 0);
        const double x = valueAt<double>(f.at("level offset x", 1).data, 0);
        const double y = valueAt<double>(f.at("level offset y", 1).data, 0);
        const std::int64_t w = valueAt<std::int64_t>(f.at("level width", 1).data, 0);
        const std::int64_t h = valueAt<std::int64_t>(f.at("level height", 1).data, 0);
        f.at("level scale", 1).data = bytesOf(2 * scale);
        f.at("level offset x", 1).data = bytesOf(2 * x - 2);
        f.at("level offset y", 1).data = bytesOf(2 * y - 2);
        f.at("level width", 1).data = bytesOf(2 * w - 4);
        f.at("level height", 1).data = bytesOf(2 * h - 4);
        f.at("level inner modes", 1).data = bytesOf(std::int64_t(0));
        f.at("level face modes", 1).data = bytesOf(std::int64_t(0));
        Matrix a = matrixOf(f.at("level appearance modes", 1));
        a.cols = 0;
        a.values.clear();
        setMatrix(f.at("level appearance modes", 1), a, false);
    }));
    EXPECT_NE(e.find("level 1: the mesh covers more than "), std::string::npos) << e;
    EXPECT_NE(e.find(" pixels, more than its textures hold"), std::string::npos) << e;
}

TEST(ModelArchive, ModesThatCannotBeOrthonormalAreRefused)
{
    // No inner mouth: every triangle in the face segment.
    const std::string noInner = errorOf(edited([](Fields &f) {
        Field &s = f.at("segments");
        for (std::size_t i = 8; i < s.data.size(); i += 8)
            std::memcpy(s.data.data() + i, bytesOf(std::int64_t(1)).data(), 8);
    }));
    EXPECT_NE(noInner.find("level 0 has "), std::string::npos) << noInner;
    EXPECT_NE(noInner.find(" appearance modes over 0 + "), std::string::npos) << noInner;

    // One shape mode more than the 68 coordinates of 34 points, with the variances, b mean
    // and combined modes grown to match (zeros).
    const std::string shape = errorOf(edited([](Fields &f) {
        Matrix modes = matrixOf(f.at("shape modes"));
        const std::int64_t m = modes.cols, extra = modes.rows + 1 - m;
        modes.cols += extra;
        modes.values.resize(std::size_t(modes.rows * modes.cols), 0.0);
        setMatrix(f.at("shape modes"), modes, true);
        std::vector<double> var = realsOf(f.at("shape variances"));
        var.resize(var.size() + std::size_t(extra), 0.0);
        setReals(f.at("shape variances"), var);
        Matrix b = matrixOf(f.at("b mean"));
        b.values.insert(b.values.begin() + m, std::size_t(extra), 0.0);
        b.rows += extra;
        setMatrix(f.at("b mean"), b, true);
        const Matrix q = matrixOf(f.at("combined modes"));
        Matrix grown{q.rows + extra, q.cols, {}};
        for (std::int64_t c = 0; c < q.cols; ++c)
            for (std::int64_t r = 0; r < grown.rows; ++r)
                grown.values.push_back(r < m ? q.values[std::size_t(c * q.rows + r)]
                                       : r < m + extra ? 0.0
                                                       : q.values[std::size_t(c * q.rows + r - extra)]);
        setMatrix(f.at("combined modes"), grown, true);
    }));
    EXPECT_NE(shape.find("it has 69 shape modes for 68 coordinates"), std::string::npos) << shape;
}

TEST(ModelArchive, TexturesBeyondSinglePrecisionAreRefused)
{
    // The archive takes either precision for any matrix: a mean texture stored in double
    // precision loads (and stores again in single precision), but not with a value a float
    // cannot hold.
    const std::string asDouble = edited([](Fields &f) {
        setMatrix(f.at("level mean texture"), matrixOf(f.at("level mean texture")), true);
    });
    EXPECT_EQ(errorOf(asDouble), "");
    EXPECT_EQ(AamModel::deserialize(asDouble).serialize(), modelBytes());
    const std::string e = errorOf(edited([](Fields &f) {
        Matrix a0 = matrixOf(f.at("level mean texture"));
        a0.values[3] = 1e300;
        setMatrix(f.at("level mean texture"), a0, true);
    }));
    EXPECT_NE(e.find("\"level mean texture\" holds a value beyond single precision"), std::string::npos) << e;
}

// The jaw rim (AamBuildOptions::jawRim, issue 12) is stored with the model, and a damaged
// one is refused like any other field.
TEST(ModelArchive, JawRimIsStoredAndChecked)
{
    const AamModel m = AamModel::deserialize(modelBytes());
    EXPECT_DOUBLE_EQ(m.options().jawRim, dv::aam::AamBuildOptions::kDefaultJawRim);
    EXPECT_NE(m.options().describe().find("jaw rim 35%"), std::string::npos) << m.options().describe();
    const std::string wide = errorOf(edited([](Fields &f) { f.at("jaw rim").data = bytesOf(0.9); }));
    EXPECT_NE(wide.find("its jaw rim (0.900000, 14 points) is invalid"), std::string::npos) << wide;
    const std::string point = errorOf(edited([](Fields &f) {
        f.at("jaw rim points").data = bytesOf(std::uint64_t(2)) + bytesOf(std::vector<std::int64_t>{0, 99});
    }));
    EXPECT_NE(point.find("its jaw rim names point 99 of 34"), std::string::npos) << point;
}

// A model stored before the jaw rim (archive version 1, tests/data/handmade/aam) loads as
// a model without one, fits as it did, and is stored again in the current layout.
TEST(ModelArchive, VersionOneModelLoadsWithoutARim)
{
    std::ifstream in(dvtest::dataPath("handmade/aam/v1-small-1level.dvaam"), std::ios::binary);
    const std::string v1{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_GT(v1.size(), 1000u);
    const AamModel m = AamModel::deserialize(v1);
    EXPECT_EQ(m.options().jawRim, 0.0);
    EXPECT_NE(m.options().describe().find("no jaw rim"), std::string::npos) << m.options().describe();
    const std::string again = m.serialize();
    EXPECT_NE(again, v1);
    const AamModel back = AamModel::deserialize(again);
    EXPECT_EQ(back.serialize(), again);
    EXPECT_EQ(back.referencePixels(), m.referencePixels());
}
