// The pair kernels for AVX2 (4 lanes), compiled with -mavx2 -ffp-contract=off (repose/CMakeLists.txt). Run only
// on a CPU that has it (pair_loop.cpp); nothing here but the kernels and the pack's inline operations.
#include "contact_laws/combination.hpp"
#include "contact_laws/laws.hpp"
#include "pair_kernel_impl.hpp"
#include "vector_models.hpp"

#define SOILDEM_KERNEL(N, T, C, R) SOILDEM_PAIR_KERNEL_AT(4, N, T, C, R)
SOILDEM_VECTOR_MODELS(SOILDEM_KERNEL)
