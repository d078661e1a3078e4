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

double protocol_time_bound(const ReposeConfig& c) {
    const Protocol& p = c.protocol;
    return p.fill_max_time + 2 * p.fill_settle_max_time + p.lift_max_height / p.lift_speed + p.settle_max_time;
}

ReposeResult run_repose(const ReposeConfig& cfg, const ProgressFn& progress) {
    if (!cfg.per_cohesion_law.empty()) return run_repose(resolve_law_values(cfg), progress);  // a scenario's base
    validate(cfg);
    double dt = automatic_time_step(cfg);
    if (cfg.numerics.dt > 0) {
        const double bound = time_step_bound(cfg);
        require(cfg.numerics.dt <= bound, "numerics.dt", cfg.numerics.dt,
                "(0, " + format_value(bound) + "] s: at least 10 steps per shortest contact (stable bound)");
        dt = cfg.numerics.dt;
    }
    // the run-length guard: the protocol's caps bound its simulated time, hence its steps, before it starts
    const double longest = protocol_time_bound(cfg), steps = longest / dt;
    const double limit = cfg.numerics.max_steps > 0 ? cfg.numerics.max_steps : kDefaultMaxSteps;
    if (!(steps <= limit))
        throw InvalidParameter("numerics.max_steps = " + format_value(limit) + ": this run may take up to " +
                               format_value(steps) + " steps (dt = " + format_value(dt) + " s, up to " + format_value(longest) +
                               " s simulated by the protocol's caps); check the stiffness that set dt, or raise numerics.max_steps");
#ifdef _OPENMP
    if (cfg.numerics.threads > 0) omp_set_num_threads(cfg.numerics.threads);
#endif
    check_compatible(cfg.model);
    const ProtocolFn run = find_protocol(model_index(cfg.model), std::make_integer_sequence<int, SOILDEM_PROTOCOL_PARTS>{});
    if (!run) throw std::logic_error("no compiled protocol for " + to_string(cfg.model));
    return run(cfg, progress, dt);
}

}  // namespace soildem
