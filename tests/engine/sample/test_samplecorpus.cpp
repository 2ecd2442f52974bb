// The sample corpus checked the way a phonetician would look at it, and as a user
// depends on it: deterministic, importable, labelled as synthetic.

#include "dv/aam/landmarkscheme.h"
#include "dv/core/phoneset.h"
#include "dv/io/textgrid.h"
#include "dv/media/video.h"
#include "dv/sample/samplecorpus.h"
#include "dv/store/corpusstore.h"
#include "dv/store/importer.h"
#include "dv/store/project.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numeric>
#include <set>

using namespace dv::sample;

namespace {

std::string bytes(const std::filesystem::path &p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

double dist(Point2 a, Point2 b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}

// Proper crossing of segments ab and cd (touching at shared endpoints does not count).
bool cross(Point2 a, Point2 b, Point2 c, Point2 d)
{
    auto orient = [](Point2 p, Point2 q, Point2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    const double d1 = orient(a, b, c), d2 = orient(a, b, d), d3 = orient(c, d, a), d4 = orient(c, d, b);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool simplePolygon(const std::vector<Point2> &poly)
{
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            if (j == i + 1 || (i == 0 && j == n - 1))
                continue; // neighbours share a vertex
            if (cross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]))
                return false;
        }
    }
    return true;
}

bool inside(Point2 p, const std::vector<Point2> &poly)
{
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
            p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
            in = !in;
    }
    return in;
}

std::vector<Point2> pick(const MouthShape &s, const std::vector<int> &idx)
{
    std::vector<Point2> out;
    for (int i : idx)
        out.push_back(s.landmarks[std::size_t(i)]);
    return out;
}

// The whole built-in sentence list, simulated (no files): 720 utterances.
struct Corpus
{
    std::vector<UtterancePlan> plans;
    std::vector<UtteranceMotion> motion;
    FrameLayout layout = FrameLayout::forSize(320, 240);
};

const Corpus &corpus()
{
    static const Corpus c = [] {
        Corpus k;
        k.plans = planUtterances(720, 11);
        for (const UtterancePlan &p : k.plans)
            k.motion.push_back(simulate(p, k.layout));
        return k;
    }();
    return c;
}

bool is(const std::string &label, std::initializer_list<const char *> names)
{
    const auto p = dv::PhoneSet::timit().parse(label);
    if (!p)
        return false;
    for (const char *n : names) {
        if (p->info->label == n)
            return true;
    }
    return false;
}

} // namespace

TEST(SampleCorpus, InnerLipInsideOuterAndNoSelfIntersectionInAnyFrame)
{
    const dv::LandmarkScheme &scheme = dv::LandmarkScheme::lipsAndJaw34();
    std::int64_t frames = 0;
    for (const UtteranceMotion &m : corpus().motion) {
        for (const MouthShape &s : m.shapes) {
            const auto outer = pick(s, scheme.outerLip());
            const auto inner = pick(s, scheme.innerLip());
            ASSERT_TRUE(simplePolygon(outer));
            ASSERT_TRUE(simplePolygon(inner));
            for (const Point2 &p : inner)
                ASSERT_TRUE(inside(p, outer)) << "inner lip point outside the outer lip, frame " << frames;
            for (std::size_t i = 0; i < inner.size(); ++i)
                for (std::size_t j = 0; j < outer.size(); ++j)
                    ASSERT_FALSE(cross(inner[i], inner[(i + 1) % inner.size()], outer[j], outer[(j + 1) % outer.size()]));
            // The dense outlines the renderer draws are simple too.
            ASSERT_TRUE(simplePolygon(s.innerLip));
            ++frames;
        }
    }
    EXPECT_GT(frames, 50000) << "the check covered the whole sentence list";
}

TEST(SampleCorpus, LipsCloseInEveryBilabial)
{
    const dv::LandmarkScheme &scheme = dv::LandmarkScheme::lipsAndJaw34();
    int bilabials = 0;
    double worst = 0;
    for (std::size_t u = 0; u < corpus().plans.size(); ++u) {
        const UtteranceMotion &m = corpus().motion[u];
        for (const dv::sample::PhoneSegment &ph : corpus().plans[u].speech.phones) {
            if (!is(ph.label, {"p", "b", "m", "em"}))
                continue;
            ++bilabials;
            // Frames inside the phone, or the one nearest its middle if it is shorter than a frame.
            double best = 1e9;
            for (std::size_t k = 0; k < m.shapes.size(); ++k) {
                const double t = m.fps.frameToSeconds(std::int64_t(k));
                if (t < ph.start || t >= ph.end)
                    continue;
                const MouthShape &s = m.shapes[k];
                const double width = dist(s.landmarks[std::size_t(scheme.leftCorner())], s.landmarks[std::size_t(scheme.rightCorner())]);
                best = std::min(best, dist(s.landmarks[std::size_t(scheme.upperInnerMiddle())],
                                           s.landmarks[std::size_t(scheme.lowerInnerMiddle())]) /
                                          width);
            }
            if (best > 1e8) {
                const auto k = std::size_t(m.fps.nearestFrame(0.5 * (ph.start + ph.end)));
                const MouthShape &s = m.shapes[std::min(k, m.shapes.size() - 1)];
                const double width = dist(s.landmarks[14], s.landmarks[20]);
                best = dist(s.landmarks[28], s.landmarks[32]) / width;
            }
            worst = std::max(worst, best);
        }
    }
    EXPECT_GT(bilabials, 1000);
    EXPECT_LT(worst, 0.01) << "every p/b/m closes the lips to under 1% of the mouth width at some frame";
}

