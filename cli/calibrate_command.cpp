// `soildem calibrate`: the calibration map (soils/src/calibrate.hpp) for a scenario.
#ifdef SOILDEM_HAVE_REPOSE

#include "commands.hpp"
#include "common.hpp"
#include "journal_options.hpp"

#include "soils/src/calibrate.hpp"
#include "soils/src/sweep.hpp"

#include <chrono>
#include <filesystem>
#include <memory>

#ifndef SOILDEM_SOURCE_DIR
#define SOILDEM_SOURCE_DIR "."
#endif

namespace soildem::cli {

void add_calibrate_command(CLI::App& app) {
    struct Options {
        std::string config, out = "calibration", measured = std::string(SOILDEM_SOURCE_DIR) + "/soils/data/table4_measured.csv";
        std::string combos = "all+table1", journal;
        JournalOptions journal_options;
        int jobs = 2, seeds = 3;
        unsigned long seed = 1;
        bool json = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("calibrate", "Calibration map: the cohesion value each combination needs for each measured cell");
    cmd->add_option("--config", o->config, "JSON scenario (e.g. soils/scenarios/table3_with_choices.json)");
    cmd->add_option("--out", o->out, "output folder (calibration.md, calibration.csv)")->capture_default_str();
    cmd->add_option("--measured", o->measured, "measured cells (Table 4 format)")->capture_default_str();
    cmd->add_option("--combos", o->combos, "combinations as for sweep: all (the 17), table1 (the nine of Table 1 not in "
                    "Table 2), all+table1, or a comma-separated list")->capture_default_str();
    cmd->add_option("--journal", o->journal, "JSON-lines file of the runs made (default OUT/calibration_runs.jsonl): "
                    "runs already in it are not made again, so a killed calibration resumes; delete it after a change "
                    "that moves trajectories");
    cmd->add_option("--jobs", o->jobs, "runs at a time")->capture_default_str();
    o->journal_options.add_to(cmd);
    cmd->add_option("--seed", o->seed, "the first seed of every grid point (the confirmation runs take the seeds after the "
                    "grid's)")->capture_default_str();
    cmd->add_option("--seeds", o->seeds, "seeds per grid point: their mean is the curve, their sd its uncertainty")->capture_default_str();
    cmd->add_flag("--json", o->json, "print the map as JSON too (curves with the seeds' mean and sd, the value for each cell)");
    cmd->callback([o] {
        ReposeConfig base;
        if (!o->config.empty()) base = load_config(o->config);
        require(o->jobs >= 1 && o->jobs <= 64, "jobs", o->jobs, "[1, 64]");
        require(o->seeds >= 1 && o->seeds <= 50, "seeds", o->seeds, "[1, 50]");
        const std::vector<ModelChoice> all = parse_combination_list(o->combos);
        const auto t0 = std::chrono::steady_clock::now();
        const std::string journal = o->journal.empty() ? o->out + "/calibration_runs.jsonl" : o->journal;
        if (const auto dir = std::filesystem::path(journal).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
        RunCache cache(journal);
        o->journal_options.apply(cache);
        const auto cells = read_measured(o->measured);
        const auto curves = calibration_curves(base, all, o->seed, o->seeds, o->jobs, cache);
        const auto confirmed = confirm_calibration(base, curves, cells, 3, o->jobs, cache);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        o->journal_options.finish(cache, journal);
        const RunLock writing = o->journal_options.outputs(o->out);
        write_calibration(o->out, curves, cells, o->config.empty() ? "(defaults)" : o->config, wall, cache.made(), cache.reused(),
                          confirmed);
        if (o->json) print_json(calibration_json(curves, cells));
    });
}

}  // namespace soildem::cli

#endif
