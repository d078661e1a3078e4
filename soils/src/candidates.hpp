// The candidate effects `soildem diagnose` may add to a baseline: each a named model extension with one
// strength parameter, a physical meaning, and a mapping from a measured row's conditions to simulation inputs.
//
// | name               | strength s (unit, grid)                   | mapping (what the row changes)                        |
// |--------------------|-------------------------------------------|-------------------------------------------------------|
// | rolling_resistance | mu_r [-], 0-0.35                          | rolling type C, mu_r = s on every contact (shape)     |
// | capillary_cohesion | k [-], 0-20: gamma = k x 0.072 N/m        | Willett bridge, V from moisture (see below)           |
// | clay_cohesion      | w_ref [J/m^2], 0-4                        | JKR w = s (clay/30 %)(moisture/20 %)                  |
// | wall_friction      | mu_w [-], 0.2-1.4                         | cylinder and base mu_s = s x wall_roughness           |
// | cementation        | f [weights], 0-4                          | constant attraction f_b = s clay/30 % within 0.05 d   |
//
// Alternative mappings (issue 13 item 4; tried with --candidates all+mappings or by name, scored by the same
// evidence, so the residual's shape chooses between them; never added on top of their own effect):
// | clay_cohesion_optimum   | w_ref [J/m^2], 0-4 | JKR w = s (clay/30 %) x e^(1-x), x = moisture/20 % (rises to an  |
// |                         |                    | optimum at 20 %, then falls)                                     |
// | clay_cohesion_clay_only | w_ref [J/m^2], 0-4 | JKR w = s (clay/30 %), whatever the moisture                     |
//
// Signatures (what makes them distinguishable): rolling resistance shifts every condition alike and does not
// scale with size; a bridge's force is 2 pi R gamma (Bond number ~ 1/d^2) and barely depends on moisture;
// clay cohesion follows clay x moisture (and 1/d^2); wall friction follows the walls; cementation follows clay
// only, in units of the weight (size-independent). Polydispersity (d (1 +- s)) was tried as a fifth candidate
// and dropped: on the reduced test case its full range moved the angle by less than the seeds' scatter (<= 2.5
// deg), so no data set could name it.
//
// The unit that each effect adds to the contact laws, and its verification:
//   rolling_resistance  contact_laws/rolling/elastic_plastic_spring.hpp   verification/tests/test_rolling.cpp
//   capillary_cohesion  contact_laws/cohesion/liquid_bridge.hpp           verification/tests/test_liquid_bridge.cpp
//   clay_cohesion       contact_laws/cohesion/jkr.hpp (added slot)        verification/tests/test_liquid_bridge.cpp,
//                                                                         test_cohesion.cpp
//   wall_friction       the tangential laws against a wall                verification/tests/test_oblique_impact.cpp
//   cementation         cohesion/added_cohesion.hpp (constant attraction) verification/tests/test_liquid_bridge.cpp
//
// Capillary bridge volume: gravimetric water w = moisture/100 gives each particle a water volume
// V_w = w (rho_s/rho_w) V_p; a bridge holds 5 % of the two particles' water, V = 0.1 V_w (the LIGGGHTS
// convention, ../shared/reference/repose-physics.md). k > 1 is cohesion scaling: the fines' capillarity lumped
// onto 5 mm grains (a water bridge alone gives Bo ~ 0.66).
//
// Plausible strengths (issue 13 item 3; each row's `plausible`, derived in soils/data/PLAUSIBLE_RANGES.md):
//   rolling_resistance 0.04-0.4 (soil calibrations 0.13-0.36, a direct measurement 0.045); wall_friction 0.2-0.8
//   (soil-steel measurements and calibrations); the three attractions at most a Bond number of 10 at the
//   wettest, most clayey Table 4 condition (Rumpf's tensile strength of a loose bed, a factor 3 above the
//   Bo 1.5-4.4 at which a 60 mm fill stands): capillary k <= 15, clay w_ref <= 1.2 J/m^2, cementation <= 1
//   weight (bonds re-form over months after the soil is disturbed; Kemper & Rosenau 1984).
//
// Adding a candidate: its force as a law unit with a verification test, and one row in candidates().
#pragma once

#include "conditions.hpp"

#include <string>
#include <vector>

namespace soildem {

/// Where a candidate's strength is physically plausible for 5 mm spheres standing for soil aggregates (not
/// grains), with the yardstick it was judged by and its sources; the derivations are in
/// soils/data/PLAUSIBLE_RANGES.md.
struct PlausibleRange {
    double low = 0, high = 0;   ///< in the strength's unit
    std::string yardstick;      ///< what the range was judged by (a Bond number, a friction angle)
    std::string source;         ///< short citations
};

/// Where a fitted strength's 95 % interval lies against the plausible range.
enum class Plausibility { inside, partly_outside, outside };
const char* to_string(Plausibility);

struct Candidate {
    std::string name;           ///< the name diagnose prints and --candidates takes
    std::string meaning;        ///< one line: what the strength is physically
    std::string unit;           ///< of the strength
    std::vector<double> grid;   ///< calibration grid, ascending; its ends are the physical range searched
    /// Why the effect cannot be added to this baseline with these data ("" = it can).
    std::string (*refusal)(const ReposeConfig& baseline, const std::vector<Condition>& rows);
    /// Switches the effect on at `strength` for the row's conditions.
    void (*apply)(ReposeConfig&, const Condition& row, double strength);
    PlausibleRange plausible;
    std::string family;         ///< an alternative mapping: the effect it maps ("": the candidate is its own effect)
    bool alternative = false;   ///< an alternative mapping: tried by --candidates all+mappings or by name, not by all
};

/// The optimum mapping's moisture law: f = x e^(1 - x), x = moisture / kOptimumMoisture (1 at the optimum, 0 dry,
/// falling beyond it as a wet granular medium's cohesion does once its pores fill).
constexpr double kOptimumMoisture = 20;  ///< [%] within the plastic limits of loams (about 15-25 %); the mapping's one choice
double moisture_optimum_factor(double moisture_pct);

/// The effect a candidate stands for: its family, or its own name. Two mappings of one effect are never added
/// together.
const std::string& effect_of(const Candidate&);

/// The interval [low, high] (NaN ends: the point `strength`) against c.plausible: inside it, crossing one of its
/// ends, or wholly outside.
Plausibility plausibility(const Candidate& c, double strength, double low, double high);

/// The table of candidates, in a fixed order.
const std::vector<Candidate>& candidates();

/// Looks a candidate up by name; throws std::invalid_argument listing the known names.
const Candidate& find_candidate(const std::string& name);

/// Comma-separated list -> candidates ("all" or empty = every candidate but the alternative mappings;
/// "all+mappings" = every one).
std::vector<const Candidate*> parse_candidates(const std::string& list);

}  // namespace soildem
