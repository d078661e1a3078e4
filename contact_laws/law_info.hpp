// What a law says about itself: its slot, name, description, source, the parameters it reads and the traits
// the compatibility rules are derived from. Every law declares one `static constexpr LawInfo info`; nothing
// else in soildem keeps a list of laws' properties (the list of laws itself is laws.hpp).
//
// The one compatibility rule, derived from traits (checked once, in registry.cpp, and at compile time):
//   a law that names the normal families it `needs` runs only with a normal law of one of them
//   (Mindlin: Hertzian; JKR: hysteretic or Hertzian; EEPA: hysteretic).
#pragma once

#include <string>

namespace soildem {

enum class Slot { Normal, Tangential, Cohesion, Rolling, Added };

/// The family of a normal law, as a bit, so a law can need several: `needs = kHysteretic | kHertzian`.
enum NormalFamily : unsigned {
    kLinearFamily = 1,      ///< a linear spring (LSD)
    kHystereticFamily = 2,  ///< a linear spring with plastic unloading (HLS, Walton-Braun)
    kHertzianFamily = 4,    ///< Hertz's elastic force, contact radius a = sqrt(R* s), stiffness 2 E* a (HSD)
};

struct LawInfo {
    Slot slot = Slot::Normal;
    const char* name = "";         ///< as typed on the command line and in names: "HSD", "mindlin", "JKR", "C"
    const char* description = "";  ///< "Hertzian spring-dashpot"
    const char* source = "";       ///< the paper(s) the equations come from
    const char* parameters = "";   ///< InteractionSpec fields it reads, space-separated (parameters.cpp checks them)
    const char* strength = "";     ///< cohesion: the field that sets its strength (calibration varies it)
    const char* table1 = "";       ///< its section in the seed's Table 1 ("1.3", "3.3"; "" = not listed there)
    bool table2 = false;           ///< one of the laws the seed's Table 2 combines into its 17 combinations
    unsigned family = 0;           ///< normal: its NormalFamily bit
    unsigned needs = 0;            ///< tangential/cohesion: the normal families it runs on (bits; 0 = any)
    unsigned table2_needs = 0;     ///< the families Table 2 pairs it with, where Table 1 allows more (JKR: HSD)
    bool replaces_normal = false;  ///< cohesion: computes the whole normal force (elastic, adhesive, dissipative)
                                   ///< from the normal law's parameters and history (JKR, EEPA), so an added
                                   ///< JKR cannot act on the same contact
    bool parallel = false;         ///< cohesion: a bond beside the contact (its own force and moments, at any gap,
                                   ///< from its formation to its break), applied by the engine, not by force()
    const char* why = "";          ///< the reason behind `needs`, quoted by the rule
    bool is_none = false;          ///< the empty law of its slot ("none")
};

constexpr bool is_hertzian(const LawInfo& normal) { return normal.family == kHertzianFamily; }

/// True when `normal` cannot carry `law` (the rule above).
constexpr bool breaks_normal_rule(const LawInfo& normal, const LawInfo& law) {
    return law.needs != 0 && (law.needs & normal.family) == 0;
}

constexpr bool compatible(const LawInfo& normal, const LawInfo& tangential, const LawInfo& cohesion) {
    return !breaks_normal_rule(normal, tangential) && !breaks_normal_rule(normal, cohesion);
}

/// The rule's text for a law that needs given normal families, naming the normal laws of those families
/// (registry.cpp, which sees the list of laws): the one wording every refusal quotes.
std::string normal_rule_text(const LawInfo& law);

}  // namespace soildem
