#pragma once
// The sample corpus's articulatory model: per-phone targets for eight visible
// articulatory parameters, blended over time with Cohen & Massaro's dominance functions
// (Cohen & Massaro 1993, "Modeling coarticulation in synthetic visual speech"), so that
// the same phone looks different in different contexts, as in the paper's figure 2.
//
// Two constraints hold whatever the context, because real speakers meet them: the lips
// close completely during every bilabial (p, b, m), and the lower lip rises under the
// upper teeth during every labiodental (f, v). Visual onsets lead the acoustic ones by
// the style's visualLead.

#include "dv/core/timebase.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dv::sample {

// One frame's articulation. Ranges: jaw, aperture, protrusion, upperRaise, lowerTuck,
// teeth, tongue in [0, 1]; width in [-1, 1] (-1 rounded, 0 neutral, +1 spread).
struct Articulation
{
    double jaw = 0;        // jaw opening
    double aperture = 0;   // how far the lips part, relative to the jaw's opening; 0 = closed
    double width = 0;      // lip spreading (+) or rounding (-)
    double protrusion = 0; // lips pushed forward
    double upperRaise = 0; // upper lip raised (shows the upper teeth)
    double lowerTuck = 0;  // lower lip raised and drawn under the upper teeth (f, v)
    double teeth = 0;      // teeth brought together and shown (s, z, iy)
    double tongue = 0;     // tongue tip visible (th, dh; l)

    static constexpr int kCount = 8;
    static const std::array<std::string_view, kCount> &names();
    double &operator[](int i);
    double operator[](int i) const;
};

// A phone as spoken: label (TIMIT/Arpabet, any case, stress digit allowed), acoustic
// start and end in seconds, syllable stress (0, 1, 2; -1 for silence).
struct PhoneSegment
{
    std::string label;
    double start = 0;
    double end = 0;
    int stress = -1;
};

struct ArticulationStyle
{
    double visualLead = 0.04; // seconds the visible movement leads the sound
    double strength = 1.0;    // articulation strength: 1 typical, < 1 hypo-, > 1 hyper-articulated
};

// What a phone aims for, and how strongly it asserts each parameter.
struct PhoneTarget
{
    Articulation target;
    Articulation offglide;  // second target of a diphthong (equal to target otherwise)
    Articulation dominance; // alpha per parameter
    double rate = 12;       // theta: how fast dominance falls off outside the phone, 1/s
    bool bilabial = false;
    bool labiodental = false;
    bool diphthong = false;
};

// The target of `label`; unknown labels and silences get the neutral, weakly dominant mouth.
PhoneTarget phoneTarget(std::string_view label);

// The neutral mouth (lips lightly together, jaw nearly closed).
Articulation neutralArticulation();

// The articulation at the start of every frame 0 .. frames-1.
std::vector<Articulation> articulate(const std::vector<PhoneSegment> &phones, TimeBase fps, std::int64_t frames,
                                     const ArticulationStyle &style);

} // namespace dv::sample
