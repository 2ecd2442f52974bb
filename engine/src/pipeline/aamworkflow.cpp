#include "dv/pipeline/aamworkflow.h"

#include "dv/aam/imagesetstore.h"
#include "dv/aam/landmarkscheme.h"
#include "dv/aam/landmarkstore.h"
#include "dv/aam/procrustes.h"
#include "dv/aam/trackstore.h"
#include "dv/core/error.h"
#include "dv/media/stillimage.h"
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
#include <cstring>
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

const char *trainingDataName(TrainingData from)
{
    switch (from) {
    case TrainingData::Frames: return "frames";
    case TrainingData::Images: return "images";
    case TrainingData::All: break;
    }
    return "all";
}

bool parseTrainingData(std::string_view name, TrainingData *from)
{
    for (TrainingData t : {TrainingData::All, TrainingData::Frames, TrainingData::Images}) {
        if (name == trainingDataName(t)) {
            *from = t;
            return true;
        }
    }
    return false;
}

namespace {

// The part of a photo round its shape, with a margin of 40% of the shape's size on every
// side (the model samples inside the shape's mesh only; the margin keeps the pyramid's
// smoothing of the border away from it), and the shape moved into it.
TrainingFrame cropForTraining(const Image &image, const Shape2d &shape)
{
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Point2d &p : shape) {
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    const double margin = 0.4 * std::max(x1 - x0, y1 - y0) + 4;
    const int left = std::clamp(int(std::floor(x0 - margin)), 0, image.width - 1);
    const int top = std::clamp(int(std::floor(y0 - margin)), 0, image.height - 1);
    const int right = std::clamp(int(std::ceil(x1 + margin)), left + 1, image.width);
    const int bottom = std::clamp(int(std::ceil(y1 + margin)), top + 1, image.height);
    TrainingFrame f;
    f.image.width = right - left;
    f.image.height = bottom - top;
    f.image.channels = image.channels;
    f.image.pixels.resize(std::size_t(f.image.width) * std::size_t(f.image.height) * std::size_t(image.channels));
    for (int y = 0; y < f.image.height; ++y)
        std::memcpy(f.image.row(y), image.row(top + y) + std::size_t(left) * std::size_t(image.channels),
                    std::size_t(f.image.width) * std::size_t(image.channels));
    for (const Point2d &p : shape)
        f.shape.push_back({p.x - left, p.y - top});
    return f;
}

} // namespace

ProjectModel buildProjectModel(Project &project, const AamBuildOptions &options, const ProgressCallback &progress,
                               TrainingData from)
{
    const LandmarkScheme &scheme = LandmarkScheme::lipsAndJaw34();
    std::vector<TrainingFrame> frames;
    const LandmarkStore landmarks(project);
    const ImageSetStore imageSets(project);
    const bool useFrames = from != TrainingData::Images, useImages = from != TrainingData::Frames;
    const double annotated =
        double(std::max(1, (useFrames ? landmarks.count() : 0) + (useImages ? imageSets.count() : 0)));
    if (useFrames) {
        for (const UtteranceSummary &s : CorpusStore(project).utterances()) {
            const auto annotations = landmarks.landmarks(s.id);
            if (annotations.empty())
                continue;
            if (s.videoPath.empty())
                throw Error(s.name + " has landmark annotations but no video");
            VideoReader video(s.videoPath);
            for (const LandmarkAnnotation &a : annotations) {
                reportProgress(progress, 0.2 * double(frames.size()) / annotated, "reading annotated frames");
                if (a.scheme != scheme.name())
                    throw Error(s.name + ", frame " + std::to_string(a.frame) + ": landmarks of the scheme " + a.scheme +
                                ", not " + scheme.name());
                frames.push_back({video.frame(a.frame), a.points});
            }
        }
    }
    const std::size_t videoFrames = frames.size();
    if (useImages) {
        for (const ImageSetInfo &set : imageSets.sets()) {
            for (const ImageAnnotation &a : imageSets.landmarksOfSet(set.id)) {
                reportProgress(progress, 0.2 * double(frames.size()) / annotated, "reading annotated images");
                const auto image = imageSets.image(a.image);
                if (a.scheme != scheme.name())
                    throw Error(image->path.string(), 0, "landmarks of the scheme " + a.scheme + ", not " + scheme.name());
                frames.push_back(cropForTraining(readStillImage(image->path), a.points));
            }
        }
    }
    const std::size_t images = frames.size() - videoFrames;
    if (frames.size() < 3)
        throw Error("the project has " + std::to_string(frames.size()) + " annotated " +
                    (from == TrainingData::Images ? "images" : from == TrainingData::Frames ? "frames" : "frames and images") +
                    "; an appearance model needs at least 3 (annotate frames or images in the landmarks editor, "
                    "or 'dvtool landmarks import' / 'dvtool images import')");
    ProjectModel pm;
    // The jaw rim (AamBuildOptions::jawRim) helps on video of one speaker against one
    // background and hurts on photos of different people against different ones (the iBUG
    // photos of test_imagesets: 5.7% of the mouth width after a fit without it, 19-22% with
    // it), so by default a model with images among its training frames has none.
    AamBuildOptions resolved = options;
    if (resolved.jawRim < 0)
        resolved.jawRim = images > 0 ? 0.0 : AamBuildOptions::kDefaultJawRim;
    pm.model = AamModel::build(scheme, frames, resolved, [&](double f, std::string_view step) {
        return !progress || progress(0.2 + 0.75 * f, step);
    });
    StoredModel stored;
    stored.name = "AAM from " + std::to_string(videoFrames) + " frames";
    if (images > 0)
        stored.name += " and " + std::to_string(images) + " images";
    stored.kind = "aam";
    stored.scheme = scheme.name();
    stored.settings = resolved.describe() + ", from " + trainingDataName(from);
    stored.summary = pm.model.summary();
    pm.id = ModelStore(project).addModel(stored, pm.model.serialize());
    reportProgress(progress, 1.0, "done");
    return pm;
}

