// Elasto-plastic adhesion in the hysteretic-spring family, one implementation with two presets (laws.hpp):
//   EEPA           Edinburgh elasto-plastic adhesion (Thakur et al. 2014; Morrissey 2013), Table 1: 3.4;
//   HSCM-adhesion  the hysteretic spring with adhesion and cohesion (Walton & Braun 1986 with Luding 2008's
//                  adhesive branch and plastic-overlap dependent unloading stiffness), Table 1: 3.5.
// Both replace the normal force (LawInfo::replaces_normal): the law computes the whole normal force and the
// HLS normal law of the combination only names the family (the compatibility rule: hysteretic normal only).
//
// Force at overlap d = s > 0 (positive repulsive), exponents n (loading) and X (adhesive):
//   f_hys = k1 d^n                  virgin loading       while k2 (d^n - dp^n) >= k1 d^n
//         = k2 (d^n - dp^n)         unloading/reloading  while k1 d^n > k2 (d^n - dp^n) > -kadh d^X
//         = -kadh d^X               adhesive branch      while -kadh d^X >= k2 (d^n - dp^n)
//   F = f_hys - f0                  f0 >= 0 a constant pull-off while in contact (Thakur writes it as -f0)
// Plastic overlap: on the loading branch dp^n = lambda_p d_max^n, lambda_p = 1 - k1/k2 (the continuity
//   k1 d_max^n = k2 (d_max^n - dp^n)); on the adhesive branch dp follows the point, dp^n = d^n + (kadh/k2) d^X,
//   so reloading climbs a k2 line from where it is until it meets k1 d^n (LIGGGHTS's rule; in the linear
//   case Luding's delta_max update).
// No viscous term (as HLS): the dissipation is the loop's area. With n = 1 and no adhesion eps = sqrt(k1/k2).
// EEPA (n, X = eepa_exponent, eepa_adhesion_exponent, default 3/2):
//   k1 = (4/3) E* R*^(2-n) (LAMMPS `epa/nonlinear`; Morrissey), or `stiffness` [N/m^n] when given;
//   lambda_p = plasticity_ratio, or (0) solved so that an adhesion-free binary collision returns the
//   restitution eps: W_out/W_in = [1 - x^(n+1) - (n+1) lambda (1 - x)]/(1 - lambda) = eps^2, x = lambda^(1/n)
//   (= 1 - lambda for n = 1);
//   kadh = adhesion_stiffness_ratio k1 when that is > 0, else Morrissey's area-dependent adhesion from the
//   work of adhesion w (Thakur's surface energy dgamma is the Dupre work of adhesion, JKR's w):
//     a = sqrt(R* dp) (the plastic contact radius, LAMMPS's convention; LIGGGHTS's geometric radius of the
//     intersection circle is sqrt(2) larger for equal spheres, and is 0 against a wall; here walls adhere),
//     f_min = -(3/2) pi w a, capped at |f_min| <= k2 dp^n / 2, dmin^n = dp^n + f_min/k2 (the unloading
//     branch's point at f_min), kadh = -f_min / dmin^X (f0 left out, as LIGGGHTS), updated while d_max grows,
//     so the pull-off grows with the plastic contact area.
// HSCM-adhesion (n = X = 1):
//   k1 = K (HLS's: `stiffness`, or E*L), k2_hat = K/eps^2 (HLS's), kc = adhesion_stiffness_ratio k1;
//   k2(d_max) = k2_hat if d_max >= d*_max, else k1 + (k2_hat - k1) d_max/d*_max,
//   d*_max = k2_hat/(k2_hat - k1) phi_f 2 R* (Luding 2008; phi_f = plastic_overlap_range, 0: k2 = k2_hat).
//   With phi_f = 0 it is EEPA with n = X = 1 and the same k1, k2, kadh (tested bit for bit).
// Friction: the Coulomb cap is mu (f_hys + kadh d^X + f0) (Thakur 2014: the adhesion does not lower it), as
//   pull_off = f0 + kadh d^X / 2 in soildem's cap mu (F + 2 F_adh).
// Stiffness handed on: n k d^(n-1), k = k1 on the loading branch, k2 otherwise.
// What ends a contact: d <= 0 (the adhesive branch reaches 0 there); the history is forgotten (a new contact
// starts on k1, as EDEM's hysteretic spring).
// History: d_max^n, dp^n, k2 and kadh of the current contact.
// Parameters: k1 [N/m^n], k2 [N/m^n], kadh [N/m^X], f0 [N], w [J/m^2], R* [m].
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