TEST(SampleCorpus, AnticipatoryRoundingBeforeUw)
{
    // /t/ and /s/ take their lip shape from the vowel that follows: rounded before /uw/,
    // spread before /iy/ (the coarticulation the paper's figure 2 shows).
    std::vector<double> beforeUw, beforeIy;
    for (std::size_t u = 0; u < corpus().plans.size(); ++u) {
        const auto &phones = corpus().plans[u].speech.phones;
        const UtteranceMotion &m = corpus().motion[u];
        for (std::size_t i = 0; i + 1 < phones.size(); ++i) {
            if (!is(phones[i].label, {"t", "s"}))
                continue;
            const auto k = std::size_t(m.fps.nearestFrame(0.5 * (phones[i].start + phones[i].end)));
            const double protrusion = m.articulation[std::min(k, m.articulation.size() - 1)].protrusion;
            if (is(phones[i + 1].label, {"uw", "ux"}))
                beforeUw.push_back(protrusion);
            else if (is(phones[i + 1].label, {"iy"}))
                beforeIy.push_back(protrusion);
        }
    }
    ASSERT_GE(beforeUw.size(), 20u);
    ASSERT_GE(beforeIy.size(), 20u);
    const double uw = std::accumulate(beforeUw.begin(), beforeUw.end(), 0.0) / double(beforeUw.size());
    const double iy = std::accumulate(beforeIy.begin(), beforeIy.end(), 0.0) / double(beforeIy.size());
    std::printf("protrusion of /t s/ before /uw/: %.3f (n=%zu), before /iy/: %.3f (n=%zu)\n", uw, beforeUw.size(), iy,
                beforeIy.size());
    EXPECT_GT(uw, iy + 0.25);
    // And the same phone looks different in the two contexts: the lip width differs too.
}

TEST(SampleCorpus, LowerLipUnderTheUpperTeethForFAndV)
{
    int labiodentals = 0;
    for (std::size_t u = 0; u < corpus().plans.size(); ++u) {
        const UtteranceMotion &m = corpus().motion[u];
        for (const dv::sample::PhoneSegment &ph : corpus().plans[u].speech.phones) {
            if (!is(ph.label, {"f", "v"}))
                continue;
            ++labiodentals;
            std::size_t best = std::size_t(m.fps.nearestFrame(0.5 * (ph.start + ph.end)));
            best = std::min(best, m.shapes.size() - 1);
            for (std::size_t k = 0; k < m.shapes.size(); ++k) {
                const double t = m.fps.frameToSeconds(std::int64_t(k));
                if (t >= ph.start && t < ph.end && m.articulation[k].lowerTuck > m.articulation[best].lowerTuck)
                    best = k;
            }
            const MouthShape &s = m.shapes[best];
            ASSERT_LT(s.lowerLipTop, s.upperTeethEdge)
                << corpus().plans[u].name << ": the lower lip's top is not above the upper teeth's edge during /"
                << ph.label << "/ at " << ph.start;
        }
    }
    EXPECT_GT(labiodentals, 300);
}

