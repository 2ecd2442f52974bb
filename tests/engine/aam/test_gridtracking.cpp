// The AAM on real video: the two GRID clips (tests/data/real/video), each with a reference
// for every frame from an independent landmark detector (face-api's 68-point net, checked
// by eye; tests/data/real/SOURCES.md). As a person would (§4.1), 10 frames spread over the
// clip are annotated ("imported" landmarks), the model is built from them and the clip
// tracked, all through the project as the studio does it; the other 65 frames are held out
// and measured against the reference, beside two baselines in the same run: linear
// interpolation between the 10 annotations, and OpenCV's pyramidal Lucas-Kanade tracking
// the points on from each annotation. The reference has its own jitter (about 1.5-2% of the mouth
// width), which is in every figure here.

#include "dv/aam/landmarkscheme.h"
#include "dv/aam/landmarkstore.h"
#include "dv/aam/pts.h"
#include "dv/aam/trackstore.h"
#include "dv/core/error.h"
#include "dv/media/video.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/store/corpusstore.h"
#include "dv/store/importer.h"
#include "dv/store/project.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace dv;
using namespace dv::aam;
using namespace dv::pipeline;

namespace {

constexpr int kFrames = 75;
constexpr int kAnnotated = 10;

struct Quantiles
{
    std::vector<double> values;
    double at(double q) const
    {
        std::vector<double> v = values;
        std::sort(v.begin(), v.end());
        return v.empty() ? 0 : v[std::size_t(double(v.size() - 1) * q)];
    }
};

// The clip's reference landmarks, frame by frame, in the 34-point scheme.
std::vector<Shape2d> referenceOf(const std::string &clip)
{
    std::vector<Shape2d> out;
    for (int k = 0; k < kFrames; ++k)
        out.push_back(
            readPtsForScheme(dvtest::dataPath("real/landmarks/" + clip + "/" + clip + "_" + std::to_string(k) + ".pts"),
                             LandmarkScheme::lipsAndJaw34()));
    return out;
}

// 10 frames evenly spread from the first to the last.
std::vector<int> annotatedFrames()
{
    std::vector<int> out;
    for (int i = 0; i < kAnnotated; ++i)
        out.push_back(int(std::lround(double(i) * (kFrames - 1) / (kAnnotated - 1))));
    return out;
}

// Linear interpolation between the annotated frames.
Shape2d interpolated(const std::vector<Shape2d> &reference, const std::vector<int> &annotated, int k)
{
    auto after = std::lower_bound(annotated.begin(), annotated.end(), k);
    if (after == annotated.end())
        return reference[std::size_t(annotated.back())];
    if (*after == k || after == annotated.begin())
        return reference[std::size_t(*after)];
    const int a = *(after - 1), b = *after;
    const double t = double(k - a) / double(b - a);
    Shape2d s = reference[std::size_t(a)];
    for (std::size_t p = 0; p < s.size(); ++p) {
        s[p].x += t * (reference[std::size_t(b)][p].x - s[p].x);
        s[p].y += t * (reference[std::size_t(b)][p].y - s[p].y);
    }
    return s;
}

// Pyramidal Lucas-Kanade (OpenCV, 21x21 windows, 3 levels), each point followed frame to
// frame from the last annotated frame; annotated frames are their annotation.
std::vector<Shape2d> lucasKanade(const std::string &clip, const std::vector<Shape2d> &reference,
                                 const std::vector<int> &annotated)
{
    VideoReader video(dvtest::dataPath("real/video/" + clip + ".mpg"));
    std::vector<Shape2d> out;
    std::vector<cv::Point2f> points;
    cv::Mat previous;
    for (int k = 0; k < kFrames; ++k) {
        const Image img = video.frame(k);
        cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t *>(img.pixels.data())), grey;
        cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
        if (std::binary_search(annotated.begin(), annotated.end(), k)) {
            points.clear();
            for (const Point2d &p : reference[std::size_t(k)])
                points.emplace_back(float(p.x), float(p.y));
        } else if (!previous.empty()) {
            std::vector<cv::Point2f> next;
            std::vector<unsigned char> status;
            std::vector<float> err;
            cv::calcOpticalFlowPyrLK(previous, grey, points, next, status, err, cv::Size(21, 21), 3);
            for (std::size_t p = 0; p < points.size(); ++p)
                if (status[p])
                    points[p] = next[p];
        }
        previous = grey;
        Shape2d s;
        for (const cv::Point2f &p : points)
            s.push_back({p.x, p.y});
        out.push_back(std::move(s));
    }
    return out;
}

