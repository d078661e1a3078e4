// The table from names to laws: every law of every slot, one line each. Adding a law is its header (with
// its `info`), its test, and one line here; names, descriptions, `soildem laws`, parsing, the compatibility
// rules, dispatch and the repose engine's instantiations all follow from these lists.
//
// The order is part of the table: a law's position is its digit in the combination ids normal.tangential.
// cohesion (normal counted from 1, the other slots from their "none" at 0), so new laws go at the end of a
// list and Table 2's ids 1.1.1 ... 3.3.3 never change.
#pragma once

#include "cohesion/constant_cohesion.hpp"
#include "cohesion/elasto_plastic_adhesion.hpp"
#include "cohesion/jkr.hpp"
#include "cohesion/linear_cohesion.hpp"
#include "cohesion/no_cohesion.hpp"
#include "cohesion/parallel_bond.hpp"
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

#include <cstddef>

namespace soildem {

template <class... Laws>
struct LawList {
    static constexpr std::size_t size = sizeof...(Laws);
};

using NormalLaws = LawList<LinearSpringDashpot,      // 1  (Table 1: 1.1)
                           HystereticLinearSpring,   // 2  (1.2)
                           HertzSpringDashpot>;      // 3  (1.3)
using TangentialLaws = LawList<NoFriction,           // 0
                               LinearSpringCoulomb,  // 1  (2.1)
                               CoulombLimit,         // 2  (2.2)
                               MindlinDeresiewicz>;  // 3  (2.3)
using CohesionLaws = LawList<NoCohesion,             // 0
                             ConstantCohesion,       // 1  (Table 2 only)
                             LinearCohesion,         // 2  (3.1)
                             JohnsonKendallRoberts,  // 3  (3.3)
                             ParallelBond,           // 4  (3.2; beyond Table 2)
                             EdinburghElastoPlasticAdhesion,  // 5  (3.4; beyond Table 2)
                             HystereticSpringAdhesion>;       // 6  (3.5; beyond Table 2)
using RollingLaws = LawList<NoRolling,               // none
                            ConstantMomentRolling,   // A
                            ElasticPlasticRolling>;  // C

}  // namespace soildem
