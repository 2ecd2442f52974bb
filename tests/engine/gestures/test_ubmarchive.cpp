// The background model through dv::ArchiveWriter / ArchiveReader: an exact round trip, and
// a damaged blob (truncated, a flipped bit, well-formed but inconsistent) refused with a
// dv::Error that names the model, never used.

#include "hmmtestutil.h"

#include "dv/core/archive.h"
#include "dv/core/error.h"
#include "dv/gestures/ubm.h"

#include <gtest/gtest.h>

using namespace dv::gestures;
using namespace gesturetest;

namespace {

const Hmm &trained()
{
    static const Hmm h = [] {
        std::mt19937 rng(21);
        const Hmm truth = randomHmm(3, 60, rng, 2.0);
        std::vector<FrameMatrix> gestures;
        while (gestures.size() < 60) {
            FrameMatrix g = sample(truth, rng, 12);
            if (g.frames >= 3)
                gestures.push_back(std::move(g));
        }
        UbmOptions o;
        o.maxIterations = 3;
        return trainUbm(gestures, o);
    }();
    return h;
}

std::string errorOf(std::string_view bytes)
{
    try {
        Hmm::deserialize(bytes);
    } catch (const dv::Error &e) {
        return e.what();
    }
    return {};
}

// An archive written field by field, as a buggy writer might.
std::string handWritten(std::int64_t states, std::int64_t dim, std::int64_t meanRows, double variance, double selfLoop)
{
    dv::ArchiveWriter w("hmm", 1);
    w.integer("states", states);
    w.integer("dim", dim);
    const std::vector<double> means(std::size_t(meanRows * states), 0.5), vars(std::size_t(dim * states), variance);
    w.matrix("means", meanRows, states, means.data());
    w.matrix("variances", dim, states, vars.data());
    w.reals("selfLoop", std::vector<double>(std::size_t(states), selfLoop));
    return w.finish();
}

} // namespace

TEST(GestureUbmArchive, RoundTripIsExact)
{
    const Hmm &h = trained();
    const std::string bytes = h.serialize();
    const Hmm back = Hmm::deserialize(bytes);
    EXPECT_EQ(back, h);
    EXPECT_EQ(back.states(), 3);
    EXPECT_EQ(back.dim(), 60);
    EXPECT_EQ(back.serialize(), bytes);
    std::mt19937 rng(1);
    const FrameMatrix o = randomSequence(9, 60, rng);
    EXPECT_EQ(back.logLikelihood(o), h.logLikelihood(o));
}

TEST(GestureUbmArchive, TruncatedBlobsAreRefused)
{
    const std::string bytes = trained().serialize();
    for (const std::size_t keep :
         {std::size_t(0), std::size_t(3), std::size_t(20), bytes.size() / 2, bytes.size() - 1}) {
        const std::string message = errorOf(std::string_view(bytes).substr(0, keep));
        EXPECT_NE(message.find("gesture background model"), std::string::npos)
            << "kept " << keep << " of " << bytes.size() << " bytes: \"" << message << "\"";
    }
}

TEST(GestureUbmArchive, FlippedBitsAreRefused)
{
    const std::string bytes = trained().serialize();
    for (std::size_t at = 0; at < bytes.size(); at += 97) {
        std::string damaged = bytes;
        damaged[at] = char(damaged[at] ^ 0x10);
        const std::string message = errorOf(damaged);
        EXPECT_NE(message.find("gesture background model"), std::string::npos)
            << "bit flipped at byte " << at << ": \"" << message << "\"";
    }
}

TEST(GestureUbmArchive, InconsistentArchivesAreRefused)
{
    // Well-formed archives (checksums right) whose contents disagree.
    EXPECT_EQ(errorOf(handWritten(3, 4, 4, 1.0, 0.5)), "");
    const std::string rows = errorOf(handWritten(3, 4, 5, 1.0, 0.5));
    EXPECT_NE(rows.find("gesture background model"), std::string::npos) << rows;
    EXPECT_NE(rows.find("means"), std::string::npos) << rows;
    const std::string variance = errorOf(handWritten(3, 4, 4, 0.0, 0.5));
    EXPECT_NE(variance.find("gesture background model"), std::string::npos) << variance;
    EXPECT_NE(variance.find("variance"), std::string::npos) << variance;
    const std::string loop = errorOf(handWritten(3, 4, 4, 1.0, 1.0));
    EXPECT_NE(loop.find("gesture background model"), std::string::npos) << loop;
    EXPECT_NE(loop.find("self-loop"), std::string::npos) << loop;
    const std::string states = errorOf(handWritten(0, 4, 4, 1.0, 0.5));
    EXPECT_NE(states.find("gesture background model"), std::string::npos) << states;
    // Another kind of archive is not a background model.
    dv::ArchiveWriter other("aam", 1);
    other.integer("states", 3);
    EXPECT_NE(errorOf(other.finish()).find("gesture background model"), std::string::npos);
}
