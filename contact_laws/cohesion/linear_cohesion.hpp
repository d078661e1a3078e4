// Linear cohesion (Rocky's "linear adhesion"; reconstructed, the detail is not public).
//
//   F_a = k_a K_lin (s + delta_a)   for s > -delta_a, attractive, along the normal,
//   K_lin = 1/(1/(E1 L1) + 1/(E2 L2)) the linear-model stiffness of the pair (also under HSD).
// Force-separation curve: zero at the adhesive distance, rising linearly through s = 0 (F = k_a K delta_a)
//   and on into the overlap. Work to separate from s = 0: W = k_a K delta_a^2 / 2.
// Parameters: k_a stiffness fraction in [0, 1], delta_a adhesive distance >= 0 [m].
// Friction: F_a raises the Coulomb cap as the pull-off force (cap mu (F_total + 2 F_a)).
// Energy (the ledger): the potential -k_a K (s + delta_a)^2 / 2 within the range, 0 beyond it.
// History: none.
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct LinearCohesion {
    static constexpr LawInfo info{.slot = Slot::Cohesion, .name = "linear", .description = "linear cohesion",
        .source = "Rocky DEM technical manual (reconstructed)", .parameters = "stiffness_fraction adhesive_distance stiffness",
        .strength = "stiffness_fraction", .table1 = "3.1", .table2 = true};
    struct Params {
        double stiffness = 0;  ///< k_a K_lin [N/m]
        double distance = 0;   ///< delta_a [m]
    };
    struct History {};
    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        return {spec.stiffness_fraction * linear_stiffness(mat, g, spec), spec.adhesive_distance};
    }
    static double range(const Params& p) { return p.distance; }
    static constexpr bool vector_ready = true;  ///< force() is written in lanes.hpp's vocabulary
    template <class T>
    static CohesionForceT<T> force(const Params& p, History&, const KinematicsT<T>& k) {
        const T reach = k.s + p.distance;
        const mask_t<T> out = reach <= 0;
        if (all(out)) return {};
        const T f = p.stiffness * reach;
        return {select(out, T(0), -f), select(out, T(0), f), mask_t<T>(false)};
    }
    static double potential(const Params& p, double s) {
        const double reach = s + p.distance;
        return reach > 0 ? -0.5 * p.stiffness * reach * reach : 0.0;
    }
};

}  // namespace soildem
