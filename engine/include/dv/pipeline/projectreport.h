#pragma once
// What a project holds, across modules, for dvtool info and the corpus table: each
// module's store contributes its part (the corpus, annotations, models, tracks), read in
// one query per module rather than one per utterance.

#include "dv/store/corpusstore.h"

#include <cstdint>
#include <map>
#include <string>

namespace dv {
class Project;
}

namespace dv::pipeline {

// The AAM side of one utterance.
struct UtteranceProgress
{
    int annotatedFrames = 0; // frames with landmark annotations
    int trackedFrames = 0;   // frames tracked with the newest appearance model
    int flaggedFrames = 0;   // of those, frames whose fit was flagged
};

// Per utterance id; utterances with nothing annotated or tracked are absent.
std::map<std::int64_t, UtteranceProgress> utteranceProgress(Project &project);

struct ProjectReport
{
    CorpusSummary corpus;
    int annotatedFrames = 0;
    int models = 0;
    int trackedFrames = 0; // with the newest appearance model
    int flaggedFrames = 0;

    // The corpus's lines, then one line per module that holds something.
    std::string briefReport() const;
};

ProjectReport projectReport(Project &project);

} // namespace dv::pipeline
