// Rolling resistance type A: constant moment (Zhou et al. 1999; Ai et al. 2011 model A; Rocky type A).
//
//   M = -min(mu_r N R_r, I_r |w_r| / dt) w_r/|w_r|
// mu_r rolling resistance coefficient (dimensionless), R_r = R* rolling radius [m], N normal load [N],
// w_r relative rolling angular velocity. The I_r |w_r|/dt bound (I_r the pair's rolling inertia,
// 1/I_r = sum_i 1/(I_i + m_i R_i^2)) lets the moment stop the rolling within one step but not reverse it,
// which removes the jitter about w_r = 0 the bare constant moment shows.
// On a flat floor a rolling sphere decelerates at (5/7) mu_r g and stops after 7 v0^2 / (10 mu_r g).
// History: none.
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct ConstantMomentRolling {
    static constexpr LawInfo info{.slot = Slot::Rolling, .name = "A", .description = "type A constant moment",
        .source = "Zhou et al. 1999; Ai et al. 2011 (model A)", .parameters = "rolling_friction"};
    struct Params {
        double mu_radius = 0;  ///< mu_r R_r [m]
        double inertia = 0;    ///< I_r [kg m^2]
    };
    struct History {};
    static Params make(const PairMaterial&, const PairGeometry& g, const InteractionSpec& spec) {
        return {spec.rolling_friction * g.rolling_radius, g.inertia_rolling};
    }
    static Vec3 moment(const Params& p, History&, const Kinematics& k, const NormalLoad& load) {
        const double w = k.w_roll.norm();
        if (w == 0) return Vec3::Zero();
        const double m = std::min(p.mu_radius * load.cap, p.inertia * w / k.dt);
        return (-m / w) * k.w_roll;
    }
};

}  // namespace soildem
