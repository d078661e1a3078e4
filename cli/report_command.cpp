// `soildem report`: tables, accuracy and figures from a sweep's results;
// `soildem reproduce`: both scenarios swept and reported into paper/ (the study's main job);
// `soildem claims`: the claims ledger (CLAIMS.md, CLAIMS.json) over every scenario of a study folder.
#ifdef SOILDEM_HAVE_REPOSE

#include "commands.hpp"
#include "common.hpp"

#include "soils/src/calibrate.hpp"
#include "soils/src/claims.hpp"
#include "soils/src/compare.hpp"
#include "soils/src/recommend.hpp"
#include "soils/src/sensitivity.hpp"
#include "soils/src/report.hpp"
#include "soils/src/sweep.hpp"
#include "repose/config.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <sstream>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <map>
#include <set>
#include <memory>

#ifndef SOILDEM_SOURCE_DIR
#define SOILDEM_SOURCE_DIR "."
#endif

namespace soildem::cli {

namespace {
std::string range_text(double lo, double hi) {
    char b[64];
    std::snprintf(b, sizeof b, "%.1f–%.1f°", lo, hi);
    return b;
}
}  // namespace

namespace {

const std::string kData = std::string(SOILDEM_SOURCE_DIR) + "/soils/data/";

struct ReportOptions {
    std::string sweep = "sweep", out = "paper", measured = kData + "table4_measured.csv",
                paper = kData + "table5_paper_angles.csv", paper6 = kData + "table6_paper_recommendation.csv",
                scenario = "(not given)";
    bool recommendations_only = false;
};

/// The sweep's provenance (OUT/sweep.json: the command that ran it and its wall time), when it was recorded.
void record_sweep(const std::string& dir, const std::string& command, double wall, std::size_t ran, std::size_t kept) {
    write_file_atomically(dir + "/sweep.json",
                      json{{"command", command}, {"wall_time_s", wall}, {"runs_made", ran}, {"runs_kept_from_before", kept}}.dump(1) + "\n");
}

/// Removes the run files (STEM.json, .h5, .xdmf, .png) in `runs` whose stem the plan does not have: a study
/// made again into an old folder must not keep an earlier plan's runs, which the report would read.
void remove_runs_not_in(const std::vector<SweepRun>& plan, const std::string& runs) {
    if (!std::filesystem::is_directory(runs)) return;
    std::set<std::string> stems;
    for (const SweepRun& p : plan) stems.insert(p.stem);
    std::vector<std::filesystem::path> stale;
    for (const auto& e : std::filesystem::directory_iterator(runs)) {
        const std::string ext = e.path().extension().string();
        if ((ext == ".json" || ext == ".h5" || ext == ".xdmf" || ext == ".png") && !stems.count(e.path().stem().string()))
            stale.push_back(e.path());
    }
    for (const auto& f : stale) std::filesystem::remove(f);
    if (!stale.empty()) std::fprintf(stderr, "reproduce: removed %zu run files of an earlier plan from %s\n", stale.size(), runs.c_str());
}

/// Writes the report and returns the angles it was made from.
std::vector<CombinationAngles> report(const ReportOptions& o, const std::string& command, double wall) {
    const auto runs = read_sweep(o.sweep);
    if (runs.empty()) throw std::runtime_error("no run results in '" + o.sweep + "/runs' (run `soildem sweep` first)");
    std::string made_by = command, provenance;
    if (std::ifstream in(o.sweep + "/sweep.json"); in) {
        json j;
        in >> j;
        made_by = j.value("command", command);
        wall = j.value("wall_time_s", wall);
        if (j.value("runs_kept_from_before", 0) > 0)
            provenance = std::to_string(j.value("runs_made", 0)) + " runs made by that call, " +
                         std::to_string(j.value("runs_kept_from_before", 0)) + " kept from an earlier call with the same parameters";
    }
    auto angles = collect(runs);
    if (o.recommendations_only) {  // from the run summaries alone (no HDF5 needed): a committed study's folder
        write_recommendations(o.out, recommend(angles, read_measured(o.measured)), o.scenario);
        std::fprintf(stderr, "report: %zu runs -> %s/RECOMMENDATIONS.md\n", runs.size(), o.out.c_str());
        return angles;
    }
    write_report(o.out, angles, read_measured(o.measured), read_paper_table5(o.paper),
                 {o.scenario, made_by, wall, provenance, o.sweep + "/runs", read_paper_table6(o.paper6)});
    std::fprintf(stderr, "report: %zu runs -> %s/REPORT.md\n", runs.size(), o.out.c_str());
    return angles;
}

struct ClaimsOptions {
    std::string study = "paper", measured = kData + "table4_measured.csv", paper = kData + "table5_paper_angles.csv",
                paper6 = kData + "table6_paper_recommendation.csv";
    bool json = false;
};

/// A path as the ledger prints it: relative to the source tree when inside it (the committed file names no machine).
std::string as_printed(const std::string& path) {
    const std::string root = std::string(SOILDEM_SOURCE_DIR) + "/";
    return path.rfind(root, 0) == 0 ? path.substr(root.size()) : path;
}

/// Writes STUDY/CLAIMS.md and STUDY/CLAIMS.json from every scenario of the study; returns the ledger.
json claims(const ClaimsOptions& o, const std::string& command) {
    LedgerInfo info{command,
                    {{"Table 4", as_printed(o.measured)}, {"Table 5", as_printed(o.paper)}, {"Table 6", as_printed(o.paper6)}},
                    read_study(o.study), ""};
    if (info.scenarios.empty())
        throw InvalidParameter("study = '" + o.study + "' holds no scenario (expected subfolders with sweep/runs/*.json)");
    const Geometry g;  // the paper's device: 60 mm cylinder, D = 130 mm
    const PaperTables paper{read_measured(o.measured), read_paper_table5(o.paper), read_paper_table6(o.paper6),
                            g.cylinder_height, g.base_diameter};
    const std::optional<SensitivityPoints> box = read_sensitivity(o.study);
    if (box) info.sensitivity = box->source;
    const auto ledger = evaluate_claims(paper, info.scenarios, box ? &*box : nullptr);
    write_claims(o.study, ledger, info);
    std::fprintf(stderr, "claims: %zu claims over %zu scenarios -> %s/CLAIMS.md\n", ledger.size(), info.scenarios.size(),
                 o.study.c_str());
    return claims_json(ledger, info);
}

/// STUDY/RECOMMENDATIONS.md: per measured cell the most likely combination in each scenario, beside each other,
/// pointing to each scenario's file (the best three, ties, exclusions) and to the sensitivity study.
void write_overall_recommendations(const std::string& dir, const std::map<std::string, std::vector<CellRecommendation>>& by_scenario,
                                   double rms_a, double rms_b) {
    const auto& a = by_scenario.at("table3_only");
    const auto& b = by_scenario.at("table3_with_choices");
    std::ostringstream md;
    char head[1400], line[512];
    std::snprintf(head, sizeof head,
                  "# Which combination for which soil\n\nWritten by `soildem reproduce`. For each measured cell (Table 4), the "
                  "combination most likely to give an angle inside the measured range, with that probability P (one more seed; "
                  "RECOMMENDATIONS.md of each scenario explains it and lists the best three, ties and the columns excluded). "
                  "Scenario B ([table3_with_choices](table3_with_choices/RECOMMENDATIONS.md)) is %s to the paper's Table 5 "
                  "(RMS %.1f° against %.1f° for scenario A, [table3_only](table3_only/RECOMMENDATIONS.md)). A P below 0.05 is "
                  "no recommendation. These hold at each scenario's values of the open choices: how those move the angles is in "
                  "[sensitivity/sensitivity.md](sensitivity/sensitivity.md) when the study has one.\n\n",
                  rms_b < rms_a ? "the closer" : rms_b > rms_a ? "the farther" : "as close as scenario A", rms_b, rms_a);
    md << head << "| soil | moisture % | measured (deg) | scenario A: best (P) | scenario B: best (P) |\n|---|---|---|---|---|\n";
    const auto best = [](const CellRecommendation& r) {
        if (r.ranked.empty() || r.ranked.front().probability < 0.05) return std::string("none");
        char b[96];
        std::snprintf(b, sizeof b, "%s %s (%.2f)", r.ranked.front().id.c_str(), r.ranked.front().combination.c_str(),
                      r.ranked.front().probability);
        return std::string(b);
    };
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
        std::snprintf(line, sizeof line, "| %s | %s | %.1f–%.1f | %s | %s |\n", a[k].cell.soil.c_str(), a[k].cell.moisture_band.c_str(),
                      a[k].cell.angle_min_deg, a[k].cell.angle_max_deg, best(a[k]).c_str(), best(b[k]).c_str());
        md << line;
    }
    write_file_atomically(dir + "/RECOMMENDATIONS.md", md.str());
}

struct ReproduceOptions {
    std::string out;  ///< empty: a fresh folder, study-YYYYmmdd-HHMMSS
    std::string combos = "all+table1";  ///< a subset makes a partial study (tests, quick looks)
    int seeds = 5, jobs = 2;
    bool resume = false, calibration = true, sensitivity = false;
};

/// A new folder's name for a study from nothing: study-YYYYmmdd-HHMMSS (UTC), with -2, -3... if it exists.
std::string fresh_study_folder() {
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "study-%Y%m%d-%H%M%S", std::gmtime(&now));
    std::string name = stamp;
    for (int k = 2; std::filesystem::exists(name); ++k) name = std::string(stamp) + "-" + std::to_string(k);
    return name;
}

