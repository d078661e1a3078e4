// The claims ledger's files: reading a study's scenarios, and CLAIMS.json / CLAIMS.md (soils/src/claims.hpp).
#include "claims.hpp"

#include "sweep.hpp"          // read_sweep
#include "repose/output.hpp"  // write_file_atomically

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace soildem {

using nlohmann::json;

// ---------------------------------------------------------------------------------------------- the files

std::vector<ScenarioRuns> read_study(const std::string& study_dir) {
    namespace fs = std::filesystem;
    std::vector<ScenarioRuns> out;
    if (!fs::is_directory(study_dir)) return out;
    for (const auto& e : fs::directory_iterator(study_dir)) {
        if (!e.is_directory() || !fs::is_directory(e.path() / "sweep" / "runs")) continue;
        auto runs = read_sweep((e.path() / "sweep").string());
        if (runs.empty()) continue;
        const std::string name = e.path().filename().string();
        out.push_back({name, name + "/sweep/runs", collect(runs)});
    }
    std::sort(out.begin(), out.end(), [](const ScenarioRuns& a, const ScenarioRuns& b) { return a.name < b.name; });
    return out;
}

std::optional<SensitivityPoints> read_sensitivity(const std::string& study_dir) {
    const std::filesystem::path file = std::filesystem::path(study_dir) / "sensitivity" / "sensitivity.json";
    std::ifstream in(file);
    if (!in) return std::nullopt;
    const json j = json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.contains("combinations")) return std::nullopt;
    SensitivityPoints out{"sensitivity/sensitivity.json", {}};
    for (const json& c : j["combinations"]) {
        auto& pts = out.points[c["combination"].get<std::string>()];
        const json& a = c["point_angles_deg"];
        const json& st = c["point_states"];
        for (std::size_t k = 0; k < a.size(); ++k)
            pts.emplace_back(a[k].is_number() ? a[k].get<double>() : NAN, st[k] == "heap" && a[k].is_number());
    }
    return out;
}

nlohmann::json claims_json(const std::vector<Claim>& claims, const LedgerInfo& info) {
    json j;
    j["written_by"] = info.written_by;
    j["sources"] = json::object();
    for (const auto& [name, path] : info.sources) j["sources"][name] = path;
    j["scenarios"] = json::array();
    for (const auto& s : info.scenarios) j["scenarios"].push_back({{"name", s.name}, {"runs_dir", s.runs_dir}});
    j["reading_of_85_percent"] = "A = 1 - |phi - phi_meas| / phi_meas >= 0.85 (phi_meas the measured cell's mean); the paper never "
                                 "defines its 85 %, this is soildem's reading";
    j["sensitivity"] = info.sensitivity.empty()
                           ? "not available: the study has no sensitivity/sensitivity.json (soildem sensitivity)"
                           : "Table 6 rows of the studied combinations judged over the plausible ranges (" + info.sensitivity + ")";
    j["claims"] = json::array();
    for (const auto& c : claims) {
        json v = json::object();
        for (const auto& [column, f] : c.columns)
            v[column] = {{"verdict", to_string(f.verdict)}, {"numbers", f.numbers}, {"data", f.data}};
        j["claims"].push_back({{"id", c.id}, {"where", c.where}, {"statement", c.statement}, {"rule", c.rule}, {"verdicts", v}});
    }
    return j;
}

