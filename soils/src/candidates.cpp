#include "candidates.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace soildem {

namespace {

constexpr double kWaterSurfaceTension = 0.072;  // [N/m] at 20 C
constexpr double kWaterDensity = 1000;          // [kg/m^3]

std::string needs_covariate(const std::vector<Condition>& rows, const char* name) {
    for (const auto& r : rows)
        if (std::isnan(r.covariate(name, NAN))) return std::string("the data have no ") + name + " column";
    return "";
}

std::string always(const ReposeConfig&, const std::vector<Condition>&) { return ""; }

void rolling_resistance(ReposeConfig& c, const Condition&, double s) {
    if (info(c.model.rolling).is_none) c.model.rolling = law_id<ElasticPlasticRolling>;
    for (InteractionSpec* x : {&c.particle_particle, &c.particle_cylinder, &c.particle_base}) x->rolling_friction = s;
}

void capillary_cohesion(ReposeConfig& c, const Condition& row, double k) {
    const double d = c.geometry.particle_diameter;
    const double particle_volume = M_PI * d * d * d / 6;
    const double water = row.moisture_pct / 100 * c.particle.density / kWaterDensity * particle_volume;
    c.particle_particle.bridge_surface_tension = k * kWaterSurfaceTension;
    c.particle_particle.bridge_contact_angle = 0;
    c.particle_particle.bridge_volume = 0.1 * water;
}

std::string clay_refusal(const ReposeConfig& base, const std::vector<Condition>& rows) {
    if (breaks_normal_rule(info(base.model.normal), AddedCohesion::jkr_info))
        return "an added JKR adhesion is refused: " + normal_rule_text(AddedCohesion::jkr_info);
    return needs_covariate(rows, "clay_pct");
}
void add_clay_work(ReposeConfig& c, double w) {
    if (c.model.cohesion == law_id<JohnsonKendallRoberts>) c.particle_particle.work_of_adhesion += w;  // one JKR law, more adhesion
    else c.particle_particle.added_work_of_adhesion = w;
}
void clay_cohesion(ReposeConfig& c, const Condition& row, double w_ref) {
    add_clay_work(c, w_ref * (row.covariate("clay_pct", 0) / 30) * (row.moisture_pct / 20));
}
void clay_cohesion_optimum(ReposeConfig& c, const Condition& row, double w_ref) {
    add_clay_work(c, w_ref * (row.covariate("clay_pct", 0) / 30) * moisture_optimum_factor(row.moisture_pct));
}
void clay_cohesion_clay_only(ReposeConfig& c, const Condition& row, double w_ref) {
    add_clay_work(c, w_ref * (row.covariate("clay_pct", 0) / 30));
}

void wall_friction(ReposeConfig& c, const Condition& row, double mu) {
    const double m = mu * row.covariate("wall_roughness", 1.0);
    for (InteractionSpec* x : {&c.particle_cylinder, &c.particle_base}) {
        x->friction_static = m;
        x->friction_dynamic = m / 3;  // Table 3's soil-funnel ratio 0.6 / 0.2
    }
}

std::string cementation_refusal(const ReposeConfig&, const std::vector<Condition>& rows) { return needs_covariate(rows, "clay_pct"); }
void cementation(ReposeConfig& c, const Condition& row, double s) {
    c.particle_particle.added_force_fraction = s * row.covariate("clay_pct", 0) / 30;
    c.particle_particle.added_adhesive_distance = 0.05 * c.geometry.particle_diameter;
}

}  // namespace

