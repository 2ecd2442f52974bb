#include <dv/visemes/visememodel.h>

#include <dv/core/archive.h>
#include <dv/core/error.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace dv::visemes {

VisemeModel::VisemeModel(std::vector<GestureInfo> gestures, std::vector<std::int32_t> labels,
                         std::vector<std::int32_t> medoids, std::vector<std::string> names)
    : mGestures(std::move(gestures))
    , mLabels(std::move(labels))
    , mNames(std::move(names))
{
    if (mNames.empty())
        mNames.resize(medoids.size());
    if (mNames.size() != medoids.size())
        throw Error("viseme model: " + std::to_string(mNames.size()) + " names for " + std::to_string(medoids.size())
                    + " visemes");
    if (mLabels.size() != mGestures.size())
        throw Error("viseme model: " + std::to_string(mLabels.size()) + " labels for " +
                    std::to_string(mGestures.size()) + " gestures");
    mVisemes.resize(medoids.size());
    for (std::size_t i = 0; i < mLabels.size(); ++i) {
        if (mLabels[i] < 0 || static_cast<std::size_t>(mLabels[i]) >= mVisemes.size())
            throw Error("viseme model: gesture " + std::to_string(i) + " has viseme " + std::to_string(mLabels[i]) +
                        ", but there are " + std::to_string(mVisemes.size()));
        if (mGestures[i].endFrame < mGestures[i].firstFrame)
            throw Error("viseme model: gesture " + std::to_string(i) + " ends before it starts");
        mVisemes[mLabels[i]].members.push_back(static_cast<std::int32_t>(i));
    }
    for (std::size_t v = 0; v < mVisemes.size(); ++v) {
        const std::int32_t m = medoids[v];
        const bool empty = mVisemes[v].members.empty();
        if (empty ? m != -1 : (m < 0 || static_cast<std::size_t>(m) >= mLabels.size() || mLabels[m] != static_cast<std::int32_t>(v)))
            throw Error("viseme model: the median gesture of viseme " + std::to_string(v) + " is not one of its members");
        mVisemes[v].medoid = m;
    }
    computeStatistics();
}

VisemeAssignment VisemeModel::assignment() const
{
    VisemeAssignment a;
    a.labels = mLabels;
    for (const Viseme &v : mVisemes)
        a.medoids.push_back(v.medoid);
    a.names = mNames;
    return a;
}

VisemeModel VisemeModel::withAssignment(VisemeAssignment assignment) const
{
    return VisemeModel(mGestures, std::move(assignment.labels), std::move(assignment.medoids),
                       std::move(assignment.names));
}

int VisemeModel::nonEmptyVisemeCount() const
{
    int n = 0;
    for (const Viseme &v : mVisemes)
        n += v.members.empty() ? 0 : 1;
    return n;
}

void VisemeModel::computeStatistics()
{
    // The phone inventory, sorted, and each phone's index.
    std::vector<std::string> phones;
    for (const GestureInfo &g : mGestures)
        phones.insert(phones.end(), g.phones.begin(), g.phones.end());
    std::sort(phones.begin(), phones.end());
    phones.erase(std::unique(phones.begin(), phones.end()), phones.end());
    mPhones = std::move(phones);
    std::unordered_map<std::string, std::int32_t> phoneIndex;
    for (std::size_t p = 0; p < mPhones.size(); ++p)
        phoneIndex.emplace(mPhones[p], static_cast<std::int32_t>(p));

    mPhoneCounts.assign(mVisemes.size(), {});
    mPhoneTotals.assign(mVisemes.size(), 0);
    for (std::size_t v = 0; v < mVisemes.size(); ++v) {
        Viseme &vis = mVisemes[v];
        std::map<std::vector<std::string>, std::int64_t> strings;
        std::vector<std::int64_t> frames;
        for (std::int32_t i : vis.members) {
            const GestureInfo &g = mGestures[i];
            ++strings[g.phones];
            frames.push_back(g.endFrame - g.firstFrame);
            for (const std::string &p : g.phones) {
                ++mPhoneCounts[v][phoneIndex.at(p)];
                ++mPhoneTotals[v];
            }
        }
        vis.phoneStrings.clear();
        for (auto &[s, c] : strings)
            vis.phoneStrings.push_back({s, c});
        std::stable_sort(vis.phoneStrings.begin(), vis.phoneStrings.end(),
                         [](const PhoneStringCount &a, const PhoneStringCount &b) { return a.count > b.count; });
        if (frames.empty())
            continue;
        std::sort(frames.begin(), frames.end());
        double sum = 0, sq = 0;
        for (std::int64_t f : frames)
            sum += static_cast<double>(f);
        vis.meanFrames = sum / static_cast<double>(frames.size());
        for (std::int64_t f : frames)
            sq += (static_cast<double>(f) - vis.meanFrames) * (static_cast<double>(f) - vis.meanFrames);
        vis.sdFrames = std::sqrt(sq / static_cast<double>(frames.size()));
        vis.minFrames = frames.front();
        vis.maxFrames = frames.back();
        vis.medianFrames = frames[(frames.size() - 1) / 2];
    }

    // Bigrams: gestures of each utterance in time order, consecutive pairs.
    std::map<std::string, std::vector<std::int32_t>> byUtterance;
    for (std::size_t i = 0; i < mGestures.size(); ++i)
        byUtterance[mGestures[i].utterance].push_back(static_cast<std::int32_t>(i));
    mBigrams.clear();
    mBigramTotal = 0;
    for (auto &[u, rows] : byUtterance) {
        std::stable_sort(rows.begin(), rows.end(),
                         [&](std::int32_t a, std::int32_t b) { return mGestures[a].firstFrame < mGestures[b].firstFrame; });
        for (std::size_t t = 1; t < rows.size(); ++t) {
            ++mBigrams[{mLabels[rows[t - 1]], mLabels[rows[t]]}];
            ++mBigramTotal;
        }
    }
}