double mouthWidth(const Shape2d &s)
{
    const LandmarkScheme &scheme = LandmarkScheme::lipsAndJaw34();
    const Point2d &l = s[std::size_t(scheme.leftCorner())], &r = s[std::size_t(scheme.rightCorner())];
    return std::hypot(r.x - l.x, r.y - l.y);
}

struct Errors
{
    Quantiles lips, jaw;
    std::vector<double> worst; // per held-out frame, its worst point
};

// Point errors of `shape` against the reference in fractions of the reference's mouth width.
void addErrors(Errors &e, const Shape2d &shape, const Shape2d &reference)
{
    const LandmarkScheme &scheme = LandmarkScheme::lipsAndJaw34();
    const double width = mouthWidth(reference);
    double worst = 0;
    for (int p = 0; p < scheme.pointCount(); ++p) {
        const double d = std::hypot(shape[std::size_t(p)].x - reference[std::size_t(p)].x,
                                    shape[std::size_t(p)].y - reference[std::size_t(p)].y)
            / width;
        (p < 14 ? e.jaw : e.lips).values.push_back(d);
        worst = std::max(worst, d);
    }
    e.worst.push_back(worst);
}

// The largest of the last `count` values (one frame's points).
double worstOf(const Quantiles &q, std::size_t count)
{
    return *std::max_element(q.values.end() - std::ptrdiff_t(count), q.values.end());
}

// One clip through the project: import, annotate 10 frames, build, track, read the track back.
struct ClipRun
{
    explicit ClipRun(const std::string &clipName, const TrackOptions &options = {})
        : clip(clipName)
        , reference(referenceOf(clipName))
        , annotated(annotatedFrames())
    {
        project = Project::create(dir / "grid.dvproj");
        const ImportSummary imported
            = importSources(*project, {sourceFromFiles({dvtest::dataPath("real/video/" + clip + ".mpg")})}, {});
        if (imported.imported != 1)
            throw Error(clip + ": " + imported.briefReport());
        utterance = *CorpusStore(*project).findUtterance(clip);
        std::vector<LandmarkAnnotation> annotations;
        for (int k : annotated)
            annotations.push_back({k, LandmarkScheme::lipsAndJaw34().name(), reference[std::size_t(k)], "imported"});
        LandmarkStore(*project).setLandmarks(utterance, annotations);
        model = buildProjectModel(*project, {});
        summary = trackProject(*project, model, {utterance}, options);
        track = TrackStore(*project).track(utterance, model.id);
    }

    std::string clip;
    std::vector<Shape2d> reference;
    std::vector<int> annotated;
    dvtest::TempDir dir;
    std::unique_ptr<Project> project;
    std::int64_t utterance = 0;
    ProjectModel model;
    TrackSummary summary;
    std::vector<StoredTrackFrame> track;
};

} // namespace

