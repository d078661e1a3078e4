// Linear spring Coulomb limit tangential law (Cundall & Strack 1979; Rocky's "linear spring Coulomb limit").
//
//   trial   F* = R(F_prev) - K_t v_t dt,  K_t = r_K k_n   (R: rotation onto the current tangent plane)
//   cap     mu N, with mu = mu_s if the contact stuck at the previous step, mu_d if it slid
//   if |F*| <= cap: stick, F = F*;   else: slide, F = mu_d N F*/|F*|
// k_n is the normal law's current tangent stiffness (K for LSD, K1/K2 for HLS, 2 E* a for HSD);
// N the normal load (incl. the cohesion's 2 F_adh). No viscous part (Rocky's is not public).
// Parameters: r_K = `tangential_stiffness_ratio` (> 0, default 1), mu_s, mu_d (>= 0, mu_d <= mu_s).
// History: the spring force vector and whether the contact slid; reset when the contact ends.
#pragma once

#include "tangent_plane.hpp"
#include "../material.hpp"

namespace soildem {

struct LinearSpringCoulomb {
    static constexpr const char* name = "linear";
    struct Params {
        double ratio = 1;     ///< r_K
        double mu_static = 0, mu_dynamic = 0;
    };
    struct History {
        Vec3 force = Vec3::Zero();
        bool sliding = false;
    };
    static Params make(const PairMaterial&, const PairGeometry&, const InteractionSpec& spec) {
        return {spec.tangential_stiffness_ratio, spec.friction_static, spec.friction_dynamic};
    }
    static Vec3 force(const Params& p, History& h, const Kinematics& k, const NormalLoad& load) {
        rotate_onto_plane(h.force, k.n);
        Vec3 trial = h.force - p.ratio * load.stiffness * k.dt * k.v_t;
        const double cap = (h.sliding ? p.mu_dynamic : p.mu_static) * load.cap;
        const double size2 = trial.squaredNorm();
        h.sliding = size2 > cap * cap;
        if (h.sliding) trial *= p.mu_dynamic * load.cap / std::sqrt(size2);
        h.force = trial;
        return trial;
    }
};

}  // namespace soildem