std::string claims_markdown(const std::vector<Claim>& claims, const LedgerInfo& info) {
    std::vector<std::string> names;
    for (const auto& s : info.scenarios) names.push_back(s.name);
    names.push_back(kPaperColumn);
    if (!info.sensitivity.empty()) names.push_back(kBoxColumn);
    auto verdict_in = [](const Claim& c, const std::string& name) -> std::string {
        for (const auto& [column, f] : c.columns)
            if (column == name) return to_string(f.verdict);
        return "–";
    };
    std::ostringstream md;
    md << "# The paper's claims, checked\n\nWritten by `" << info.written_by << "` (soils/src/claims.cpp); do not edit by hand. "
       << "Every claim of the paper's results (section 3), its Table 5 and Table 6 and its conclusions, each with a verdict — "
          "**reproduced**, **contradicted** or **not decidable** from what the paper reports — in each scenario of the study "
          "and, where that says something, against the paper's own tables; the rule beside every verdict, and the numbers "
          "behind it below. Machine-readable: CLAIMS.json.\n\n";
    md << "Read from:";
    for (const auto& s : info.scenarios) md << " `" << s.runs_dir << "/*.json` (" << s.name << ");";
    for (const auto& [name, path] : info.sources) md << " " << name << " `" << path << "`;";
    md << " every combination's run files are listed in CLAIMS.json. What each scenario sets is in SCENARIOS.md (written "
          "beside this file by `soildem reproduce`).\n\n"
       << "**The 85 % reading.** The paper never defines its \"accuracy of 85 %\". soildem reads it as A = 1 − |φ − φ_meas| / "
          "φ_meas ≥ 0.85, φ the height-method angle arctan(2H/D) and φ_meas the measured cell's mean (Table 4): a reading, not "
          "the paper's definition. P beside it is the probability that one more seed lands inside the measured range "
          "(RECOMMENDATIONS.md).\n\n"
       << "**The rules.** A column's angle of a combination is an interval: for a scenario the seeds' mean ± 2 standard errors "
          "(SE = sd/√n), for the paper its printed value or range. FIT: a combination fits a cell — reproduced if A ≥ 0.85 over "
          "the whole interval, contradicted if A < 0.85 over all of it or if a seed stood or sagged as a column (no heap), "
          "otherwise not decidable. TABLE 5: reproduced if the paper's value meets the seeds' mean ± 2 SE, contradicted if it "
          "lies outside the 95 % predictive interval of one more seed (mean ± t₀.₉₇₅,ₙ₋₁ sd √(1 + 1/n)), otherwise not decidable "
          "(it would depend on how many runs the paper averaged, which it does not say). all_of: contradicted if any part is, "
          "reproduced if every part is; any_of: reproduced if any part is, contradicted if every part is; none_of: any_of "
          "negated.\n\n"
       << (info.sensitivity.empty()
               ? "**Sensitivity.** Verdicts over the plausible ranges of the open choices: not available (the study has no "
                 "sensitivity/sensitivity.json; `soildem sensitivity` makes one).\n\n"
               : "**Sensitivity.** The column \"" + std::string(kBoxColumn) + "\" judges a Table 6 row of a combination the "
                 "sensitivity study (`" + info.sensitivity + "`, sensitivity.md) sampled, over the plausible ranges of the "
                 "choices the paper leaves open. BOX: in each cell the row covers, the fraction f of the box's points that are "
                 "heaps with A ≥ 0.85 — reproduced if f ≥ 1/2 (most plausible settings fit), contradicted if f = 0 (none does), "
                 "otherwise not decidable (it depends on the open choices); all_of over the cells.\n\n");
    md << "## Summary\n\n| claim | where | what the paper says |";
    for (const auto& n : names) md << " " << n << " |";
    md << "\n|---|---|---|";
    for (std::size_t k = 0; k < names.size(); ++k) md << "---|";
    md << "\n";
    std::map<std::string, std::map<std::string, int>> counts;
    for (const auto& c : claims) {
        md << "| [" << c.id << "](#" << anchor(c.id) << ") | " << c.where << " | " << c.statement << " |";
        for (const auto& n : names) {
            const std::string v = verdict_in(c, n);
            md << " " << v << " |";
            if (v != "–") ++counts[n][v];
        }
        md << "\n";
    }
    md << "\n";
    for (const auto& n : names)
        md << "- " << n << ": " << counts[n]["reproduced"] << " reproduced, " << counts[n]["contradicted"] << " contradicted, "
           << counts[n]["not decidable"] << " not decidable.\n";
    md << "\n## Each claim: its rule and its numbers\n";
    for (const auto& c : claims) {
        md << "\n### <a id=\"" << anchor(c.id) << "\"></a>" << c.id << " (" << c.where << ")\n\n" << c.statement << "\n\nRule: "
           << c.rule << ".\n\n| column | verdict | the numbers behind it |\n|---|---|---|\n";
        for (const auto& [column, f] : c.columns) md << "| " << column << " | **" << to_string(f.verdict) << "** | " << f.numbers << " |\n";
    }
    return md.str();
}

void write_claims(const std::string& dir, const std::vector<Claim>& claims, const LedgerInfo& info) {
    write_file_atomically(dir + "/CLAIMS.md", claims_markdown(claims, info));
    write_file_atomically(dir + "/CLAIMS.json", claims_json(claims, info).dump(1) + "\n");
}

}  // namespace soildem
