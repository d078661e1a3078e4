#include "parameters.hpp"

#include "cohesion/added_cohesion.hpp"
#include "registry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace soildem {

namespace {
using S = InteractionSpec;
constexpr Range kNonNegative{};
constexpr Range kPositive{.lo_open = true};
constexpr Range kFraction{.hi = 1, .hi_open = false};  // [0, 1]
}  // namespace

const std::vector<Field<InteractionSpec>>& interaction_fields() {
    static const std::vector<Field<S>> rows{
        {.name = "restitution", .number = &S::restitution, .range = {.hi = 1, .lo_open = true, .hi_open = false},
         .help = "coefficient of restitution eps of a binary collision (LSD, HLS, HSD; Mindlin's damping)"},
        {.name = "friction_static", .number = &S::friction_static, .range = kNonNegative,
         .help = "static friction coefficient mu_s (Table 3: soil-soil 0.75, soil-funnel 0.6)", .alias = "friction"},
        {.name = "friction_dynamic", .number = &S::friction_dynamic, .range = {.hi_open = false, .upper = "friction_static"},
         .help = "dynamic friction coefficient mu_d (Table 3: soil-soil 0.25)"},
        {.name = "stiffness", .number = &S::stiffness, .unit = "N/m", .range = kNonNegative, .note = "(0 = from E*L)",
         .help = "normal stiffness K of LSD/HLS; 0: Rocky's K = 1/(1/(E1 L1) + 1/(E2 L2))"},
        {.name = "tangential_stiffness_ratio", .number = &S::tangential_stiffness_ratio, .range = kPositive,
         .help = "r_K = K_t/K_n of the linear spring Coulomb limit"},
        {.name = "hls_floor", .number = &S::hls_floor, .range = {.hi = 1},
         .help = "HLS unloading floor lambda: F >= lambda K1 s (0: Walton-Braun)"},
        {.name = "lsd_clip_tension", .flag = &S::lsd_clip_tension, .help = "LSD: clip the force at 0 (the damping is "
         "then solved for the exact eps; reachable for eps > e^-2)", .omit_when_default = true},
        {.name = "force_fraction", .number = &S::force_fraction, .range = kNonNegative,
         .help = "constant cohesion f_c: F_a = f_c g min(m1, m2)", .grid = {0, 1, 2, 4, 8}},
        {.name = "stiffness_fraction", .number = &S::stiffness_fraction, .range = kFraction,
         .help = "linear cohesion k_a: F_a = k_a K (s + delta_a)", .grid = {0, 0.002, 0.005, 0.01, 0.02}},
        {.name = "adhesive_distance", .number = &S::adhesive_distance, .unit = "m", .range = kNonNegative,
         .help = "reach delta_a of constant and linear cohesion: they act while the gap < delta_a"},
        {.name = "work_of_adhesion", .number = &S::work_of_adhesion, .unit = "J/m^2", .range = kNonNegative,
         .help = "JKR work of adhesion w (w = 2 gamma for a surface energy gamma per surface; pull-off 1.5 pi w R*)",
         .grid = {0.1, 0.5, 1.5, 4, 9.5}},
        {.name = "eepa_exponent", .number = &S::eepa_exponent, .range = {.lo = 1, .hi = 2, .hi_open = false},
         .help = "EEPA loading exponent n: F = k1 s^n (3/2 Hertzian, 1 linear)", .omit_when_default = true},
        {.name = "eepa_adhesion_exponent", .number = &S::eepa_adhesion_exponent,
         .range = {.hi = 2, .lo_open = true, .hi_open = false},
         .help = "EEPA adhesive exponent X: adhesive branch -kadh s^X", .omit_when_default = true},
        {.name = "plasticity_ratio", .number = &S::plasticity_ratio, .range = {.hi = 1}, .note = "(0 = from restitution)",
         .help = "EEPA plasticity lambda_p = 1 - k1/k2 (0: solved so an adhesion-free collision returns eps)",
         .omit_when_default = true},
        {.name = "adhesion_stiffness_ratio", .number = &S::adhesion_stiffness_ratio, .range = kNonNegative,
         .help = "adhesive-branch stiffness kadh/k1 of HSCM-adhesion (Luding's kc/k1) and of EEPA (0: EEPA's from "
         "work_of_adhesion, Morrissey)", .omit_when_default = true, .grid = {0.05, 0.1, 0.2, 0.5, 1}},
        {.name = "plastic_overlap_range", .number = &S::plastic_overlap_range, .range = kFraction,
         .note = "(0 = constant k2)", .help = "HSCM-adhesion phi_f: k2 grows with the largest overlap up to "
         "phi_f 2 R* k2/(k2 - k1) (Luding 2008)", .omit_when_default = true},
        {.name = "pull_off_force", .number = &S::pull_off_force, .unit = "N", .range = kNonNegative,
         .help = "EEPA and HSCM-adhesion constant pull-off f0 while in contact: F = f_hys - f0", .omit_when_default = true},
        {.name = "bond_radius_multiplier", .number = &S::bond_radius_multiplier, .range = kPositive,
         .help = "parallel bond radius R_b / min(R1, R2), lambda", .omit_when_default = true},
        {.name = "bond_normal_stiffness", .number = &S::bond_normal_stiffness, .unit = "Pa/m", .range = kNonNegative,
         .note = "(0 = E/L)", .help = "parallel bond normal stiffness per area k_n (0: E_b/(R1 + R2), E_b = 2/(1/E1 + "
         "1/E2), Potyondy-Cundall's beam calibration)", .omit_when_default = true},
        {.name = "bond_shear_stiffness", .number = &S::bond_shear_stiffness, .unit = "Pa/m", .range = kNonNegative,
         .note = "(0 = k_n/2.5)", .help = "parallel bond shear stiffness per area k_s (0: k_n/2.5)", .omit_when_default = true},
        {.name = "bond_tensile_strength", .number = &S::bond_tensile_strength, .unit = "Pa", .range = kPositive,
         .help = "parallel bond tensile strength sigma_c (breaks at -F_n/A + beta |M_b| R_b/I >= sigma_c)",
         .omit_when_default = true, .grid = {300, 1000, 1500, 2000, 2500, 3000}},  // heap at 1 kPa, column at 3
        {.name = "bond_shear_strength", .number = &S::bond_shear_strength, .unit = "Pa", .range = kPositive,
         .help = "parallel bond shear strength tau_c (breaks at |F_s|/A + beta |M_t| R_b/J >= tau_c)", .omit_when_default = true},
        {.name = "bond_moment_factor", .number = &S::bond_moment_factor, .range = kFraction,
         .help = "parallel bond moment factor beta on the break criterion's moment terms (1: Potyondy-Cundall)",
         .omit_when_default = true},
        {.name = "bond_compression_breaks", .flag = &S::bond_compression_breaks,
         .help = "parallel bond: compression breaks it too (|F_n| in sigma_max, the LIGGGHTS-INL variant)",
         .omit_when_default = true},
        {.name = "bond_friction_angle", .number = &S::bond_friction_angle, .unit = "rad",
         .range = {.hi = M_PI / 2, .text = "[0, pi/2)"}, .note = "(0 = Potyondy-Cundall's constant tau_c)",
         .help = "parallel bond friction angle phi (PFC >= 5's Mohr-Coulomb variant): the shear strength is "
         "bond_shear_strength - sigma tan(phi), sigma = -F_n/A tension positive", .omit_when_default = true},
        {.name = "bond_formation_gap", .number = &S::bond_formation_gap, .unit = "m", .range = kNonNegative,
         .help = "parallel bonds form between particles closer than this gap (repose: once the fill has settled; "
         "collide: when the spheres first come that close)", .omit_when_default = true},
        {.name = "rolling_friction", .number = &S::rolling_friction, .range = kNonNegative,
         .help = "rolling resistance coefficient mu_r (lever arm R_r = R*)"},
        {.name = "rolling_damping_ratio", .number = &S::rolling_damping_ratio, .range = kNonNegative,
         .help = "type C rolling damping eta_r, fraction of critical"},
        {.name = "bridge_surface_tension", .number = &S::bridge_surface_tension, .unit = "N/m", .range = kNonNegative,
         .note = "(0 = no bridge)", .help = "liquid bridge: surface tension gamma (water 0.072)", .omit_when_default = true},
        {.name = "bridge_contact_angle", .number = &S::bridge_contact_angle, .unit = "rad",
         .range = {.hi = M_PI / 2, .text = "[0, pi/2)"}, .help = "liquid bridge: contact angle theta of the liquid "
         "on the solid", .omit_when_default = true},
        {.name = "bridge_volume", .number = &S::bridge_volume, .unit = "m^3", .range = kNonNegative,
         .note = "(0 = no bridge)", .help = "liquid bridge: liquid volume V of one bridge (rupture at "
         "(1 + theta/2) V^(1/3))", .omit_when_default = true},
        {.name = "added_work_of_adhesion", .number = &S::added_work_of_adhesion, .unit = "J/m^2", .range = kNonNegative,
         .note = "(0 = off)", .help = "added JKR adhesion w on top of the combination's cohesion (Hertzian normal "
         "law; not with JKR cohesion)", .omit_when_default = true},
        {.name = "added_force_fraction", .number = &S::added_force_fraction, .range = kNonNegative,
         .note = "(0 = off)", .help = "added constant attraction f_b (cementation bonds): F = f_b g min(m1, m2)",
         .omit_when_default = true},
        {.name = "added_adhesive_distance", .number = &S::added_adhesive_distance, .unit = "m", .range = kNonNegative,
         .help = "reach delta_b of the added constant attraction: it acts while the gap < delta_b",
         .omit_when_default = true},
    };
    return rows;
}

