#pragma once
// Curating a viseme model by hand (issue 9: "merge two visemes, split one, move a gesture
// to another viseme, name a viseme"). Each edit is a pure function: it returns a new
// VisemeModel of the same gestures, whose statistics (phone strings, durations, bigrams,
// Pr(phone | viseme)) are computed afresh and whose touched visemes have their median
// gesture recomputed from the super-features (the same medoid as clusterMedoids).
//
// Viseme indices stay stable, so what a person calls "V12" stays V12 through every edit:
//   - merge: the lower index survives with every member of both; the higher one is left
//     in place, empty (no members, medoid -1, no name). No other index changes.
//   - split: the part holding the viseme's old median keeps the index (and the name); the
//     other part becomes a new viseme appended at the end (index visemeCount()).
//   - move: the gesture changes viseme; a viseme it leaves empty stays, empty.
//   - rename: nothing but the name changes.
// Empty visemes are kept rather than compacted away; they have no median gesture, so
// synthesis never picks them.
//
// `features` are the super-features the model was clustered from, one row per gesture in
// the model's gesture order (pipeline::loadDiscoveryData of the model's discovery run).
// Every function throws dv::Error on an index out of range, features of the wrong size,
// or an edit that cannot be made (merging a viseme with itself, splitting fewer than two
// gestures); the model passed in is never changed.

#include <dv/visemes/evaluation.h>
#include <dv/visemes/features.h>
#include <dv/visemes/visememodel.h>

#include <cstdint>
#include <string>

namespace dv::visemes {

// All members of `a` and `b` in min(a, b); max(a, b) left empty. Either may be empty.
VisemeModel mergeVisemes(const VisemeModel &model, FeatureView features, int a, int b,
                         const MedoidOptions &medoids = {});

struct SplitOptions
{
    // The two parts are found by k-means++ with k = 2 over the members' super-features
    // (kmeansPlusPlus, seeded as here, Lloyd to convergence). k-means rather than METIS:
    // a split is asked for when a person sees two kinds of gesture in one viseme, which
    // need not be two halves, and METIS balances its parts (within 3% by default), so it
    // would cut a small odd group and half of the rest; it also needs a kNN graph of the
    // members, which for a handful of gestures hardly exists.
    std::uint64_t seed = 1;
    int maxIterations = 100;
    MedoidOptions medoids;
};

// Re-clusters viseme v's members into two. Throws dv::Error when v has fewer than two
// members or their super-features are all equal (no two parts exist).
VisemeModel splitViseme(const VisemeModel &model, FeatureView features, int v, const SplitOptions &options = {});

// Gesture `gesture` (an index into the model's gestures) moved to viseme `to`; the medians
// of the viseme it leaves and of `to` are recomputed. Moving it to its own viseme is an
// error (nothing to do).
VisemeModel moveGesture(const VisemeModel &model, FeatureView features, std::size_t gesture, int to,
                        const MedoidOptions &medoids = {});

// Viseme v named `name` ("" removes the name). Names need not be unique; leading and
// trailing white space is dropped, and a name with a line break or other control character
// is refused.
VisemeModel renameViseme(const VisemeModel &model, int v, const std::string &name);

// The median gesture of `members` (gesture indices into `features`, ascending), by
// clusterMedoids on those rows; -1 when there are none.
std::int32_t medoidOf(FeatureView features, const std::vector<std::int32_t> &members,
                      const MedoidOptions &options = {});

} // namespace dv::visemes
