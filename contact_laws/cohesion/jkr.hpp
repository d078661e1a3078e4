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
// Pairing: JKR replaces the Hertz elastic force of HSD, so this law returns F_JKR - K_hz max(s,0)^(3/2) and
//   the HSD law adds the Hertz part and its damping. Only valid with HSD (compatibility rule).
// Friction: the cap becomes mu (F_total + 2 F_c) (Thornton & Yin 1991), positive through the neck.
// History: whether the neck exists, and sqrt(a) from the last step (Newton's start).
#pragma once

#include "../kinematics.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct JohnsonKendallRoberts {
    static constexpr const char* name = "JKR";
    struct Params {
        double young_eff = 0;     ///< E* [Pa]
        double radius_eff = 0;    ///< R* [m]
        double c = 0;             ///< sqrt(2 pi w / E*) [m^0.5]
        double adhesion = 0;      ///< sqrt(8 pi w E*) [N/m^1.5]
        double k_hertz = 0;       ///< (4/3) E* sqrt(R*) (the part HSD already applies)
        double pull_off = 0;      ///< F_c = 1.5 pi w R* [N]
        double separation = 0;    ///< s_f < 0 [m]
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
        return p;
    }
    static double range(const Params& p) { return -p.separation; }

    /// Contact radius a(s) on the stable branch, or -1 when s < s_f (no root).
    static double contact_radius(const Params& p, double s, double x_guess = 0) {
        if (s < p.separation) return -1;
        // f(x) = x^4/R - c x - s, convex for x > 0; the stable branch is the largest root.
        // Start right of it: x_hi = (R s+)^(1/4) + (c R)^(1/3) satisfies f(x_hi) >= 0 (AM-GM), so Newton
        // descends monotonically; the last step's root, when still right of the new one, is a closer start.
        const double r = p.radius_eff;
        auto f = [&](double x) { return x * x * x * x / r - p.c * x - s; };
        double x = std::sqrt(std::sqrt(r * std::max(s, 0.0))) + std::cbrt(p.c * r);
        if (x_guess > 0 && f(x_guess) >= 0 && x_guess < x) x = x_guess;
        const double x_min = std::cbrt(p.c * r / 4);  // f'(x_min) = 0: the branch point
        for (int i = 0; i < 100; ++i) {
            const double df = 4 * x * x * x / r - p.c;
            if (df <= 0) { x = x_min; break; }
            const double step = f(x) / df;
            x -= step;
            if (x < x_min) { x = x_min; break; }
            if (std::abs(step) <= 1e-14 * x) break;
        }
        return x * x;
    }

    /// The full JKR force at contact radius a [N].
    static double jkr_force(const Params& p, double a) {
        const double a3 = a * a * a;
        return 4 * p.young_eff * a3 / (3 * p.radius_eff) - p.adhesion * std::sqrt(a3);
    }

    static CohesionForce force(const Params& p, History& h, const Kinematics& k) {
        if (!h.neck) {
            if (k.s < 0) return {};
            h.neck = true;  // snap-in on touching
            h.x = 0;
        }
        const double a = contact_radius(p, k.s, h.x);
        if (a < 0) {
            h = {};
            return {};
        }
        h.x = std::sqrt(a);
        const double sp = std::max(k.s, 0.0);
        const double f = jkr_force(p, a) - p.k_hertz * sp * std::sqrt(sp);
        return {f, p.pull_off, true};
    }
};

}  // namespace soildem