#include <algorithm>
#include <cmath>

namespace soildem {

enum class PlasticAdhesionPreset { Eepa, HscmAdhesion };

template <PlasticAdhesionPreset Preset>
struct ElastoPlasticAdhesion {
    static constexpr bool eepa = Preset == PlasticAdhesionPreset::Eepa;
    static constexpr LawInfo info = eepa
        ? LawInfo{.slot = Slot::Cohesion, .name = "EEPA", .description = "Edinburgh elasto-plastic adhesion",
                  .source = "Thakur et al. 2014; Morrissey 2013",
                  .parameters = "eepa_exponent eepa_adhesion_exponent plasticity_ratio restitution work_of_adhesion "
                                "adhesion_stiffness_ratio pull_off_force stiffness",
                  .strength = "work_of_adhesion", .table1 = "3.4", .needs = kHystereticFamily, .replaces_normal = true,
                  .why = "its elasto-plastic branches replace the hysteretic spring's"}
        : LawInfo{.slot = Slot::Cohesion, .name = "HSCM-adhesion",
                  .description = "hysteretic spring with adhesion and cohesion",
                  .source = "Walton & Braun 1986; Luding 2008",
                  .parameters = "stiffness restitution adhesion_stiffness_ratio plastic_overlap_range pull_off_force",
                  .strength = "adhesion_stiffness_ratio", .table1 = "3.5", .needs = kHystereticFamily,
                  .replaces_normal = true, .why = "its adhesive branch extends the hysteretic spring's"};

    struct Params {
        double n = 1, chi = 1;        ///< loading and adhesive exponents
        double k1 = 0;                ///< loading stiffness [N/m^n]
        double k2_hat = 0;            ///< unloading stiffness (at large d_max) [N/m^n]
        double k_adh_fixed = -1;      ///< kadh given [N/m^X], or -1: from w (Morrissey)
        double pull_off_force = 0;    ///< f0 [N]
        double work_of_adhesion = 0;  ///< w [J/m^2]
        double radius_eff = 0;        ///< R* [m]
        double overlap_star = 0;      ///< d*_max [m] (HSCM; 0 = constant k2)
    };
    struct History {
        double max_n = 0;     ///< d_max^n [m^n]
        double plastic_n = 0; ///< dp^n [m^n]
        double k2 = 0;        ///< unloading stiffness of this contact [N/m^n] (0 before the first step)
        double k_adh = 0;     ///< [N/m^X]
    };

    static double power(double d, double e) { return e == 1 ? d : e == 1.5 ? d * std::sqrt(d) : std::pow(d, e); }

    /// W_out/W_in of an adhesion-free cycle with plasticity lambda (header): the squared restitution.
    static double energy_ratio(double lambda, double n) {
        const double x = std::pow(lambda, 1 / n);
        return (1 - std::pow(x, n + 1) - (n + 1) * lambda * (1 - x)) / (1 - lambda);
    }
    /// lambda_p with energy_ratio = eps^2 (bisection: the ratio falls monotonically from 1 at lambda = 0).
    static double plasticity_for(double eps, double n) {
        if (eps >= 1) return 0;
        double lo = 0, hi = 1 - 1e-15;
        for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
            const double mid = 0.5 * (lo + hi);
            (energy_ratio(mid, n) > eps * eps ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    }

    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        p.radius_eff = g.radius_eff;
        p.pull_off_force = spec.pull_off_force;
        p.work_of_adhesion = spec.work_of_adhesion;
        if constexpr (eepa) {
            p.n = spec.eepa_exponent;
            p.chi = spec.eepa_adhesion_exponent;
            p.k1 = spec.stiffness > 0 ? spec.stiffness : 4.0 / 3.0 * mat.young_eff * std::pow(g.radius_eff, 2 - p.n);
            if (spec.plasticity_ratio > 0) p.k2_hat = p.k1 / (1 - spec.plasticity_ratio);
            else if (p.n == 1) p.k2_hat = p.k1 / (spec.restitution * spec.restitution);  // HLS's K2, bit for bit
            else p.k2_hat = p.k1 / (1 - plasticity_for(spec.restitution, p.n));
        } else {
            p.k1 = linear_stiffness(mat, g, spec);
            p.k2_hat = p.k1 / (spec.restitution * spec.restitution);
            if (spec.plastic_overlap_range > 0 && p.k2_hat > p.k1)
                p.overlap_star = p.k2_hat / (p.k2_hat - p.k1) * spec.plastic_overlap_range * 2 * g.radius_eff;
        }
        if (!eepa || spec.adhesion_stiffness_ratio > 0) p.k_adh_fixed = spec.adhesion_stiffness_ratio * p.k1;
        return p;
    }
    static double range(const Params&) { return 0; }

