// soildem's laws as LAMMPS 29Sep2021 pair_style granular coefficients (repose/lammps_export.hpp for the conventions).
#include "lammps_export.hpp"

#include "contact_laws/laws.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace soildem {

double tsuji_polynomial(double e) {
    // Horner form of LAMMPS' coefficients, highest power first (pair_granular.cpp, damping tsuji)
    static constexpr double c[] = {4.8218, -18.022, 27.467, -22.348, 11.087, -4.2783, 1.2728};
    double p = 0;
    for (double k : c) p = p * e + k;
    return p;
}

double tsuji_input_for(double alpha, const std::string& field) {
    const double hi = tsuji_polynomial(0), lo = tsuji_polynomial(1);
    if (!(alpha >= lo && alpha <= hi))
        throw ExportRefused(field + ": its dashpot needs tsuji alpha = " + format_value(alpha) +
                            ", outside what LAMMPS' polynomial reaches [" + format_value(lo) + ", " + format_value(hi) + "]");
    double a = 0, b = 1;  // P falls monotonically on [0, 1] (MAPPING.md: checked at 1001 points)
    for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
        const double m = 0.5 * (a + b);
        (tsuji_polynomial(m) > alpha ? a : b) = m;
    }
    return 0.5 * (a + b);
}

namespace {

std::string num(double x) { return deck_number(x); }

bool is(std::string_view name, std::string_view want) { return name == want; }

/// E and nu typed for LAMMPS so that its mixing gives soildem's E*: between two particles of one type it mixes
/// E*, G* as soildem does (E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu))), so nu = (4r - 1)/(2r - 1),
/// r = G*/E*, makes both exact; fix wall/gran of LAMMPS 29Sep2021 takes E* = E / (2 (1 - nu)) (its
/// fix_wall_gran.cpp; measured: a wall contact 0.887x soildem's with E typed as for a pair), so a wall gets
/// E = 2 E* (1 - nu). Tangential stiffnesses are typed explicitly (never NULL), so nu reaches nothing else.
std::pair<double, double> typed_moduli(const PairMaterial& m, bool wall, const std::string& who) {
    const double r = m.shear_eff / m.young_eff;
    const double nu = (4 * r - 1) / (2 * r - 1);
    if (!(nu > -1 && nu <= 0.5))
        throw ExportRefused(who + ": G*/E* = " + format_value(r) + " gives no Poisson ratio in (-1, 0.5] for LAMMPS' mixing");
    return {wall ? 2 * m.young_eff * (1 - nu) : 2 * m.young_eff * (1 - nu * nu), nu};
}

double hertz_stiffness(const GranularCase& c) { return 4.0 / 3.0 * c.material.young_eff * std::sqrt(c.geometry.radius_eff); }

}  // namespace

double static_overlap(const GranularCase& c, double load) {
    if (is(to_string(c.model.normal), "LSD")) return load / linear_stiffness(c.material, c.geometry, c.spec);
    return std::pow(load / hertz_stiffness(c), 2.0 / 3.0);
}

