// `soildem diagnose`: find the effect a baseline misses (soils/src/diagnose.hpp);
// `soildem synthesize`: "measured" data with a hidden effect, to prove that diagnose names it.
#ifdef SOILDEM_HAVE_REPOSE

#include "commands.hpp"
#include "common.hpp"
#include "journal_options.hpp"

#include "soils/src/diagnose.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

namespace soildem::cli {

namespace {

ReposeConfig baseline_config(const std::string& config, const std::string& combo) {
    ReposeConfig base;
    if (!config.empty()) base = load_config(config);
    set_combination(base, combo);  // a name without +rolling- keeps the file's rolling choice
    base = resolve_law_values(base);  // the scenario's values for the baseline's cohesion law
    validate(base);
    return base;
}

std::vector<double> parse_numbers(const std::string& text, const char* field) {
    std::vector<double> v;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');) {
        try {
            std::size_t used = 0;
            v.push_back(std::stod(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            throw InvalidParameter(std::string(field) + " = '" + item + "' is not a number");
        }
    }
    return v;
}

}  // namespace

void add_diagnose_command(CLI::App& app) {
    struct Options {
        std::string measured, baseline, config, candidates = "all", out = "diagnosis";
        DiagnoseOptions d;
        JournalOptions journal_options;
        bool json = false, quiet = false, no_pairs = false, no_joint = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("diagnose", "Find where a baseline misses measured data, name the missing effect, add it");
    cmd->add_option("--measured", o->measured, "measured conditions CSV (soils/data/table4_conditions.csv format)")->required();
    cmd->add_option("--baseline", o->baseline, "baseline combination (name or id, e.g. HSD-mindlin-linear or 3.3.2)")->required();
    cmd->add_option("--config", o->config, "JSON scenario for the baseline (e.g. soils/scenarios/table3_only.json)");
    cmd->add_option("--candidates", o->candidates, "comma-separated candidate effects, all (the five effects) or all+mappings (with clay cohesion's alternative mappings)")->capture_default_str();
    cmd->add_option("--out", o->out, "output folder (diagnosis.md/.json/.csv/.png and the run journal runs.jsonl)")->capture_default_str();
    cmd->add_option("--seeds", o->d.seeds, "seeds per condition")->capture_default_str();
    cmd->add_option("--jobs", o->d.jobs, "runs at a time")->capture_default_str();
    cmd->add_option("--rounds", o->d.max_rounds, "at most this many effects, one per round")->capture_default_str();
    cmd->add_option("--bic-threshold", o->d.bic_threshold, "name an effect only when delta BIC <= this")->capture_default_str();
    cmd->add_option("--confirm-threshold", o->d.confirm_threshold,
                    "keep a name only when new runs at its fitted strength give delta BIC <= this (default: --bic-threshold)");
    cmd->add_flag("--no-pairs", o->no_pairs, "no search over pairs of candidates (each pair screened from the single fits, the best one simulated)");
    cmd->add_flag("--no-joint", o->no_joint, "no joint refit of the named strengths once a second effect is named");
    cmd->add_flag("--json", o->json, "print the figures as JSON");
    cmd->add_flag("--quiet", o->quiet, "no progress lines");
    o->journal_options.add_to(cmd);
    cmd->callback([o] {
        o->d.pairs = !o->no_pairs;
        o->d.joint = !o->no_joint;
        require(o->d.jobs >= 1 && o->d.jobs <= 64, "jobs", o->d.jobs, "[1, 64]");
        require(o->d.bic_threshold < 0, "bic-threshold", o->d.bic_threshold, "(-inf, 0)");
        if (!std::isnan(o->d.confirm_threshold))
            require(o->d.confirm_threshold < 0, "confirm-threshold", o->d.confirm_threshold, "(-inf, 0)");
        const ReposeConfig base = baseline_config(o->config, o->baseline);
        const auto rows = read_conditions(o->measured, true);
        const auto cands = parse_candidates(o->candidates);
        scored_conditions(base, rows);  // too few within the test's reach: refused before anything is written
        std::filesystem::create_directories(o->out);
        RunCache cache(o->out + "/runs.jsonl");  // resumable: runs already journalled are not repeated
        o->journal_options.apply(cache);
        o->d.progress = !o->quiet && !o->json;
        const Diagnosis d = diagnose(base, rows, cands, o->d, cache);
        o->journal_options.finish(cache, o->out + "/runs.jsonl");
        const RunLock writing = o->journal_options.outputs(o->out);
        std::ostringstream cmdline;
        cmdline << "soildem diagnose --measured " << o->measured << " --baseline " << o->baseline
                << (o->config.empty() ? "" : " --config " + o->config) << " --candidates " << o->candidates << " --seeds "
                << o->d.seeds << " --rounds " << o->d.max_rounds << (o->no_pairs ? " --no-pairs" : "") << (o->no_joint ? " --no-joint" : "");
        write_diagnosis(o->out, d, cmdline.str());
        const json j = to_json(d);
        if (o->json) print_json(j);
        else {
            for (const auto& e : d.excluded)
                std::printf("left out: %s at %g %% moisture: %s\n", e.row.soil.c_str(), e.row.moisture_pct, e.reason.c_str());
            for (const auto& w : d.baseline_warnings) std::printf("warning: %s\n", w.c_str());
            for (const auto& r : j["rounds"]) {
                const bool withdrawn = !r["not_confirmed"].get<std::string>().empty();  // its runs are shown, not kept
                std::printf("round: %-20s strength %-10s gap %.2f -> %s deg  (%s)\n", r["named_effect"].get<std::string>().c_str(),
                            r["strength"].is_null() ? "-" : std::to_string(r["strength"].get<double>()).c_str(),
                            r["gap_before_deg"].get<double>(),
                            withdrawn || r["gap_after_deg"].is_null() ? "-" : std::to_string(r["gap_after_deg"].get<double>()).c_str(),
                            r["verdict"].get<std::string>().c_str());
            }
            std::printf("%s/diagnosis.md (%zu runs made, %zu reused, %.0f s)\n", o->out.c_str(), d.runs_made, d.runs_reused, d.wall_time_s);
        }
    });

    struct SynthOptions {
        std::string baseline, config, hidden = "none", strength, conditions, out;
        double noise = 0.5;
        unsigned long seed = 1;
        int seeds = 3, jobs = 2;
        bool json = false;
    };
    auto s = std::make_shared<SynthOptions>();
    CLI::App* syn = app.add_subcommand("synthesize", "Measured-like data: the baseline with a hidden effect, at every condition, plus noise");
    syn->add_option("--baseline", s->baseline, "baseline combination (name or id)")->required();
    syn->add_option("--config", s->config, "JSON scenario for the baseline");
    syn->add_option("--hidden", s->hidden, "hidden effect(s), comma-separated, or none")->capture_default_str();
    syn->add_option("--strength", s->strength, "strength(s) of the hidden effect(s), comma-separated");
    syn->add_option("--conditions", s->conditions, "conditions CSV (its angle columns are ignored)")->required();
    syn->add_option("--noise-deg", s->noise, "Gaussian noise added to each angle [deg]")->capture_default_str();
    syn->add_option("--seed", s->seed, "seed of the noise; the simulations use seeds 1000 n + 1 ...")->capture_default_str();
    syn->add_option("--seeds", s->seeds, "simulation seeds per condition")->capture_default_str();
    syn->add_option("--jobs", s->jobs, "runs at a time")->capture_default_str();
    syn->add_option("--out", s->out, "output CSV")->required();
    syn->add_flag("--json", s->json, "print the rows as JSON");
    syn->callback([s] {
        require(s->jobs >= 1 && s->jobs <= 64, "jobs", s->jobs, "[1, 64]");
        require(s->seed >= 1, "seed", static_cast<double>(s->seed), "[1, inf)");
        const ReposeConfig base = baseline_config(s->config, s->baseline);
        std::vector<AddedEffect> hidden;
        if (s->hidden != "none") {
            const auto cands = parse_candidates(s->hidden);
            const auto x = parse_numbers(s->strength, "strength");
            if (x.size() != cands.size())
                throw InvalidParameter("--strength needs one value per hidden effect (" + std::to_string(cands.size()) + " given in --hidden, " +
                                       std::to_string(x.size()) + " strengths)");
            for (std::size_t k = 0; k < cands.size(); ++k) {
                const auto& g = cands[k]->grid;
                require(x[k] >= g.front() && x[k] <= g.back(), "strength of " + cands[k]->name, x[k],
                        "[" + format_value(g.front()) + ", " + format_value(g.back()) + "] " + cands[k]->unit);
                hidden.push_back({cands[k], x[k]});
            }
        }
        RunCache cache;
        const auto rows = synthesize(base, read_conditions(s->conditions, false), hidden, s->noise, s->seed, s->seeds, s->jobs, cache);
        write_conditions(s->out, rows);
        if (s->json) {
            json j = json::array();
            for (const auto& r : rows) j.push_back({{"soil", r.soil}, {"moisture_pct", r.moisture_pct}, {"angle_deg", r.angle_deg}});
            print_json(json{{"out", s->out}, {"hidden", s->hidden}, {"rows", j}});
        } else {
            std::printf("%s: %zu conditions (hidden: %s)\n", s->out.c_str(), rows.size(), s->hidden.c_str());
        }
    });
}

}  // namespace soildem::cli

#endif