    /// k2 for a contact loaded to d_max (HSCM's Luding rule; constant for EEPA).
    static double unloading_stiffness(const Params& p, double max_n) {
        if (p.overlap_star <= 0) return p.k2_hat;
        const double d_max = power(max_n, 1 / p.n);
        return d_max >= p.overlap_star ? p.k2_hat : p.k1 + (p.k2_hat - p.k1) * d_max / p.overlap_star;
    }
    /// kadh for plastic overlap dp^n and unloading stiffness k2 (header: fixed, or Morrissey's from w).
    static double adhesion_stiffness(const Params& p, double plastic_n, double k2) {
        if (p.k_adh_fixed >= 0) return p.k_adh_fixed;
        if (plastic_n <= 0 || p.work_of_adhesion <= 0) return 0;
        const double a = std::sqrt(p.radius_eff * power(plastic_n, 1 / p.n));
        const double f_min = -std::min(1.5 * M_PI * p.work_of_adhesion * a, 0.5 * k2 * plastic_n);
        const double min_n = plastic_n + f_min / k2;
        return -f_min / power(power(min_n, 1 / p.n), p.chi);
    }

    /// Duration of loading from impact speed v to rest on F = k d^n [s]: d_max/v * sqrt(pi) G(1 + 1/(n+1)) /
    /// G(1/2 + 1/(n+1)), d_max = ((n+1) m* v^2 / (2k))^(1/(n+1)) (pi/2 sqrt(m*/k) for n = 1).
    static double loading_time(double k, double n, double m, double v) {
        const double d_max = std::pow((n + 1) * m * v * v / (2 * k), 1 / (n + 1));
        return d_max / v * std::sqrt(M_PI) * std::tgamma(1 + 1 / (n + 1)) / std::tgamma(0.5 + 1 / (n + 1));
    }
    /// Its contact time for the time step: loading on k1 plus unloading on k2 [s] (the adhesive branch is softer).
    static double contact_time(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, double v) {
        const Params p = make(m, g, spec);
        return loading_time(p.k1, p.n, g.mass_eff, v) + loading_time(p.k2_hat, p.n, g.mass_eff, v);
    }
    static double shortest_branch_time(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, double v) {
        const Params p = make(m, g, spec);
        return loading_time(p.k2_hat, p.n, g.mass_eff, v);
    }

    template <class Normal>
    static NormalAdhesiveForce force(const Params& p, History& h, const Kinematics& k, const typename Normal::Params&,
                                     typename Normal::History&) {
        if (k.s <= 0) {
            h = {};
            return {};
        }
        if (h.k2 == 0) h.k2 = unloading_stiffness(p, 0);
        const double dn = power(k.s, p.n);
        const double f_load = p.k1 * dn;
        const double f_unload = h.k2 * (dn - h.plastic_n);
        const bool virgin = f_unload >= f_load;  // a new maximum overlap
        if (virgin) {
            h.max_n = dn;
            h.k2 = unloading_stiffness(p, dn);
            h.plastic_n = (1 - p.k1 / h.k2) * dn;
            h.k_adh = adhesion_stiffness(p, h.plastic_n, h.k2);
        }
        const double adhesive = h.k_adh * power(k.s, p.chi);  // kadh d^X
        double f, stiffness;
        if (virgin) {
            f = f_load;
            stiffness = p.k1;
        } else {
            stiffness = h.k2;
            if (f_unload > -adhesive) {
                f = f_unload;
            } else {  // the adhesive branch; the k2 line through this point for a later reloading
                f = -adhesive;
                h.plastic_n = dn + adhesive / h.k2;
            }
        }
        const double tangent = p.n == 1 ? stiffness : p.n * stiffness * dn / k.s;
        return {f - p.pull_off_force, tangent, p.pull_off_force + 0.5 * adhesive, true};
    }
};

using EdinburghElastoPlasticAdhesion = ElastoPlasticAdhesion<PlasticAdhesionPreset::Eepa>;
using HystereticSpringAdhesion = ElastoPlasticAdhesion<PlasticAdhesionPreset::HscmAdhesion>;

}  // namespace soildem
