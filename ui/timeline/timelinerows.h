#pragma once
// Row renderers: the horizontal bands that time-aligned views stack on one TimeAxis (Praat's
// TextGrid editor, Audacity's tracks). A row paints its name in the axis's gutter and its
// content across the axis's columns; the view decides where rows go, which are shown, and
// what the mouse does on them (see timelinetools.h). Rows own no data: each points at what
// it shows, and is cheap enough to make for every paint.

#include "dv/core/tier.h"
#include "dv/media/audio.h"

#include <QColor>
#include <QRect>
#include <QString>

#include <cstdint>
#include <vector>

class QPainter;

namespace dv {

class TimeAxis;

// Where a row is painted: `rect` spans the whole widget width (gutter included).
struct RowGeometry
{
    const TimeAxis &axis;
    int width; // the widget's width, which fixes the axis's pixel columns
    QRect rect;

    int left() const;
    int right() const;
    double x(double seconds) const;
    // The axis columns of this row.
    QRect content() const { return {left(), rect.top(), right() - left(), rect.height()}; }
};

class TimelineRow
{
public:
    virtual ~TimelineRow() = default;
    virtual int height() const = 0;
    virtual void paint(QPainter &p, const RowGeometry &g) const = 0;

protected:
    // The row's name, left-aligned in the gutter.
    static void paintName(QPainter &p, const RowGeometry &g, const QString &name, bool bold = false);
};

// Seconds, at a step that keeps labels ~90 px apart, and frame starts as small ticks once
// frames are at least 5 px wide.
class RulerRow : public TimelineRow
{
public:
    static constexpr int kHeight = 22;
    int height() const override { return kHeight; }
    void paint(QPainter &p, const RowGeometry &g) const override;

    // The label step for a view `seconds` long over `pixels` (1, 2 or 5 times a power of 10).
    static double labelStep(double seconds, int pixels);
};

// The audio as min/max peaks per pixel, from the coarsest level of `peaks` that still has
// a bucket per pixel (or the samples themselves when zoomed in further).
class WaveformRow : public TimelineRow
{
public:
    static constexpr int kHeight = 100;
    WaveformRow(const AudioBuffer &audio, const std::vector<WaveformPeaks> &peaks)
        : mAudio(audio)
        , mPeaks(peaks)
    {
    }
    int height() const override { return kHeight; }
    void paint(QPainter &p, const RowGeometry &g) const override;

private:
    const AudioBuffer &mAudio;
    const std::vector<WaveformPeaks> &mPeaks;
};

// One tier: intervals with their labels and boundaries, or points with their marks.
class TierRow : public TimelineRow
{
public:
    static constexpr int kHeight = 46;
    struct Highlight
    {
        bool tier = false; // the tier is selected
        int interval = -1; // selected interval
        int boundary = 0; // selected or dragged boundary (drawn red and thick)
        int hiddenLabel = -1; // an interval whose label is being edited in place
    };
    TierRow(const Tier &tier, Highlight highlight)
        : mTier(tier)
        , mHighlight(highlight)
    {
    }
    int height() const override { return kHeight; }
    void paint(QPainter &p, const RowGeometry &g) const override;

private:
    const Tier &mTier;
    Highlight mHighlight;
};

struct ShownGesture;

// A discovery run's gestures (§4.2), read-only: each gesture an interval labelled by the
// phones it overlaps ("s-p-iy", elided to fit), on alternating tinted grounds that tell it
// from the editable tiers; flagged frames as red marks along the bottom (a gesture the
// store marks as flagged without its track: a dashed red line under all of it).
class GestureRow : public TimelineRow
{
public:
    static constexpr int kHeight = 46;
    struct Data
    {
        const std::vector<ShownGesture> &gestures;
        QString name; // in the gutter, "gestures"
        QString detail; // under the name, small: "run 3"
        QString empty; // shown across the row when there are no gestures
        int selected = -1; // the selected gesture, drawn as a selected interval
    };
    explicit GestureRow(const Data &data)
        : mData(data)
    {
    }
    int height() const override { return kHeight; }
    void paint(QPainter &p, const RowGeometry &g) const override;

    // The phones of `g` as the row labels it: "s-p-iy" (empty when it overlaps none).
    static QString label(const ShownGesture &g);

private:
    const Data &mData;
};

// A per-frame quantity against time, such as the tracking residual (paper section 3.2):
// one value per video frame, drawn at the frame's start; frames can be marked (annotated:
// amber) or flagged (red), and a dashed line shows a threshold.
class FramePlotRow : public TimelineRow
{
public:
    struct Data
    {
        std::vector<double> values;
        std::vector<bool> flagged;
        std::vector<bool> annotated;
        double threshold = 0; // 0: none
        QString name;
        QString empty; // shown when there are no values
    };
    FramePlotRow(const Data &data, int height)
        : mData(data)
        , mHeight(height)
    {
    }
    int height() const override { return mHeight; }
    void paint(QPainter &p, const RowGeometry &g) const override;

private:
    const Data &mData;
    int mHeight;
};

namespace timelinecolors {
inline const QColor background(250, 250, 248);
inline const QColor gutter(236, 236, 232);
inline const QColor grid(226, 226, 222);
inline const QColor cursor(40, 90, 200);
inline const QColor playhead(220, 50, 40);
inline const QColor range(120, 170, 235, 60);
} // namespace timelinecolors

} // namespace dv
