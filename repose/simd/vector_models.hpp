// The models the vector pair loop compiles kernels for: every model whose four laws are vector-ready
// (Combination::vector_ready). pair_loop.cpp checks at compile time that this list and the registry agree, so a
// law made vector-ready without a line here fails the build instead of running scalar unnoticed.
#pragma once

#define SOILDEM_VECTOR_MODELS(X)                                  \
    X(LinearSpringDashpot, CoulombLimit, NoCohesion, NoRolling)   \
    X(LinearSpringDashpot, CoulombLimit, ConstantCohesion, NoRolling) \
    X(LinearSpringDashpot, CoulombLimit, LinearCohesion, NoRolling)   \
    X(HertzSpringDashpot, CoulombLimit, NoCohesion, NoRolling)    \
    X(HertzSpringDashpot, CoulombLimit, ConstantCohesion, NoRolling)  \
    X(HertzSpringDashpot, CoulombLimit, LinearCohesion, NoRolling)
