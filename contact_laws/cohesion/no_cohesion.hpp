// No cohesion: the slot left empty (verification runs; a dry, cohesionless material).
#pragma once

#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct NoCohesion {
    static constexpr const char* name = "none";
    struct Params {};
    struct History {};
    static Params make(const PairMaterial&, const PairGeometry&, const InteractionSpec&) { return {}; }
    static double range(const Params&) { return 0; }
    static CohesionForce force(const Params&, History&, const Kinematics&) { return {}; }
};

}  // namespace soildem
