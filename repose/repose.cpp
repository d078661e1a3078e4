#include "repose.hpp"

#include "protocol_parts.hpp"

#include <algorithm>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace soildem {

namespace {
template <int... Part>
ProtocolFn find_protocol(std::size_t model_index, std::integer_sequence<int, Part...>) {
    ProtocolFn fn = nullptr;
    ((fn = fn ? fn : protocol_part<Part>(model_index)), ...);
    return fn;
}
}  // namespace

ReposeResult run_repose(const ReposeConfig& cfg, const ProgressFn& progress) {
    validate(cfg);
    double dt = automatic_time_step(cfg);
    if (cfg.numerics.dt > 0) {
        const double bound = time_step_bound(cfg);
        require(cfg.numerics.dt <= bound, "numerics.dt", cfg.numerics.dt,
                "(0, " + format_value(bound) + "] s: at least 10 steps per shortest contact (stable bound)");
        dt = cfg.numerics.dt;
    }
#ifdef _OPENMP
    if (cfg.numerics.threads > 0) omp_set_num_threads(cfg.numerics.threads);
#endif
    check_compatible(cfg.model);
    const ProtocolFn run = find_protocol(model_index(cfg.model), std::make_integer_sequence<int, SOILDEM_PROTOCOL_PARTS>{});
    if (!run) throw std::logic_error("no compiled protocol for " + to_string(cfg.model));
    return run(cfg, progress, dt);
}

}  // namespace soildem
