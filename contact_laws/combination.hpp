// A contact model: one normal, one tangential, one cohesion and one rolling law, composed in a fixed order.
//
//   1. normal    F_n from the overlap (and its rate)
//   2. cohesion  F_a added along the normal: F = F_n + F_a  (F_a < 0 attracts)
//   3. tangential capped by mu N with N = max(0, F + 2 F_adh): cohesion raises the cap as it raises the load
//   4. rolling   limited by mu_r N R_r with the same N
// Each law keeps its own history; the combination's history is just the four side by side.
// A tangential or rolling history lives only while the bodies touch (overlap, or a JKR neck).
#pragma once

#include "cohesion/constant_cohesion.hpp"
#include "cohesion/jkr.hpp"
#include "cohesion/linear_cohesion.hpp"
#include "cohesion/no_cohesion.hpp"
#include "normal/hertz_spring_dashpot.hpp"
#include "normal/hysteretic_linear_spring.hpp"
#include "normal/linear_spring_dashpot.hpp"
#include "rolling/constant_moment.hpp"
#include "rolling/elastic_plastic_spring.hpp"
#include "rolling/no_rolling.hpp"
#include "tangential/coulomb_limit.hpp"
#include "tangential/linear_spring_coulomb.hpp"
#include "tangential/mindlin_deresiewicz.hpp"
#include "tangential/no_friction.hpp"

#include <string>

namespace soildem {

template <class NormalLaw, class TangentialLaw, class CohesionLaw, class RollingLaw>
struct Combination {
    using Normal = NormalLaw;
    using Tangential = TangentialLaw;
    using Cohesion = CohesionLaw;
    using Rolling = RollingLaw;

    struct Params {
        typename Normal::Params normal;
        typename Tangential::Params tangential;
        typename Cohesion::Params cohesion;
        typename Rolling::Params rolling;
    };
    struct History {
        typename Normal::History normal;
        typename Tangential::History tangential;
        typename Cohesion::History cohesion;
        typename Rolling::History rolling;
    };

    static std::string name() {
        return std::string(Normal::name) + "-" + Tangential::name + "-" + Cohesion::name +
               (std::string(Rolling::name) == "none" ? "" : std::string("+rolling-") + Rolling::name);
    }

    static Params make(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& s) {
        return {Normal::make(m, g, s), Tangential::make(m, g, s), Cohesion::make(m, g, s), Rolling::make(m, g, s)};
    }

    /// How far beyond touching (a gap, in m) this model still exerts a force: the cohesion's reach.
    static double range(const Params& p) { return Cohesion::range(p.cohesion); }

    static ContactForce force(const Params& p, History& h, const Kinematics& k) {
        const NormalForce fn = Normal::force(p.normal, h.normal, k);
        const CohesionForce fa = Cohesion::force(p.cohesion, h.cohesion, k);
        ContactForce out;
        out.normal = fn.force + fa.force;
        out.touching = fn.contact || fa.contact;
        out.active = out.touching || fa.force != 0;
        if (!out.touching) {
            h.tangential = {};
            h.rolling = {};
            return out;
        }
        const NormalLoad load{std::max(0.0, out.normal + 2 * fa.pull_off), fn.stiffness};
        out.tangential = Tangential::force(p.tangential, h.tangential, k, load);
        out.rolling_moment = Rolling::moment(p.rolling, h.rolling, k, load);
        return out;
    }
};

}  // namespace soildem
