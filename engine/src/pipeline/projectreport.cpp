#include "dv/pipeline/projectreport.h"

#include "dv/aam/landmarkstore.h"
#include "dv/aam/trackstore.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"

namespace dv::pipeline {

std::map<std::int64_t, UtteranceProgress> utteranceProgress(Project &project)
{
    std::map<std::int64_t, UtteranceProgress> out;
    for (const auto &[id, n] : LandmarkStore(project).countsByUtterance())
        out[id].annotatedFrames = n;
    if (const auto model = ModelStore(project).newestModel("aam")) {
        for (const auto &[id, c] : TrackStore(project).countsByUtterance(model->id)) {
            out[id].trackedFrames = c.tracked;
            out[id].flaggedFrames = c.flagged;
        }
    }
    return out;
}

ProjectReport projectReport(Project &project)
{
    ProjectReport r;
    r.corpus = CorpusStore(project).summary();
    r.models = ModelStore(project).count();
    for (const auto &[id, p] : utteranceProgress(project)) {
        r.annotatedFrames += p.annotatedFrames;
        r.trackedFrames += p.trackedFrames;
        r.flaggedFrames += p.flaggedFrames;
    }
    return r;
}

std::string ProjectReport::briefReport() const
{
    std::string r = corpus.briefReport();
    if (annotatedFrames > 0 || models > 0)
        r += "  " + std::to_string(annotatedFrames) + " annotated frames, " + std::to_string(models)
            + (models == 1 ? " model, " : " models, ") + std::to_string(trackedFrames) + " frames tracked ("
            + std::to_string(flaggedFrames) + " flagged)\n";
    return r;
}

} // namespace dv::pipeline
