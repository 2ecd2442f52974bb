// The AAM on the sample corpus, as the paper uses it (§4.1): built from at most 30
// annotated frames (ground-truth landmarks standing in for a person's clicks), tracking
// utterances it was not built from, read back from their video files. The error is
// measured against the ground truth in % of the mouth width, and compared with OpenCV's
// pyramidal Lucas-Kanade point tracking from the same start.

#include "dv/aam/aammodel.h"
#include "dv/aam/fitter.h"
#include "dv/aam/landmarkscheme.h"
#include "dv/aam/procrustes.h"
#include "dv/aam/tracker.h"
#include "dv/media/video.h"
#include "dv/sample/samplecorpus.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <tuple>

using namespace dv;
using namespace dv::aam;

namespace {

struct Errors
{
    std::vector<double> values; // per point and frame, fraction of the mouth width
    double quantile(double q) const
    {
        std::vector<double> v = values;
        std::sort(v.begin(), v.end());
        return v.empty() ? 0 : v[std::size_t(double(v.size() - 1) * q)];
    }
};

void addErrors(Errors &e, const Shape2d &tracked, const std::array<sample::Point2, 34> &truth)
{
    const double width = std::hypot(truth[20].x - truth[14].x, truth[20].y - truth[14].y);
    for (std::size_t i = 0; i < 34; ++i)
        e.values.push_back(std::hypot(tracked[i].x - truth[i].x, tracked[i].y - truth[i].y) / width);
}

Shape2d toShape(const std::array<sample::Point2, 34> &pts)
{
    return Shape2d(pts.begin(), pts.end());
}

// Frames spread over the shapes: farthest-point sampling on similarity-aligned shapes.
std::vector<std::pair<int, int>> spreadFrames(const std::vector<std::vector<std::array<sample::Point2, 34>>> &truth, int count)
{
    std::vector<std::pair<int, int>> all;
    std::vector<Shape2d> shapes;
    const Shape2d reference = toShape(truth[0][0]);
    for (int u = 0; u < int(truth.size()); ++u) {
        for (int k = 0; k < int(truth[std::size_t(u)].size()); k += 2) {
            const Shape2d s = toShape(truth[std::size_t(u)][std::size_t(k)]);
            shapes.push_back(alignSimilarity(s, reference).apply(s));
            all.emplace_back(u, k);
        }
    }
    std::vector<double> nearest(shapes.size(), 1e18);
    std::vector<std::pair<int, int>> picked;
    std::size_t current = 0;
    for (int n = 0; n < count; ++n) {
        picked.push_back(all[current]);
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            double d = 0;
            for (std::size_t p = 0; p < 34; ++p)
                d += std::hypot(shapes[i][p].x - shapes[current][p].x, shapes[i][p].y - shapes[current][p].y);
            nearest[i] = std::min(nearest[i], d);
        }
        current = std::size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    }
    return picked;
}

} // namespace

