// The AAM steps of a project as dvtool and the studio run them (workflow.h), on a small
// sample corpus: annotate from ground truth, build, track, and measure against the truth.

#include "dv/aam/trackstore.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/sample/samplecorpus.h"
#include "dv/store/corpusstore.h"
#include "dv/store/importer.h"
#include "dv/store/project.h"
#include "testutil.h"

#include <gtest/gtest.h>

using namespace dv;
using namespace dv::aam;
using namespace dv::pipeline;

// trackAccuracy measures the tracker, so it leaves out the annotated frames: they keep
// their annotation, which here is the ground truth, and would pull the error towards zero.
TEST(Workflow, TrackAccuracyCountsOnlyTrackedFrames)
{
    dvtest::TempDir dir;
    sample::SampleCorpusOptions o;
    o.outDir = dir / "corpus";
    o.sentences = 3;
    o.seed = 5;
    o.speech = sample::SpeechSource::Shipped;
    const sample::SampleCorpusSummary corpus = sample::generateSampleCorpus(o);
    auto project = Project::create(dir / "p.dvproj");
    ImportOptions io;
    io.synthetic = true;
    ASSERT_EQ(importSources(*project, planFolderImport(o.outDir).sources, io).imported, 3);
    const int annotated = annotateFromGroundTruth(*project, 12);
    ASSERT_EQ(annotated, 12);
    const ProjectModel model = buildProjectModel(*project, {});
    trackProject(*project, model, {});

    const auto a = trackAccuracy(*project);
    ASSERT_TRUE(a);
    std::printf("accuracy: %s\n", a->briefReport().c_str());
    EXPECT_EQ(a->utterances, 3);
    EXPECT_EQ(a->annotatedFrames, annotated);
    EXPECT_EQ(a->frames, int(corpus.frames) - annotated);
    EXPECT_NE(a->briefReport().find("(12 annotated frames not counted)"), std::string::npos) << a->briefReport();

    // Move every annotated frame's stored points far off: the accuracy must not change.
    for (const UtteranceSummary &u : dv::CorpusStore(*project).utterances()) {
        auto track = dv::TrackStore(*project).track(u.id, model.id);
        for (StoredTrackFrame &f : track)
            if (f.annotated)
                for (Point2d &p : f.points)
                    p.x += 40;
        dv::TrackStore(*project).setTrack(u.id, model.id, track);
    }
    const auto b = trackAccuracy(*project);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->frames, a->frames);
    EXPECT_EQ(b->medianError, a->medianError);
    EXPECT_EQ(b->p95Error, a->p95Error);
    EXPECT_EQ(b->failedFrames, a->failedFrames);
}