std::int64_t VisemeModel::bigram(int from, int to) const
{
    const auto it = mBigrams.find({from, to});
    return it == mBigrams.end() ? 0 : it->second;
}

double VisemeModel::phoneGivenViseme(std::string_view phone, int v) const
{
    if (v < 0 || v >= visemeCount() || mPhoneTotals[v] == 0)
        return 0;
    const auto p = std::lower_bound(mPhones.begin(), mPhones.end(), phone);
    if (p == mPhones.end() || *p != phone)
        return 0;
    const auto it = mPhoneCounts[v].find(static_cast<std::int32_t>(p - mPhones.begin()));
    return it == mPhoneCounts[v].end() ? 0 : static_cast<double>(it->second) / static_cast<double>(mPhoneTotals[v]);
}

std::string VisemeModel::briefReport() const
{
    std::size_t named = 0;
    for (const std::string &n : mNames)
        named += n.empty() ? 0 : 1;
    char buf[240];
    std::snprintf(buf, sizeof buf, "viseme model: %d visemes (%d non-empty), %zu gestures, %zu phones, %lld bigrams",
                  visemeCount(), nonEmptyVisemeCount(), gestureCount(), mPhones.size(),
                  static_cast<long long>(mBigramTotal));
    if (named > 0)
        return std::string(buf) + ", " + std::to_string(named) + " named";
    return buf;
}

std::string VisemeModel::serialise() const
{
    ArchiveWriter w("visemes", kArchiveVersion);
    const std::size_t n = mGestures.size();
    w.integer("gestures", static_cast<std::int64_t>(n));
    w.integer("visemes", visemeCount());
    w.integer("phones", static_cast<std::int64_t>(mPhones.size()));
    for (const std::string &p : mPhones)
        w.string("phone", p);
    std::vector<std::string> utterances;
    for (const GestureInfo &g : mGestures)
        utterances.push_back(g.utterance);
    std::sort(utterances.begin(), utterances.end());
    utterances.erase(std::unique(utterances.begin(), utterances.end()), utterances.end());
    w.integer("utterances", static_cast<std::int64_t>(utterances.size()));
    for (const std::string &u : utterances)
        w.string("utterance", u);
    std::vector<std::int64_t> utt(n), first(n), end(n), offsets{0}, ids, labels(mLabels.begin(), mLabels.end()), medoids;
    for (std::size_t i = 0; i < n; ++i) {
        const GestureInfo &g = mGestures[i];
        utt[i] = std::lower_bound(utterances.begin(), utterances.end(), g.utterance) - utterances.begin();
        first[i] = g.firstFrame;
        end[i] = g.endFrame;
        for (const std::string &p : g.phones)
            ids.push_back(std::lower_bound(mPhones.begin(), mPhones.end(), p) - mPhones.begin());
        offsets.push_back(static_cast<std::int64_t>(ids.size()));
    }
    for (const Viseme &v : mVisemes)
        medoids.push_back(v.medoid);
    w.integers("utterance of gesture", utt);
    w.integers("first frame", first);
    w.integers("end frame", end);
    w.integers("phone offsets", offsets);
    w.integers("phone ids", ids);
    w.integers("labels", labels);
    w.integers("medoids", medoids);
    for (const std::string &name : mNames) // version 2
        w.string("name", name);
    return w.finish();
}

