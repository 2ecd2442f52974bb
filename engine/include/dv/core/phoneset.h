#pragma once
// The phone set: TIMIT's 61 labels (a superset of Arpabet), their folding to the 39
// labels of Lee & Hon (1989), Arpabet stress digits, silences and stop closures.
//
// Labels in tiers stay exactly as the user or aligner wrote them; the phone set is how the
// engine *interprets* them ("AH0", "ah" and "AH" are all the vowel ah with or without
// stress; "sil", "sp", "pau", "h#" and "" are all silence).

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace dv {

enum class PhoneClass {
    Vowel,
    Stop,
    Affricate,
    Fricative,
    Nasal,
    Semivowel, // liquids and glides: l r w y, and the aspirates hh hv
    Closure, // TIMIT stop closures: bcl dcl gcl pcl tcl kcl
    Silence, // pau, epi, h# and the aligners' spellings of silence
};

// Where the main visible constriction is; used by the sample corpus and by analyses that
// group phones the way a lip reader would.
enum class Place {
    None, // vowels, silence
    Bilabial,
    Labiodental,
    Dental,
    Alveolar,
    Postalveolar,
    Palatal,
    Velar,
    Glottal,
    LabialVelar, // w
};

struct PhoneInfo
{
    std::string_view label; // TIMIT spelling, lower case: "ah", "ax-h", "h#"
    PhoneClass phoneClass;
    Place place;
    std::string_view fold39; // its label in the 39-phone set; empty for q (deleted)
    std::string_view example; // a word showing it, for tooltips: "bUt"
};

// A phone label as interpreted by the phone set.
struct Phone
{
    const PhoneInfo *info = nullptr; // never null in a Phone returned by PhoneSet
    int stress = -1; // 0, 1, 2 from an Arpabet digit; -1 when absent
};

class PhoneSet
{
public:
    // The TIMIT / Arpabet set. Lives for the whole program.
    static const PhoneSet &timit();

    // All 61 TIMIT labels, in the order of the TIMIT documentation.
    std::span<const PhoneInfo> phones() const;

    // Interprets a label: case-insensitive, an Arpabet stress digit is split off ("AH0"),
    // and silence spellings are recognised ("sil", "sp", "SIL", "<sil>", "" → pau).
    // Returns nullopt for a label that is not a phone of this set (say "spn" or "x").
    std::optional<Phone> parse(std::string_view label) const;

    // The entry for an exact TIMIT label ("ah"), or null.
    const PhoneInfo *find(std::string_view timitLabel) const;

    // The 39-set label of `label` ("ax" → "ah", "pcl" → "sil"); empty if the phone is
    // deleted by the folding (q) or unknown.
    std::string fold39(std::string_view label) const;

    bool isSilence(std::string_view label) const;
};

} // namespace dv