GranularCoefficients lammps_coefficients(const GranularCase& c) {
    GranularCoefficients out;
    const std::string normal{to_string(c.model.normal)}, tangential{to_string(c.model.tangential)};
    const std::string cohesion{to_string(c.model.cohesion)}, rolling{to_string(c.model.rolling)};
    const InteractionSpec& s = c.spec;
    const std::string who = c.who.empty() ? std::string("interaction") : c.who;
    auto refuse = [&](const std::string& why) { throw ExportRefused(who + ": " + why); };

    if (has_added_cohesion(s))
        refuse("added cohesion (bridge_volume, added_work_of_adhesion, added_force_fraction) has no LAMMPS counterpart: "
               "pair granular allows one cohesion term per contact");
    if (is(normal, "HLS")) refuse("HLS (Walton-Braun) has no LAMMPS 29Sep2021 equivalent: pair granular has no hysteretic normal model");
    const bool pulls = cohesion_acts(c.model, s);
    if (pulls && !is(cohesion, "JKR") && !is(cohesion, "constant"))
        refuse(cohesion + " cohesion has no pair granular equivalent in LAMMPS 29Sep2021");
    if (pulls && is(cohesion, "constant") && !is(normal, "HSD"))
        refuse("LAMMPS' only constant attraction (dmt) is Hertzian: constant cohesion on " + normal + " cannot be expressed");

    const double eps = s.restitution;
    double damping_normal = 0;  // eta_n at the reference overlap [kg/s], for coulomb's regularisation
    std::string limit;
    if (is(normal, "LSD")) {
        const double k = linear_stiffness(c.material, c.geometry, s);
        const double alpha = 2 * LinearSpringDashpot::damping_ratio(eps, s.lsd_clip_tension);
        out.restitution_input = tsuji_input_for(alpha, who + ".restitution = " + format_value(eps));
        out.words = "hooke " + num(k) + " " + num(out.restitution_input) + " damping tsuji";
        if (s.lsd_clip_tension) limit = " limit_damping";
        damping_normal = alpha * std::sqrt(c.geometry.mass_eff * k);
    } else {  // HSD, with or without a Hertzian cohesion
        const bool clipped = !(is(cohesion, "JKR") || (is(cohesion, "constant") && pulls));
        const double alpha = HertzSpringDashpot::damping_coefficient(eps, clipped);
        out.restitution_input = tsuji_input_for(alpha, who + ".restitution = " + format_value(eps));
        const auto [e, nu] = typed_moduli(c.material, c.wall, who);
        const std::string en = num(e) + " " + num(out.restitution_input) + " " + num(nu);
        if (is(cohesion, "JKR") && pulls) {
            out.words = "jkr " + en + " " + num(0.5 * s.work_of_adhesion) + " damping tsuji";
            out.differences.push_back("JKR's neck breaks at -a_c^2/(3R*) where F = -F_c (LAMMPS), at s_f = -(3/4)(pi^2 w^2 R*/E*^2)^(1/3) "
                                      "where F = -(5/9)F_c (soildem): LAMMPS ends the contact at 0.48 of soildem's stretch");
        } else if (is(cohesion, "constant") && pulls) {
            const double pull = s.force_fraction * kGravity * c.geometry.mass_min;
            out.words = "dmt " + en + " " + num(pull / (4 * M_PI * c.geometry.radius_eff)) + " damping tsuji";
            out.differences.push_back("constant cohesion as DMT: the Hertz dashpot unclipped (LAMMPS refuses limit_damping with dmt; "
                                      "soildem clips the Hertz part, then adds the pull)");
            if (s.adhesive_distance > 0)
                out.differences.push_back("constant cohesion's reach " + format_value(s.adhesive_distance) +
                                          " m is lost: DMT pulls only in contact");
        } else {
            out.words = "hertz/material " + en + " damping tsuji";
            if (clipped) limit = " limit_damping";
        }
        const double a = std::sqrt(c.geometry.radius_eff * c.reference_overlap);
        damping_normal = alpha * std::sqrt(c.geometry.mass_eff * 4.0 / 3.0 * c.material.young_eff * a);
    }

    const double mu_s = s.friction_static, mu_d = s.friction_dynamic;
    auto one_mu = [&](double mu, const char* which) {
        if (mu_s != mu_d)
            out.differences.push_back("one friction coefficient mu = " + format_value(mu) + " (" + which + "): soildem's mu_s = " +
                                      format_value(mu_s) + ", mu_d = " + format_value(mu_d));
        return num(mu);
    };
    if (is(tangential, "none")) {
        // JKR keeps its neck in the pair's history, which LAMMPS 29Sep2021 sizes from the tangential model's: with
        // none it aborts at the first neighbour rebuild ("Neighbor history overflow"; fixed in LAMMPS PR #3728)
        out.words += is(cohesion, "JKR") && pulls ? " tangential linear_history 0 0 0" : " tangential linear_nohistory 0 0";
    } else if (is(tangential, "coulomb")) {
        const double x = c.geometry.mass_tangential / (c.dt * damping_normal);
        out.words += " tangential linear_nohistory " + num(x) + " " + one_mu(mu_d, "the sliding one");
        out.differences.push_back("coulomb's one-step stop force m_t |v_t| / dt as a viscous force x eta_n |v_t|, x set at the reference "
                                  "overlap " + format_value(c.reference_overlap) + " m");
    } else if (is(tangential, "linear")) {
        if (is(normal, "LSD"))
            out.words += " tangential linear_history " + num(s.tangential_stiffness_ratio * linear_stiffness(c.material, c.geometry, s)) +
                         " 0 " + one_mu(mu_s, "the static one");
        else  // K_t = r_K dF/ds = r_K 2 E* a: LAMMPS multiplies its k_t by a, stores the force, scales it as a falls
            out.words += " tangential mindlin_rescale/force " + num(2 * s.tangential_stiffness_ratio * c.material.young_eff) + " 0 " +
                         one_mu(mu_s, "the static one");
    } else if (is(tangential, "mindlin")) {
        // soildem's sticking damping 2 sqrt(5/6) zeta sqrt(m* 8 G* a) as x times tsuji's P(e_in) sqrt(m* (4/3) E* a)
        const double l = std::log(eps), zeta = eps >= 1 ? 0.0 : -l / std::sqrt(M_PI * M_PI + l * l);
        const double x = 2 * std::sqrt(5.0 / 6.0) * zeta * std::sqrt(6 * c.material.shear_eff / c.material.young_eff) /
                         tsuji_polynomial(out.restitution_input);
        // the force-storing variant: the displacement-storing mindlin / mindlin_rescale re-stick as a falls while
        // sliding (measured: a 60 deg wall impact in gross sliding returns e_t 0.798 against Coulomb's 0.740)
        out.words += " tangential mindlin_rescale/force " + num(8 * c.material.shear_eff) + " " + num(x) + " " +
                     one_mu(mu_s, "the static one");
        out.differences.push_back("Mindlin-Deresiewicz as LAMMPS mindlin_rescale/force: a spring of the initial stiffness 8 G* a up "
                                  "to mu N (no micro-slip, no Masing branches), its damping acting also while sliding");
    }

    if (!c.wall && (is(tangential, "linear") || is(tangential, "mindlin")))
        out.differences.push_back("the stored tangential vector follows the turning contact plane differently: LAMMPS projects it "
                                  "only when it points along +n and scales it by |x|/(|x| - x.n), soildem projects it always and "
                                  "restores its length (agree where the normal does not turn: walls)");
    // soildem caps friction at mu max(0, F + 2 F_adh), LAMMPS at mu |F|: they differ only while the force pulls
    const bool can_pull = (is(normal, "LSD") && !s.lsd_clip_tension) || (pulls && !is(tangential, "none"));
    if (can_pull && !is(tangential, "none"))
        out.differences.push_back("friction cap: LAMMPS mu |F_n| acts also while the normal force pulls (soildem: mu max(0, F_n + 2 F_adh))");

    if (is(rolling, "A")) refuse("rolling A (constant moment) has no pair granular counterpart: rolling sds is a spring");
    if (is(rolling, "C") && s.rolling_friction > 0) {
        const double mu_r = s.rolling_friction;
        double k_n = 0;
        if (is(normal, "LSD")) k_n = linear_stiffness(c.material, c.geometry, s);
        else {
            k_n = 2 * c.material.young_eff * std::sqrt(c.geometry.radius_eff * c.reference_overlap);
            out.differences.push_back("rolling C's K_r from k_n = 2E*a at the reference overlap " + format_value(c.reference_overlap) +
                                      " m (soildem: the contact's current k_n)");
        }
        // gamma_roll = 0: at full mobilisation LAMMPS resets the stored spring to -(F_crit f/|f| + gamma v)/k, so a
        // dashpot larger than the limit (above ~1 rad/s here) leaves the spring pointing along the rolling, and a
        // contact that stops holds a moment that pushes it on (helper-17: a sphere stopped on the base rolls forward
        // again; heaps 13.05 mm with soildem's dashpot, 16.03 mm without, soildem 16.01 mm without, 17.00 with)
        const double k_roll = 2.25 * k_n * mu_r * mu_r;
        out.words += " rolling sds " + num(k_roll) + " 0 " + num(mu_r);
        if (s.rolling_damping_ratio > 0)
            out.differences.push_back("rolling C as sds without its dashpot (rolling_damping_ratio = " + format_value(s.rolling_damping_ratio) +
                                      " dropped): sds folds its dashpot into the stored spring at full mobilisation, which then "
                                      "pushes a stopped contact on");
    }
    out.words += limit;
    return out;
}

}  // namespace soildem
