#include "dv/pipeline/aamworkflow.h"

#include "dv/aam/landmarkscheme.h"
#include "dv/aam/landmarkstore.h"
#include "dv/aam/procrustes.h"
#include "dv/aam/trackstore.h"
#include "dv/core/error.h"
#include "dv/media/video.h"
#include "dv/sample/samplecorpus.h"
#include "dv/store/corpusstore.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace dv::pipeline {

using namespace dv::aam;


std::vector<std::size_t> farthestPoints(const std::vector<std::vector<double>> &features, int count)
{
    std::vector<std::size_t> picked;
    if (features.empty() || count <= 0)
        return picked;
    std::vector<double> nearest(features.size(), 1e300);
    std::size_t current = 0;
    for (int n = 0; n < count && n < int(features.size()); ++n) {
        picked.push_back(current);
        for (std::size_t i = 0; i < features.size(); ++i) {
            double d = 0;
            for (std::size_t k = 0; k < features[i].size(); ++k) {
                const double x = features[i][k] - features[current][k];
                d += x * x;
            }
            nearest[i] = std::min(nearest[i], d);
        }
        current = std::size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
        if (nearest[current] <= 0)
            break; // everything left is a duplicate
    }
    return picked;
}

std::vector<FrameRef> suggestFrames(Project &project, int count, int step, const ProgressCallback &progress)
{
    std::vector<FrameRef> refs;
    std::vector<std::vector<double>> features;
    const auto utterances = CorpusStore(project).utterances();
    const LandmarkStore landmarks(project);
    for (std::size_t u = 0; u < utterances.size(); ++u) {
        const UtteranceSummary &s = utterances[u];
        reportProgress(progress, double(u) / double(std::max<std::size_t>(1, utterances.size())), s.name);
        if (s.videoPath.empty())
            continue;
        std::set<std::int64_t> annotated;
        for (const LandmarkAnnotation &a : landmarks.landmarks(s.id))
            annotated.insert(a.frame);
        VideoReader video(s.videoPath);
        for (std::int64_t k = 0; k < video.info().frameCount; k += std::max(1, step)) {
            if (annotated.count(k))
                continue;
            const Image img = video.frame(k);
            const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t *>(img.pixels.data()));
            cv::Mat grey, small;
            cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
            cv::resize(grey, small, cv::Size(24, 18), 0, 0, cv::INTER_AREA);
            std::vector<double> f;
            double mean = 0;
            for (int i = 0; i < small.rows * small.cols; ++i)
                mean += small.data[i];
            mean /= double(small.rows * small.cols);
            for (int i = 0; i < small.rows * small.cols; ++i)
                f.push_back(double(small.data[i]) - mean);
            features.push_back(std::move(f));
            refs.push_back({s.id, k});
        }
    }
    std::vector<FrameRef> out;
    for (std::size_t i : farthestPoints(features, count))
        out.push_back(refs[i]);
    reportProgress(progress, 1.0, "done");
    return out;
}

std::optional<std::filesystem::path> groundTruthFor(const std::filesystem::path &video)
{
    std::filesystem::path p = video;
    p.replace_extension(".landmarks.csv");
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec))
        return p;
    return std::nullopt;
}

int annotateFromGroundTruth(Project &project, int count, const ProgressCallback &progress)
{
    struct Candidate
    {
        std::int64_t utterance;
        std::int64_t frame;
        Shape2d shape;
    };
    std::vector<Candidate> candidates;
    std::vector<std::vector<double>> features;
    const auto utterances = CorpusStore(project).utterances();
    Shape2d reference;
    for (std::size_t u = 0; u < utterances.size(); ++u) {
        const UtteranceSummary &s = utterances[u];
        reportProgress(progress, 0.8 * double(u) / double(std::max<std::size_t>(1, utterances.size())), s.name);
        const auto truth = s.videoPath.empty() ? std::nullopt : groundTruthFor(s.videoPath);
        if (!truth)
            continue;
        const auto frames = sample::readLandmarksCsv(*truth);
        for (std::size_t k = 0; k < frames.size(); k += 2) {
            Shape2d shape(frames[k].begin(), frames[k].end());
            if (reference.empty())
                reference = shape;
            // Spread over mouth shapes: compare shapes with the head's pose taken out.
            const Shape2d aligned = alignSimilarity(shape, reference).apply(shape);
            std::vector<double> f;
            for (const Point2d &p : aligned) {
                f.push_back(p.x);
                f.push_back(p.y);
            }
            features.push_back(std::move(f));
            candidates.push_back({s.id, std::int64_t(k), std::move(shape)});
        }
    }
    if (candidates.empty())
        throw Error(project.path().string(), 0,
                    "has no utterance with ground-truth landmarks (only the sample corpus has them)");
    std::map<std::int64_t, std::vector<LandmarkAnnotation>> byUtterance;
    const std::vector<std::size_t> picked = farthestPoints(features, count);
    for (std::size_t i : picked)
        byUtterance[candidates[i].utterance].push_back(
            {candidates[i].frame, LandmarkScheme::lipsAndJaw34().name(), candidates[i].shape, "ground truth"});
    for (const auto &[utterance, annotations] : byUtterance)
        LandmarkStore(project).setLandmarks(utterance, annotations);
    reportProgress(progress, 1.0, "done");
    return int(picked.size());
}