VisemeModel VisemeModel::deserialise(std::string_view bytes)
{
    ArchiveReader r(bytes, "visemes", kOldestArchiveVersion, kArchiveVersion, "the stored viseme model");
    constexpr std::int64_t kMax = 0x7fffffff;
    const std::int64_t n = r.integer("gestures", 0, kMax);
    const std::int64_t k = r.integer("visemes", 0, kMax);
    const std::int64_t np = r.integer("phones", 0, kMax);
    std::vector<std::string> phones;
    for (std::int64_t p = 0; p < np; ++p)
        phones.push_back(r.string("phone"));
    const std::int64_t nu = r.integer("utterances", 0, kMax);
    std::vector<std::string> utterances;
    for (std::int64_t u = 0; u < nu; ++u)
        utterances.push_back(r.string("utterance"));
    const auto utt = r.integers("utterance of gesture", n);
    const auto first = r.integers("first frame", n);
    const auto end = r.integers("end frame", n);
    const auto offsets = r.integers("phone offsets", n + 1);
    const auto ids = r.integers("phone ids");
    const auto labels = r.integers("labels", n);
    const auto medoids = r.integers("medoids", k);
    std::vector<std::string> names;
    if (r.version() >= 2) {
        // One name per viseme (k is bounded already: the medoids field held k values).
        for (std::int64_t v = 0; v < k; ++v)
            names.push_back(r.string("name"));
    }
    r.finish();

    if (offsets[0] != 0 || offsets[static_cast<std::size_t>(n)] != static_cast<std::int64_t>(ids.size()))
        r.fail("the phone offsets do not span the phone ids");
    std::vector<GestureInfo> gestures(static_cast<std::size_t>(n));
    std::vector<std::int32_t> lab(static_cast<std::size_t>(n)), med(static_cast<std::size_t>(k));
    for (std::size_t i = 0; i < gestures.size(); ++i) {
        if (utt[i] < 0 || utt[i] >= nu)
            r.fail("gesture " + std::to_string(i) + " names no stored utterance");
        if (offsets[i + 1] < offsets[i])
            r.fail("the phone offsets decrease at gesture " + std::to_string(i));
        if (labels[i] < 0 || labels[i] >= k)
            r.fail("gesture " + std::to_string(i) + " has viseme " + std::to_string(labels[i]) + " of " + std::to_string(k));
        if (end[i] < first[i])
            r.fail("gesture " + std::to_string(i) + " ends before it starts");
        GestureInfo &g = gestures[i];
        g.utterance = utterances[static_cast<std::size_t>(utt[i])];
        g.firstFrame = first[i];
        g.endFrame = end[i];
        for (std::int64_t t = offsets[i]; t < offsets[i + 1]; ++t) {
            const std::int64_t p = ids[static_cast<std::size_t>(t)];
            if (p < 0 || p >= np)
                r.fail("gesture " + std::to_string(i) + " spans an unknown phone");
            g.phones.push_back(phones[static_cast<std::size_t>(p)]);
        }
        lab[i] = static_cast<std::int32_t>(labels[i]);
    }
    for (std::size_t v = 0; v < med.size(); ++v) {
        if (medoids[v] < -1 || medoids[v] >= n)
            r.fail("viseme " + std::to_string(v) + " has an impossible median gesture");
        med[v] = static_cast<std::int32_t>(medoids[v]);
    }
    try {
        return VisemeModel(std::move(gestures), std::move(lab), std::move(med), std::move(names));
    } catch (const Error &e) {
        r.fail(e.what());
    }
}

double phoneContextPurity(const std::vector<GestureInfo> &gestures, const std::vector<std::int32_t> &labels)
{
    if (gestures.size() != labels.size())
        throw Error("purity: " + std::to_string(labels.size()) + " labels for " + std::to_string(gestures.size()) +
                    " gestures");
    if (gestures.empty())
        return 1;
    std::map<std::vector<std::string>, std::map<std::int32_t, std::int64_t>> counts;
    for (std::size_t i = 0; i < gestures.size(); ++i)
        ++counts[gestures[i].phones][labels[i]];
    std::int64_t agree = 0;
    for (const auto &[s, perViseme] : counts) {
        std::int64_t best = 0;
        for (const auto &[v, c] : perViseme)
            best = std::max(best, c);
        agree += best;
    }
    return static_cast<double>(agree) / static_cast<double>(gestures.size());
}

} // namespace dv::visemes
