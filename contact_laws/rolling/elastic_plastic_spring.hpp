// Rolling resistance type C: elastic-plastic spring-dashpot (Ai, Chen, Rotter & Ooi 2011, model C;
// Rocky's "linear spring rolling limit", LIGGGHTS `epsd`).
//
//   spring   M_k = R(M_k,prev) - K_r w_r dt,   K_r = 2.25 k_n mu_r^2 R_r^2   (Ai et al. 2011)
//   limit    |M_k| <= M_max = mu_r N R_r   (full mobilisation: the spring slips, plastic)
//   damping  M_d = -eta_r 2 sqrt(I_r K_r) w_r while the spring is elastic, 0 once fully mobilised
//   M = M_k + M_d, capped at |M| <= M_max (the damping may not push the moment past full mobilisation:
//   without the cap a contact that forms while rolling fast, with its spring still at zero, received a
//   damping moment of order 2 sqrt(I_r K_r)|w_r|, hundreds of times M_max)
// k_n is the normal tangent stiffness, N the normal load, I_r the pair's rolling inertia, eta_r the
// fraction of critical damping (`rolling_damping_ratio`, default 1: a pile comes to rest without rocking;
// Ai et al. used 0.3). Parameters: mu_r, eta_r. History: the spring moment; reset when the contact ends.
// Energy (the ledger): the spring stores |M_k|^2/(2 K_r) at the current K_r.
#pragma once

#include "../law_info.hpp"
#include "../tangential/tangent_plane.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct ElasticPlasticRolling {
    static constexpr LawInfo info{.slot = Slot::Rolling, .name = "C", .description = "type C elastic-plastic spring",
        .source = "Ai, Chen, Rotter & Ooi 2011 (model C)", .parameters = "rolling_friction rolling_damping_ratio"};
    struct Params {
        double mu = 0;       ///< mu_r
        double radius = 0;   ///< R_r [m]
        double inertia = 0;  ///< I_r [kg m^2]
        double damping_ratio = 1;
    };
    template <class T>
    struct HistoryT {
        vec_t<T> moment = vec_t<T>::Zero();
        auto fields() { return std::tie(moment); }
    };
    using History = HistoryT<double>;
    static Params make(const PairMaterial&, const PairGeometry& g, const InteractionSpec& spec) {
        return {spec.rolling_friction, g.rolling_radius, g.inertia_rolling, spec.rolling_damping_ratio};
    }
    static constexpr bool vector_ready = true;  ///< moment() is written in lanes.hpp's vocabulary
    template <class T>
    static vec_t<T> moment(const Params& p, HistoryT<T>& h, const KinematicsT<T>& k, const NormalLoadT<T>& load) {
        using V = vec_t<T>;
        const T kr = 2.25 * load.stiffness * p.mu * p.mu * p.radius * p.radius;
        const T limit = p.mu * load.cap * p.radius;
        rotate_onto_plane(h.moment, k.n);
        h.moment -= kr * k.dt * k.w_roll;
        const T size2 = h.moment.squaredNorm();
        // the spring beyond its limit: scaled back onto it (a zero limit leaves a zero spring), and returned undamped
        const auto full = size2 >= limit * limit;
        const auto at_limit = [&] { return pick(size2 > 0, [&] { return V(h.moment * (limit / sqrt(size2))); }, [&] { return h.moment; }); };
        if (all(full)) {
            h.moment = at_limit();
            return h.moment;
        }
        V m = h.moment - p.damping_ratio * 2 * sqrt(p.inertia * kr) * k.w_roll;
        const T total2 = m.squaredNorm();
        m = pick(total2 > limit * limit, [&] { return V(m * (limit / sqrt(total2))); }, [&] { return m; });
        h.moment = pick(full, at_limit, [&] { return h.moment; });  // (one contact: not full here, h.moment stays)
        return pick(full, [&] { return h.moment; }, [&] { return m; });
    }
    /// The spring's stored energy at the state `h` this law left [J].
    static double stored(const Params& p, const History& h, const NormalLoad& load) {
        const double kr = 2.25 * load.stiffness * p.mu * p.mu * p.radius * p.radius;
        return kr > 0 ? 0.5 * h.moment.squaredNorm() / kr : 0.0;
    }
};

}  // namespace soildem
