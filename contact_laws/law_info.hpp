// What a law says about itself: its slot, name, description, source, the parameters it reads and the traits
// the compatibility rules are derived from. Every law declares one `static constexpr LawInfo info`; nothing
// else in soildem keeps a list of laws' properties (the list of laws itself is laws.hpp).
//
// The one compatibility rule, derived from traits (checked once, in registry.cpp, and at compile time):
//   a law that `needs_hertzian_normal` runs only with a normal law that is `hertzian`.
#pragma once

#include <string>

namespace soildem {

enum class Slot { Normal, Tangential, Cohesion, Rolling, Added };

struct LawInfo {
    Slot slot = Slot::Normal;
    const char* name = "";         ///< as typed on the command line and in names: "HSD", "mindlin", "JKR", "C"
    const char* description = "";  ///< "Hertzian spring-dashpot"
    const char* source = "";       ///< the paper(s) the equations come from
    const char* parameters = "";   ///< InteractionSpec fields it reads, space-separated (parameters.cpp checks them)
    const char* strength = "";     ///< cohesion: the field that sets its strength (calibration varies it)
    const char* table1 = "";       ///< its section in the seed's Table 1 ("1.3", "3.3"; "" = not listed there)
    bool table2 = false;           ///< one of the laws the seed's Table 2 combines into its 17 combinations
    bool hertzian = false;         ///< normal: Hertz's elastic force, contact radius a = sqrt(R* s), stiffness 2 E* a
    bool needs_hertzian_normal = false;  ///< tangential/cohesion: reads the Hertz contact radius or force
    bool replaces_elastic = false; ///< cohesion: returns its own elastic-adhesive force minus the normal law's
                                   ///< elastic part (JKR), so two such laws cannot act on one contact
    const char* why = "";          ///< the reason behind needs_hertzian_normal, quoted by the rule
    bool is_none = false;          ///< the empty law of its slot ("none")
};

/// True when `normal` cannot carry `law` (the Hertz rule above).
constexpr bool breaks_hertz_rule(const LawInfo& normal, const LawInfo& law) {
    return law.needs_hertzian_normal && !normal.hertzian;
}

constexpr bool compatible(const LawInfo& normal, const LawInfo& tangential, const LawInfo& cohesion) {
    return !breaks_hertz_rule(normal, tangential) && !breaks_hertz_rule(normal, cohesion);
}

/// The rule's text for a law that needs a Hertzian normal law, naming the normal laws that are
/// (registry.cpp, which sees the list of laws): the one wording every refusal quotes.
std::string hertz_rule_text(const LawInfo& law);

}  // namespace soildem
