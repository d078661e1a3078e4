#include "repose.hpp"

#include "protocol_parts.hpp"

#include <algorithm>
#include <cmath>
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
    const double fill = p.fill == FillMethod::lattice ? 0.0 : p.fill_max_time;  // the lattice is placed at once
    if (c.numerics.benchmark_steps > 0) return fill + 2 * p.fill_settle_max_time;  // then the timed steps alone
    return fill + 2 * p.fill_settle_max_time + p.lift_max_height / p.lift_speed + p.settle_max_time;
}

RunPlan plan_run(const ReposeConfig& cfg) {
    RunPlan p;
    p.dt = automatic_time_step(cfg);
    if (cfg.numerics.dt > 0) {
        const double bound = time_step_bound(cfg);
        require(cfg.numerics.dt <= bound, "numerics.dt", cfg.numerics.dt,
                "(0, " + format_value(bound) + "] s: at least 10 steps per shortest contact (stable bound)");
        p.dt = cfg.numerics.dt;
    }
    p.simulated_time = protocol_time_bound(cfg) + static_cast<double>(cfg.numerics.benchmark_steps) * p.dt;
    p.steps = p.simulated_time / p.dt;
    p.particles = estimated_fill_particles(cfg);
    p.wall_time = p.particles * p.steps / kPlannedParticleStepsPerSecond;
    p.step_limit = cfg.numerics.max_steps > 0 ? cfg.numerics.max_steps : kDefaultMaxSteps;
    return p;
}

namespace {
/// The field that made a run long, as the user wrote it: of the protocol's caps if its simulated time grew
/// more than its time step shrank against the default case of the same model, else of what sets the step.
std::string longest_cause(const ReposeConfig& c, const RunPlan& p) {
    if (static_cast<double>(c.numerics.benchmark_steps) * p.dt > 0.5 * p.simulated_time) return "numerics.benchmark_steps";
    ReposeConfig ref;
    ref.model = c.model;
    const Protocol &a = c.protocol, &b = ref.protocol;
    if (p.simulated_time / protocol_time_bound(ref) >= automatic_time_step(ref) / p.dt) {
        const std::pair<double, const char*> grown[] = {
            {a.fill_max_time - b.fill_max_time, "protocol.fill_max_time"},
            {2 * (a.fill_settle_max_time - b.fill_settle_max_time), "protocol.fill_settle_max_time"},
            {a.lift_max_height / a.lift_speed - b.lift_max_height / b.lift_speed,
             a.lift_speed != b.lift_speed ? "protocol.lift_speed" : "protocol.lift_max_height"},
            {a.settle_max_time - b.settle_max_time, "protocol.settle_max_time"}};
        return std::max_element(std::begin(grown), std::end(grown))->second;
    }
    if (c.numerics.dt > 0) return "numerics.dt";
    const std::pair<bool, const char*> set[] = {
        {c.numerics.steps_per_contact != ref.numerics.steps_per_contact, "numerics.steps_per_contact"},
        {c.numerics.design_speed != ref.numerics.design_speed, "numerics.design_speed"},
        {c.particle.young != ref.particle.young, "particle.young"},
        {c.particle.density != ref.particle.density, "particle.density"},
        {c.geometry.particle_diameter != ref.geometry.particle_diameter, "geometry.particle_diameter"}};
    for (const auto& [changed, name] : set)
        if (changed) return name;
    return "numerics.max_steps";
}
}  // namespace

void check_run_length(const ReposeConfig& c, const RunPlan& p) {
    if (!(p.particles <= kMaxParticles))  // memory, ~2 kB a particle (README): not a choice --allow-long can make
        throw InvalidParameter("geometry.particle_diameter = " + format_value(c.geometry.particle_diameter) +
                               " m: this fill needs ~" + format_value(std::round(p.particles)) +
                               (c.protocol.fill == FillMethod::lattice ? " particles (the lattice's sites), above the "
                                                                       : " particles (0.60 of the fill volume), above the ") +
                               format_value(kMaxParticles) + " a repose run holds");
    if (p.steps <= p.step_limit) return;
    const std::string cause = longest_cause(c, p);
    const nlohmann::json written = to_json(c);
    const auto dot = cause.find('.');
    const nlohmann::json& section = written.at(cause.substr(0, dot));
    const std::string key = cause.substr(dot + 1);
    const std::string value = section.contains(key) ? section.at(key).dump() : "?";
    throw InvalidParameter(cause + " = " + value + " makes this run too long: up to " + format_value(p.steps) +
                           " steps (dt = " + format_value(p.dt) + " s, up to " + format_value(p.simulated_time) +
                           " s simulated by the protocol's caps; ~" + format_value(std::round(p.particles)) +
                           " particles, up to ~" + format_value(std::round(p.wall_time / 3600 * 10) / 10) +
                           " h at 4.4 M particle-steps/s) against numerics.max_steps = " + format_value(p.step_limit) +
                           "; go on with --allow-long");
}

ReposeResult run_repose(const ReposeConfig& cfg, const ProgressFn& progress) {
    if (!cfg.per_cohesion_law.empty()) return run_repose(resolve_law_values(cfg), progress);  // a scenario's base
    validate(cfg);
    const RunPlan plan = plan_run(cfg);
    check_run_length(cfg, plan);  // the run-length guard, before anything is simulated
    const double dt = plan.dt;
#ifdef _OPENMP
    if (cfg.numerics.threads > 0) omp_set_num_threads(cfg.numerics.threads);
#endif
    check_compatible(cfg.model);
    const ProtocolFn run = find_protocol(model_index(cfg.model), std::make_integer_sequence<int, SOILDEM_PROTOCOL_PARTS>{});
#ifdef SOILDEM_ONLY_MODELS
    if (!run)
        throw IncompatibleModel("this is a profiling build compiled for SOILDEM_ONLY_MODELS=\"" SOILDEM_ONLY_MODELS
                                "\" only; " + to_string(cfg.model) + " is not among them");
#endif
    if (!run) throw std::logic_error("no compiled protocol for " + to_string(cfg.model));
    return run(cfg, progress, dt);
}

}  // namespace soildem
