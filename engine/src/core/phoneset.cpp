#include "dv/core/phoneset.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace dv {

namespace {

using PC = PhoneClass;
using PL = Place;

// TIMIT phone list (timit/doc/phoncode.doc) with the Lee & Hon (1989) folding to 39.
constexpr std::array<PhoneInfo, 61> kTimit{{
    // Vowels
    {"iy", PC::Vowel, PL::None, "iy", "bEEt"},
    {"ih", PC::Vowel, PL::None, "ih", "bIt"},
    {"eh", PC::Vowel, PL::None, "eh", "bEt"},
    {"ey", PC::Vowel, PL::None, "ey", "bAIt"},
    {"ae", PC::Vowel, PL::None, "ae", "bAt"},
    {"aa", PC::Vowel, PL::None, "aa", "bOtt"},
    {"aw", PC::Vowel, PL::None, "aw", "bOUt"},
    {"ay", PC::Vowel, PL::None, "ay", "bIte"},
    {"ah", PC::Vowel, PL::None, "ah", "bUt"},
    {"ao", PC::Vowel, PL::None, "aa", "bOUGHt"},
    {"oy", PC::Vowel, PL::None, "oy", "bOY"},
    {"ow", PC::Vowel, PL::None, "ow", "bOAt"},
    {"uh", PC::Vowel, PL::None, "uh", "bOOk"},
    {"uw", PC::Vowel, PL::None, "uw", "bOOt"},
    {"ux", PC::Vowel, PL::None, "uw", "tOOt"},
    {"er", PC::Vowel, PL::None, "er", "bIRd"},
    {"ax", PC::Vowel, PL::None, "ah", "About"},
    {"ix", PC::Vowel, PL::None, "ih", "debIt"},
    {"axr", PC::Vowel, PL::None, "er", "buttER"},
    {"ax-h", PC::Vowel, PL::None, "ah", "sUspect"},
    // Stops
    {"b", PC::Stop, PL::Bilabial, "b", "Bee"},
    {"d", PC::Stop, PL::Alveolar, "d", "Day"},
    {"g", PC::Stop, PL::Velar, "g", "Gay"},
    {"p", PC::Stop, PL::Bilabial, "p", "Pea"},
    {"t", PC::Stop, PL::Alveolar, "t", "Tea"},
    {"k", PC::Stop, PL::Velar, "k", "Key"},
    {"dx", PC::Stop, PL::Alveolar, "dx", "muDDy"},
    {"q", PC::Stop, PL::Glottal, "", "bat (glottal stop)"},
    // Affricates
    {"jh", PC::Affricate, PL::Postalveolar, "jh", "Joke"},
    {"ch", PC::Affricate, PL::Postalveolar, "ch", "CHoke"},
    // Fricatives
    {"s", PC::Fricative, PL::Alveolar, "s", "Sea"},
    {"sh", PC::Fricative, PL::Postalveolar, "sh", "SHe"},
    {"z", PC::Fricative, PL::Alveolar, "z", "Zone"},
    {"zh", PC::Fricative, PL::Postalveolar, "sh", "aZure"},
    {"f", PC::Fricative, PL::Labiodental, "f", "Fin"},
    {"th", PC::Fricative, PL::Dental, "th", "THin"},
    {"v", PC::Fricative, PL::Labiodental, "v", "Van"},
    {"dh", PC::Fricative, PL::Dental, "dh", "THen"},
    // Nasals
    {"m", PC::Nasal, PL::Bilabial, "m", "Mom"},
    {"n", PC::Nasal, PL::Alveolar, "n", "Noon"},
    {"ng", PC::Nasal, PL::Velar, "ng", "siNG"},
    {"em", PC::Nasal, PL::Bilabial, "m", "bottOM"},
    {"en", PC::Nasal, PL::Alveolar, "n", "buttON"},
    {"eng", PC::Nasal, PL::Velar, "ng", "washINGton"},
    {"nx", PC::Nasal, PL::Alveolar, "n", "wiNNer"},
    // Semivowels and glides
    {"l", PC::Semivowel, PL::Alveolar, "l", "Lay"},
    {"r", PC::Semivowel, PL::Postalveolar, "r", "Ray"},
    {"w", PC::Semivowel, PL::LabialVelar, "w", "Way"},
    {"y", PC::Semivowel, PL::Palatal, "y", "Yacht"},
    {"hh", PC::Semivowel, PL::Glottal, "hh", "Hay"},
    {"hv", PC::Semivowel, PL::Glottal, "hh", "aHead"},
    {"el", PC::Semivowel, PL::Alveolar, "l", "bottLE"},
    // Closures
    {"bcl", PC::Closure, PL::Bilabial, "sil", "b closure"},
    {"dcl", PC::Closure, PL::Alveolar, "sil", "d closure"},
    {"gcl", PC::Closure, PL::Velar, "sil", "g closure"},
    {"pcl", PC::Closure, PL::Bilabial, "sil", "p closure"},
    {"tcl", PC::Closure, PL::Alveolar, "sil", "t closure"},
    {"kcl", PC::Closure, PL::Velar, "sil", "k closure"},
    // Pauses
    {"pau", PC::Silence, PL::None, "sil", "pause"},
    {"epi", PC::Silence, PL::None, "sil", "epenthetic silence"},
    {"h#", PC::Silence, PL::None, "sil", "utterance start/end"},
}};

std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

} // namespace

const PhoneSet &PhoneSet::timit()
{
    static const PhoneSet set;
    return set;
}

std::span<const PhoneInfo> PhoneSet::phones() const
{
    return kTimit;
}

const PhoneInfo *PhoneSet::find(std::string_view timitLabel) const
{
    for (const PhoneInfo &p : kTimit) {
        if (p.label == timitLabel)
            return &p;
    }
    return nullptr;
}

std::optional<Phone> PhoneSet::parse(std::string_view label) const
{
    // Trim blanks: aligners sometimes pad labels.
    while (!label.empty() && std::isspace(static_cast<unsigned char>(label.front())))
        label.remove_prefix(1);
    while (!label.empty() && std::isspace(static_cast<unsigned char>(label.back())))
        label.remove_suffix(1);

    std::string l = lower(label);
    static constexpr std::array<std::string_view, 8> kSilences{"",        "sil", "sp",  "<sil>",
                                                               "silence", "#",   "<p>", "pause"};
    if (std::find(kSilences.begin(), kSilences.end(), l) != kSilences.end())
        return Phone{find("pau"), -1};

    int stress = -1;
    if (l.size() > 1 && l.back() >= '0' && l.back() <= '2') {
        stress = l.back() - '0';
        l.pop_back();
    }
    const PhoneInfo *info = find(l);
    if (!info)
        return std::nullopt;
    // Only vowels carry stress in Arpabet; "b1" is not a phone.
    if (stress >= 0 && info->phoneClass != PhoneClass::Vowel)
        return std::nullopt;
    return Phone{info, stress};
}

std::string PhoneSet::fold39(std::string_view label) const
{
    const std::optional<Phone> p = parse(label);
    if (!p)
        return {};
    return std::string(p->info->fold39);
}

bool PhoneSet::isSilence(std::string_view label) const
{
    const std::optional<Phone> p = parse(label);
    return p && p->info->phoneClass == PhoneClass::Silence;
}

} // namespace dv
