// Johnson-Kendall-Roberts adhesion, full hysteretic form (Johnson, Kendall & Roberts 1971;
// Rocky's JKR as reconstructed in ../shared/reference/contact-laws.md).
//
// Contact radius a from the overlap:  s = a^2/R* - sqrt(2 pi w a / E*)
// JKR normal force:                  F_JKR = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3)   (< 0 tensile)
// Convention: w is the WORK OF ADHESION [J/m^2] (energy to separate unit area). A surface energy gamma
//   per surface gives w = 2 gamma (LAMMPS, EDEM); Rocky's "surface energy" is this w. Pull-off under
//   force control F_c = 1.5 pi w R*.
// Hysteresis (what starts and ends a contact):
//   approach: no force until the surfaces touch (s = 0), then the contact snaps in at a_0 = (2 pi w R*^2 / E*)^(1/3),
//             F = -(8/9) F_c;
//   retreat:  the neck survives into negative overlap down to s_f = -(3/4)(pi^2 w^2 R* / E*^2)^(1/3)
//             (F = -(5/9) F_c there), then breaks.
// Pairing (LawInfo::replaces_normal: this law returns the whole normal force, through `force<Normal>`):
//   On HSD (Table 2): F = F_JKR(a) + c(a) s_dot, c(a) = alpha_u sqrt(m* K_hz) sqrt(a)/R*^(1/4): HSD's dashpot
//   with its s^(1/4) read through the contact radius (sqrt(a/sqrt(R*)) = s^(1/4) for a Hertz contact), acting
//   wherever the neck exists (also at s < 0) and never clipped (a JKR contact may pull); alpha_u(eps) is the
//   dashpot's coefficient for which an unclipped Hertz collision returns eps, so as w -> 0 the law becomes
//   HSD without its clip and returns eps. (Before: HSD's clipped force plus JKR's excess, so the neck had no
//   damping and the dashpot's pull was capped at HSD's clip.)
//   On HLS (Table 1 allows JKR with "models 2 or 3")
//   the hysteretic spring carries the repulsion and its loop the dissipation, and the neck adds JKR's
//   adhesive excess over Hertz: F = F_HLS(s) + F_JKR(a) - K_hz s+^(3/2), with K_hz = (4/3) E* sqrt(R*) from the
//   material. Snap-in, the neck, its break at s_f and the pull-off under load control F_c = 1.5 pi w R* stay
//   JKR's (all at s <= 0, where the spring carries no force); the loop adds Walton-Braun's area, and the
//   sticking speed follows from both (verification/tests/test_jkr.cpp, against an independent integration).
//   Refused with LSD (the rule, from the traits).
// Friction: the cap becomes mu (F_total + 2 F_c) (Thornton & Yin 1991), positive through the neck.
// Energy (the ledger): the JKR force is conservative along the stable branch, with the potential
//   U(a) = int F ds = 8 E* a^5/(15 R*^2) - (4/3) sqrt(2 pi w E*) a^(7/2)/R* + pi w a^2   (U = 0 at a = 0),
//   U(a_0) = -0.3 x_0 E* c^3 R* at snap-in (s = 0) and U(a_f) = +0.05 x_f E* c^3 R* at the break (s = s_f),
//   x = sqrt(a), c = sqrt(2 pi w/E*). The loop's loss is what appears at snap-in (-U(a_0) > 0) and what vanishes
//   at the break (U(a_f)): the ledger books these as cohesion dissipation. On HSD the dashpot c(a) s_dot is the
//   rest of the force; on HLS the spring's own terms (hysteretic_linear_spring.hpp) plus JKR's excess potential
//   U(a) - (2/5) K_hz s+^(5/2).
// History: whether the neck exists, and sqrt(a) from the last step (Newton's start).
#pragma once

#include "../energy.hpp"
#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"
#include "../normal/hertz_spring_dashpot.hpp"

#include <algorithm>
#include <cmath>

