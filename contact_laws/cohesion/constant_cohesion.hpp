// Constant cohesion force (Rocky's "constant adhesion").
//
//   F_a = f_c g min(m1, m2)    (a wall: f_c g m_p),   acting while s > -delta_a (in contact and across a gap
//   smaller than the adhesive distance), attractive, along the normal.
// Parameters: f_c force fraction >= 0 (F_a in units of the lighter body's weight), delta_a adhesive
//   distance >= 0 [m], g = 9.81 m/s^2.
// Work to separate from contact: W = F_a delta_a (the force is a step of height F_a and width delta_a).
// Friction: the pull-off force F_a raises the Coulomb cap to mu (F_total + 2 F_a) = mu (F_n + F_a).
// Energy (the ledger): the potential -F_a (s + delta_a) within the range, 0 beyond it.
// History: none.
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct ConstantCohesion {
    static constexpr LawInfo info{.slot = Slot::Cohesion, .name = "constant", .description = "constant force",
        .source = "Rocky DEM technical manual", .parameters = "force_fraction adhesive_distance",
        .strength = "force_fraction", .table2 = true};
    struct Params {
        double force = 0;     ///< F_a [N]
        double distance = 0;  ///< delta_a [m]
    };
    struct History {};
    static Params make(const PairMaterial&, const PairGeometry& g, const InteractionSpec& spec) {
        return {spec.force_fraction * kGravity * g.mass_min, spec.adhesive_distance};
    }
    static double range(const Params& p) { return p.distance; }
    static constexpr bool vector_ready = true;  ///< force() is written in lanes.hpp's vocabulary
    /// Out of range: s <= -delta_a, or (delta_a = 0) s <= 0, written as one comparison per case because delta_a
    /// is the same in every lane.
    template <class T>
    static CohesionForceT<T> force(const Params& p, History&, const KinematicsT<T>& k) {
        const mask_t<T> out = p.distance == 0 ? mask_t<T>(k.s <= 0) : mask_t<T>(k.s <= -p.distance);
        if (all(out)) return {};
        return {select(out, T(0), T(-p.force)), select(out, T(0), T(p.force)), mask_t<T>(false)};
    }
    static double potential(const Params& p, double s) {
        if (s <= -p.distance || (s <= 0 && p.distance == 0)) return 0;
        return -p.force * (s + p.distance);
    }
};

}  // namespace soildem