TEST(AamTracking, SampleCorpusUnseenUtterancesWithinTwoPercentOfMouthWidth)
{
    dvtest::TempDir dir;
    sample::SampleCorpusOptions o;
    o.outDir = dir / "corpus";
    o.sentences = 14;
    o.seed = 21;
    o.speech = sample::SpeechSource::Shipped;
    const sample::SampleCorpusSummary corpus = sample::generateSampleCorpus(o);
    std::vector<std::vector<std::array<sample::Point2, 34>>> truth;
    for (const std::string &name : corpus.names)
        truth.push_back(sample::readLandmarksCsv(o.outDir / (name + ".landmarks.csv")));

    // Build from 30 frames of the first 8 utterances.
    const int trainingUtterances = 8;
    std::vector<std::vector<std::array<sample::Point2, 34>>> trainTruth(truth.begin(), truth.begin() + trainingUtterances);
    std::vector<TrainingFrame> frames;
    for (const auto &[u, k] : spreadFrames(trainTruth, 30)) {
        VideoReader video(o.outDir / (corpus.names[std::size_t(u)] + ".mp4"));
        frames.push_back({video.frame(k), toShape(truth[std::size_t(u)][std::size_t(k)])});
    }
    const AamModel model = AamModel::build(LandmarkScheme::lipsAndJaw34(), frames, {});
    std::printf("model: %s\n", model.summary().c_str());

    // Track the other utterances from the first annotated frame (of another utterance).
    std::vector<TrackInput> inputs;
    for (std::size_t u = trainingUtterances; u < corpus.names.size(); ++u)
        inputs.push_back({o.outDir / (corpus.names[u] + ".mp4"), {}, frames.front().shape});
    TrackSummary summary;
    const auto tracks = trackVideos(model, inputs, {}, {}, &summary);
    std::printf("tracking: %s\n", summary.briefReport().c_str());

    Errors aam, lk;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const auto &gt = truth[trainingUtterances + i];
        ASSERT_EQ(tracks[i].size(), gt.size());
        for (std::size_t k = 0; k < gt.size(); ++k)
            addErrors(aam, tracks[i][k].shape, gt[k]);
        // Baseline: pyramidal Lucas-Kanade, from the same start, frame to frame.
        VideoReader video(inputs[i].video);
        std::vector<cv::Point2f> points;
        for (const Point2d &p : inputs[i].fallbackStart)
            points.emplace_back(float(p.x), float(p.y));
        cv::Mat previous;
        for (std::int64_t k = 0; k < video.info().frameCount; ++k) {
            const Image img = video.frame(k);
            cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t *>(img.pixels.data())), grey;
            cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
            if (!previous.empty()) {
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
            addErrors(lk, s, gt[std::size_t(k)]);
        }
    }
    // Where the error is: per contour, and per frame of the first tracked utterance.
    for (const auto &[name, lo, hi] : {std::tuple{"jaw", 0, 14}, {"outer lip", 14, 26}, {"inner lip", 26, 34}}) {
        Errors part;
        for (std::size_t k = 0; k < aam.values.size(); ++k)
            if (int(k % 34) >= lo && int(k % 34) < hi)
                part.values.push_back(aam.values[k]);
        std::printf("  %-9s median %.2f%%, p95 %.2f%%\n", name, 100 * part.quantile(0.5), 100 * part.quantile(0.95));
    }
    if (const char *dump = std::getenv("DV_TRACKING_DUMP")) {
        // Frames of the first tracked utterance with ground truth (green) and track (red).
        VideoReader video(inputs[0].video);
        for (std::size_t k = 0; k < tracks[0].size(); ++k) {
            const Image img = video.frame(std::int64_t(k));
            cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t *>(img.pixels.data())), big;
            cv::resize(rgb, big, cv::Size(), 2, 2, cv::INTER_NEAREST);
            const auto &gt = truth[trainingUtterances][k];
            for (std::size_t p = 0; p < 34; ++p) {
                cv::circle(big, cv::Point(int(gt[p].x * 2), int(gt[p].y * 2)), 2, cv::Scalar(0, 255, 0), -1);
                cv::circle(big, cv::Point(int(tracks[0][k].shape[p].x * 2), int(tracks[0][k].shape[p].y * 2)), 2,
                           cv::Scalar(255, 0, 0), -1);
            }
            cv::Mat bgr;
            cv::cvtColor(big, bgr, cv::COLOR_RGB2BGR);
            cv::imwrite(std::string(dump) + "/frame" + std::to_string(k) + ".png", bgr);
        }
    }
    if (std::getenv("DV_TRACKING_DETAIL")) {
        for (std::size_t k = 0; k < tracks[0].size(); ++k) {
            double e = 0;
            for (std::size_t p = 0; p < 34; ++p)
                e = std::max(e, aam.values[k * 34 + p]);
            std::printf("  frame %zu: max error %.2f%%, residual %.3f%s%s\n", k, 100 * e, tracks[0][k].residual,
                        tracks[0][k].flagged ? " flagged" : "", tracks[0][k].reinitialised ? " reinit" : "");
        }
    }
    // The flags: a frame whose worst point is off by more than 5% of the mouth width is a
    // failed fit; how many of those are flagged, and how many flags are false alarms.
    int frameCount = 0, failures = 0, failuresFlagged = 0, flagged = 0, falseAlarms = 0;
    double worstUnflagged = 0;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        const auto &gt = truth[trainingUtterances + i];
        for (std::size_t k = 0; k < gt.size(); ++k) {
            Errors frame;
            addErrors(frame, tracks[i][k].shape, gt[k]);
            const double worst = frame.quantile(1.0);
            const bool failed = worst > 0.05;
            ++frameCount;
            failures += failed;
            flagged += tracks[i][k].flagged;
            failuresFlagged += failed && tracks[i][k].flagged;
            falseAlarms += !failed && tracks[i][k].flagged;
            if (!tracks[i][k].flagged)
                worstUnflagged = std::max(worstUnflagged, worst);
        }
    }
    std::printf("flags: %d of %d frames flagged; %d frames failed (worst point > 5%% of the mouth width), %d of them "
                "flagged; %d false alarms; worst unflagged frame %.2f%%\n",
                flagged, frameCount, failures, failuresFlagged, falseAlarms, 100 * worstUnflagged);

    const double median = aam.quantile(0.5), p95 = aam.quantile(0.95);
    std::printf("AAM point error, %% of mouth width: median %.2f%%, 95th percentile %.2f%% (%zu points)\n",
                100 * median, 100 * p95, aam.values.size());
    std::printf("Lucas-Kanade baseline:            median %.2f%%, 95th percentile %.2f%%\n", 100 * lk.quantile(0.5),
                100 * lk.quantile(0.95));
    EXPECT_LT(median, 0.02);
    EXPECT_LT(p95, 0.05);
    // Flags a person can act on: every failure among them, and few enough to look at.
    EXPECT_EQ(failuresFlagged, failures);
    EXPECT_LT(flagged, frameCount / 10);
}