const std::vector<Field<Material>>& material_fields() {
    using M = Material;
    static const std::vector<Field<M>> rows{
        {.name = "young", .number = &M::young, .unit = "Pa", .range = {.lo_open = true, .hi_open = false},
         .help = "Young's modulus E (inf: rigid; Table 3: 1.4 MPa)"},
        {.name = "poisson", .number = &M::poisson, .range = {.lo = -1, .hi = 0.5, .lo_open = true, .hi_open = false},
         .help = "Poisson's ratio nu (Table 3: 0.35)"},
        {.name = "density", .number = &M::density, .unit = "kg/m^3", .range = kPositive,
         .help = "density (walls: unused; not given by the paper)"},
    };
    return rows;
}

const Field<InteractionSpec>* find_interaction_field(const std::string& name) {
    for (const auto& f : interaction_fields())
        if (name == f.name) return &f;
    return nullptr;
}


std::vector<std::string> parameter_names(const LawInfo& law) {
    std::vector<std::string> names;
    std::istringstream words(law.parameters);
    for (std::string w; words >> w;) names.push_back(w);
    return names;
}

bool reads(const LawInfo& law, const std::string& field) {
    const auto names = parameter_names(law);
    return std::find(names.begin(), names.end(), field) != names.end();
}

std::vector<std::string> laws_reading(const std::string& field) {
    std::vector<std::string> names;
    const auto scan = [&](const LawInfo& law, const std::string& label) {
        if (reads(law, field)) names.push_back(label);
    };
    const auto slot = [&](const auto& laws, const char* what) {
        for (const LawInfo& law : laws) scan(law, std::string(what) + " " + law.name);
    };
    slot(slot_laws<Slot::Normal>, "normal");
    slot(slot_laws<Slot::Tangential>, "tangential");
    slot(slot_laws<Slot::Cohesion>, "cohesion");
    slot(slot_laws<Slot::Rolling>, "rolling");
    scan(AddedCohesion::info, "added cohesion");
    return names;
}

std::string parameter_summary(const LawInfo& law, const InteractionSpec& s) {
    std::string out;
    for (const std::string& w : parameter_names(law)) {
        const Field<InteractionSpec>* f = find_interaction_field(w);
        if (!f) continue;
        out += (out.empty() ? "" : ", ") + w + " = " +
               (f->flag ? std::string(s.*(f->flag) ? "true" : "false") : format_value(s.*(f->number))) +
               (*f->unit ? std::string(" ") + f->unit : "");
    }
    return out;
}

void validate(const InteractionSpec& s, const std::string& who, const InteractionSpec* defaults) {
    validate_fields(s, interaction_fields(), who, "", defaults);
}
void validate(const Material& m, const std::string& who, const std::string& suffix) {
    validate_fields(m, material_fields(), who, suffix);
}

void validate_bridge_volume(const InteractionSpec& s, double r_min, const std::string& who) {
    if (s.bridge_volume == 0) return;  // no bridge
    const double v_min = 4.0 / 3.0 * M_PI * r_min * r_min * r_min;
    require(s.bridge_volume < v_min, field_label(who, "bridge_volume"), s.bridge_volume,
            "[0, " + format_value(v_min) + ") m^3 (below the smaller particle's volume)");
}

}  // namespace soildem