namespace soildem {

struct JohnsonKendallRoberts {
    static constexpr LawInfo info{.slot = Slot::Cohesion, .name = "JKR", .description = "Johnson-Kendall-Roberts",
        .source = "Johnson, Kendall & Roberts 1971", .parameters = "work_of_adhesion restitution",
        .strength = "work_of_adhesion",
        .table1 = "3.3", .table2 = true, .needs = kHystereticFamily | kHertzianFamily,
        .table2_needs = kHertzianFamily, .replaces_normal = true,
        .why = "its neck is a Hertzian contact's, laid on a Hertzian or hysteretic spring"};
    struct Params {
        double young_eff = 0;     ///< E* [Pa]
        double radius_eff = 0;    ///< R* [m]
        double c = 0;             ///< sqrt(2 pi w / E*) [m^0.5]
        double adhesion = 0;      ///< sqrt(8 pi w E*) [N/m^1.5]
        double k_hertz = 0;       ///< (4/3) E* sqrt(R*) (the part HSD already applies)
        double pull_off = 0;      ///< F_c = 1.5 pi w R* [N]
        double separation = 0;    ///< s_f < 0 [m]
        double x_touch = 0;       ///< sqrt(a) where the surfaces touch (s = 0): (c R*)^(1/3)
        double x_branch = 0;      ///< sqrt(a) at the branch point f'(x) = 0: (c R*/4)^(1/3)
        double damping = 0;       ///< alpha_u sqrt(m* K_hz) / R*^(1/4) [N s / m^1.5] (on HSD: c(a) = this sqrt(a))
    };
    struct History {
        bool neck = false;
        double x = 0;  ///< sqrt(a) [m^0.5]
    };

    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        const double w = spec.work_of_adhesion, e = mat.young_eff, r = g.radius_eff;
        p.young_eff = e;
        p.radius_eff = r;
        p.c = std::sqrt(2 * M_PI * w / e);
        p.adhesion = std::sqrt(8 * M_PI * w * e);
        p.k_hertz = 4.0 / 3.0 * e * std::sqrt(r);
        p.pull_off = 1.5 * M_PI * w * r;
        p.separation = -0.75 * std::cbrt(M_PI * M_PI * w * w * r / (e * e));
        p.x_touch = std::cbrt(p.c * r);
        p.x_branch = std::cbrt(p.c * r / 4);
        p.damping = HertzSpringDashpot::damping_coefficient(spec.restitution, false) * std::sqrt(g.mass_eff * p.k_hertz) /
                    std::sqrt(std::sqrt(r));
        return p;
    }
    static double range(const Params& p) { return -p.separation; }

    /// x = sqrt(a) on the stable branch for overlap s, or -1 when s < s_f (no root).
    /// f(x) = x^4/R - c x - s is convex for x > 0 and the stable branch is its largest root. Newton converges
    /// to it from any start right of the branch point x_b (f' > 0): from the right monotonically, from the
    /// left after one step that lands right of the root. The last step's root is such a start (2-3 steps);
    /// without one, x_hi = (R s+)^(1/4) + (c R)^(1/3) (f(x_hi) >= 0 by AM-GM) is.
    static double contact_root(const Params& p, double s, double x_guess = 0) {
        if (s < p.separation) return -1;
        const double r = p.radius_eff;
        double x = x_guess > p.x_branch ? x_guess : std::sqrt(std::sqrt(r * std::max(s, 0.0))) + p.x_touch;
        for (int i = 0; i < 60; ++i) {
            const double x3 = x * x * x;
            const double df = 4 * x3 / r - p.c;
            if (df <= 0) return p.x_branch;
            const double step = (x3 * x / r - p.c * x - s) / df;
            x -= step;
            if (x <= p.x_branch) return p.x_branch;
            if (std::abs(step) <= 1e-13 * x) break;
        }
        return x;
    }

    /// Contact radius a(s) on the stable branch [m], or -1 when s < s_f.
    static double contact_radius(const Params& p, double s, double x_guess = 0) {
        const double x = contact_root(p, s, x_guess);
        return x < 0 ? -1 : x * x;
    }

    /// The full JKR force at contact radius a [N].
    static double jkr_force(const Params& p, double a) {
        const double a3 = a * a * a;
        return 4 * p.young_eff * a3 / (3 * p.radius_eff) - p.adhesion * std::sqrt(a3);
    }

