// Rolling resistance type C: elastic-plastic spring-dashpot (Ai, Chen, Rotter & Ooi 2011, model C;
// Rocky's "linear spring rolling limit", LIGGGHTS `epsd`).
//
//   spring   M_k = R(M_k,prev) - K_r w_r dt,   K_r = 2.25 k_n mu_r^2 R_r^2   (Ai et al. 2011)
//   limit    |M_k| <= M_max = mu_r N R_r   (full mobilisation: the spring slips, plastic)
//   damping  M_d = -eta_r 2 sqrt(I_r K_r) w_r while the spring is elastic, 0 once fully mobilised
//   M = M_k + M_d, capped at |M| <= M_max (the damping may not push the moment past full mobilisation:
//   without the cap a contact that forms while rolling fast, with its spring still at zero, received a
//   damping moment of order 2 sqrt(I_r K_r)|w_r|, hundreds of times M_max)
// k_n is the normal tangent stiffness, N the normal load, I_r the pair's rolling inertia, eta_r the
// fraction of critical damping (`rolling_damping_ratio`, default 1: a pile comes to rest without rocking;
// Ai et al. used 0.3). Parameters: mu_r, eta_r. History: the spring moment; reset when the contact ends.
// Energy (the ledger): the spring stores |M_k|^2/(2 K_r) at the current K_r.
#pragma once

#include "../law_info.hpp"
#include "../tangential/tangent_plane.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct ElasticPlasticRolling {
    static constexpr LawInfo info{.slot = Slot::Rolling, .name = "C", .description = "type C elastic-plastic spring",
        .source = "Ai, Chen, Rotter & Ooi 2011 (model C)", .parameters = "rolling_friction rolling_damping_ratio"};
    struct Params {
        double mu = 0;       ///< mu_r
        double radius = 0;   ///< R_r [m]
        double inertia = 0;  ///< I_r [kg m^2]
        double damping_ratio = 1;
    };
    struct History {
        Vec3 moment = Vec3::Zero();
    };
    static Params make(const PairMaterial&, const PairGeometry& g, const InteractionSpec& spec) {
        return {spec.rolling_friction, g.rolling_radius, g.inertia_rolling, spec.rolling_damping_ratio};
    }
    static Vec3 moment(const Params& p, History& h, const Kinematics& k, const NormalLoad& load) {
        const double kr = 2.25 * load.stiffness * p.mu * p.mu * p.radius * p.radius;
        const double limit = p.mu * load.cap * p.radius;
        rotate_onto_plane(h.moment, k.n);
        h.moment -= kr * k.dt * k.w_roll;
        const double size2 = h.moment.squaredNorm();
        if (size2 >= limit * limit) {
            if (size2 > 0) h.moment *= limit / std::sqrt(size2);
            return h.moment;
        }
        Vec3 m = h.moment - p.damping_ratio * 2 * std::sqrt(p.inertia * kr) * k.w_roll;
        const double total2 = m.squaredNorm();
        if (total2 > limit * limit) m *= limit / std::sqrt(total2);
        return m;
    }
    /// The spring's stored energy at the state `h` this law left [J].
    static double stored(const Params& p, const History& h, const NormalLoad& load) {
        const double kr = 2.25 * load.stiffness * p.mu * p.mu * p.radius * p.radius;
        return kr > 0 ? 0.5 * h.moment.squaredNorm() / kr : 0.0;
    }
};

}  // namespace soildem