const std::vector<Candidate>& candidates() {
    static const std::vector<Candidate> table = {
        {"rolling_resistance", "particle shape as rolling resistance (type C), mu_r on every contact", "-",
         {0, 0.05, 0.1, 0.2, 0.35}, always, rolling_resistance,
         {0.04, 0.4, "rolling-friction angle arctan(mu_r) 2.3-21.8 deg",
          "soil DEM calibrations 0.13-0.36 (Qi et al. 2025; Agriculture 15:1365, 2025), measured 0.045; Ai et al. 2011"}, "", false},
        {"capillary_cohesion", "liquid bridges (Willett force, Lian rupture), surface tension k x water's, volume from moisture",
         "x 0.072 N/m", {0, 0.25, 0.5, 1, 2, 5, 20}, always, capillary_cohesion,
         {0, 15, "Bond number 2 pi R k gamma_w/(m g) = 0.665 k <= 10 (water alone: k <= 1)",
          "Willett et al. 2000; Rumpf 1962 with the critical height of a cut (derived, PLAUSIBLE_RANGES.md)"}, "", false},
        {"clay_cohesion", "JKR work of adhesion growing with clay and moisture, w = s (clay/30 %)(moisture/20 %)", "J/m^2",
         {0, 0.25, 0.5, 1, 2, 4}, clay_refusal, clay_cohesion,
         {0, 1.2, "Bond number 1.5 pi w R*/(m g) <= 10 at the wettest heavy loam (w = 2.49 s)",
          "soil JKR calibration w = 0.46 J/m^2 (Qi et al. 2025); Rumpf 1962 (derived, PLAUSIBLE_RANGES.md)"}, "", false},
        {"wall_friction", "soil-wall friction of the cylinder and base, mu_w = s x wall_roughness", "-",
         {0.2, 0.6, 1.0, 1.4}, always, wall_friction,
         {0.2, 0.8, "soil-steel friction angle 11.3-38.7 deg",
          "Manuwa & Afolabi 2007 (steel 0.19-0.39); Manuwa 2012 (0.13-0.85); calibrations 0.31-0.69; the paper 0.6"}, "", false},
        {"cementation", "clay bonds between aggregates, independent of water: attraction of s (clay/30 %) particle weights "
                        "within 0.05 d", "weights", {0, 0.5, 1, 2, 4}, cementation_refusal, cementation,
         {0, 1, "Bond number s clay/30 <= 1.75 at 52.5 % clay (a freshly poured sample keeps few bonds)",
          "Kemper & Rosenau 1984 (bonds re-form over months); Rumpf 1962 (derived, PLAUSIBLE_RANGES.md)"}, "", false},
        // alternative mappings of clay cohesion (issue 13 item 4): the same JKR unit, another law from the row to w
        {"clay_cohesion_optimum", "JKR work of adhesion rising with moisture to an optimum and falling beyond it, "
                                  "w = s (clay/30 %) x e^(1-x), x = moisture/20 %", "J/m^2",
         {0, 0.25, 0.5, 1, 2, 4}, clay_refusal, clay_cohesion_optimum,
         {0, 1.65, "Bond number 3.46 s f <= 10 at the most cohesive Table 4 condition (heavy loam at 22 %: f = 1.74)",
          "cohesion falling as the pores fill (Mitarai & Nori 2006, review); Rumpf 1962 (derived, PLAUSIBLE_RANGES.md)"},
         "clay_cohesion", true},
        {"clay_cohesion_clay_only", "JKR work of adhesion from clay alone, w = s (clay/30 %)", "J/m^2",
         {0, 0.25, 0.5, 1, 2, 4}, clay_refusal, clay_cohesion_clay_only,
         {0, 1.65, "Bond number 3.46 s f <= 10 at 52.5 % clay (f = 1.75)", "Rumpf 1962 (derived, PLAUSIBLE_RANGES.md)"},
         "clay_cohesion", true},
    };
    return table;
}

double moisture_optimum_factor(double moisture_pct) {
    const double x = moisture_pct / kOptimumMoisture;
    return x * std::exp(1 - x);
}

const std::string& effect_of(const Candidate& c) { return c.family.empty() ? c.name : c.family; }

const char* to_string(Plausibility p) {
    switch (p) {
        case Plausibility::inside: return "inside";
        case Plausibility::partly_outside: return "partly outside";
        case Plausibility::outside: return "outside";
    }
    return "?";
}

Plausibility plausibility(const Candidate& c, double strength, double low, double high) {
    const double a = std::isnan(low) ? strength : low, b = std::isnan(high) ? strength : high;
    if (a >= c.plausible.low && b <= c.plausible.high) return Plausibility::inside;
    if (b < c.plausible.low || a > c.plausible.high) return Plausibility::outside;
    return Plausibility::partly_outside;
}

const Candidate& find_candidate(const std::string& name) {
    std::string known;
    for (const auto& c : candidates()) {
        if (c.name == name) return c;
        known += (known.empty() ? "" : ", ") + c.name;
    }
    throw std::invalid_argument("unknown candidate effect '" + name + "' (known: " + known + ")");
}

std::vector<const Candidate*> parse_candidates(const std::string& list) {
    std::vector<const Candidate*> out;
    if (list.empty() || list == "all" || list == "all+mappings") {
        for (const auto& c : candidates())
            if (!c.alternative || list == "all+mappings") out.push_back(&c);
        return out;
    }
    std::stringstream s(list);
    for (std::string name; std::getline(s, name, ',');)
        if (!name.empty()) out.push_back(&find_candidate(name));
    return out;
}

}  // namespace soildem
