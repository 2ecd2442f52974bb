#pragma once
// Interval and point tiers, as in Praat's TextGrid.
//
// Times are in seconds. An interval tier's intervals are ordered, do not overlap and, as
// in Praat, cover [xmin, xmax] without gaps: readers of formats that allow gaps (TIMIT,
// HTK) fill them with empty-label intervals, and writers of those formats leave
// empty-label intervals out again. A point tier's points are in increasing time order.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dv {

struct Interval
{
    double start = 0.0;
    double end = 0.0;
    std::string label;

    friend bool operator==(const Interval &, const Interval &) = default;
};

struct Point
{
    double time = 0.0;
    std::string mark;

    friend bool operator==(const Point &, const Point &) = default;
};

enum class TierKind { Interval, Point };

class Tier
{
public:
    // Two boundaries closer than this (seconds) are the same boundary.
    static constexpr double kEpsilon = 1e-9;

    Tier() = default;
    static Tier intervalTier(std::string name, double xmin, double xmax);
    static Tier pointTier(std::string name, double xmin, double xmax);

    std::string name;
    TierKind kind = TierKind::Interval;
    double xmin = 0.0;
    double xmax = 0.0;
    std::vector<Interval> intervals; // kind == Interval
    std::vector<Point> points; // kind == Point

    bool isInterval() const noexcept { return kind == TierKind::Interval; }
    // Number of intervals or points.
    int size() const noexcept { return int(isInterval() ? intervals.size() : points.size()); }

    // Index of the interval containing `t` (start <= t < end; the last interval also
    // contains its end), or -1 when `t` is outside the tier.
    int intervalAt(double t) const;

    // Boundaries are numbered 1 .. intervals.size()-1: boundary b lies between intervals
    // b-1 and b. Its time is intervals[b].start.
    int boundaryCount() const noexcept { return intervals.empty() ? 0 : int(intervals.size()) - 1; }
    double boundaryTime(int b) const { return intervals.at(std::size_t(b)).start; }
    // The inner boundary within `tolerance` seconds of `t` nearest to it, or 0 if none.
    int boundaryNear(double t, double tolerance) const;

    // Splits the interval containing `t` at `t`. The left part keeps the label, the right
    // part gets `rightLabel`. Returns the new boundary's number, or nullopt when `t` is
    // outside the tier or on an existing boundary.
    std::optional<int> insertBoundary(double t, std::string rightLabel = {});
    // Removes boundary b, joining the two intervals; their labels are joined with a space
    // (or whichever is non-empty). Returns false when b is not an inner boundary.
    bool removeBoundary(int b);
    // Moves boundary b to `t`. Refused (false) unless `t` stays strictly inside the two
    // intervals the boundary separates.
    bool moveBoundary(int b, double t);
    // The allowed open range for boundary b: (previous boundary, next boundary).
    std::pair<double, double> boundaryRange(int b) const;

    // Checks the invariants above; on failure returns false and says why in *why.
    bool isValid(std::string *why = nullptr) const;

    // Labels of intervals with a non-empty label, in order.
    std::vector<std::string> labels() const;

    friend bool operator==(const Tier &, const Tier &) = default;
};

// The tiers of one utterance, like a Praat TextGrid: a time range and ordered tiers.
struct TierSet
{
    double xmin = 0.0;
    double xmax = 0.0;
    std::vector<Tier> tiers;

    // Index of the tier called `name` (exact), or -1.
    int indexOf(std::string_view name) const;
    // Index of the words / phones tier under the names aligners use: "words"/"word",
    // "phones"/"phone" (any case), MFA's "<speaker> - words" / "<speaker> - phones".
    // -1 when there is none.
    int wordsTier() const;
    int phonesTier() const;

    // Extends xmin/xmax to cover every tier.
    void updateRange();

    friend bool operator==(const TierSet &, const TierSet &) = default;
};

// True when `tierName` names a words / phones tier as aligners spell it.
bool isWordsTierName(std::string_view tierName);
bool isPhonesTierName(std::string_view tierName);

// Fills gaps between the given (ordered, non-overlapping) intervals, and between them and
// [xmin, xmax], with empty-label intervals. Used by readers of gap-allowing formats.
std::vector<Interval> fillGaps(std::vector<Interval> intervals, double xmin, double xmax);

} // namespace dv
