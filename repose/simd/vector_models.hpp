// The models the vector pair loop compiles kernels for: every model whose four laws are vector-ready
// (Combination::vector_ready): {LSD, HSD} x {Coulomb limit, linear spring Coulomb} x {none, constant, linear} x
// {no rolling, rolling C}. pair_loop.cpp checks at compile time that this list and the registry agree, so a law
// made vector-ready without its lines here fails the build instead of running scalar unnoticed.
#pragma once

#define SOILDEM_VECTOR_MODELS(X) \
    X(LinearSpringDashpot, CoulombLimit, NoCohesion, NoRolling) \
    X(LinearSpringDashpot, CoulombLimit, NoCohesion, ElasticPlasticRolling) \
    X(LinearSpringDashpot, CoulombLimit, ConstantCohesion, NoRolling) \
    X(LinearSpringDashpot, CoulombLimit, ConstantCohesion, ElasticPlasticRolling) \
    X(LinearSpringDashpot, CoulombLimit, LinearCohesion, NoRolling) \
    X(LinearSpringDashpot, CoulombLimit, LinearCohesion, ElasticPlasticRolling) \
    X(LinearSpringDashpot, LinearSpringCoulomb, NoCohesion, NoRolling) \
    X(LinearSpringDashpot, LinearSpringCoulomb, NoCohesion, ElasticPlasticRolling) \
    X(LinearSpringDashpot, LinearSpringCoulomb, ConstantCohesion, NoRolling) \
    X(LinearSpringDashpot, LinearSpringCoulomb, ConstantCohesion, ElasticPlasticRolling) \
    X(LinearSpringDashpot, LinearSpringCoulomb, LinearCohesion, NoRolling) \
    X(LinearSpringDashpot, LinearSpringCoulomb, LinearCohesion, ElasticPlasticRolling) \
    X(HertzSpringDashpot, CoulombLimit, NoCohesion, NoRolling) \
    X(HertzSpringDashpot, CoulombLimit, NoCohesion, ElasticPlasticRolling) \
    X(HertzSpringDashpot, CoulombLimit, ConstantCohesion, NoRolling) \
    X(HertzSpringDashpot, CoulombLimit, ConstantCohesion, ElasticPlasticRolling) \
    X(HertzSpringDashpot, CoulombLimit, LinearCohesion, NoRolling) \
    X(HertzSpringDashpot, CoulombLimit, LinearCohesion, ElasticPlasticRolling) \
    X(HertzSpringDashpot, LinearSpringCoulomb, NoCohesion, NoRolling) \
    X(HertzSpringDashpot, LinearSpringCoulomb, NoCohesion, ElasticPlasticRolling) \
    X(HertzSpringDashpot, LinearSpringCoulomb, ConstantCohesion, NoRolling) \
    X(HertzSpringDashpot, LinearSpringCoulomb, ConstantCohesion, ElasticPlasticRolling) \
    X(HertzSpringDashpot, LinearSpringCoulomb, LinearCohesion, NoRolling) \
    X(HertzSpringDashpot, LinearSpringCoulomb, LinearCohesion, ElasticPlasticRolling)