ProjectModel buildProjectModel(Project &project, const AamBuildOptions &options, const ProgressCallback &progress)
{
    const LandmarkScheme &scheme = LandmarkScheme::lipsAndJaw34();
    std::vector<TrainingFrame> frames;
    const auto utterances = CorpusStore(project).utterances();
    const LandmarkStore landmarks(project);
    const double annotatedFrames = double(std::max(1, landmarks.count()));
    for (const UtteranceSummary &s : utterances) {
        const auto annotations = landmarks.landmarks(s.id);
        if (annotations.empty())
            continue;
        if (s.videoPath.empty())
            throw Error(s.name + " has landmark annotations but no video");
        VideoReader video(s.videoPath);
        for (const LandmarkAnnotation &a : annotations) {
            reportProgress(progress, 0.2 * double(frames.size()) / annotatedFrames,
                           "reading annotated frames");
            if (a.scheme != scheme.name())
                throw Error(s.name + ", frame " + std::to_string(a.frame) + ": landmarks of the scheme " + a.scheme +
                            ", not " + scheme.name());
            frames.push_back({video.frame(a.frame), a.points});
        }
    }
    if (frames.size() < 3)
        throw Error("the project has " + std::to_string(frames.size()) +
                    " annotated frames; an appearance model needs at least 3 (annotate frames in the landmarks editor, "
                    "or 'dvtool landmarks import')");
    ProjectModel pm;
    pm.model = AamModel::build(scheme, frames, options, [&](double f, std::string_view step) {
        return !progress || progress(0.2 + 0.75 * f, step);
    });
    StoredModel stored;
    stored.name = "AAM from " + std::to_string(frames.size()) + " frames";
    stored.kind = "aam";
    stored.scheme = scheme.name();
    stored.settings = options.describe();
    stored.summary = pm.model.summary();
    pm.id = ModelStore(project).addModel(stored, pm.model.serialize());
    reportProgress(progress, 1.0, "done");
    return pm;
}

std::optional<ProjectModel> loadNewestModel(Project &project)
{
    const auto stored = ModelStore(project).newestModel("aam");
    if (!stored)
        return std::nullopt;
    try {
        return ProjectModel{stored->id, AamModel::deserialize(ModelStore(project).modelData(stored->id))};
    } catch (const Error &e) {
        // Refused, never used: say which model and what to do.
        throw Error(project.path().string(), 0,
                    "model " + std::to_string(stored->id) + " (" + stored->name + ") cannot be used: " + e.what()
                        + "; build the appearance model again");
    }
}