// On each clip, the AAM's lips beat interpolating between the annotations, typical and
// large error; the jaw and the flags are reported.
TEST(GridTracking, RealClipsHeldOutFramesBeatInterpolation)
{
    for (const std::string clip : {"grid-bbaf2n", "grid-id2_vcd_swwp2s"}) {
        SCOPED_TRACE(clip);
        const ClipRun run(clip);
        ASSERT_EQ(run.track.size(), std::size_t(kFrames));
        std::printf("%s: model %s\n  tracking: %s\n", clip.c_str(), run.model.model.summary().c_str(),
                    run.summary.briefReport().c_str());
        const std::vector<Shape2d> lk = lucasKanade(clip, run.reference, run.annotated);
        Errors aam, interp, flow;
        int failed = 0, failedFlagged = 0, failedLips = 0, failedLipsFlagged = 0, flagged = 0, heldOut = 0;
        for (int k = 0; k < kFrames; ++k) {
            if (std::binary_search(run.annotated.begin(), run.annotated.end(), k)) {
                EXPECT_TRUE(run.track[std::size_t(k)].annotated) << "frame " << k;
                continue;
            }
            ++heldOut;
            const Shape2d &ref = run.reference[std::size_t(k)];
            addErrors(aam, run.track[std::size_t(k)].points, ref);
            addErrors(interp, interpolated(run.reference, run.annotated, k), ref);
            addErrors(flow, lk[std::size_t(k)], ref);
            const bool bad = aam.worst.back() > 0.05, flag = run.track[std::size_t(k)].flagged;
            const bool badLips = worstOf(aam.lips, 20) > 0.05;
            failed += bad;
            failedFlagged += bad && flag;
            failedLips += badLips;
            failedLipsFlagged += badLips && flag;
            flagged += flag;
            if (std::getenv("DV_TRACKING_DETAIL"))
                std::printf("  frame %2d: worst %.2f%% (interpolation %.2f%%), residual %.3f%s\n", k,
                            100 * aam.worst.back(), 100 * interp.worst.back(), run.track[std::size_t(k)].residual,
                            flag ? " flagged" : "");
        }
        std::printf("  %d held-out frames; error in %% of the mouth width against the detector's reference (which "
                    "jitters itself):\n",
                    heldOut);
        std::printf("    AAM            lips median %.2f%%, p95 %.2f%%; jaw median %.2f%%, p95 %.2f%%\n",
                    100 * aam.lips.at(0.5), 100 * aam.lips.at(0.95), 100 * aam.jaw.at(0.5), 100 * aam.jaw.at(0.95));
        std::printf("    interpolation  lips median %.2f%%, p95 %.2f%%; jaw median %.2f%%, p95 %.2f%%\n",
                    100 * interp.lips.at(0.5), 100 * interp.lips.at(0.95), 100 * interp.jaw.at(0.5),
                    100 * interp.jaw.at(0.95));
        std::printf("    Lucas-Kanade   lips median %.2f%%, p95 %.2f%%; jaw median %.2f%%, p95 %.2f%%\n",
                    100 * flow.lips.at(0.5), 100 * flow.lips.at(0.95), 100 * flow.jaw.at(0.5), 100 * flow.jaw.at(0.95));
        std::printf("  flags: %d of %d held-out frames have a point more than 5%% off, %d of them flagged; %d with a "
                    "lip point more than 5%% off, %d of them flagged; %d flagged in all (%.1f%%)\n",
                    failed, heldOut, failedFlagged, failedLips, failedLipsFlagged, flagged, 100.0 * flagged / heldOut);
        // The lips, which the paper's units are made of (§4.1), beat both baselines, typical
        // and large error. The jaw beats Lucas-Kanade, and interpolation's median, by a thin
        // margin (with the jaw rim, AamBuildOptions::jawRim: bbaf2n 2.08% against 2.15%,
        // id2_vcd_swwp2s 2.44% against 2.47%); its p95 is reported, not asserted: it does
        // not beat interpolation's (bbaf2n 6.64% against 6.41%, id2_vcd_swwp2s 6.03% against
        // 5.72%; without the rim 7.76% and 6.34%). The GRID speakers' jaws hardly move, and
        // the detector's jaw is its least steady part, 3.4% worst-point jitter
        // (tests/data/real/SOURCES.md).
        EXPECT_LT(aam.lips.at(0.5), interp.lips.at(0.5)) << "lips, median";
        EXPECT_LT(aam.lips.at(0.95), interp.lips.at(0.95)) << "lips, 95th percentile";
        EXPECT_LT(aam.lips.at(0.5), flow.lips.at(0.5)) << "lips, median, against Lucas-Kanade";
        EXPECT_LT(aam.lips.at(0.95), flow.lips.at(0.95)) << "lips, 95th percentile, against Lucas-Kanade";
        EXPECT_LT(aam.jaw.at(0.5), flow.jaw.at(0.5)) << "jaw, median, against Lucas-Kanade";
        EXPECT_LT(aam.jaw.at(0.95), flow.jaw.at(0.95)) << "jaw, 95th percentile, against Lucas-Kanade";
        EXPECT_LT(aam.jaw.at(0.5), interp.jaw.at(0.5)) << "jaw, median";
        // The flags: few, and a flagged frame is most often a real failure. Their recall is
        // low and reported (measured: bbaf2n 3 of 21 frames with a point more than 5% off,
        // 1 of 4 with a lip point, 4.6% of the frames flagged; id2_vcd_swwp2s 4 of 27 and
        // 4 of 13, 6.2%). The goal, 90% recall with under 10% flagged, cannot be met
        // here: a third of the held-out frames have a point more than 5% off this
        // reference, so flagging under 10% of the frames catches under a third of them.
        EXPECT_LT(10 * flagged, heldOut) << "a tenth of the frames or more flagged";
        EXPECT_GE(2 * failedFlagged, flagged) << "most flags are false alarms";
    }
}