/// After a study: each scenario's angles against the committed study's (paper/ of the source tree), written to
/// OUT/SCENARIO/compare_committed/ and summarised on stderr. Nothing when OUT is the committed study itself.
void compare_with_committed(const std::string& out) {
    namespace fs = std::filesystem;
    const fs::path committed = fs::path(SOILDEM_SOURCE_DIR) / "paper";
    std::error_code ec;
    if (fs::equivalent(out, committed, ec)) return;
    for (const std::string scenario : {"table3_only", "table3_with_choices"}) {
        const auto before = read_sweep((committed / scenario / "sweep").string());
        const auto after = read_sweep(out + "/" + scenario + "/sweep");
        if (before.empty() || after.empty()) continue;
        const Comparison c = compare_sweeps(before, after);
        write_comparison(out + "/" + scenario + "/compare_committed", c, "the committed study (paper/" + scenario + "/sweep)",
                         out + "/" + scenario + "/sweep");
        std::fprintf(stderr, "reproduce: %s against the committed study: %zu combinations, %zu outside the seeds' spread, "
                             "%zu of %zu runs bit-identical -> %s/%s/compare_committed/compare.md\n",
                     scenario.c_str(), c.rows.size(), c.outside_spread(), c.runs_identical, c.runs_paired, out.c_str(), scenario.c_str());
    }
}

}  // namespace

