// Hertzian spring-dashpot (HSD) normal law with restitution-exact damping
// (Hertz 1882; Tsuji et al. 1992 damping form; Rocky's "Hertzian spring dashpot").
//
//   F_n = max(0, K_hz s^(3/2) + alpha sqrt(m* K_hz) s^(1/4) s_dot),   K_hz = (4/3) E* sqrt(R*),  s > 0
//
// The damping form makes the restitution independent of the impact speed: in units s = S x,
// t = T tau the collision ODE is x'' = -max(0, x^(3/2) + alpha x^(1/4) x'), one equation for all speeds.
// alpha(eps) is found once by bisection on that dimensionless single-collision ODE *with* the clip, so a
// binary collision returns exactly eps (Rocky tabulates the same). Without the clip the closed form is
// alpha = sqrt(5) (-ln eps)/sqrt(pi^2 + ln^2 eps) (Antypov & Elliott 2011); the clip raises eps at that alpha.
// Parameters: E* [Pa] and R* [m] (mixed from the two bodies), m* [kg], eps in (0, 1].
// Elastic tangent stiffness handed on: dF/ds = (3/2) K_hz sqrt(s) = 2 E* a, a = sqrt(R* s).
// Energy (the ledger): stored (2/5) K_hz s^(5/2); the dashpot is the rest of the force, F - K_hz s^(3/2)
// (where the clip holds F at 0, -K_hz s^(3/2)).
// History: none.
#pragma once

#include "../energy.hpp"
#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct HertzSpringDashpot {
    static constexpr LawInfo info{.slot = Slot::Normal, .name = "HSD", .description = "Hertzian spring-dashpot",
        .source = "Hertz 1882; Tsuji et al. 1992 (damping form)", .parameters = "restitution", .table1 = "1.3",
        .table2 = true, .family = kHertzianFamily};
    struct Params {
        double k_hertz = 0;  ///< K_hz [N/m^1.5]
        double damping = 0;  ///< alpha sqrt(m* K_hz) [N s / m^1.25]
    };
    struct History {};

    /// alpha(eps) such that one clipped collision returns eps (0 for eps = 1). `clip = false`: the same for the
    /// unclipped dashpot (the force may pull; the collision ends when the overlap returns to 0), which JKR uses.
    static double damping_coefficient(double eps, bool clip = true);
    /// Restitution of one collision for a given alpha (the dimensionless ODE, RK4), clipped or not.
    static double restitution_for(double alpha, bool clip = true);

    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        p.k_hertz = 4.0 / 3.0 * mat.young_eff * std::sqrt(g.radius_eff);
        p.damping = damping_coefficient(spec.restitution) * std::sqrt(g.mass_eff * p.k_hertz);
        return p;
    }

    /// Duration of one elastic collision at impact speed v [s] (Johnson 1985), for choosing time steps:
    /// t_c = 2.868266 (m*^2 / (R* E*^2 v))^(1/5).
    static double contact_time(const PairMaterial& m, const PairGeometry& g, const InteractionSpec&, double speed) {
        return 2.868266 * std::pow(g.mass_eff * g.mass_eff / (g.radius_eff * m.young_eff * m.young_eff * speed), 0.2);
    }

    static constexpr bool vector_ready = true;  ///< force() is written in lanes.hpp's vocabulary
    template <class T>
    static NormalForceT<T> force(const Params& p, History&, const KinematicsT<T>& k) {
        const mask_t<T> apart = k.s <= 0;
        if (all(apart)) return {};
        const T root = sqrt(k.s);
        const T quarter = sqrt(root);
        T f = p.k_hertz * k.s * root + p.damping * quarter * k.s_dot;
        f = select(f < 0, T(0), f);
        return {select(apart, T(0), f), select(apart, T(0), 1.5 * p.k_hertz * root), !apart};
    }

    /// The ledger's terms for the force `f` this law returned at k.s.
    static NormalEnergy energy(const Params& p, const History&, const Kinematics& k, double f) {
        if (k.s <= 0) return {};
        const double elastic = p.k_hertz * k.s * std::sqrt(k.s);
        return {.stored = 0.4 * elastic * k.s, .damping_force = f - elastic, .stiffness = 1.5 * p.k_hertz * std::sqrt(k.s)};
    }
};

}  // namespace soildem
