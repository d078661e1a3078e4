#include "repose.hpp"

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace soildem {

template <class Model>
ReposeResult run_protocol(const ReposeConfig&, const ProgressFn&, double dt);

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
    return dispatch(cfg.model, [&]<class Model>() { return run_protocol<Model>(cfg, progress, dt); });
}

}  // namespace soildem
