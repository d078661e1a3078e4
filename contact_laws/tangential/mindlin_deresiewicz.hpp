// Mindlin-Deresiewicz tangential law with Masing unloading (Mindlin & Deresiewicz 1953; Masing's rule as
// used in DEM by Thornton 1991 and Di Renzo & Di Maio 2005; Rocky's slip limit as reconstructed in
// ../shared/reference/contact-laws.md; load rescaling as Thornton et al. 2011 / LAMMPS `mindlin_rescale`).
//
// Slip limit      delta_max = 3 mu N / (2 k_t0),  k_t0 = 8 G* a = (4 G*/E*) k_n
//                 (= mu s E*/(4 G*) = mu s / sum_i (1-nu_i)/(2-nu_i) for a Hertz contact)
// With g(u) = 1 - (1 - u)^(3/2):
// Virgin loading  F = -mu N g(|delta|/delta_max) delta/|delta|                    while |delta| < delta_max
// After a reversal at displacement delta* with force F* (Masing: the virgin curve, doubled):
//                 F = F* - 2 mu N g(|D|/(2 delta_max)) D/|D|,  D = delta - delta*   while |D| < 2 delta_max
//                 so a cycle +A -> -A -> +A closes on itself and dissipates the loop's area (micro-slip),
//                 with the full stiffness k_t0 again right after each reversal. A reversal is a step whose
//                 displacement increment points back against the current branch (d delta . D < 0).
// Sliding         once the branch reaches its limit (or |F| reaches mu N): F = -mu_d N along the slip;
//                 the state restarts as a virgin curve at its limit in that direction.
// Damping         -2 sqrt(5/6) zeta(eps) sqrt(m* k_t) v_t while sticking, k_t = (3/2)(mu N/delta_max) sqrt(1-u)
//                 the current branch's stiffness; total capped at mu N. zeta = -ln eps / sqrt(pi^2 + ln^2 eps).
// History         the displacement delta, the turning point delta* and the force there as a fraction of mu N,
//                 all rotated onto the tangent plane each step; the last slip limit; branch and sliding flags.
//                 The force is a function of delta/delta_max: when the load falls, delta and delta* are scaled by
//                 delta_max_new/delta_max_old so the stored force falls with the load. Without this rescaling an
//                 elastic oblique impact can end with more energy than it began with (Thornton et al. 2011).
// mu is mu_s while the contact sticks, mu_d once it slides. Pairs only with HSD (compatibility rule).
// Parameters: G*, E* [Pa] (mixed), m* [kg], mu_s, mu_d, eps.
#pragma once

#include "../law_info.hpp"
#include "tangent_plane.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct MindlinDeresiewicz {
    static constexpr LawInfo info{.slot = Slot::Tangential, .name = "mindlin", .description = "Mindlin-Deresiewicz",
        .source = "Mindlin & Deresiewicz 1953; Thornton 1991; Thornton et al. 2011",
        .parameters = "friction_static friction_dynamic restitution", .table1 = "2.3", .table2 = true,
        .needs = kHertzianFamily, .why = "its slip limit and stiffness follow the Hertz contact radius"};
    struct Params {
        double shear_to_young = 0;  ///< 4 G*/E*  (k_t0 = this * k_n)
        double mu_static = 0, mu_dynamic = 0;
        double damping = 0;         ///< 2 sqrt(5/6) zeta sqrt(m*) [kg^0.5]
    };
    struct History {
        Vec3 delta = Vec3::Zero();
        Vec3 turn = Vec3::Zero();           ///< delta* [m]
        Vec3 turn_fraction = Vec3::Zero();  ///< F*/(mu N)
        double limit = 0;                   ///< delta_max at the previous step [m]
        bool branch = false;                ///< on an unloading/reloading branch (else the virgin curve)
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

    /// The elastic force as a fraction of mu N, its branch's direction of travel and u = progress to slip.
    struct Elastic {
        Vec3 fraction = Vec3::Zero();
        Vec3 travel = Vec3::Zero();  ///< delta (virgin) or D (branch)
        double u = 0;
    };
    static double g(double u) { return 1 - (1 - u) * std::sqrt(1 - u); }
    static Elastic elastic(const History& h, double limit) {
        Elastic e;
        if (!h.branch) {
            e.travel = h.delta;
            const double d = h.delta.norm();
            e.u = d / limit;
            if (d > 0) e.fraction = (-g(std::min(e.u, 1.0)) / d) * h.delta;
        } else {
            e.travel = h.delta - h.turn;
            const double d = e.travel.norm();
            e.u = d / (2 * limit);
            e.fraction = h.turn_fraction;
            if (d > 0) e.fraction -= (2 * g(std::min(e.u, 1.0)) / d) * e.travel;
        }
        return e;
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
        if (h.branch) {  // the turning point only matters on a branch
            rotate_onto_plane(h.turn, k.n);
            rotate_onto_plane(h.turn_fraction, k.n);
        }
        if (h.limit > limit) {  // unloading: the stored force follows the load
            h.delta *= limit / h.limit;
            h.turn *= limit / h.limit;
        }
        h.limit = limit;
        const Vec3 step = k.v_t * k.dt;
        const Vec3 travel = h.branch ? Vec3(h.delta - h.turn) : h.delta;
        if (travel.dot(step) < 0) {  // reversal: a new branch starts here (Masing)
            h.turn_fraction = elastic(h, limit).fraction;
            h.turn = h.delta;
            h.branch = true;
        }
        h.delta += step;
        const Elastic now = elastic(h, limit);
        const double size = now.fraction.norm();
        if (now.u >= 1 || size >= 1) {  // gross sliding along the branch's travel
            const double t = now.travel.norm();
            const Vec3 dir = t > 0 ? Vec3(now.travel / t) : Vec3(-now.fraction / std::max(size, 1e-300));
            h.sliding = true;
            h.branch = false;
            h.delta = limit * dir;  // a virgin curve at its limit in the slip direction
            return (-p.mu_dynamic * load.cap) * dir;
        }
        h.sliding = false;
        const double kt = 1.5 * cap / limit * std::sqrt(1 - now.u);
        Vec3 f = cap * now.fraction - p.damping * std::sqrt(kt) * k.v_t;
        const double size2 = f.squaredNorm();
        if (size2 > cap * cap) f *= cap / std::sqrt(size2);
        return f;
    }
};

}  // namespace soildem
