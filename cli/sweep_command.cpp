// `soildem sweep`: the repose test for every combination (or a subset) x N seeds, resumable and shardable.
#ifdef SOILDEM_HAVE_REPOSE

#include "commands.hpp"
#include "common.hpp"

#include "soils/src/sweep.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>

namespace soildem::cli {

namespace {

struct SweepOptions {
    std::string combos = "all", config, out = "sweep", shard = "0/1";
    int seeds = 5, jobs = 2;
    bool resume = false, json = false, quiet = false, merge = false;
};

void run(const SweepOptions& o) {
    ReposeConfig base;
    if (!o.config.empty()) base = load_config(o.config);
    if (o.merge) {  // the shards' folder, checked; no run made
        validate(base);
        const SweepCheck check = check_sweep(base, plan_sweep(parse_combination_list(o.combos), o.seeds), o.out);
        std::fprintf(stderr, "%s: %s\n", o.out.c_str(), check.line().c_str());
        if (!check.clean()) throw std::runtime_error("merge refused: " + check.line());
        if (o.json) print_json({{"planned", check.planned}, {"present", check.present}, {"out", o.out}});
        return;
    }
    const std::vector<SweepRun> plan = plan_sweep(parse_combination_list(o.combos), o.seeds, parse_shard(o.shard));
    const bool tty = isatty(fileno(stderr));
    auto bar = [&](const SweepProgress& p) {
        if (o.quiet || o.json) return;
        const int width = 30, filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
        std::fprintf(stderr, "%s[%s%s] %zu/%zu runs, %.0f s elapsed, ~%.0f s left (%s)%s", tty ? "\r" : "",
                     std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), p.done, p.total,
                     p.elapsed_s, p.eta_s, p.last.c_str(), tty && p.done < p.total ? "" : "\n");
        std::fflush(stderr);
    };
    const SweepOutcome out = run_sweep(base, plan, o.out, o.resume, o.jobs, bar);
    json j;
    j["planned"] = plan.size();
    j["ran"] = out.ran;
    j["skipped"] = out.skipped;
    j["out"] = o.out;
    json rows = json::array();
    for (const json& s : out.summaries)
        rows.push_back({{"stem", s["stem"]},
                        {"angle_height_deg", s["results"]["angle_height_deg"]},
                        {"angle_fit_deg", s["results"]["angle_fit_deg"]}});
    j["runs"] = rows;
    if (o.json) {
        print_json(j);
        return;
    }
    std::printf("%zu runs planned, %zu ran, %zu already done (results in %s/runs)\n", plan.size(), out.ran,
                out.skipped, o.out.c_str());
    for (const json& r : rows)
        std::printf("  %-44s %s deg (fit %s)\n", r["stem"].get<std::string>().c_str(), r["angle_height_deg"].dump().c_str(),
                    r["angle_fit_deg"].dump().c_str());
}

}  // namespace

void add_sweep_command(CLI::App& app) {
    auto o = std::make_shared<SweepOptions>();
    CLI::App* cmd = app.add_subcommand("sweep", "Repose test for many combinations x seeds (resumable, shardable)");
    cmd->add_option("--combos", o->combos, "'all' (the 17 of Table 2), 'table1' (the nine of Table 1 not in Table 2), 'all+table1', or a comma-separated list of these and names/ids")->capture_default_str();
    cmd->add_option("--seeds", o->seeds, "seeds per combination (1..N)")->capture_default_str();
    cmd->add_option("--config", o->config, "JSON parameter file (the scenario)");
    cmd->add_option("--out", o->out, "output folder (runs go to OUT/runs/)")->capture_default_str();
    cmd->add_flag("--resume", o->resume, "skip runs already finished with the same parameters");
    cmd->add_option("--shard", o->shard, "I/N: run every N-th run starting at I (0-based), for job arrays")->capture_default_str();
    cmd->add_option("--jobs", o->jobs, "runs at a time (one thread each)")->capture_default_str();
    cmd->add_flag("--merge", o->merge, "make no run: check that the folder the shards filled holds every planned run with "
                  "the plan's parameters and nothing else (then `soildem report --sweep OUT`)");
    cmd->add_flag("--json", o->json, "print the summary as JSON only");
    cmd->add_flag("--quiet", o->quiet, "no progress bar");
    cmd->callback([o] { run(*o); });
}

}  // namespace soildem::cli

#endif
