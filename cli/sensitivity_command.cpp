// `soildem sensitivity`: Morris elementary effects of the angle to the choices the paper leaves open
// (soils/src/sensitivity.hpp), resumable through its journal and shardable.
#ifdef SOILDEM_HAVE_REPOSE

#include "commands.hpp"
#include "common.hpp"
#include "journal_options.hpp"

#include "soils/src/sensitivity.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#ifndef SOILDEM_SOURCE_DIR
#define SOILDEM_SOURCE_DIR "."
#endif

namespace soildem::cli {

void add_sensitivity_command(CLI::App& app) {
    struct Options {
        std::string config = std::string(SOILDEM_SOURCE_DIR) + "/soils/scenarios/table3_with_choices.json";
        std::string combos = "representative", out = "sensitivity", journal;
        JournalOptions journal_options;
        std::string measured = std::string(SOILDEM_SOURCE_DIR) + "/soils/data/table4_measured.csv";
        std::string table6 = std::string(SOILDEM_SOURCE_DIR) + "/soils/data/table6_paper_recommendation.csv";
        SensitivityOptions s;
        bool json = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("sensitivity", "Morris sensitivity of the angle to the open choices over their plausible ranges");
    cmd->add_option("--config", o->config, "JSON scenario")->capture_default_str();
    cmd->add_option("--combos", o->combos, "'representative' (1.2.2, 2.1.2, 3.1.2, 3.2.1, 3.3.3) or a list as for sweep")->capture_default_str();
    cmd->add_option("--trajectories", o->s.trajectories, "Morris trajectories r (each k + 1 runs)")->capture_default_str();
    cmd->add_option("--levels", o->s.levels, "Morris levels p (even)")->capture_default_str();
    cmd->add_option("--seeds", o->s.seeds, "seeds of the scenario's values (noise floor) and of the half-time-step check")->capture_default_str();
    cmd->add_option("--design-seed", o->s.design_seed, "random seed of the Morris design")->capture_default_str();
    cmd->add_option("--out", o->out, "output folder (sensitivity.md, .csv, .json, figures/)")->capture_default_str();
    cmd->add_option("--journal", o->journal, "JSON-lines file of the runs made (default OUT/sensitivity_runs.jsonl): runs in it "
                    "are not made again, so a killed study resumes and shards share it")->capture_default_str();
    o->journal_options.add_to(cmd);
    cmd->add_option("--jobs", o->s.jobs, "runs at a time (one thread each)")->capture_default_str();
    cmd->add_option("--measured", o->measured, "measured cells (Table 4 format)")->capture_default_str();
    cmd->add_option("--table6", o->table6, "the paper's recommendations (Table 6 format)")->capture_default_str();
    cmd->add_flag("--json", o->json, "print the study as JSON only");
    cmd->callback([o] {
        validate(o->s);  // before anything is written
        const ReposeConfig scenario = load_config(o->config);
        const std::vector<ModelChoice> models =
            o->combos == "representative" ? representative_combinations() : parse_combination_list(o->combos);
        const auto cells = read_measured(o->measured);
        const auto table6 = read_paper_table6(o->table6);
        std::filesystem::create_directories(o->out);
        const std::string journal = o->journal.empty() ? o->out + "/sensitivity_runs.jsonl" : o->journal;
        RunCache cache(journal);
        o->journal_options.apply(cache);
        std::string name = o->config;  // as the report names it: relative to the source tree when inside it
        if (const std::string root = std::string(SOILDEM_SOURCE_DIR) + "/"; name.rfind(root, 0) == 0) name = name.substr(root.size());
        const SensitivityStudy st = run_sensitivity(scenario, name, models, o->s, cache);
        o->journal_options.finish(cache, journal);
        const RunLock writing = o->journal_options.outputs(o->out);
        write_sensitivity(o->out, st, cells, table6);
        if (o->json) {
            json j = to_json(st);
            j["out"] = o->out;
            print_json(j);
            return;
        }
        std::printf("%zu runs planned, %zu made now (%.0f s)\n", st.runs, st.made, st.wall_s);
        for (const auto& c : st.combinations) {
            std::printf("%s %s: noise mu* 95 %% limit %.2f deg, column fraction %.2f\n", c.id.c_str(), c.combination.c_str(),
                        c.noise.upper95, c.column_fraction);
            for (std::size_t i = 0; i < c.factors.size(); ++i)
                std::printf("  %-20s mu* %6.2f +- %.2f deg  sigma %6.2f  (%d steps, %d with a column)\n", c.factors[i].name,
                            c.indices[i].mu_star, c.indices[i].mu_star_se, c.indices[i].sigma, c.indices[i].steps, c.indices[i].skipped);
        }
        std::printf("written: %s/sensitivity.md, sensitivity.csv, sensitivity.json, figures/sensitivity.png\n", o->out.c_str());
    });
}

}  // namespace soildem::cli

#endif