TEST(SampleCorpus, LandmarkSpeedsLikeRealSpeech)
{
    // Real lips and jaw: peak speeds of about 100-200 mm/s in speech (Kuehn & Moll 1976,
    // J. Phonetics 4, cineradiography), an adult mouth about 50 mm wide (Farkas 1994,
    // anthropometry, ch-ch). So peaks of 2-4 mouth widths per second, and mean speeds
    // over running speech, pauses included, a small fraction of that.
    const dv::LandmarkScheme &scheme = dv::LandmarkScheme::lipsAndJaw34();
    std::vector<double> speeds, lowerLip;
    for (const UtteranceMotion &m : corpus().motion) {
        const double fps = m.fps.fps();
        for (std::size_t k = 1; k < m.shapes.size(); ++k) {
            const MouthShape &a = m.shapes[k - 1], &b = m.shapes[k];
            auto speed = [&](int i) {
                return dist(a.landmarks[std::size_t(i)], b.landmarks[std::size_t(i)]) * fps / corpus().layout.mouthWidth;
            };
            for (int i : scheme.outerLip())
                speeds.push_back(speed(i));
            lowerLip.push_back(speed(23)); // the outer lower lip's middle (iBUG 57)
        }
    }
    auto quantile = [](std::vector<double> v, double q) {
        std::sort(v.begin(), v.end());
        return v[std::size_t(double(v.size() - 1) * q)];
    };
    const double mean = std::accumulate(speeds.begin(), speeds.end(), 0.0) / double(speeds.size());
    double var = 0;
    for (double s : speeds)
        var += (s - mean) * (s - mean);
    const double sd = std::sqrt(var / double(speeds.size()));
    const double lipPeak = quantile(lowerLip, 0.99);
    std::printf("outer-lip landmark speed, mouth widths per second: mean %.3f, sd %.3f, p95 %.3f; "
                "lower lip p50 %.3f, p99 %.3f\n",
                mean, sd, quantile(speeds, 0.95), quantile(lowerLip, 0.5), lipPeak);
    EXPECT_GT(mean, 0.1);
    EXPECT_LT(mean, 1.0);
    EXPECT_GT(sd, 0.5 * mean) << "speech is not a steady drift";
    // The lower lip's fastest movements: 2-4 widths/s in real speech; allow 1.5-6.
    EXPECT_GT(lipPeak, 1.5);
    EXPECT_LT(lipPeak, 6.0);
}

TEST(SampleCorpus, SameSeedSameFilesOtherSeedOtherCorpus)
{
    dvtest::TempDir dir;
    SampleCorpusOptions o;
    o.sentences = 5;
    o.seed = 7;
    o.landmarksOnly = true;
    o.outDir = dir / "a";
    generateSampleCorpus(o);
    o.outDir = dir / "b";
    generateSampleCorpus(o);
    o.seed = 8;
    o.outDir = dir / "c";
    generateSampleCorpus(o);
    int differences = 0;
    for (int i = 1; i <= 5; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "sample-%04d", i);
        for (const char *ext : {".TextGrid", ".landmarks.csv", ".params.csv"}) {
            const std::string a = bytes(dir / "a" / (std::string(name) + ext));
            ASSERT_FALSE(a.empty());
            EXPECT_EQ(a, bytes(dir / "b" / (std::string(name) + ext))) << name << ext;
            differences += a != bytes(dir / "c" / (std::string(name) + ext));
        }
    }
    EXPECT_EQ(bytes(dir / "a" / "corpus.json"), bytes(dir / "b" / "corpus.json"));
    EXPECT_EQ(differences, 15) << "another seed changes every file";
    EXPECT_NE(bytes(dir / "a" / "README.txt").find("SYNTHETIC"), std::string::npos);
    EXPECT_NE(bytes(dir / "a" / "corpus.json").find("\"synthetic\": true"), std::string::npos);
}

TEST(SampleCorpus, SameSeedSameFrames)
{
    dvtest::TempDir dir;
    SampleCorpusOptions o;
    o.sentences = 2;
    o.seed = 3;
    o.width = 160;
    o.height = 120;
    o.speech = SpeechSource::Shipped;
    o.outDir = dir / "a";
    generateSampleCorpus(o);
    o.outDir = dir / "b";
    generateSampleCorpus(o);
    for (const char *name : {"sample-0001.mp4", "sample-0002.mp4"}) {
        dv::VideoReader a(dir / "a" / name), b(dir / "b" / name);
        ASSERT_EQ(a.info().frameCount, b.info().frameCount);
        EXPECT_EQ(a.info().fps, dv::TimeBase(30000, 1001));
        EXPECT_EQ(a.info().width, 160);
        std::set<std::vector<std::uint8_t>> distinct;
        for (std::int64_t k = 0; k < a.info().frameCount; ++k) {
            const dv::Image fa = a.frame(k);
            ASSERT_EQ(fa.pixels, b.frame(k).pixels) << name << " frame " << k;
            distinct.insert(fa.pixels);
        }
        EXPECT_GT(distinct.size(), std::size_t(a.info().frameCount * 9 / 10)) << "the mouth moves";
        // A reader that is not ours sees the NTSC rate the corpus claims, and every frame.
        const auto probe = dvtest::ffprobeVideoStream(dir / "a" / name);
        ASSERT_FALSE(probe.empty()) << "ffprobe (installed by packaging/install-deps.sh) could not read " << name;
        EXPECT_EQ(probe.at("r_frame_rate"), "30000/1001") << name;
        EXPECT_EQ(probe.at("avg_frame_rate"), "30000/1001") << name;
        EXPECT_EQ(probe.at("nb_read_frames"), std::to_string(a.info().frameCount)) << name;
    }
}

