// Linear spring-dashpot (LSD) normal law (Cundall & Strack 1979; Rocky's "linear spring dashpot").
//
//   F_n = K s + C s_dot,   C = 2 zeta sqrt(m* K),   while s > 0
//
// Parameters: K [N/m] = 1/(1/(E1 L1) + 1/(E2 L2)) (Rocky's E*L stiffness, or given directly),
//             eps restitution (0, 1].
// End-of-contact rule (stated, as the verification suite asserts it):
//   default  -- the contact lasts while the overlap is positive and the dashpot may pull at the end
//               (as LAMMPS `hooke` and LIGGGHTS do). Then exactly (damped oscillator):
//               zeta = -ln eps / sqrt(pi^2 + ln^2 eps),  t_c = pi / (w0 sqrt(1 - zeta^2)),  w0 = sqrt(K/m*).
//   clip     -- `lsd_clip_tension`: F_n = max(0, K s + C s_dot); the contact ends when the force reaches 0
//               (Schwager & Poeschel 2007). The damping is then solved so the realised restitution is
//               still the requested eps: eps = exp(-beta t_c), t_c = (pi - atan2(2 beta w, w^2 - beta^2))/w,
//               beta = C/(2 m*), w = sqrt(w0^2 - beta^2). Reachable for eps > e^-2 only.
// Energy (the ledger): stored K s^2/2; the dashpot is the rest of the force, F - K s (with the clip, -K s
// where the clip holds the force at 0).
// History: none.
#pragma once

#include "../energy.hpp"
#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

namespace soildem {

struct LinearSpringDashpot {
    static constexpr LawInfo info{.slot = Slot::Normal, .name = "LSD", .description = "linear spring-dashpot",
        .source = "Cundall & Strack 1979; Schwager & Poeschel 2007 (clip)", .parameters = "stiffness restitution lsd_clip_tension",
        .table1 = "1.1", .table2 = true, .family = kLinearFamily};
    struct Params {
        double stiffness = 0;  ///< K [N/m]
        double damping = 0;    ///< C [N s/m]
        bool clip = false;
    };
    struct History {};

    /// Damping ratio zeta = C / (2 sqrt(m* K)) that returns `eps` under the chosen end-of-contact rule.
    static double damping_ratio(double eps, bool clip);

    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        p.stiffness = linear_stiffness(mat, g, spec);
        p.clip = spec.lsd_clip_tension;
        p.damping = 2 * damping_ratio(spec.restitution, p.clip) * std::sqrt(g.mass_eff * p.stiffness);
        return p;
    }

    /// Duration of one undamped collision, pi sqrt(m*/K) [s], for choosing time steps (any speed).
    static double contact_time(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, double) {
        return M_PI * std::sqrt(g.mass_eff / linear_stiffness(m, g, spec));
    }

    static constexpr bool vector_ready = true;  ///< force() is written in lanes.hpp's vocabulary
    template <class T>
    static NormalForceT<T> force(const Params& p, History&, const KinematicsT<T>& k) {
        const mask_t<T> apart = k.s <= 0;
        if (all(apart)) return {};
        T f = p.stiffness * k.s + p.damping * k.s_dot;
        if (p.clip) f = select(f < 0, T(0), f);
        return {select(apart, T(0), f), select(apart, T(0), T(p.stiffness)), !apart};
    }

    /// The ledger's terms for the force `f` this law returned at k.s.
    static NormalEnergy energy(const Params& p, const History&, const Kinematics& k, double f) {
        if (k.s <= 0) return {};
        return {.stored = 0.5 * p.stiffness * k.s * k.s, .damping_force = f - p.stiffness * k.s, .stiffness = p.stiffness};
    }
};

}  // namespace soildem
