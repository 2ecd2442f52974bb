// Fuzz harness: the gesture background model (the universal background HMM of §4.3) as a
// project stores it, dv::gestures::Hmm::deserialize, with the archive's length and checksum
// repaired first (archiverepair.h) so that mutations reach its fields and their checks; the
// archive header and checksum themselves are fuzz_aammodel's. A model that loads is used
// (a forward pass over a few frames) and stored again.

#include "archiverepair.h"
#include "dv/gestures/hmm.h"
#include "fuzzutil.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string bytes = dvfuzz::repairedArchive(data, size);
    dvfuzz::refusalIsFine([&] {
        const dv::gestures::Hmm hmm = dv::gestures::Hmm::deserialize(bytes);
        // A model that loads can score a gesture: its states' frames at their means.
        dv::gestures::FrameMatrix o;
        o.frames = hmm.states();
        o.dim = hmm.dim();
        for (int j = 0; j < hmm.states(); ++j)
            o.values.insert(o.values.end(), hmm.mean(j), hmm.mean(j) + hmm.dim());
        const double ll = hmm.logLikelihood(o);
        dvfuzz::require(!std::isnan(ll), "a model that loads gives a likelihood that is a number");
        const std::string stored = hmm.serialize();
        dvfuzz::require(dv::gestures::Hmm::deserialize(stored) == hmm, "a model that loads stores and loads again the same");
    });
    return 0;
}
