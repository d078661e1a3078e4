// No rolling resistance (the paper's runs): smooth spheres roll freely.
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct NoRolling {
    static constexpr LawInfo info{.slot = Slot::Rolling, .name = "none", .description = "no rolling resistance", .is_none = true};
    struct Params {};
    struct History {};
    static Params make(const PairMaterial&, const PairGeometry&, const InteractionSpec&) { return {}; }
    static constexpr bool vector_ready = true;
    template <class T>
    static vec_t<T> moment(const Params&, History&, const KinematicsT<T>&, const NormalLoadT<T>&) { return vec_t<T>::Zero(); }
};

}  // namespace soildem