    /// The whole normal force (LawInfo::replaces_normal): the normal law's force plus JKR's excess over Hertz.
    template <class Normal>
    static NormalAdhesiveForce force(const Params& p, History& h, const Kinematics& k, const typename Normal::Params& pn,
                                     typename Normal::History& hn) {
        if constexpr (is_hertzian(Normal::info)) {
            const double x = neck(p, h, k.s);  // sqrt(a), or -1 without a contact
            if (x < 0) return {};
            const double x3 = x * x * x;
            const double f = 4 * p.young_eff * x3 * x3 / (3 * p.radius_eff) - p.adhesion * x3 + p.damping * x * k.s_dot;
            return {f, 2 * p.young_eff * x * x, p.pull_off, true};  // dF/ds of the Hertz part, 2 E* a
        } else {
            const NormalForce fn = Normal::force(pn, hn, k);
            const CohesionForce fa = excess(p, h, k);
            return {fn.force + fa.force, fn.stiffness, fa.pull_off, fn.contact || fa.contact};
        }
    }

    /// The neck's state at overlap s: snaps in on touching, follows the stable branch, breaks below s_f.
    /// Returns sqrt(a), or -1 when there is no contact (the history is then reset).
    static double neck(const Params& p, History& h, double s) {
        if (!h.neck) {
            if (s < 0) return -1;
            h.neck = true;  // snap-in on touching
            h.x = 0;
        }
        const double x = contact_root(p, s, h.x);
        if (x < 0) {
            h = {};
            return -1;
        }
        h.x = x;
        return x;
    }

    /// JKR's excess over the Hertz force, F_JKR(a) - K_hz max(s, 0)^(3/2), and the neck (the added JKR's force).
    static CohesionForce excess(const Params& p, History& h, const Kinematics& k) {
        const double x = neck(p, h, k.s);
        if (x < 0) return {};
        const double x3 = x * x * x;  // a^(3/2)
        const double sp = std::max(k.s, 0.0);
        const double f = 4 * p.young_eff * x3 * x3 / (3 * p.radius_eff) - p.adhesion * x3 - p.k_hertz * sp * std::sqrt(sp);
        return {f, p.pull_off, true};
    }

    /// U(a) at x = sqrt(a) [J] (the header's potential; 8/15 E x^10/R^2 - (2/3)(2 E c) x^7/R + (E c^2/2) x^4).
    static double potential(const Params& p, double x) {
        const double e = p.young_eff, r = p.radius_eff, x2 = x * x, x4 = x2 * x2, x7 = x4 * x2 * x;
        return 8.0 / 15.0 * e * x7 * x2 * x / (r * r) - 2.0 / 3.0 * p.adhesion * x7 / r + 0.5 * e * p.c * p.c * x4;
    }

    /// The energy a neck holds, U(a) at its last step's contact radius [J] (0 without a neck): what vanishes when
    /// the engine ends the contact (out of reach, a particle removed) without the law seeing it.
    static double held(const Params& p, const History& h) { return h.neck ? potential(p, h.x) : 0.0; }

    /// The ledger's terms: `before` and `after` the step's history, `hn` the normal law's, `f` the whole force.
    template <class Normal>
    static NormalEnergy energy(const Params& p, const History& before, const History& after, const Kinematics& k,
                               const typename Normal::Params& pn, const typename Normal::History& hn, double f) {
        NormalEnergy e;
        if (!before.neck && after.neck) e.jump = potential(p, p.x_touch);
        if (before.neck && !after.neck) e.jump = -potential(p, p.x_branch);
        if constexpr (is_hertzian(Normal::info)) {
            if (!after.neck) return e;
            const double x = after.x, x3 = x * x * x;
            e.stored = potential(p, x);
            e.damping_force = f - (4 * p.young_eff * x3 * x3 / (3 * p.radius_eff) - p.adhesion * x3);
            e.stiffness = 2 * p.young_eff * x * x;
        } else {
            const NormalEnergy spring = Normal::energy(pn, hn, k, 0.0);
            e.stored = spring.stored;
            e.hysteresis_force = spring.hysteresis_force;
            e.stiffness = spring.stiffness;
            if (after.neck) {
                const double sp = std::max(k.s, 0.0);
                e.stored += potential(p, after.x) - 0.4 * p.k_hertz * sp * sp * std::sqrt(sp);
            }
        }
        return e;
    }
};

}  // namespace soildem
