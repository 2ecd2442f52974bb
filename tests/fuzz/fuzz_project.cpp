// Fuzz harness: project files opened read-only. The bytes are written to a scratch file
// (one folder per process, under TMPDIR), opened with dv::Project::open(ReadOnly), and
// everything a viewer reads is read through the module stores: the project report (the
// summary), the utterances with their tiers, the landmarks, the models and their data, and
// every track.

#include "dv/aam/landmarkstore.h"
#include "dv/aam/trackstore.h"
#include "dv/gestures/gesturestore.h"
#include "dv/pipeline/projectreport.h"
#include "dv/store/corpusstore.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "dv/visemes/visemestore.h"
#include "fuzzutil.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

const std::filesystem::path &scratchFolder()
{
    static const std::filesystem::path folder = [] {
        auto f = std::filesystem::temp_directory_path() / ("dvfuzz-project-" + std::to_string(::getpid()));
        std::filesystem::create_directories(f);
        return f;
    }();
    return folder;
}

// SQLite leaves -wal and -shm files beside a database in WAL mode; each input starts clean.
void removeScratch(const std::filesystem::path &file)
{
    std::error_code ec;
    for (const char *suffix : {"", "-wal", "-shm", "-journal"})
        std::filesystem::remove(file.string() + suffix, ec);
}

struct ScratchCleanup
{
    ~ScratchCleanup()
    {
        std::error_code ec;
        std::filesystem::remove_all(scratchFolder(), ec);
    }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static ScratchCleanup cleanup;
    const std::filesystem::path file = scratchFolder() / "fuzz.dvproj";
    removeScratch(file);
    {
        std::ofstream out(file, std::ios::binary);
        out.write(reinterpret_cast<const char *>(data), std::streamsize(size));
        if (!out) {
            std::fprintf(stderr, "fuzz_project: cannot write %s\n", file.string().c_str());
            std::abort();
        }
    }
    dvfuzz::refusalIsFine([&] {
        const auto project = dv::Project::open(file, dv::OpenMode::ReadOnly);
        (void)dv::pipeline::projectReport(*project).briefReport();
        const dv::CorpusStore corpus(*project);
        const dv::ModelStore modelStore(*project);
        const dv::LandmarkStore landmarkStore(*project);
        const dv::TrackStore trackStore(*project);
        (void)corpus.summary().briefReport();
        const auto models = modelStore.models();
        for (const dv::StoredModel &m : models)
            dvfuzz::refusalIsFine([&] { (void)modelStore.modelData(m.id); });
        for (const dv::UtteranceSummary &u : corpus.utterances()) {
            dvfuzz::refusalIsFine([&] { (void)corpus.loadUtterance(u.id); });
            dvfuzz::refusalIsFine([&] { (void)landmarkStore.landmarks(u.id); });
            for (const dv::StoredModel &m : models)
                dvfuzz::refusalIsFine([&] { (void)trackStore.track(u.id, m.id); });
        }
        const dv::GestureStore gestureStore(*project);
        for (const dv::StoredGestureRun &r : gestureStore.runs()) {
            dvfuzz::refusalIsFine([&] { (void)gestureStore.allGestures(r.id); });
            dvfuzz::refusalIsFine([&] { (void)gestureStore.superFeatures(r.id); });
        }
        const dv::VisemeStore visemeStore(*project);
        for (const dv::StoredVisemeVersion &v : visemeStore.versions())
            dvfuzz::refusalIsFine([&] { (void)visemeStore.load(v.id).briefReport(); });
        dvfuzz::refusalIsFine([&] { (void)visemeStore.sweeps(); });
        dvfuzz::refusalIsFine([&] { (void)visemeStore.latestSweep(); });
    });
    removeScratch(file);
    return 0;
}
