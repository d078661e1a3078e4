// Hysteretic linear spring (HLS) normal law (Walton & Braun 1986; Rocky's "hysteretic linear spring").
//
//   loading   K1 = K (the E*L stiffness, or given), unloading K2 = K1 / eps^2 (so eps = sqrt(K1/K2));
//   ds = s - s_prev:
//     ds >= 0:  F = min(F_prev + K2 ds, K1 s)
//     ds <  0:  F = max(F_prev + K2 ds, lambda K1 s)
//   then F >= 0. No viscous term: all dissipation is the loop's area.
// Closed forms (lambda = 0): eps = sqrt(K1/K2), s_max = v sqrt(m*/K1), residual overlap
//   s0 = s_max (1 - K1/K2), t_c = (pi/2)(sqrt(m*/K1) + sqrt(m*/K2)), all independent of v.
// Parameters: K [N/m], eps (0, 1], lambda = `hls_floor` in [0, 1) (Rocky's floor, open; 0 = Walton-Braun).
// Energy (the ledger): stored F^2/(2 K2), the energy the K2 line returns on unloading to F = 0 (exact for
//   lambda = 0; with a floor lambda > 0 the unloading ends on the floor line and this overstates it). On the
//   loading branch dF = K1 ds, so of the power F s_dot the part F (1 - K1/K2) s_dot is the loop's dissipation;
//   on a K2 line nothing is dissipated.
// History: previous force and overlap; reset when the overlap is lost (s <= 0).
#pragma once

#include "../energy.hpp"
#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

#include <algorithm>

namespace soildem {

struct HystereticLinearSpring {
    static constexpr LawInfo info{.slot = Slot::Normal, .name = "HLS", .description = "hysteretic linear spring (Walton-Braun)",
        .source = "Walton & Braun 1986", .parameters = "stiffness restitution hls_floor", .table1 = "1.2", .table2 = true,
        .family = kHystereticFamily};
    struct Params {
        double k_load = 0;    ///< K1 [N/m]
        double k_unload = 0;  ///< K2 [N/m]
        double floor = 0;     ///< lambda
    };
    struct History {
        double force = 0;    ///< F_prev [N]
        double overlap = 0;  ///< s_prev [m]
    };

    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        p.k_load = linear_stiffness(mat, g, spec);
        p.k_unload = p.k_load / (spec.restitution * spec.restitution);
        p.floor = spec.hls_floor;
        return p;
    }

    /// The law's own contact time (pi/2)(sqrt(m*/K1) + sqrt(m*/K2)) [s], for choosing time steps.
    static double contact_time(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, double) {
        const double k1 = linear_stiffness(m, g, spec), k2 = k1 / (spec.restitution * spec.restitution);
        return 0.5 * M_PI * (std::sqrt(g.mass_eff / k1) + std::sqrt(g.mass_eff / k2));
    }
    /// Its shortest branch, the unloading on K2: (pi/2) sqrt(m*/K2) [s]. The time step keeps several steps on
    /// it (repose/time_step.cpp), so the loop's area, hence eps and the residual overlap, stay resolved.
    static double shortest_branch_time(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, double) {
        const double k2 = linear_stiffness(m, g, spec) / (spec.restitution * spec.restitution);
        return 0.5 * M_PI * std::sqrt(g.mass_eff / k2);
    }

    static NormalForce force(const Params& p, History& h, const Kinematics& k) {
        if (k.s <= 0) {
            h = {};
            return {};
        }
        const double ds = k.s - h.overlap;
        double f;
        if (ds >= 0) {
            f = std::min(h.force + p.k_unload * ds, p.k_load * k.s);
        } else {
            f = std::max(h.force + p.k_unload * ds, p.floor * p.k_load * k.s);
        }
        f = std::max(f, 0.0);
        const bool on_loading_branch = f >= p.k_load * k.s * (1 - 1e-12);
        h.force = f;
        h.overlap = k.s;
        return {f, on_loading_branch ? p.k_load : p.k_unload, true};
    }

    /// The ledger's terms at the state `h` this law left (h.force is the force it returned).
    static NormalEnergy energy(const Params& p, const History& h, const Kinematics& k, double) {
        if (k.s <= 0) return {};
        const double f = h.force;
        const bool loading = f > 0 && f >= p.k_load * k.s * (1 - 1e-12);
        return {.stored = 0.5 * f * f / p.k_unload, .hysteresis_force = loading ? f * (1 - p.k_load / p.k_unload) : 0.0,
                .stiffness = loading ? p.k_load : p.k_unload};
    }
};

}  // namespace soildem
