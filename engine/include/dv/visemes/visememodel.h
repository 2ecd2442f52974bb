#pragma once
// The viseme model (§4.5, §5): per viseme its gestures, the phone strings they span, their
// durations and the median gesture; viseme bigrams in the corpus; Pr(phone | viseme). It
// is what synthesis searches (§5.1), stored through dv::ArchiveWriter (kind "visemes").
// A viseme may also carry a name a person gave it; curation (dv/visemes/curation.h) edits
// models and returns new ones.

#include <dv/visemes/features.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace dv::visemes {

struct PhoneStringCount
{
    std::vector<std::string> phones;
    std::int64_t count = 0;
};

struct Viseme
{
    std::vector<std::int32_t> members;          // gesture indices, ascending
    std::int32_t medoid = -1;                   // the median gesture (a member), -1 if empty
    std::vector<PhoneStringCount> phoneStrings; // by descending count, then lexicographic
    // Durations of the members in frames (endFrame - firstFrame).
    double meanFrames = 0, sdFrames = 0; // sd: population standard deviation
    std::int64_t minFrames = 0, maxFrames = 0, medianFrames = 0; // median: lower middle
};

// Everything of a viseme model but its gestures: which viseme each gesture is in, each
// viseme's median gesture and name. Small beside the model (no strings per gesture), so
// the studio's undo keeps these rather than whole models.
struct VisemeAssignment
{
    std::vector<std::int32_t> labels; // per gesture, in [0, medoids.size())
    std::vector<std::int32_t> medoids; // per viseme: a member, or -1 when it has none
    std::vector<std::string> names; // per viseme ("" when unnamed), or empty: none named

    bool operator==(const VisemeAssignment &) const = default;
};

class VisemeModel
{
public:
    VisemeModel() = default;
    // `labels[i]` is gesture i's viseme in [0, visemes); `medoids[v]` is viseme v's median
    // gesture (clusterMedoids), a member of v or -1 for an empty one; `names` is empty or
    // one name per viseme ("" for none). Copies what it needs. Throws dv::Error when the
    // sizes disagree or a label or medoid is out of range.
    VisemeModel(std::vector<GestureInfo> gestures, std::vector<std::int32_t> labels, std::vector<std::int32_t> medoids,
                std::vector<std::string> names = {});

    // The assignment of this model, and a model of the same gestures with another one
    // (checked as the constructor checks; the statistics are computed afresh).
    VisemeAssignment assignment() const;
    VisemeModel withAssignment(VisemeAssignment assignment) const;

    // Viseme indices are [0, visemeCount()). A viseme can be empty (a clustering that left
    // a part empty, or curation that merged it away); it then has no medoid (-1).
    int visemeCount() const { return static_cast<int>(mVisemes.size()); }
    // Visemes with at least one member.
    int nonEmptyVisemeCount() const;
    // The name a person gave viseme v, or "" (the studio then shows "V<v + 1>").
    const std::string &name(int v) const { return mNames.at(static_cast<std::size_t>(v)); }
    std::size_t gestureCount() const { return mGestures.size(); }
    const Viseme &viseme(int v) const { return mVisemes.at(static_cast<std::size_t>(v)); }
    const GestureInfo &gesture(std::size_t i) const { return mGestures.at(i); }
    const std::vector<std::int32_t> &labels() const { return mLabels; }

    // How often viseme `to` directly follows viseme `from` within an utterance, gestures
    // ordered by firstFrame (consecutive gestures of one utterance; none across utterances).
    std::int64_t bigram(int from, int to) const;
    // Number of utterance-internal gesture transitions counted.
    std::int64_t bigramTotal() const { return mBigramTotal; }
    // Pr(phone | viseme): each phone occurrence in a member's phone string counts once;
    // the count of `phone` over all phone occurrences in the viseme's members. 0 if none.
    double phoneGivenViseme(std::string_view phone, int v) const;
    // Every distinct phone, sorted.
    const std::vector<std::string> &phones() const { return mPhones; }

    // The archive (kind "visemes", version kArchiveVersion): gestures, labels, medoids and,
    // from version 2, names; the statistics are recomputed when read. Version 1 archives
    // (no names) are still read, their visemes unnamed. Throws dv::Error on damaged or
    // foreign bytes.
    std::string serialise() const;
    static VisemeModel deserialise(std::string_view bytes);
    static constexpr std::uint32_t kArchiveVersion = 2;
    static constexpr std::uint32_t kOldestArchiveVersion = 1;

    std::string briefReport() const;

private:
    void computeStatistics();

    std::vector<GestureInfo> mGestures;
    std::vector<std::int32_t> mLabels;
    std::vector<Viseme> mVisemes;
    std::vector<std::string> mNames; // one per viseme
    std::vector<std::string> mPhones;
    std::map<std::pair<int, int>, std::int64_t> mBigrams;
    std::int64_t mBigramTotal = 0;
    // per viseme: phone index -> count, and the total
    std::vector<std::map<std::int32_t, std::int64_t>> mPhoneCounts;
    std::vector<std::int64_t> mPhoneTotals;
};

// Phone-context purity of a clustering, for comparing methods (issue 9): for each distinct
// phone string s (a gesture's whole phone sequence) with n_s gestures, m_s of which fall in
// the viseme holding most of them, purity = sum_s m_s / sum_s n_s, in (0, 1]: 1 when every
// phone string lies in a single viseme. (It rewards few visemes: compare at equal k.)
double phoneContextPurity(const std::vector<GestureInfo> &gestures, const std::vector<std::int32_t> &labels);

} // namespace dv::visemes
