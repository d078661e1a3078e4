// The pair kernels for AVX2 (4 lanes), compiled with -mavx2 -ffp-contract=off (repose/CMakeLists.txt). Run only on
// a CPU that has AVX2 (pair_loop.cpp); nothing here but the kernels and the pack's inline operations.
#include "contact_laws/combination.hpp"
#include "contact_laws/laws.hpp"
#include "pair_kernel_impl.hpp"
#include "vector_models.hpp"

namespace soildem {
#define SOILDEM_KERNEL(N, T, C, R)                                                                   \
    template void pair_kernel<Combination<N, T, C, R>, 4>(const Combination<N, T, C, R>::Params&, double, double, \
                                                          AddedCohesion::History&,                              \
                                                          PairBlockFor<Combination<N, T, C, R>, 4>&);
SOILDEM_VECTOR_MODELS(SOILDEM_KERNEL)
}  // namespace soildem
