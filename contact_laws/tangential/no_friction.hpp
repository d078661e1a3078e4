// No tangential force (verification of the normal laws alone; a frictionless material).
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct NoFriction {
    static constexpr LawInfo info{.slot = Slot::Tangential, .name = "none", .description = "no friction", .is_none = true};
    struct Params {};
    struct History {};
    static Params make(const PairMaterial&, const PairGeometry&, const InteractionSpec&) { return {}; }
    static Vec3 force(const Params&, History&, const Kinematics&, const NormalLoad&) { return Vec3::Zero(); }
};

}  // namespace soildem
