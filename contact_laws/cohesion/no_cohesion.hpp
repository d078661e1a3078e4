// No cohesion: the slot left empty (verification runs; a dry, cohesionless material).
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct NoCohesion {
    static constexpr LawInfo info{.slot = Slot::Cohesion, .name = "none", .description = "no cohesion", .is_none = true};
    struct Params {};
    struct History {};
    static Params make(const PairMaterial&, const PairGeometry&, const InteractionSpec&) { return {}; }
    static double range(const Params&) { return 0; }
    static constexpr bool vector_ready = true;
    template <class T>
    static CohesionForceT<T> force(const Params&, History&, const KinematicsT<T>&) { return {}; }
};

}  // namespace soildem
