#include "dv/core/tier.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace dv {

Tier Tier::intervalTier(std::string name, double xmin, double xmax)
{
    Tier t;
    t.name = std::move(name);
    t.kind = TierKind::Interval;
    t.xmin = xmin;
    t.xmax = xmax;
    if (xmax > xmin)
        t.intervals.push_back({xmin, xmax, {}});
    return t;
}

Tier Tier::pointTier(std::string name, double xmin, double xmax)
{
    Tier t;
    t.name = std::move(name);
    t.kind = TierKind::Point;
    t.xmin = xmin;
    t.xmax = xmax;
    return t;
}

int Tier::intervalAt(double t) const
{
    if (intervals.empty() || t < intervals.front().start || t > intervals.back().end)
        return -1;
    // First interval whose end is beyond t.
    auto it = std::upper_bound(intervals.begin(), intervals.end(), t,
                               [](double v, const Interval &iv) { return v < iv.end; });
    if (it == intervals.end())
        return int(intervals.size()) - 1;
    return int(it - intervals.begin());
}

int Tier::boundaryNear(double t, double tolerance) const
{
    int best = 0;
    double bestDistance = tolerance;
    for (int b = 1; b <= boundaryCount(); ++b) {
        const double d = std::abs(boundaryTime(b) - t);
        if (d <= bestDistance) {
            best = b;
            bestDistance = d;
        }
    }
    return best;
}

std::optional<int> Tier::insertBoundary(double t, std::string rightLabel)
{
    if (!isInterval())
        return std::nullopt;
    const int i = intervalAt(t);
    if (i < 0)
        return std::nullopt;
    Interval &iv = intervals[std::size_t(i)];
    if (t - iv.start <= kEpsilon || iv.end - t <= kEpsilon)
        return std::nullopt;
    Interval right{t, iv.end, std::move(rightLabel)};
    iv.end = t;
    intervals.insert(intervals.begin() + i + 1, std::move(right));
    return i + 1;
}

bool Tier::removeBoundary(int b)
{
    if (!isInterval() || b < 1 || b > boundaryCount())
        return false;
    Interval &left = intervals[std::size_t(b - 1)];
    Interval &right = intervals[std::size_t(b)];
    left.end = right.end;
    if (left.label.empty())
        left.label = std::move(right.label);
    else if (!right.label.empty())
        left.label += ' ' + right.label;
    intervals.erase(intervals.begin() + b);
    return true;
}

std::pair<double, double> Tier::boundaryRange(int b) const
{
    return {intervals.at(std::size_t(b - 1)).start, intervals.at(std::size_t(b)).end};
}

bool Tier::moveBoundary(int b, double t)
{
    if (!isInterval() || b < 1 || b > boundaryCount())
        return false;
    const auto [lo, hi] = boundaryRange(b);
    if (!(t - lo > kEpsilon && hi - t > kEpsilon))
        return false;
    intervals[std::size_t(b - 1)].end = t;
    intervals[std::size_t(b)].start = t;
    return true;
}

bool Tier::isValid(std::string *why) const
{
    auto fail = [why](std::string message) {
        if (why)
            *why = std::move(message);
        return false;
    };
    if (!(xmax >= xmin))
        return fail("tier \"" + name + "\" ends before it starts");
    if (isInterval()) {
        double previousEnd = xmin;
        for (std::size_t i = 0; i < intervals.size(); ++i) {
            const Interval &iv = intervals[i];
            const std::string where = "interval " + std::to_string(i + 1) + " of tier \"" + name + "\"";
            if (!(iv.end > iv.start))
                return fail(where + " does not end after it starts");
            if (std::abs(iv.start - previousEnd) > kEpsilon)
                return fail(where
                            + (iv.start < previousEnd ? " overlaps the one before it"
                                                      : " leaves a gap after the one before it"));
            previousEnd = iv.end;
        }
        if (!intervals.empty() && std::abs(previousEnd - xmax) > kEpsilon)
            return fail("the intervals of tier \"" + name + "\" do not reach its end");
    } else {
        for (std::size_t i = 1; i < points.size(); ++i) {
            if (!(points[i].time > points[i - 1].time))
                return fail("point " + std::to_string(i + 1) + " of tier \"" + name
                            + "\" is not after the one before it");
        }
    }
    return true;
}

std::vector<std::string> Tier::labels() const
{
    std::vector<std::string> out;
    for (const Interval &iv : intervals) {
        if (!iv.label.empty())
            out.push_back(iv.label);
    }
    return out;
}

int TierSet::indexOf(std::string_view name) const
{
    for (std::size_t i = 0; i < tiers.size(); ++i) {
        if (tiers[i].name == name)
            return int(i);
    }
    return -1;
}

namespace {

std::string lowerTrimmed(std::string_view s)
{
    std::string out;
    for (char c : s)
        out += char(std::tolower(static_cast<unsigned char>(c)));
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out;
}

bool matchesTierName(std::string_view tierName, std::string_view singular, std::string_view plural)
{
    const std::string n = lowerTrimmed(tierName);
    if (n == singular || n == plural)
        return true;
    // MFA: "<speaker> - words"
    const std::string suffix = " - " + std::string(plural);
    return n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int findTier(const TierSet &set, bool (*match)(std::string_view))
{
    for (std::size_t i = 0; i < set.tiers.size(); ++i) {
        if (set.tiers[i].isInterval() && match(set.tiers[i].name))
            return int(i);
    }
    return -1;
}

} // namespace

bool isWordsTierName(std::string_view tierName)
{
    return matchesTierName(tierName, "word", "words");
}

bool isPhonesTierName(std::string_view tierName)
{
    return matchesTierName(tierName, "phone", "phones");
}

int TierSet::wordsTier() const
{
    return findTier(*this, &isWordsTierName);
}

int TierSet::phonesTier() const
{
    return findTier(*this, &isPhonesTierName);
}

void TierSet::updateRange()
{
    bool first = true;
    for (const Tier &t : tiers) {
        if (first) {
            xmin = t.xmin;
            xmax = t.xmax;
            first = false;
        } else {
            xmin = std::min(xmin, t.xmin);
            xmax = std::max(xmax, t.xmax);
        }
    }
}

std::vector<Interval> fillGaps(std::vector<Interval> intervals, double xmin, double xmax)
{
    std::vector<Interval> out;
    out.reserve(intervals.size() + 2);
    double cursor = xmin;
    for (Interval &iv : intervals) {
        if (iv.start - cursor > Tier::kEpsilon)
            out.push_back({cursor, iv.start, {}});
        else
            iv.start = cursor; // within rounding of the previous end: make them one boundary
        cursor = iv.end;
        out.push_back(std::move(iv));
    }
    if (xmax - cursor > Tier::kEpsilon)
        out.push_back({cursor, xmax, {}});
    return out;
}

} // namespace dv
