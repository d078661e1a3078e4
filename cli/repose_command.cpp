// `soildem repose`: one lifted-cylinder angle-of-repose run (repose/), its figures as text or JSON, and
// its HDF5 + XDMF + PNG files.
#ifdef SOILDEM_HAVE_REPOSE

#include "commands.hpp"
#include "common.hpp"

#include "repose/output.hpp"
#include "repose/repose.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

namespace soildem::cli {

namespace {

struct ReposeOptions {
    std::string combo, config, out = "repose.h5", png;
    std::string rolling, dump_fill, fill;
    long benchmark_steps = -1;
    std::optional<unsigned long> seed;  ///< --seed; absent: the configuration file's seed (default 1)
    int threads = -1;
    double rolling_friction = -1;
    bool json = false, quiet = false, no_png = false, check = false, allow_long = false, energy = false;
    std::optional<double> energy_tolerance;  ///< --energy-tolerance (implies --energy)
};

/// The progress line: stage and simulated time, redrawn in place on a terminal, a line every ~2 s otherwise.
ProgressFn progress_printer(bool quiet) {
    if (quiet) return {};
    const bool tty = isatty(fileno(stderr));
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    return [tty, last](const std::string& stage, double t, double e) {
        const auto now = std::chrono::steady_clock::now();
        const bool done = stage == "done";
        if (!done && now - *last < std::chrono::milliseconds(tty ? 200 : 2000)) return;
        *last = now;
        std::fprintf(stderr, "%s[%-6s] t = %6.3f s simulated, kinetic energy %.2e J/particle%s", tty ? "\r" : "",
                     stage.c_str(), t, e, tty && !done ? "" : "\n");
        std::fflush(stderr);
    };
}

/// "key   value" lines of a JSON object, numbers to the digits that round-trip (format_number).
void print_figures(const json& j, int width) {
    for (const auto& [key, value] : j.items())
        std::printf("%-*s %s\n", width, key.c_str(),
                    value.is_number_float() ? format_number(value.get<double>()).c_str() : value.dump().c_str());
}

void run(const ReposeOptions& o) {
    ReposeConfig cfg;
    if (!o.config.empty()) cfg = load_config(o.config);
    set_combination(cfg, o.combo);
    if (!o.rolling.empty()) cfg.model.rolling = parse_law<Slot::Rolling>(o.rolling);
    if (o.rolling_friction >= 0)
        for (InteractionSpec* s : {&cfg.particle_particle, &cfg.particle_cylinder, &cfg.particle_base})
            s->rolling_friction = o.rolling_friction;
    if (!o.fill.empty()) cfg.protocol.fill = parse_fill_method(o.fill);
    if (o.seed) cfg.seed = *o.seed;
    if (o.threads >= 0) cfg.numerics.threads = o.threads;
    if (o.benchmark_steps >= 0) cfg.numerics.benchmark_steps = o.benchmark_steps;
    if (o.allow_long) cfg.numerics.max_steps = std::numeric_limits<double>::max();
    if (o.energy) cfg.numerics.energy_ledger = true;
    if (o.energy_tolerance) {
        cfg.numerics.energy_ledger = true;
        cfg.numerics.energy_tolerance = *o.energy_tolerance;
    }
    cfg = resolve_law_values(cfg);  // the scenario's values for this cohesion law (per_cohesion_law)
    validate(cfg);
    if (o.check) {  // the plan only: validated, costed, nothing simulated or written
        const RunPlan p = plan_run(cfg);
        const json j = {{"combination", to_string(cfg.model)}, {"dt_s", p.dt}, {"simulated_time_bound_s", p.simulated_time},
                        {"steps_bound", p.steps}, {"particles_estimate", std::round(p.particles)},
                        {"wall_time_bound_s", p.wall_time}, {"wall_time_rate_particle_steps_per_s", kPlannedParticleStepsPerSecond},
                        {"step_limit", p.step_limit}, {"within_limit", p.steps <= p.step_limit}};
        if (o.json) print_json(j);
        else print_figures(j, 36);
        check_run_length(cfg, p);
        return;
    }
    // refuse to start a run whose files could not be written
    const std::filesystem::path out(o.out);
    if (out.has_parent_path() && !std::filesystem::exists(out.parent_path()))
        throw std::runtime_error("output folder '" + out.parent_path().string() + "' does not exist");

    const ReposeResult r = run_repose(cfg, progress_printer(o.quiet || o.json));
    if (!o.dump_fill.empty()) {  // the packing after the fill: x y z radius [m], for a peer code's identical case
        std::string text = "# x_m y_m z_m radius_m (soildem fill, " + to_string(cfg.model) + ", seed " +
                           std::to_string(cfg.seed) + ")\n";
        for (std::size_t i = 0; i < r.fill_position.size(); ++i)
            text += format_number(r.fill_position[i].x()) + " " + format_number(r.fill_position[i].y()) + " " +
                    format_number(r.fill_position[i].z()) + " " + format_number(r.fill_radius[i]) + "\n";
        write_file_atomically(o.dump_fill, text);
    }
    if (cfg.numerics.benchmark_steps > 0) {  // the benchmark case has no heap to store
        json j = result_json(r);
        if (o.json) print_json(j);
        else print_figures(j, 30);
        return;
    }
    write_repose_hdf5(o.out, cfg, r);
    std::string png = o.png;
    if (png.empty()) png = std::filesystem::path(o.out).replace_extension(".png").string();
    bool drew = false;
    if (!o.no_png) drew = write_heap_png(png, cfg, r, to_string(cfg.model) + "  seed " + std::to_string(cfg.seed));

    json figures = result_json(r);
    if (o.json) {
        print_json(figures);
        return;
    }
    const std::string id = combination_id(cfg.model);
    std::cout << "combination            " << to_string(cfg.model)
              << (id.empty() ? std::string(" (in neither of the seed's tables)")
                  : paper_id(cfg.model).empty() ? " (id " + id + ", Table 1, not in Table 2)" : " (paper id " + id + ")") << "\n";
    print_figures(figures, 22);
    std::cout << "results                " << o.out << " (+ .xdmf)" << (drew ? ", " + png : std::string()) << "\n";
}

}  // namespace

void add_repose_command(CLI::App& app) {
    auto opts = std::make_shared<ReposeOptions>();
    CLI::App* cmd = app.add_subcommand(
        "repose", "Lifted-cylinder angle-of-repose test (cylinder 50 x 60 mm on a 130 mm base, 5 mm spheres, lift 0.1 m/s)");
    cmd->add_option("--combo", opts->combo, "combination: paper name (HSD-coulomb-JKR) or id (3.2.3); default HSD-linear-linear");
    cmd->add_option("--config", opts->config, "JSON parameter file (see soils/scenarios/)");
    cmd->add_option("--seed", opts->seed, "random seed of the fill (default: the --config file's seed, else 1)");
    cmd->add_option("--out", opts->out, "HDF5 result file (an .xdmf and a .png are written beside it)")->capture_default_str();
    cmd->add_option("--png", opts->png, "heap picture (default: --out with .png)");
    cmd->add_flag("--no-png", opts->no_png, "do not draw the heap picture");
    cmd->add_option("--rolling", opts->rolling, "rolling resistance none|A|C (overrides the file)");
    cmd->add_option("--rolling-friction", opts->rolling_friction, "rolling friction mu_r of every contact (overrides the file)");
    cmd->add_option("--fill", opts->fill, "how the cylinder is filled: pour (default: an inlet rains particles), layers, or lattice (all at once on a cubic lattice: benchmarks of large packings)");
    cmd->add_option("--threads", opts->threads, "OpenMP threads (0 = all)");
    cmd->add_option("--benchmark-steps", opts->benchmark_steps,
                    "benchmark case: after the fill, time this many steps of the packing at rest and stop");
    cmd->add_option("--dump-fill", opts->dump_fill, "write the packing after the fill (x y z r per line) to this file");
    cmd->add_flag("--check", opts->check, "validate the configuration and print the run's plan (time step, step and "
                  "wall-time bounds) without running it; exit 2 if the run-length guard would refuse it");
    cmd->add_flag("--allow-long", opts->allow_long, "run even if the protocol's caps allow more steps than "
                  "numerics.max_steps (the run-length guard)");
    const auto& ledger = numerics_field("energy_ledger");
    const auto& tolerance = numerics_field("energy_tolerance");
    cmd->add_flag("--energy", opts->energy, std::string(ledger.help) + " (numerics.energy_ledger)");
    cmd->add_option("--energy-tolerance", opts->energy_tolerance,
                    std::string(tolerance.help) + "; allowed " + allowed_text(tolerance) + ", default " +
                        format_value(Numerics{}.energy_tolerance) + " (numerics.energy_tolerance; implies --energy)");
    cmd->add_flag("--json", opts->json, "print the figures as JSON only");
    cmd->add_flag("--quiet", opts->quiet, "no progress line");
    cmd->callback([opts] { run(*opts); });
}

}  // namespace soildem::cli

#endif