TrackSummary trackProject(Project &project, const ProjectModel &model, const std::vector<std::int64_t> &which,
                          const TrackOptions &options, const ProgressCallback &progress)
{
    const auto utterances = CorpusStore(project).utterances();
    const LandmarkStore landmarks(project);
    // Where to start utterances that have no annotation of their own: the annotation
    // nearest the mean mouth (the camera set-up is the same across a corpus).
    Shape2d fallback;
    double best = 1e300;
    for (const UtteranceSummary &s : utterances) {
        for (const LandmarkAnnotation &a : landmarks.landmarks(s.id)) {
            Similarity pose;
            const auto p = model.model.shapeParams(a.points, &pose);
            double d = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
                d += p[i] * p[i] / std::max(1e-12, model.model.shapeVariances()[i]);
            if (d < best) {
                best = d;
                fallback = a.points;
            }
        }
    }
    if (fallback.empty())
        throw Error("the project has no annotated frame to start tracking from");
    std::vector<TrackInput> inputs;
    std::vector<std::int64_t> ids;
    for (const UtteranceSummary &s : utterances) {
        if (s.videoPath.empty())
            continue;
        if (!which.empty() && std::find(which.begin(), which.end(), s.id) == which.end())
            continue;
        TrackInput in;
        in.video = s.videoPath;
        for (const LandmarkAnnotation &a : landmarks.landmarks(s.id))
            in.annotations[a.frame] = a.points;
        in.fallbackStart = fallback;
        inputs.push_back(std::move(in));
        ids.push_back(s.id);
    }
    if (inputs.empty())
        throw Error("there is no utterance with video to track");
    TrackSummary summary;
    const auto tracks = trackVideos(model.model, inputs, options, progress, &summary);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        std::vector<StoredTrackFrame> frames;
        for (std::size_t k = 0; k < tracks[i].size(); ++k) {
            const TrackedFrame &f = tracks[i][k];
            frames.push_back({std::int64_t(k), f.shape, f.c, f.residual, f.flagged, f.reinitialised, f.annotated});
        }
        TrackStore(project).setTrack(ids[i], model.id, frames);
    }
    return summary;
}

std::string TrackAccuracy::briefReport() const
{
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "median %.2f%%, 95th percentile %.2f%% of the mouth width over %d tracked frames of %d utterances "
                  "(%d annotated frames not counted); %d frames off by more than %.0f%%, %d of them flagged; %d "
                  "flagged in all",
                  100 * medianError, 100 * p95Error, frames, utterances, annotatedFrames, failedFrames, 100 * failure,
                  failedAndFlagged, flaggedFrames);
    return buf;
}

std::optional<TrackAccuracy> trackAccuracy(Project &project, const std::vector<std::int64_t> &which, double failure)
{
    const auto model = ModelStore(project).newestModel("aam");
    if (!model)
        return std::nullopt;
    TrackAccuracy a;
    a.failure = failure;
    std::vector<double> errors;
    const TrackStore tracks(project);
    for (const UtteranceSummary &s : CorpusStore(project).utterances()) {
        if (!which.empty() && std::find(which.begin(), which.end(), s.id) == which.end())
            continue;
        const auto truthFile = s.videoPath.empty() ? std::nullopt : groundTruthFor(s.videoPath);
        if (!truthFile)
            continue;
        const auto track = tracks.track(s.id, model->id);
        if (track.empty())
            continue;
        const auto truth = sample::readLandmarksCsv(*truthFile);
        ++a.utterances;
        for (const StoredTrackFrame &f : track) {
            if (f.frame < 0 || std::size_t(f.frame) >= truth.size() || f.points.size() != truth[0].size())
                continue;
            // An annotated frame keeps its annotation, here the ground truth itself: its
            // error is zero by construction and says nothing about the tracker.
            if (f.annotated) {
                ++a.annotatedFrames;
                continue;
            }
            const auto &gt = truth[std::size_t(f.frame)];
            const LandmarkScheme &scheme = LandmarkScheme::lipsAndJaw34();
            const auto &l = gt[std::size_t(scheme.leftCorner())], &r = gt[std::size_t(scheme.rightCorner())];
            const double width = std::max(1e-9, std::hypot(r.x - l.x, r.y - l.y));
            double worst = 0;
            for (std::size_t i = 0; i < gt.size(); ++i) {
                const double e = std::hypot(f.points[i].x - gt[i].x, f.points[i].y - gt[i].y) / width;
                errors.push_back(e);
                worst = std::max(worst, e);
            }
            ++a.frames;
            a.flaggedFrames += f.flagged;
            if (worst > failure) {
                ++a.failedFrames;
                a.failedAndFlagged += f.flagged;
            }
        }
    }
    if (errors.empty())
        return std::nullopt;
    std::sort(errors.begin(), errors.end());
    auto quantile = [&](double q) { return errors[std::size_t(q * double(errors.size() - 1))]; };
    a.medianError = quantile(0.5);
    a.p95Error = quantile(0.95);
    return a;
}

} // namespace dv::pipeline