// Not run by ctest: how the flags were chosen on real video, calibrated on grid-bbaf2n
// (DV_CLIP chooses the clip); RealClipsHeldOutFramesBeatInterpolation checks them on
// grid-id2_vcd_swwp2s. Tracks the clip as the test does (default options, both ways) and
// prints, for thresholds on the two ways' disagreement (TrackOptions::maxDisagreement) and
// on the residual relative to the clip's median (TrackOptions::residualRatio), with the
// other flags as they are, the recall of frames with a point more than 5% off the
// reference (all points; lips only) and the share of frames flagged. Run:
// test_gridtracking --gtest_also_run_disabled_tests --gtest_filter=*Calibrate*
TEST(GridTracking, DISABLED_CalibrateFlags)
{
    const char *clip = std::getenv("DV_CLIP") ? std::getenv("DV_CLIP") : "grid-bbaf2n";
    const ClipRun run(clip);
    TrackInput input;
    input.video = dvtest::dataPath(std::string("real/video/") + clip + ".mpg");
    for (int k : run.annotated)
        input.annotations[k] = run.reference[std::size_t(k)];
    input.fallbackStart = run.reference[0];
    TrackOptions options;
    options.maxDisagreement = 0;
    options.residualRatio = 0;
    const auto frames = trackVideo(run.model.model, input, options);
    struct Row
    {
        double worst, worstLips, disagreement, residual;
        bool flaggedOtherwise;
    };
    std::vector<Row> rows;
    std::vector<double> residuals;
    for (int k = 0; k < kFrames; ++k) {
        const TrackedFrame &f = frames[std::size_t(k)];
        if (f.annotated)
            continue;
        Errors e;
        addErrors(e, f.shape, run.reference[std::size_t(k)]);
        rows.push_back({e.worst.back(), worstOf(e.lips, 20), f.disagreement, f.residual, f.flagged});
        residuals.push_back(f.residual);
        if (std::getenv("DV_TRACKING_DETAIL"))
            std::printf("  frame %2d: worst %.2f%%, lips %.2f%%, disagreement %.2f%%, residual %.3f%s\n", k,
                        100 * e.worst.back(), 100 * worstOf(e.lips, 20), 100 * f.disagreement, f.residual,
                        f.flagged ? " flagged" : "");
    }
    std::sort(residuals.begin(), residuals.end());
    const double median = residuals[residuals.size() / 2];
    for (double g : {0.0, 0.03, 0.05, 0.08, 0.12}) {
        for (double q : {0.0, 1.3, 1.5, 1.75, 2.0, 2.5}) {
            int failed = 0, caught = 0, failedLips = 0, caughtLips = 0, flagged = 0;
            for (const Row &r : rows) {
                const bool flag
                    = r.flaggedOtherwise || (g > 0 && r.disagreement > g) || (q > 0 && r.residual > q * median);
                flagged += flag;
                failed += r.worst > 0.05;
                caught += r.worst > 0.05 && flag;
                failedLips += r.worstLips > 0.05;
                caughtLips += r.worstLips > 0.05 && flag;
            }
            std::printf(
                "%s  disagreement %2.0f%%  ratio %.2f: all points %2d of %2d failures flagged, lips %2d of %2d; "
                "%2d of %zu frames flagged (%.1f%%)\n",
                clip, 100 * g, q, caught, failed, caughtLips, failedLips, flagged, rows.size(),
                100.0 * flagged / double(rows.size()));
        }
    }
}
