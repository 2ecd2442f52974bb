#include "dv/sample/articulation.h"

#include "dv/core/phoneset.h"

#include <algorithm>
#include <cmath>

namespace dv::sample {

const std::array<std::string_view, Articulation::kCount> &Articulation::names()
{
    static const std::array<std::string_view, kCount> n{"jaw",        "aperture",   "width", "protrusion",
                                                        "upper_raise", "lower_tuck", "teeth", "tongue"};
    return n;
}

double &Articulation::operator[](int i)
{
    switch (i) {
    case 0:
        return jaw;
    case 1:
        return aperture;
    case 2:
        return width;
    case 3:
        return protrusion;
    case 4:
        return upperRaise;
    case 5:
        return lowerTuck;
    case 6:
        return teeth;
    default:
        return tongue;
    }
}

double Articulation::operator[](int i) const
{
    return const_cast<Articulation &>(*this)[i];
}

Articulation neutralArticulation()
{
    return {0.06, 0.15, 0.0, 0.05, 0.0, 0.0, 0.1, 0.0};
}

namespace {

Articulation make(double jaw, double aperture, double width, double protrusion, double upperRaise, double lowerTuck,
                  double teeth, double tongue)
{
    return {jaw, aperture, width, protrusion, upperRaise, lowerTuck, teeth, tongue};
}

Articulation uniform(double v)
{
    return {v, v, v, v, v, v, v, v};
}

// Targets after the phonetics of English lip and jaw positions (Ladefoged & Johnson, "A
// Course in Phonetics"; Fromkin 1964 for lip rounding and spreading of vowels): open
// vowels lower the jaw, front vowels spread the lips, back rounded vowels round and
// protrude them; consonants made behind the lips assert little on the lips, so their lip
// shape comes from the neighbouring vowels.
PhoneTarget targetFor(const PhoneInfo *info)
{
    PhoneTarget t;
    t.target = neutralArticulation();
    t.dominance = uniform(0.3);
    t.rate = 16;
    if (!info || info->phoneClass == PhoneClass::Silence) {
        t.dominance = uniform(0.25);
        t.rate = 10;
        t.offglide = t.target;
        return t;
    }
    const std::string_view l = info->label;
    auto vowel = [&](double jaw, double aperture, double width, double protrusion, double teeth) {
        t.target = make(jaw, aperture, width, protrusion, 0.05, 0, teeth, 0.05);
        t.dominance = uniform(1.0);
        t.rate = 15;
    };
    if (l == "iy")
        vowel(0.14, 0.6, 0.85, 0.0, 0.8);
    else if (l == "ih" || l == "ix")
        vowel(0.24, 0.65, 0.5, 0.0, 0.6);
    else if (l == "ey")
        vowel(0.3, 0.7, 0.55, 0.0, 0.55);
    else if (l == "eh")
        vowel(0.4, 0.75, 0.45, 0.0, 0.45);
    else if (l == "ae")
        vowel(0.6, 0.85, 0.55, 0.0, 0.4);
    else if (l == "aa")
        vowel(0.85, 0.9, 0.15, 0.05, 0.3);
    else if (l == "ao")
        vowel(0.6, 0.8, -0.35, 0.45, 0.25);
    else if (l == "ah" || l == "ax" || l == "ax-h")
        vowel(0.45, 0.75, 0.15, 0.05, 0.35);
    else if (l == "uh")
        vowel(0.25, 0.5, -0.5, 0.6, 0.2);
    else if (l == "uw" || l == "ux")
        vowel(0.14, 0.35, -0.95, 1.0, 0.15);
    else if (l == "er" || l == "axr")
        vowel(0.25, 0.5, -0.3, 0.45, 0.3);
    else if (l == "ow") {
        vowel(0.45, 0.6, -0.55, 0.65, 0.25);
        t.diphthong = true;
        t.offglide = make(0.2, 0.4, -0.9, 0.95, 0.05, 0, 0.15, 0.05);
    } else if (l == "aw") {
        vowel(0.75, 0.9, 0.25, 0.05, 0.3);
        t.diphthong = true;
        t.offglide = make(0.22, 0.45, -0.8, 0.85, 0.05, 0, 0.15, 0.05);
    } else if (l == "ay") {
        vowel(0.75, 0.9, 0.2, 0.05, 0.3);
        t.diphthong = true;
        t.offglide = make(0.2, 0.6, 0.7, 0.0, 0.05, 0, 0.7, 0.05);
    } else if (l == "oy") {
        vowel(0.5, 0.7, -0.5, 0.55, 0.25);
        t.diphthong = true;
        t.offglide = make(0.2, 0.6, 0.7, 0.0, 0.05, 0, 0.7, 0.05);
    } else {
        // Consonants by place: lips free unless the place is labial.
        t.rate = 24;
        t.dominance = make(0.6, 0.35, 0.2, 0.2, 0.3, 1.0, 0.5, 0.6);
        switch (info->place) {
        case Place::Bilabial:
            t.target = make(0.08, 0.0, 0.0, 0.15, 0.0, 0.0, 0.0, 0.0);
            t.dominance = make(0.8, 12.0, 0.6, 0.5, 1.0, 1.0, 1.0, 1.0);
            t.bilabial = true;
            break;
        case Place::Labiodental:
            t.target = make(0.12, 0.35, 0.05, 0.0, 0.3, 1.0, 0.9, 0.0);
            t.dominance = make(0.8, 2.0, 0.5, 0.5, 2.0, 12.0, 2.0, 1.0);
            t.labiodental = true;
            break;
        case Place::Dental:
            t.target = make(0.18, 0.6, 0.1, 0.0, 0.2, 0.0, 0.8, 1.0);
            t.dominance = make(0.8, 0.8, 0.3, 0.2, 0.5, 1.0, 1.5, 6.0);
            break;
        case Place::Alveolar:
            if (l == "s" || l == "z") {
                t.target = make(0.08, 0.45, 0.25, 0.0, 0.1, 0.0, 1.0, 0.0);
                t.dominance = make(1.0, 0.4, 0.15, 0.15, 0.3, 1.0, 3.0, 1.0);
            } else if (l == "l" || l == "el") {
                t.target = make(0.25, 0.6, 0.05, 0.0, 0.05, 0.0, 0.5, 0.7);
                t.dominance = make(0.6, 0.4, 0.2, 0.2, 0.3, 1.0, 0.6, 3.0);
            } else {
                t.target = make(0.15, 0.5, 0.1, 0.0, 0.05, 0.0, 0.6, 0.3);
                t.dominance = make(0.6, 0.35, 0.15, 0.15, 0.3, 1.0, 0.6, 1.0);
            }
            break;
        case Place::Postalveolar:
            if (l == "r") {
                t.target = make(0.2, 0.45, -0.35, 0.45, 0.05, 0.0, 0.3, 0.1);
                t.dominance = make(0.5, 0.6, 0.8, 0.8, 0.3, 1.0, 0.5, 0.5);
            } else {
                // sh zh ch jh: rounded and protruded
                t.target = make(0.14, 0.55, -0.45, 0.75, 0.15, 0.0, 0.8, 0.0);
                t.dominance = make(0.7, 0.7, 1.5, 1.5, 0.5, 1.0, 1.5, 1.0);
            }
            break;
        case Place::Palatal: // y
            t.target = make(0.12, 0.4, 0.5, 0.0, 0.05, 0.0, 0.5, 0.0);
            t.dominance = make(0.5, 0.5, 0.6, 0.4, 0.3, 1.0, 0.5, 0.5);
            break;
        case Place::LabialVelar: // w
            t.target = make(0.1, 0.25, -0.9, 0.9, 0.0, 0.0, 0.0, 0.0);
            t.dominance = make(0.5, 1.2, 2.5, 2.5, 0.5, 1.0, 1.0, 1.0);
            break;
        case Place::Velar: // k g ng: the lips follow the vowels
            t.target = make(0.2, 0.5, 0.1, 0.05, 0.05, 0.0, 0.4, 0.0);
            t.dominance = make(0.5, 0.3, 0.1, 0.1, 0.3, 1.0, 0.4, 0.5);
            break;
        case Place::Glottal: // hh hv q: nearly transparent
            t.target = make(0.3, 0.6, 0.1, 0.05, 0.05, 0.0, 0.3, 0.0);
            t.dominance = uniform(0.1);
            break;
        case Place::None:
            break;
        }
        if (info->phoneClass == PhoneClass::Closure) {
            // A closure looks like its stop.
            t.dominance = make(0.5, t.bilabial ? 12.0 : 0.3, 0.15, 0.15, 0.3, 1.0, 0.5, 0.5);
        }
    }
    if (!t.diphthong)
        t.offglide = t.target;
    return t;
}

// A weight that is 1 on [a, b] and falls to 0 over `ramp` seconds either side
// (raised-cosine edges).
double hold(double t, double a, double b, double ramp)
{
    if (t >= a && t <= b)
        return 1.0;
    const double d = t < a ? a - t : t - b;
    if (d >= ramp)
        return 0.0;
    return 0.5 * (1.0 + std::cos(M_PI * d / ramp));
}

} // namespace

PhoneTarget phoneTarget(std::string_view label)
{
    const auto phone = PhoneSet::timit().parse(label);
    return targetFor(phone ? phone->info : nullptr);
}

std::vector<Articulation> articulate(const std::vector<PhoneSegment> &phones, TimeBase fps, std::int64_t frames,
                                     const ArticulationStyle &style)
{
    struct Visual
    {
        PhoneTarget target;
        double start, end;           // visual interval: the acoustic one shifted earlier by the lead
        double acousticStart, acousticEnd;
        double emphasis;             // stressed vowels reach further
    };
    std::vector<Visual> segs;
    segs.reserve(phones.size());
    for (const PhoneSegment &p : phones) {
        Visual v{phoneTarget(p.label), p.start - style.visualLead, p.end - style.visualLead, p.start, p.end,
                 p.stress == 1 ? 1.08 : p.stress == 0 ? 0.9 : 1.0};
        segs.push_back(v);
    }
    const Articulation neutral = neutralArticulation();
    std::vector<Articulation> out(std::size_t(std::max<std::int64_t>(0, frames)));
    for (std::int64_t k = 0; k < frames; ++k) {
        const double t = fps.frameToSeconds(k);
        Articulation sum;
        Articulation weight;
        for (int p = 0; p < Articulation::kCount; ++p) {
            sum[p] = 0.02 * neutral[p];
            weight[p] = 0.02;
        }
        for (const Visual &v : segs) {
            const double dist = t < v.start ? v.start - t : t > v.end ? t - v.end : 0.0;
            if (dist > 0.5)
                continue;
            const double falloff = std::exp(-v.target.rate * dist);
            // Diphthongs glide from their first to their second target within the phone.
            const double f = v.target.diphthong
                                 ? std::clamp((t - v.start) / std::max(1e-3, v.end - v.start) * 1.6 - 0.3, 0.0, 1.0)
                                 : 0.0;
            for (int p = 0; p < Articulation::kCount; ++p) {
                double target = v.target.target[p] + f * (v.target.offglide[p] - v.target.target[p]);
                if (v.target.dominance[p] >= 1.0 && v.emphasis != 1.0)
                    target = neutral[p] + v.emphasis * (target - neutral[p]);
                const double d = v.target.dominance[p] * falloff;
                sum[p] += d * target;
                weight[p] += d;
            }
        }
        Articulation a;
        for (int p = 0; p < Articulation::kCount; ++p)
            a[p] = neutral[p] + style.strength * (sum[p] / weight[p] - neutral[p]);

        // The constraints real speakers meet whatever the context.
        double closure = 0;
        double tuck = 0;
        for (const Visual &v : segs) {
            const double d = v.acousticEnd - v.acousticStart;
            if (v.target.bilabial)
                closure = std::max(closure, hold(t, v.acousticStart - std::max(0.02, 0.8 * style.visualLead),
                                                 v.acousticEnd, 0.03));
            if (v.target.labiodental)
                tuck = std::max(tuck, hold(t, v.acousticStart - std::max(0.015, 0.5 * style.visualLead),
                                           v.acousticEnd - 0.2 * d, 0.035));
        }
        a.aperture *= 1.0 - closure;
        // Closed lips are closed: a neighbouring f or v does not pull the lower lip away.
        a.lowerTuck = std::max(a.lowerTuck, tuck) * (1.0 - closure);
        a.jaw = std::clamp(a.jaw, 0.0, 1.0);
        a.aperture = std::clamp(a.aperture, 0.0, 1.0);
        a.width = std::clamp(a.width, -1.0, 1.0);
        a.protrusion = std::clamp(a.protrusion, 0.0, 1.0);
        a.upperRaise = std::clamp(a.upperRaise, 0.0, 1.0);
        a.lowerTuck = std::clamp(a.lowerTuck, 0.0, 1.0);
        a.teeth = std::clamp(a.teeth, 0.0, 1.0);
        a.tongue = std::clamp(a.tongue, 0.0, 1.0);
        out[std::size_t(k)] = a;
    }
    return out;
}

} // namespace dv::sample