void add_report_command(CLI::App& app) {
    auto o = std::make_shared<ReportOptions>();
    CLI::App* cmd = app.add_subcommand("report", "Tables 5 and 6, accuracy and figures from a sweep's results");
    cmd->add_option("--sweep", o->sweep, "the sweep's output folder")->capture_default_str();
    cmd->add_option("--out", o->out, "report folder")->capture_default_str();
    cmd->add_option("--measured", o->measured, "measured cells (Table 4 format)")->capture_default_str();
    cmd->add_option("--paper", o->paper, "the paper's Table 5")->capture_default_str();
    cmd->add_option("--paper-table6", o->paper6, "the paper's Table 6")->capture_default_str();
    cmd->add_option("--scenario", o->scenario, "a name for the scenario, printed in the report");
    cmd->add_flag("--recommendations-only", o->recommendations_only,
                  "write only RECOMMENDATIONS.md, recommendations.csv and .json (match probabilities per measured cell)");
    cmd->callback([o] { report(*o, "soildem report --sweep " + o->sweep + " --out " + o->out, 0); });

    auto c = std::make_shared<ClaimsOptions>();
    CLI::App* cl = app.add_subcommand("claims", "The claims ledger: every claim of the paper's results, Table 5, Table 6 and "
                                                "conclusions with its verdict per scenario (STUDY/CLAIMS.md, CLAIMS.json)");
    cl->add_option("--study", c->study, "the study folder (one subfolder per scenario, each with sweep/runs/)")->capture_default_str();
    cl->add_option("--measured", c->measured, "measured cells (Table 4 format)")->capture_default_str();
    cl->add_option("--paper", c->paper, "the paper's Table 5")->capture_default_str();
    cl->add_option("--paper-table6", c->paper6, "the paper's Table 6")->capture_default_str();
    cl->add_flag("--json", c->json, "print the ledger (CLAIMS.json) on stdout");
    cl->callback([c] {
        const json ledger = claims(*c, "soildem claims --study " + c->study);
        if (c->json) {
            print_json(ledger);
            return;
        }
        for (const auto& claim : ledger["claims"]) {
            std::printf("%-9s", claim["id"].get<std::string>().c_str());
            for (const auto& column : claim["verdicts"].items())
                std::printf("  %s: %s", column.key().c_str(), column.value()["verdict"].get<std::string>().c_str());
            std::printf("\n");
        }
    });

    auto r = std::make_shared<ReproduceOptions>();
    CLI::App* rep = app.add_subcommand("reproduce", "Sweep both scenarios (soils/scenarios/; the 17 and the nine of Table 1 not in Table 2) and write their reports, into a fresh study-YYYYmmdd-HHMMSS/ unless --out; ends with a comparison against the committed paper/");
    rep->add_option("--out", r->out, "study folder (one subfolder per scenario); default: a fresh study-YYYYmmdd-HHMMSS; "
                                     "--out paper regenerates the committed study");
    rep->add_flag("--resume", r->resume, "reuse the finished runs in --out (without it every run is made again)");
    rep->add_option("--seeds", r->seeds, "seeds per combination")->capture_default_str();
    rep->add_option("--combos", r->combos, "combinations, as for sweep (a subset makes a partial study)")->capture_default_str();
    rep->add_option("--jobs", r->jobs, "runs at a time")->capture_default_str();
    rep->add_flag("!--no-calibration", r->calibration, "skip the calibration map of scenario B");
    rep->add_flag("--with-sensitivity", r->sensitivity, "also the sensitivity study of scenario B (soildem sensitivity's "
                  "defaults; 400 runs, about 47 min with 2 jobs on the machine of the README) into OUT/sensitivity, read by the claims ledger");
    rep->callback([r] {
        require(r->seeds >= 1 && r->seeds <= 1000, "seeds", r->seeds, "[1, 1000]");
        require(r->jobs >= 1 && r->jobs <= 64, "jobs", r->jobs, "[1, 64]");
        if (r->out.empty()) {
            if (r->resume) throw InvalidParameter("--resume needs --out: the study folder whose runs to reuse");
            r->out = fresh_study_folder();
        }
        const std::string command = "soildem reproduce --out " + r->out + (r->resume ? " --resume" : "") +
                                    (r->combos != "all+table1" ? " --combos " + r->combos : "") + " --seeds " +
                                    std::to_string(r->seeds) + " --jobs " + std::to_string(r->jobs);  // provenance
        std::fprintf(stderr, "reproduce: the study goes to %s/ (%s)\n", r->out.c_str(),
                     r->resume ? "finished runs reused" : "every run made again");
        if (!r->resume) {  // the journals are caches of runs: from nothing means without them (and their records)
            std::filesystem::remove(r->out + "/table3_with_choices/calibration_runs.jsonl");
            std::filesystem::remove(r->out + "/table3_with_choices/calibration.json");
            std::filesystem::remove(r->out + "/sensitivity/made_by.json");
            if (r->sensitivity) std::filesystem::remove(r->out + "/sensitivity/sensitivity_runs.jsonl");
        }
        const auto start = std::chrono::steady_clock::now();
        std::ostringstream cmp;  // which scenario is closer to the paper's Table 5
        cmp << "# The two scenarios against the paper's Table 5\n\nWritten by `soildem reproduce`. Difference = our mean "
               "height-method angle minus the paper's value (or the nearer end of its range), over the 17 combinations.\n\n"
               "| scenario | RMS difference [°] | mean difference [°] | largest [°] | combinations within 3° of the paper |\n"
               "|---|---|---|---|---|\n";
        struct ScenarioSummary {  // what the closing paragraph says, computed
            InteractionSpec pp;  // the scenario's particle-particle values
            double rms = 0, floor_deg = 0, paper_lo = INFINITY, paper_hi = -INFINITY, worst = 0, worst_ours = 0, worst_paper = 0;
            int single_layer = 0, n = 0, worst_columns = 0, worst_seeds = 0;
            std::string worst_id;
        };
        std::map<std::string, ScenarioSummary> summary;
        std::map<std::string, std::vector<CellRecommendation>> recommended;  // per scenario, for the top-level file
        for (const std::string scenario : {"table3_only", "table3_with_choices"}) {
            const std::string config = std::string(SOILDEM_SOURCE_DIR) + "/soils/scenarios/" + scenario + ".json";
            const std::string sweep_dir = r->out + "/" + scenario + "/sweep";
            const auto t0 = std::chrono::steady_clock::now();
            const std::vector<ModelChoice> all = parse_combination_list(r->combos);  // by default the 17, then the nine
            const bool tty = isatty(fileno(stderr));
            const std::vector<SweepRun> plan = plan_sweep(all, r->seeds);
            if (!r->resume) remove_runs_not_in(plan, sweep_dir + "/runs");  // the study is what this call makes
            const SweepOutcome done = run_sweep(load_config(config), plan, sweep_dir, r->resume, r->jobs,
                      [&](const SweepProgress& p) {
                          std::fprintf(stderr, "%s[%s] %zu/%zu runs, %.0f s, ~%.0f s left%s", tty ? "\r" : "", scenario.c_str(),
                                       p.done, p.total, p.elapsed_s, p.eta_s, tty && p.done < p.total ? "" : "\n");
                      });
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (done.ran > 0)  // a call that found everything done keeps the provenance of the call that made the runs
                record_sweep(sweep_dir, command, wall, done.ran, done.skipped);
            ReportOptions o;
            o.sweep = sweep_dir;
            o.out = r->out + "/" + scenario;
            o.scenario = "soils/scenarios/" + scenario + ".json";
            const auto angles =
                report(o, command, wall);
            const auto paper = read_paper_table5(o.paper);
            double ss = 0, sum = 0, worst = 0;
            int n = 0, close = 0;
            ScenarioSummary& sm = summary[scenario];
            const ReposeConfig scenario_config = load_config(config);
            sm.pp = scenario_config.particle_particle;
            sm.floor_deg = height_method_angle_deg(scenario_config.geometry.particle_diameter, scenario_config.geometry.base_diameter);
            for (const auto& c : angles)
                for (const auto& p : paper)
                    if (p.id == c.id) {
                        const double d = p.difference(c.height.mean);
                        ss += d * d, sum += d, ++n, close += std::abs(d) <= 3;
                        if (c.height.mean <= sm.floor_deg + 0.5) {
                            ++sm.single_layer;
                            sm.paper_lo = std::min(sm.paper_lo, p.min_deg);
                            sm.paper_hi = std::max(sm.paper_hi, p.max_deg);
                        }
                        if (std::abs(d) > std::abs(worst)) {
                            worst = d;
                            sm.worst_id = c.id + " " + c.combination;
                            sm.worst_ours = c.height.mean;
                            sm.worst_paper = d > 0 ? p.max_deg : p.min_deg;
                            sm.worst_columns = c.collapsed_not;
                            sm.worst_seeds = static_cast<int>(c.height.n);
                        }
                    }
            recommended[scenario] = recommend(angles, read_measured(o.measured));
            sm.rms = std::sqrt(ss / std::max(n, 1));
            sm.n = n;
            sm.worst = worst;
            char line[256];
            std::snprintf(line, sizeof line, "| [%s](%s/REPORT.md) | %.1f | %+.1f | %+.1f | %d of %d |\n", scenario.c_str(),
                          scenario.c_str(), std::sqrt(ss / std::max(n, 1)), sum / std::max(n, 1), worst, close, n);
            cmp << line;
        }
        {
            const ScenarioSummary& a = summary["table3_only"];
            const ScenarioSummary& b = summary["table3_with_choices"];
            char text[1600];
            std::snprintf(text, sizeof text,
                          "\nScenario A (`table3_only`) takes Table 3's values and nothing else: no rolling "
                          "resistance, and zero strength for the constant and linear cohesion, whose strengths Table 3 does not give, "
                          "so those combinations have no cohesion at all: %d of its %d combinations spread to a single "
                          "layer of spheres (a mean within 0.5° of atan(2d/D) = %.1f°)%s. Scenario B (`table3_with_choices`) adds "
                          "rolling resistance (mu_r = %g) and cohesion strengths (constant f_c = %g, linear k_a = %g; JKR keeps "
                          "w = %g J/m²): its RMS difference from the paper is %.1f° "
                          "against scenario A's %.1f°. Its largest miss is %s, %.1f° against the paper's %.1f°, where %d of its %d "
                          "seeds stood or sagged as a column.\n",
                          a.single_layer, a.n, a.floor_deg,
                          a.single_layer ? (", where the paper reports " + range_text(a.paper_lo, a.paper_hi) + " for them").c_str() : "",
                          b.pp.rolling_friction, b.pp.force_fraction, b.pp.stiffness_fraction, b.pp.work_of_adhesion,
                          b.rms, a.rms, b.worst_id.c_str(), b.worst_ours, b.worst_paper, b.worst_columns, b.worst_seeds);
            cmp << text;
            if (2 * a.single_layer > a.n && b.rms < a.rms)
                cmp << "\nSo Table 3's values alone do not make a pile of spheres stand in this test: the paper's unreported "
                       "settings must include something that does, such as rolling resistance or non-spherical particles (its "
                       "code's usual shape proxies).\n";
        }
        write_file_atomically(r->out + "/SCENARIOS.md", cmp.str());
        write_overall_recommendations(r->out, recommended, summary["table3_only"].rms, summary["table3_with_choices"].rms);
        if (r->calibration) {  // beyond the paper: the cohesion value each combination needs, scenario B
            const std::string scenario = "table3_with_choices";
            const std::string config = std::string(SOILDEM_SOURCE_DIR) + "/soils/scenarios/" + scenario + ".json";
            const std::vector<ModelChoice> all = parse_combination_list(r->combos);
            std::fprintf(stderr, "[calibration] %zu combinations, each on its strength's grid ...\n", all.size());
            const auto t0 = std::chrono::steady_clock::now();
            std::filesystem::create_directories(r->out + "/" + scenario);
            // journalled beside the map, as the sweep keeps its runs: a resumed reproduce makes only what is new
            RunCache journal(r->out + "/" + scenario + "/calibration_runs.jsonl");
            const auto cells = read_measured(kData + "table4_measured.csv");
            const ReposeConfig scenario_b = load_config(config);
            const auto curves = calibration_curves(scenario_b, all, 1, 3, r->jobs, journal);
            const auto confirmed = confirm_calibration(scenario_b, curves, cells, 3, r->jobs, journal);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            write_calibration(r->out + "/" + scenario, curves, cells, "soils/scenarios/" + scenario + ".json", wall,
                              journal.made(), journal.reused(), confirmed);
        }
        if (r->sensitivity) {  // the open choices over their plausible ranges, scenario B (before the ledger reads it)
            std::fprintf(stderr, "[sensitivity] Morris study of the open choices ...\n");
            SensitivityOptions so;
            so.jobs = r->jobs;
            std::filesystem::create_directories(r->out + "/sensitivity");
            RunCache journal(r->out + "/sensitivity/sensitivity_runs.jsonl");
            const SensitivityStudy st = run_sensitivity(load_config(std::string(SOILDEM_SOURCE_DIR) + "/soils/scenarios/table3_with_choices.json"),
                                                        "soils/scenarios/table3_with_choices.json", representative_combinations(), so, journal);
            write_sensitivity(r->out + "/sensitivity", st, read_measured(kData + "table4_measured.csv"),
                              read_paper_table6(kData + "table6_paper_recommendation.csv"));
        }
        ClaimsOptions co;  // the ledger over both scenarios, at the study's top
        co.study = r->out;
        claims(co, "soildem claims --study " + r->out);
        compare_with_committed(r->out);
        std::fprintf(stderr, "reproduce: done in %.0f s\n",
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    });
}

}  // namespace soildem::cli

#endif
