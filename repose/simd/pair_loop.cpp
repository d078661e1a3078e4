#include "pair_loop.hpp"

#include "contact_laws/laws.hpp"
#include "contact_laws/material.hpp"  // InvalidParameter
#include "contact_laws/registry.hpp"
#include "vector_models.hpp"

#include <cstdlib>
#include <string>
#include <utility>

namespace soildem {

namespace {
// The kernels' list is the registry's vector-ready models, no more and no fewer.
template <std::size_t... I>
constexpr std::size_t ready_models(std::index_sequence<I...>) {
    return (std::size_t{0} + ... + std::size_t{model_compatible_v<I> && ModelAt<I>::vector_ready});
}
#define SOILDEM_COUNT(N, T, C, R) +1
#define SOILDEM_READY(N, T, C, R) static_assert(Combination<N, T, C, R>::vector_ready);
SOILDEM_VECTOR_MODELS(SOILDEM_READY)
static_assert(ready_models(std::make_index_sequence<kModelCount>{}) == 0 SOILDEM_VECTOR_MODELS(SOILDEM_COUNT),
              "a vector-ready model has no kernel: add it to SOILDEM_VECTOR_MODELS (vector_models.hpp)");

PairLoop best_supported() {
    if (pair_loop_supported(PairLoop::avx512)) return PairLoop::avx512;
    if (pair_loop_supported(PairLoop::avx2)) return PairLoop::avx2;
    return PairLoop::scalar;
}

PairLoop from_environment() {
    const char* v = std::getenv("SOILDEM_PAIR_LOOP");
    if (!v || !*v) return best_supported();
    for (PairLoop loop : {PairLoop::scalar, PairLoop::avx2, PairLoop::avx512})
        if (std::string(v) == pair_loop_name(loop)) {
            if (!pair_loop_supported(loop))
                throw InvalidParameter(std::string("SOILDEM_PAIR_LOOP = ") + v + ": this CPU or build cannot run it (allowed: scalar" +
                                       (pair_loop_supported(PairLoop::avx2) ? ", avx2" : "") + ")");
            return loop;
        }
    throw InvalidParameter(std::string("SOILDEM_PAIR_LOOP = ") + v + ": not a pair loop (allowed: scalar, avx2, avx512)");
}

PairLoop& chosen() {
    static PairLoop loop = from_environment();
    return loop;
}
}  // namespace

const char* pair_loop_name(PairLoop loop) {
    switch (loop) {
        case PairLoop::avx2: return "avx2";
        case PairLoop::avx512: return "avx512";
        default: return "scalar";
    }
}

bool pair_loop_supported(PairLoop loop) {
    switch (loop) {
        case PairLoop::scalar: return true;
#if defined(__x86_64__) && defined(SOILDEM_VECTOR_KERNELS)
        // libgcc's check includes the OS's support for the wider registers (XCR0); init: safe even if first
        // called during static initialisation
        case PairLoop::avx2: return __builtin_cpu_init(), __builtin_cpu_supports("avx2");
        case PairLoop::avx512: return __builtin_cpu_init(), __builtin_cpu_supports("avx512f");
#endif
        default: return false;
    }
}

PairLoop current_pair_loop() { return chosen(); }

void set_pair_loop(PairLoop loop) {
    if (!pair_loop_supported(loop))
        throw InvalidParameter(std::string("pair loop ") + pair_loop_name(loop) + ": this CPU or build cannot run it");
    chosen() = loop;
}

}  // namespace soildem
