// Coulomb limit tangential law, no history (Rocky's "Coulomb limit"; its regularisation is not public).
//
//   F = -min(F_stop, mu N) v_t/|v_t|,   F_stop = m_t |v_t| / dt
// F_stop is the force that brings the slip to rest in one step: 1/m_t = sum_i (1/m_i + R_i^2/I_i) is the
// contact point's tangential inertia (m_t = 2/7 m* for solid spheres), so the friction can stop the
// slip but never reverse it within a step (no chatter). Static or dynamic without memory:
// mu = mu_s when F_stop <= mu_s N (the slip can be arrested by static friction: the contact sticks),
// otherwise mu_d (it slides). Parameters: mu_s, mu_d. History: none.
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct CoulombLimit {
    static constexpr LawInfo info{.slot = Slot::Tangential, .name = "coulomb", .description = "Coulomb limit",
        .source = "Rocky DEM technical manual (reconstructed)", .parameters = "friction_static friction_dynamic",
        .table1 = "2.2", .table2 = true};
    struct Params {
        double mu_static = 0, mu_dynamic = 0;
        double mass_tangential = 0;  ///< m_t [kg]
    };
    struct History {};
    static Params make(const PairMaterial&, const PairGeometry& g, const InteractionSpec& spec) {
        return {spec.friction_static, spec.friction_dynamic, g.mass_tangential};
    }
    static constexpr bool vector_ready = true;  ///< force() is written in lanes.hpp's vocabulary
    template <class T>
    static vec_t<T> force(const Params& p, History&, const KinematicsT<T>& k, const NormalLoadT<T>& load) {
        const T speed = k.v_t.norm();
        const mask_t<T> still = speed == 0;
        if (all(still)) return vec_t<T>::Zero();
        const T stop = p.mass_tangential * speed / k.dt;
        const T f = select(stop <= p.mu_static * load.cap, stop, p.mu_dynamic * load.cap);
        return select(still, vec_t<T>(vec_t<T>::Zero()), vec_t<T>((-f / speed) * k.v_t));
    }
};

}  // namespace soildem
