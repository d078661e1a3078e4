// Mindlin-Deresiewicz tangential law (Mindlin & Deresiewicz 1953; Rocky's form as reconstructed in
// ../shared/reference/contact-laws.md; rescaling as Thornton et al. 2011 / LAMMPS `mindlin_rescale`).
//
// Slip limit      delta_max = 3 mu N / (2 k_t0),  k_t0 = 8 G* a = (4 G*/E*) k_n
//                 (= mu s E*/(4 G*) = mu s / sum_i (1-nu_i)/(2-nu_i) for a Hertz contact)
// Elastic part    F = -mu N [1 - (1 - |delta|/delta_max)^(3/2)] delta/|delta|,  |delta| < delta_max
// Sliding         F = -mu_d N delta/|delta|, |delta| held at delta_max,  once |delta| >= delta_max
// Damping         -2 sqrt(5/6) zeta(eps) sqrt(m* k_t) v_t while sticking, k_t = dF/d|delta|
//                 = (3/2)(mu N/delta_max) sqrt(1 - |delta|/delta_max); total capped at mu N.
//                 zeta = -ln eps / sqrt(pi^2 + ln^2 eps) (the Tsuji/LIGGGHTS tangential form)
// History         the tangential displacement delta (rotated onto the tangent plane each step,
//                 delta += v_t dt), the last slip limit and the sticking state. The force is a function of
//                 delta/delta_max: when the load falls, delta is rescaled by delta_max_new/delta_max_old so
//                 the stored force falls with the load. Without this rescaling an elastic oblique impact can
//                 end with more energy than it began with (Thornton et al. 2011).
// mu is mu_s while the contact sticks, mu_d once it slides. Pairs only with HSD (compatibility rule).
// Parameters: G*, E* [Pa] (mixed), m* [kg], mu_s, mu_d, eps.
#pragma once

#include "tangent_plane.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct MindlinDeresiewicz {
    static constexpr const char* name = "mindlin";
    struct Params {
        double shear_to_young = 0;  ///< 4 G*/E*  (k_t0 = this * k_n)
        double mu_static = 0, mu_dynamic = 0;
        double damping = 0;         ///< 2 sqrt(5/6) zeta sqrt(m*) [kg^0.5]
    };
    struct History {
        Vec3 delta = Vec3::Zero();
        double limit = 0;  ///< delta_max at the previous step [m]
        bool sliding = false;
    };
    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        p.shear_to_young = 4 * mat.shear_eff / mat.young_eff;
        p.mu_static = spec.friction_static;
        p.mu_dynamic = spec.friction_dynamic;
        const double l = std::log(spec.restitution);
        const double zeta = spec.restitution >= 1 ? 0.0 : -l / std::sqrt(M_PI * M_PI + l * l);
        p.damping = 2 * std::sqrt(5.0 / 6.0) * zeta * std::sqrt(g.mass_eff);
        return p;
    }
    static Vec3 force(const Params& p, History& h, const Kinematics& k, const NormalLoad& load) {
        const double mu = h.sliding ? p.mu_dynamic : p.mu_static;
        const double cap = mu * load.cap;
        const double kt0 = p.shear_to_young * load.stiffness;
        if (cap <= 0 || kt0 <= 0) {  // no load (or an adhesive neck with no Hertz stiffness): nothing to hold
            h = {};
            return Vec3::Zero();
        }
        const double limit = 1.5 * cap / kt0;
        rotate_onto_plane(h.delta, k.n);
        if (h.limit > limit) h.delta *= limit / h.limit;  // unloading: the stored force follows the load
        h.limit = limit;
        h.delta += k.v_t * k.dt;
        const double d = h.delta.norm();
        if (d >= limit) {
            h.sliding = true;
            h.delta *= limit / d;
            return (-p.mu_dynamic * load.cap / limit) * h.delta;
        }
        h.sliding = false;
        if (d == 0) return Vec3::Zero();
        const double u = 1 - d / limit;
        const double elastic = cap * (1 - u * std::sqrt(u));
        const double kt = 1.5 * cap / limit * std::sqrt(u);
        Vec3 f = (-elastic / d) * h.delta - p.damping * std::sqrt(kt) * k.v_t;
        const double size2 = f.squaredNorm();
        if (size2 > cap * cap) f *= cap / std::sqrt(size2);
        return f;
    }
};

}  // namespace soildem