TEST(SampleCorpus, ImportsAsASyntheticProjectWithItsGroundTruth)
{
    dvtest::TempDir dir;
    SampleCorpusOptions o;
    o.sentences = 3;
    o.width = 160;
    o.height = 120;
    o.outDir = dir / "corpus";
    const SampleCorpusSummary summary = generateSampleCorpus(o);
    auto project = dv::Project::create(dir / "sample.dvproj");
    dv::ImportOptions io;
    io.synthetic = true;
    const auto imported = dv::importSources(*project, dv::planFolderImport(o.outDir).sources, io);
    ASSERT_EQ(imported.imported, 3) << imported.briefReport();
    std::int64_t frames = 0;
    for (const auto &u : dv::CorpusStore(*project).utterances()) {
        EXPECT_TRUE(u.synthetic);
        EXPECT_EQ(u.fps, dv::TimeBase(30000, 1001));
        EXPECT_GT(u.phoneCount, 10);
        EXPECT_EQ(u.audioPath.empty(), !summary.festival) << "Festival's speech is beside the video";
        // Video, labels and ground truth agree on the number of frames.
        const auto landmarks = readLandmarksCsv(o.outDir / (u.name + ".landmarks.csv"));
        EXPECT_EQ(std::int64_t(landmarks.size()), u.frameCount) << u.name;
        frames += u.frameCount;
        const dv::Utterance full = dv::CorpusStore(*project).loadUtterance(u.id);
        EXPECT_GE(full.tiers.wordsTier(), 0);
        EXPECT_GE(full.tiers.phonesTier(), 0);
        EXPECT_NEAR(full.tiers.xmax, full.duration, 0.05);
    }
    EXPECT_EQ(frames, summary.frames);
    EXPECT_EQ(dv::CorpusStore(*project).summary().synthetic, 3);
}

// Its own ctest entry (tests/engine/CMakeLists.txt), so that without Festival ctest shows
// this test skipped and the rest of the program passed.
TEST(SampleCorpus, FestivalSpeaksWithAudio)
{
    const FestivalStatus festival = findFestival();
    if (!festival.available)
        DV_SKIP_OR_FAIL_IN_CI(festival.problem);
    dvtest::TempDir dir;
    SampleCorpusOptions o;
    o.sentences = 2;
    o.width = 160;
    o.height = 120;
    o.speech = SpeechSource::Festival;
    o.outDir = dir / "f";
    const auto s = generateSampleCorpus(o);
    EXPECT_TRUE(s.festival);
    for (const std::string &name : s.names) {
        const auto wav = o.outDir / (name + ".wav");
        ASSERT_TRUE(std::filesystem::exists(wav));
        const dv::TierSet tg = dv::io::readTextGrid(o.outDir / (name + ".TextGrid"));
        // 16 kHz mono 16-bit: the audio lasts as long as the phones (within 50 ms).
        const double seconds = double(std::filesystem::file_size(wav) - 44) / 32000.0;
        EXPECT_NEAR(seconds, tg.xmax, 0.05) << name;
    }
}

TEST(SampleCorpus, WithoutFestivalTheGeneratorSaysWhyNot)
{
    // Without Festival on PATH the generator says so and still makes the corpus.
    const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    setenv("PATH", "/nonexistent", 1);
    dvtest::TempDir dir;
    SampleCorpusOptions o;
    o.sentences = 2;
    o.width = 160;
    o.height = 120;
    o.outDir = dir / "none";
    const auto s = generateSampleCorpus(o);
    setenv("PATH", path.c_str(), 1);
    EXPECT_FALSE(s.festival);
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_NE(s.notes[0].find("Festival is not installed"), std::string::npos) << s.notes[0];
    EXPECT_TRUE(std::filesystem::exists(o.outDir / "sample-0001.mp4"));
    EXPECT_FALSE(std::filesystem::exists(o.outDir / "sample-0001.wav"));
}

TEST(SampleCorpus, ShippedLabelsCoverEverySentence)
{
    const auto &sentences = builtinSentences();
    const auto &speech = shippedSpeech();
    ASSERT_EQ(sentences.size(), 720u);
    ASSERT_EQ(speech.size(), sentences.size());
    for (std::size_t i = 0; i < speech.size(); ++i) {
        EXPECT_EQ(speech[i].text, sentences[i]);
        ASSERT_GT(speech[i].phones.size(), 10u);
        for (const auto &p : speech[i].phones)
            ASSERT_TRUE(dv::PhoneSet::timit().parse(p.label)) << "Festival's \"" << p.label << "\" is in the phone set";
    }
}
