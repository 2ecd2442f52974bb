// Curating a viseme model by hand: merge, split, move, rename (see curation.h for the
// index rules).

#include <dv/visemes/curation.h>

#include <dv/core/error.h>
#include <dv/visemes/clustering.h>

#include <algorithm>
#include <cmath>

namespace dv::visemes {

namespace {

void checkViseme(const VisemeModel &model, int v, const char *what)
{
    if (v < 0 || v >= model.visemeCount())
        throw Error(std::string(what) + ": there is no viseme " + std::to_string(v) + " (the model has "
                    + std::to_string(model.visemeCount()) + ")");
}

void checkRows(const VisemeModel &model, FeatureView features, const char *what)
{
    if (features.rows != model.gestureCount() || features.data == nullptr || features.cols == 0)
        throw Error(std::string(what) + ": " + std::to_string(features.rows) + " super-features for a model of "
                    + std::to_string(model.gestureCount()) + " gestures");
}

std::vector<std::int32_t> membersWith(const std::vector<std::int32_t> &labels, std::int32_t v)
{
    std::vector<std::int32_t> out;
    for (std::size_t i = 0; i < labels.size(); ++i)
        if (labels[i] == v)
            out.push_back(static_cast<std::int32_t>(i));
    return out;
}

} // namespace

std::int32_t medoidOf(FeatureView features, const std::vector<std::int32_t> &members, const MedoidOptions &options)
{
    if (members.empty())
        return -1;
    // The members' rows as a matrix of their own, one cluster: clusterMedoids then does
    // for this viseme exactly what it does for each cluster of a whole clustering, and
    // since `members` ascend, its ties to the lower row are ties to the lower gesture.
    std::vector<double> rows(members.size() * features.cols);
    for (std::size_t i = 0; i < members.size(); ++i)
        std::copy_n(features.row(static_cast<std::size_t>(members[i])), features.cols, rows.data() + i * features.cols);
    Clustering one;
    one.clusters = 1;
    one.labels.assign(members.size(), 0);
    const std::vector<std::int32_t> m = clusterMedoids({rows.data(), members.size(), features.cols}, one, options);
    return members.at(static_cast<std::size_t>(m.at(0)));
}

VisemeModel mergeVisemes(const VisemeModel &model, FeatureView features, int a, int b, const MedoidOptions &medoids)
{
    checkViseme(model, a, "merge");
    checkViseme(model, b, "merge");
    if (a == b)
        throw Error("merge: a viseme cannot be merged with itself");
    checkRows(model, features, "merge");
    const int keep = std::min(a, b), gone = std::max(a, b);
    VisemeAssignment s = model.assignment();
    for (std::int32_t &l : s.labels)
        if (l == gone)
            l = keep;
    s.medoids[static_cast<std::size_t>(keep)] = medoidOf(features, membersWith(s.labels, keep), medoids);
    s.medoids[static_cast<std::size_t>(gone)] = -1;
    s.names[static_cast<std::size_t>(gone)].clear();
    return model.withAssignment(std::move(s));
}

VisemeModel splitViseme(const VisemeModel &model, FeatureView features, int v, const SplitOptions &options)
{
    checkViseme(model, v, "split");
    checkRows(model, features, "split");
    const std::vector<std::int32_t> &members = model.viseme(v).members;
    if (members.size() < 2)
        throw Error("split: viseme " + std::to_string(v) + " has " + std::to_string(members.size())
                    + " gesture(s); a split needs at least two");
    std::vector<double> rows(members.size() * features.cols);
    for (std::size_t i = 0; i < members.size(); ++i)
        std::copy_n(features.row(static_cast<std::size_t>(members[i])), features.cols, rows.data() + i * features.cols);
    KMeansOptions km;
    km.clusters = 2;
    km.seed = options.seed;
    km.maxIterations = options.maxIterations;
    km.threads = 1; // a viseme's members are few; one thread is deterministic and quick
    const Clustering c = kmeansPlusPlus({rows.data(), members.size(), features.cols}, km);
    // k-means re-seeds an emptied cluster, so both parts have members unless every row is
    // the same point, which no split can separate.
    std::size_t second = 0;
    for (std::int32_t l : c.labels)
        second += l == 1 ? 1 : 0;
    if (second == 0 || second == members.size())
        throw Error("split: the gestures of viseme " + std::to_string(v)
                    + " have the same super-feature; there are no two parts to split them into");

    // The part holding the old median keeps the index.
    const std::int32_t oldMedoid = model.viseme(v).medoid;
    std::int32_t keepLabel = 0;
    for (std::size_t i = 0; i < members.size(); ++i)
        if (members[i] == oldMedoid)
            keepLabel = c.labels[i];
    VisemeAssignment s = model.assignment();
    const auto added = static_cast<std::int32_t>(model.visemeCount());
    for (std::size_t i = 0; i < members.size(); ++i)
        if (c.labels[i] != keepLabel)
            s.labels[static_cast<std::size_t>(members[i])] = added;
    s.medoids[static_cast<std::size_t>(v)] = medoidOf(features, membersWith(s.labels, v), options.medoids);
    s.medoids.push_back(medoidOf(features, membersWith(s.labels, added), options.medoids));
    s.names.emplace_back();
    return model.withAssignment(std::move(s));
}

VisemeModel moveGesture(const VisemeModel &model, FeatureView features, std::size_t gesture, int to,
                        const MedoidOptions &medoids)
{
    if (gesture >= model.gestureCount())
        throw Error("move: there is no gesture " + std::to_string(gesture) + " (the model has "
                    + std::to_string(model.gestureCount()) + ")");
    checkViseme(model, to, "move");
    checkRows(model, features, "move");
    VisemeAssignment s = model.assignment();
    const std::int32_t from = s.labels[gesture];
    if (from == to)
        throw Error("move: gesture " + std::to_string(gesture) + " is in viseme " + std::to_string(to) + " already");
    s.labels[gesture] = to;
    s.medoids[static_cast<std::size_t>(from)] = medoidOf(features, membersWith(s.labels, from), medoids);
    s.medoids[static_cast<std::size_t>(to)] = medoidOf(features, membersWith(s.labels, to), medoids);
    return model.withAssignment(std::move(s));
}

VisemeModel renameViseme(const VisemeModel &model, int v, const std::string &name)
{
    checkViseme(model, v, "rename");
    const auto space = [](char c) { return c == ' ' || c == '\t'; };
    std::size_t first = 0, last = name.size();
    while (first < last && space(name[first]))
        ++first;
    while (last > first && space(name[last - 1]))
        --last;
    const std::string trimmed = name.substr(first, last - first);
    for (char c : trimmed) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f)
            throw Error("rename: a viseme's name cannot hold a line break or another control character");
    }
    VisemeAssignment s = model.assignment();
    s.names[static_cast<std::size_t>(v)] = trimmed;
    return model.withAssignment(std::move(s));
}

} // namespace dv::visemes