namespace {

std::vector<double> thumbnail(const Image &img, const std::optional<FaceBox> &box)
{
    const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t *>(img.pixels.data()));
    cv::Rect r(0, 0, img.width, img.height);
    if (box) {
        r = cv::Rect(int(box->left), int(box->top), std::max(1, int(box->width)), std::max(1, int(box->height))) &
            cv::Rect(0, 0, img.width, img.height);
        if (r.area() <= 0)
            r = cv::Rect(0, 0, img.width, img.height);
    }
    cv::Mat grey, small;
    cv::cvtColor(rgb(r), grey, cv::COLOR_RGB2GRAY);
    cv::resize(grey, small, cv::Size(18, 18), 0, 0, cv::INTER_AREA);
    std::vector<double> f;
    double mean = 0;
    for (int i = 0; i < small.rows * small.cols; ++i)
        mean += small.data[i];
    mean /= double(small.rows * small.cols);
    for (int i = 0; i < small.rows * small.cols; ++i)
        f.push_back(double(small.data[i]) - mean);
    return f;
}

} // namespace

std::vector<std::int64_t> suggestImages(Project &project, std::int64_t set, int count, const ProgressCallback &progress)
{
    const ImageSetStore store(project);
    const auto images = store.images(set);
    std::vector<std::vector<double>> features;
    std::vector<bool> annotated;
    for (std::size_t i = 0; i < images.size(); ++i) {
        reportProgress(progress, 0.9 * double(i) / double(std::max<std::size_t>(1, images.size())), images[i].file);
        const auto a = store.landmarks(images[i].id);
        std::optional<FaceBox> box = images[i].box;
        if (!box && a)
            box = boxAround(a->points);
        features.push_back(thumbnail(readStillImage(images[i].path), box));
        annotated.push_back(a.has_value());
    }
    auto distance = [&](std::size_t i, std::size_t j) {
        double d = 0;
        for (std::size_t k = 0; k < features[i].size(); ++k)
            d += (features[i][k] - features[j][k]) * (features[i][k] - features[j][k]);
        return d;
    };
    // Farthest-point sampling seeded with what is annotated.
    std::vector<double> nearest(images.size(), 1e300);
    bool anyAnnotated = false;
    for (std::size_t j = 0; j < images.size(); ++j) {
        if (!annotated[j])
            continue;
        anyAnnotated = true;
        for (std::size_t i = 0; i < images.size(); ++i)
            nearest[i] = std::min(nearest[i], distance(i, j));
    }
    std::vector<std::int64_t> out;
    std::vector<bool> taken = annotated;
    while (int(out.size()) < count) {
        std::size_t best = images.size();
        for (std::size_t i = 0; i < images.size(); ++i) {
            if (taken[i])
                continue;
            if (!anyAnnotated && out.empty()) {
                best = i; // nothing to be far from yet: the first image
                break;
            }
            if (best == images.size() || nearest[i] > nearest[best])
                best = i;
        }
        if (best == images.size())
            break;
        taken[best] = true;
        out.push_back(images[best].id);
        for (std::size_t i = 0; i < images.size(); ++i)
            nearest[i] = std::min(nearest[i], distance(i, best));
    }
    reportProgress(progress, 1.0, "done");
    return out;
}

std::string DetectSummary::briefReport() const
{
    return "found a face in " + std::to_string(found) + " of " + std::to_string(images) + " images";
}

DetectSummary detectFaceBoxes(Project &project, std::int64_t set, bool redo, const ProgressCallback &progress)
{
    ImageSetStore store(project);
    (void)cascadeFile(); // a missing opencv-data is said before any work
    DetectSummary summary;
    const auto images = store.images(set);
    for (std::size_t i = 0; i < images.size(); ++i) {
        const SetImage &im = images[i];
        if (im.box && !redo)
            continue;
        reportProgress(progress, double(i) / double(images.size()), im.file);
        ++summary.images;
        const auto faces = detectFaces(readStillImage(im.path));
        // An annotated image's face is the one round its landmarks (photos often show
        // several people); otherwise the largest.
        auto face = faces.begin();
        if (const auto a = store.landmarks(im.id)) {
            const Point2d c = centroid(a->points);
            face = std::find_if(faces.begin(), faces.end(), [&](const FaceBox &f) {
                return c.x > f.left && c.x < f.left + f.width && c.y > f.top && c.y < f.top + f.height;
            });
        }
        if (face == faces.end()) {
            summary.missed.push_back(im.file);
            continue;
        }
        store.setBox(im.id, *face);
        ++summary.found;
    }
    reportProgress(progress, 1.0, "done");
    return summary;
}

Shape2d startingShape(const AamModel *model, const Image &image, const std::optional<FaceBox> &box, bool detect)
{
    const Shape2d &reference = model && !model->isNull() ? model->meanShape() : defaultLipsAndJaw();
    std::optional<FaceBox> b = box;
    if (!b && detect) {
        const auto faces = detectFaces(image);
        if (!faces.empty())
            b = faces.front();
    }
    if (!b) {
        // No face box: a face filling the picture's width, as in a close-up.
        const double side = std::min(image.width, image.height) * 0.9;
        b = FaceBox{(image.width - side) / 2, (image.height - side) / 2, side, side};
    }
    return shapeInBox(reference, *b);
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
