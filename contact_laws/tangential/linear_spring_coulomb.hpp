// Linear spring Coulomb limit tangential law (Cundall & Strack 1979; Rocky's "linear spring Coulomb limit").
//
//   trial   F* = R(F_prev) - K_t v_t dt,  K_t = r_K k_n   (R: rotation onto the current tangent plane)
//   cap     mu N, with mu = mu_s if the contact stuck at the previous step, mu_d if it slid
//   if |F*| <= cap: stick, F = F*;   else: slide, F = mu_d N F*/|F*|
// k_n is the normal law's current tangent stiffness (K for LSD, K1/K2 for HLS, 2 E* a for HSD);
// N the normal load (incl. the cohesion's 2 F_adh). No viscous part (Rocky's is not public).
// Unloading rescale: when K_t falls (HSD unloading, HLS back to K1), the stored force is first scaled by
//   K_t,new/K_t,old, so the spring keeps its displacement F/K_t rather than its force. Without it the stored
//   energy F^2/(2 K_t) grows as K_t falls and an elastic oblique impact can end with more kinetic energy than
//   it began with (found by the verification suite: +3.6e-4 E0 at mu = 0.5, 15 deg, HSD; cf. Thornton et al.
//   2011 and LAMMPS `mindlin_rescale`). A rising K_t is left alone (it cannot create energy).
// Parameters: r_K = `tangential_stiffness_ratio` (> 0, default 1), mu_s, mu_d (>= 0, mu_d <= mu_s).
// Energy (the ledger): the spring stores |F|^2/(2 K_t) (exact for the linear spring at its current K_t).
// History: the spring force vector, the last K_t and whether the contact slid; reset when the contact ends.
#pragma once

#include "../law_info.hpp"
#include "tangent_plane.hpp"
#include "../material.hpp"

namespace soildem {

struct LinearSpringCoulomb {
    static constexpr LawInfo info{.slot = Slot::Tangential, .name = "linear", .description = "linear spring Coulomb limit",
        .source = "Cundall & Strack 1979", .parameters = "friction_static friction_dynamic tangential_stiffness_ratio",
        .table1 = "2.1", .table2 = true};
    struct Params {
        double ratio = 1;     ///< r_K
        double mu_static = 0, mu_dynamic = 0;
    };
    template <class T>
    struct HistoryT {
        vec_t<T> force = vec_t<T>::Zero();
        T stiffness = 0;  ///< K_t at the previous step [N/m]
        mask_t<T> sliding = mask_t<T>(false);
        auto fields() { return std::tie(force, stiffness, sliding); }
    };
    using History = HistoryT<double>;
    static Params make(const PairMaterial&, const PairGeometry&, const InteractionSpec& spec) {
        return {spec.tangential_stiffness_ratio, spec.friction_static, spec.friction_dynamic};
    }
    static constexpr bool vector_ready = true;  ///< force() is written in lanes.hpp's vocabulary
    template <class T>
    static vec_t<T> force(const Params& p, HistoryT<T>& h, const KinematicsT<T>& k, const NormalLoadT<T>& load) {
        using V = vec_t<T>;
        const T kt = p.ratio * load.stiffness;
        rotate_onto_plane(h.force, k.n);
        // unloading: keep the spring's displacement
        h.force = pick(kt < h.stiffness, [&] { return V(h.force * (kt / h.stiffness)); }, [&] { return h.force; });
        h.stiffness = kt;
        V trial = h.force - kt * k.dt * k.v_t;
        const T cap = select(h.sliding, T(p.mu_dynamic), T(p.mu_static)) * load.cap;
        const T size2 = trial.squaredNorm();
        h.sliding = size2 > cap * cap;
        trial = pick(h.sliding, [&] { return V(trial * (p.mu_dynamic * load.cap / sqrt(size2))); }, [&] { return trial; });
        h.force = trial;
        return trial;
    }
    /// The spring's stored energy at the state `h` this law left [J].
    static double stored(const Params&, const History& h, const NormalLoad&) {
        return h.stiffness > 0 ? 0.5 * h.force.squaredNorm() / h.stiffness : 0.0;
    }
};

}  // namespace soildem
