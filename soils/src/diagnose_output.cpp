// The diagnosis's outputs: JSON, Markdown, CSV and the figure (diagnose.hpp).
#include "diagnose.hpp"
#include "text_format.hpp"

#include "repose/output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace soildem {

namespace fs = std::filesystem;

// ---- output ------------------------------------------------------------------------------------------------

namespace {

nlohmann::json next_json(const NextMeasurement& m) {
    using nlohmann::json;
    if (!m.found) return nullptr;
    json predicted = json::object();
    for (std::size_t c = 0; c < m.candidates.size(); ++c) predicted[m.candidates[c]] = m.predicted_deg[c];
    return {{"covariate", m.proposal.covariate}, {"value", m.proposal.value}, {"experiment", m.proposal.experiment},
            {"from", {{"soil", m.proposal.row.soil}, {"moisture_pct", m.proposal.row.moisture_pct}}},
            {"candidates", {m.candidate_a, m.candidate_b}}, {"predicted_difference_deg", m.difference_deg}, {"z", m.z},
            {"decisive", m.decisive}, {"predicted_deg", predicted}};
}

nlohmann::json effects_json(const std::vector<AddedEffect>& effects) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : effects) j.push_back({{"name", e.candidate->name}, {"strength", e.strength}});
    return j;
}

/// The point estimate inside the candidate's plausible range (the interval's place: `plausibility`).
bool plausible(const std::string& candidate, double strength) {
    return plausibility(find_candidate(candidate), strength, NAN, NAN) == Plausibility::inside;
}
/// Every effect the round named inside its plausible range.
bool plausible(const DiagnosisRound& R) {
    const auto named = named_effects(R);
    return std::all_of(named.begin(), named.end(), [](const AddedEffect& e) { return plausible(e.candidate->name, e.strength); });
}
/// "name (strength)" for each effect the round named, joined by " + ".
std::string named_label(const DiagnosisRound& R) {
    std::string s;
    for (const AddedEffect& e : named_effects(R)) s += (s.empty() ? "" : " + ") + e.candidate->name + " (" + fmt("%.3g", e.strength) + ")";
    return s;
}

nlohmann::json pair_json(const PairSearch& P) {
    using nlohmann::json;
    if (P.a.empty()) return nullptr;
    auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
    return {{"pair", {P.a, P.b}},
            {"screen", {{"strengths", {num(P.screen_strength_a), num(P.screen_strength_b)}}, {"rmse_deg", num(P.screen_rmse_deg)},
                        {"bic", num(P.screen_bic)}}},
            {"screen_reference_bic", num(P.screen_reference_bic)},
            {"reference_bic", num(P.reference_bic)},
            {"simulated", P.simulated ? json{{"strengths", {num(P.strength_a), num(P.strength_b)}}, {"rmse_deg", num(P.rmse_deg)},
                                             {"bic", num(P.bic)}, {"passes", P.passes}}
                                      : json(nullptr)},
            {"named", P.named}};
}

constexpr const char* kCensoring =
    "a run that left a column (heap_state sagged_column or standing_column) did not flow, so the model's angle is at "
    "least the one it shows: it scores as max(shown, measured), the least error consistent with it";

}  // namespace

nlohmann::json to_json(const Diagnosis& d) {
    using nlohmann::json;
    const std::vector<Condition>& rows = d.rows;
    auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
    json rounds = json::array();
    for (const auto& R : d.rounds) {
        json scores = json::array();
        for (const auto& s : R.scores) {
            json j{{"name", s.name}};
            if (!s.note.empty()) j["note"] = s.note;
            const Candidate& candidate = find_candidate(s.name);
            if (!s.refusal.empty()) j["refused"] = s.refusal;
            else
                j.update({{"strength", num(s.strength)}, {"rmse_deg", num(s.rmse_deg)}, {"bic", num(s.bic)},
                          {"delta_bic", num(s.delta_bic)}, {"loso_rmse_deg", num(s.loso_rmse_deg)},
                          {"strength_interval", {num(s.strength_low), num(s.strength_high)}},
                          {"expected_separation_from_best", num(s.separation_from_best)},
                          {"plausible_range", {candidate.plausible.low, candidate.plausible.high}},
                          {"plausibility", to_string(plausibility(candidate, s.strength, s.strength_low, s.strength_high))},
                          {"plausible", plausible(s.name, s.strength)},
                          {"grid", s.grid},
                          {"grid_deg", s.grid_deg}});
            scores.push_back(j);
        }
        json trends = json::array();
        for (const auto& t : R.trends)
            trends.push_back({{"covariate", t.covariate}, {"slope_deg_per_unit", t.slope}, {"r2", t.r2}, {"p_value", num(t.p_value)}});
        const json effects = effects_json(R.effects);
        const std::size_t i = R.largest_row;
        rounds.push_back({{"model_in", effects},
                          {"named_effect", R.named_effect},
                          {"indistinguishable", R.indistinguishable},
                          {"strength", num(R.strength)},
                          {"strength_interval", {num(R.strength_low), num(R.strength_high)}},
                          {"plausible", names_an_effect(R) ? json(plausible(R)) : json(nullptr)},
                          {"delta_bic", num(R.delta_bic)},
                          {"gap_before_deg", R.gap_before_deg},
                          {"gap_after_deg", num(R.gap_after_deg)},
                          {"confirmed_delta_bic", num(R.confirmed_delta_bic)},
                          {"not_confirmed", R.not_confirmed},
                          {"verdict", R.verdict},
                          {"largest_disagreement",
                           {{"soil", rows[i].soil}, {"moisture_pct", rows[i].moisture_pct}, {"measured_deg", rows[i].angle_deg},
                            {"simulated_deg", R.before_deg[i]}, {"residual_deg", rows[i].angle_deg - R.before_deg[i]}}},
                          {"residual_trends", trends},
                          {"candidates", scores},
                          {"before_deg", R.before_deg},
                          {"before_sd_deg", R.before_sd_deg},
                          {"before_columns", R.before_columns},
                          {"after_deg", R.after_deg},
                          {"next_measurement", next_json(R.next)},
                          {"pair_search", pair_json(R.pair)},
                          {"joint_refit", R.joint_passes == 0 ? json(nullptr) : json{{"effects", effects_json(R.joint)}, {"passes", R.joint_passes},
                                                                                      {"gap_deg", num(R.gap_joint_deg)}, {"after_deg", R.joint_after_deg}}}});
    }
    const auto& first = d.rounds.front();
    double gap_after = first.gap_before_deg;  // after every named effect (the last confirmed model)
    std::vector<json> named;  // the model at the end: each round's named effect, as the last joint refit left them
    for (const auto& R : d.rounds)
        if (names_an_effect(R)) {
            gap_after = R.joint_passes > 0 ? R.gap_joint_deg : R.gap_after_deg;
            if (R.joint_passes > 0) named = effects_json(R.joint).get<std::vector<json>>();
            else named.push_back({{"name", R.named_effect}, {"strength", R.strength}});
        }
    json excluded = json::array();
    for (const auto& e : d.excluded)
        excluded.push_back({{"soil", e.row.soil}, {"moisture_pct", e.row.moisture_pct}, {"measured_deg", e.row.angle_deg},
                            {"measured_range_deg", {num(e.row.angle_min_deg), num(e.row.angle_max_deg)}}, {"reason", e.reason}});
    return {{"baseline", d.baseline},
            {"named_effect", first.named_effect},
            {"strength", num(first.strength)},
            {"strength_interval", {num(first.strength_low), num(first.strength_high)}},
            {"plausible", rounds.front()["plausible"]},
            {"gap_before_deg", first.gap_before_deg},
            {"indistinguishable", first.indistinguishable},
            {"gap_after_deg", num(names_an_effect(first) ? first.gap_after_deg : first.gap_before_deg)},
            {"delta_bic", num(first.delta_bic)},
            {"largest_disagreement", rounds.front()["largest_disagreement"]},
            {"residual_trends", rounds.front()["residual_trends"]},
            {"candidates", rounds.front()["candidates"]},
            {"effects_named", named},
            {"gap_after_all_deg", gap_after},
            {"rounds", rounds},
            {"wall_time_s", d.wall_time_s},
            {"runs_made", d.runs_made},
            {"runs_reused", d.runs_reused},
            {"excluded_conditions", excluded},
            {"reach_deg", d.reach_deg},
            {"bic_threshold", d.bic_threshold},
            {"confirm_threshold", d.confirm_threshold},
            {"censoring", kCensoring},
            {"baseline_warnings", d.baseline_warnings},
            {"next_measurement", next_json(d.rounds.back().next)}};
}

void write_diagnosis(const std::string& dir, const Diagnosis& d, const std::string& command) {
    fs::create_directories(dir);
    const std::vector<Condition>& rows = d.rows;
    const nlohmann::json j = to_json(d);
    write_file_atomically(dir + "/diagnosis.json", j.dump(1) + "\n");

    // per condition: measured, the baseline, after each named effect
    std::ostringstream csv, md;
    csv << "soil,moisture_pct,measured_deg,measured_min_deg,measured_max_deg,baseline_deg";
    std::vector<const DiagnosisRound*> named;
    const DiagnosisRound* joint = nullptr;  // the last joint refit: the model the diagnosis ends with
    for (const auto& R : d.rounds) {
        if (names_an_effect(R)) named.push_back(&R), csv << ",after_" << R.named_effect << "_deg";
        if (R.joint_passes > 0) joint = &R;
    }
    if (joint) csv << ",after_joint_refit_deg";
    csv << "\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        csv << rows[i].soil << "," << rows[i].moisture_pct << "," << rows[i].angle_deg << "," << rows[i].angle_min_deg << ","
            << rows[i].angle_max_deg << "," << d.rounds.front().before_deg[i];
        for (const auto* R : named) csv << "," << R->after_deg[i];
        if (joint) csv << "," << joint->joint_after_deg[i];
        csv << "\n";
    }
    write_file_atomically(dir + "/diagnosis.csv", csv.str());

    md << "# Diagnosis: what is missing from " << d.baseline << "\n\nProduced by `" << command << "`: " << d.runs_made
       << " runs made, " << d.runs_reused << " reused, wall time " << fmt("%.0f", d.wall_time_s) << " s.\n\n"
       << "Method (soils/src/diagnose.hpp): residual r = φ_measured − φ_simulated; each candidate's strength calibrated by "
          "least squares on a grid of simulations (linear interpolation, GSL Brent); BIC = n ln(SSE/n) + p ln n; an effect is "
          "named when ΔBIC ≤ " << fmt("%g", d.bic_threshold) << " and its leave-one-soil-out (LOSO) RMSE is below the current model's (soils/src/naming_rule.hpp). "
          "Rivals within 2 BIC units whose predictions differ by less than the data's noise (E = n ln(1 + D/n) < 2, "
          "D = Σ((p_a − p_b)/σ)², σ from the seeds' sd and the measured range read as ±2σ) make the verdict ambiguous; between "
          "rivals that predict differently the lower LOSO error decides, among those that pass " << fmt("%g", d.bic_threshold) << " themselves; "
          "and the name stands only if new runs at the fitted strength pass " << fmt("%g", d.confirm_threshold) << " too (the interpolant's "
          "minimum over noisy runs is biased low). Pairs of candidates are screened from the single fits "
          "(each one's change from the model going in, summed; both strengths fitted jointly, no new runs); the best pair, when its BIC "
          "beats the round's best model by " << fmt("%g", -d.bic_threshold) << ", is refitted jointly in simulated runs and named in the "
          "single's place if those runs pass " << fmt("%g", d.confirm_threshold) << " against the named single's runs (else the model going in).\n\n"
       << candidates_table() << "\n";
    md << "## What was scored\n\n" << rows.size() << " of " << rows.size() + d.excluded.size()
       << " measured conditions (the test shows at most " << fmt("%.1f", d.reach_deg) << "°). Censoring: " << kCensoring << ".\n\n";
    if (!d.excluded.empty()) {
        md << "Left out of every score, out of the test's reach:\n\n| soil | moisture [%] | measured [°] | why |\n|---|---|---|---|\n";
        for (const auto& e : d.excluded)
            md << "| " << e.row.soil << " | " << fmt("%g", e.row.moisture_pct) << " | " << fmt("%.1f", e.row.angle_deg) << " | " << e.reason << " |\n";
        md << "\n";
    }
    for (const auto& w : d.baseline_warnings) md << "**Warning:** " << w << ".\n\n";
    for (std::size_t k = 0; k < d.rounds.size(); ++k) {
        const auto& R = d.rounds[k];
        md << "## Round " << k + 1 << "\n\nModel in: " << d.baseline;
        for (const auto& e : R.effects) md << " + " << e.candidate->name << " (" << fmt("%.4g", e.strength) << ")";
        const std::size_t i = R.largest_row;
        md << ". Gap (RMSE over " << rows.size() << " conditions): **" << fmt("%.2f", R.gap_before_deg) << "°**. Largest disagreement: "
           << rows[i].soil << " at " << fmt("%g", rows[i].moisture_pct) << " % moisture, measured " << fmt("%.1f", rows[i].angle_deg)
           << "°, simulated " << fmt("%.1f", R.before_deg[i]) << "°.\n\n| residual against | slope [° per unit] | R² | p |\n|---|---|---|---|\n";
        for (const auto& t : R.trends)
            md << "| " << t.covariate << " | " << fmt("%.3g", t.slope) << " | " << fmt("%.2f", t.r2) << " | "
               << (std::isfinite(t.p_value) ? fmt("%.2g", t.p_value) : "–") << " |\n";
        md << "\n| candidate | strength (95 % interval) | plausible | RMSE [°] | ΔBIC | LOSO RMSE [°] | E vs the lowest BIC |\n"
              "|---|---|---|---|---|---|---|\n";
        for (const auto& s : R.scores) {
            if (!s.refusal.empty()) {
                md << "| " << s.name << " | not tried: " << s.refusal << " | | | | | |\n";
                continue;
            }
            const bool is_named = s.name == R.named_effect;
            const Candidate& c = find_candidate(s.name);
            md << "| " << (is_named ? "**" + s.name + "**" : s.name) << " | " << fmt("%.4g", s.strength) << " ("
               << fmt("%.3g", s.strength_low) << "–" << fmt("%.3g", s.strength_high) << ") " << c.unit << " | "
               << fmt("%g", c.plausible.low) << "–" << fmt("%g", c.plausible.high) << ": "
               << to_string(plausibility(c, s.strength, s.strength_low, s.strength_high)) << " | " << fmt("%.2f", s.rmse_deg) << " | " << fmt("%.1f", s.delta_bic) << " | " << fmt("%.2f", s.loso_rmse_deg)
               << (s.note.empty() ? "" : " (" + s.note + ")") << " | " << fmt("%.1f", s.separation_from_best) << " |\n";
        }
        if (!R.pair.a.empty()) {
            const PairSearch& P = R.pair;
            md << "\nPairs (additive screen from the single fits, no new runs): best " << P.a << " " << fmt("%.3g", P.screen_strength_a)
               << " + " << P.b << " " << fmt("%.3g", P.screen_strength_b) << ", RMSE " << fmt("%.2f", P.screen_rmse_deg) << "°, BIC "
               << fmt("%+.1f", P.screen_bic - P.screen_reference_bic) << " against the round's best model";
            if (P.simulated)
                md << "; simulated joint refit (" << P.passes << " passes): " << fmt("%.3g", P.strength_a) << " + " << fmt("%.3g", P.strength_b)
                   << ", RMSE " << fmt("%.2f", P.rmse_deg) << "°, BIC " << fmt("%+.1f", P.bic - P.reference_bic)
                   << " against it in new runs" << (P.named ? ": named" : ": not named");
            else
                md << ": above " << fmt("%g", d.bic_threshold) << ", not simulated";
            md << ".\n";
        }
        md << "\nVerdict: " << R.verdict << ".\n\n";
        if (R.next.found) {
            md << "Next measurement, predicted for each tied candidate at its strength (" << R.next.proposal.experiment << ", "
               << R.next.proposal.covariate << " = " << fmt("%g", R.next.proposal.value) << "):";
            for (std::size_t c = 0; c < R.next.candidates.size(); ++c)
                md << " " << R.next.candidates[c] << " " << fmt("%.1f", R.next.predicted_deg[c]) << "°" << (c + 1 < R.next.candidates.size() ? "," : ".");
            md << "\n\n";
        }
    }
    md << "## Per condition\n\n| soil | moisture [%] | measured [°] | baseline [°] |";
    for (const auto* R : named) md << " + " << R->named_effect << " [°] |";
    if (joint) md << " joint refit [°] |";
    md << "\n|---|---|---|---|";
    for (std::size_t k = 0; k < named.size() + (joint ? 1 : 0); ++k) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        md << "| " << rows[i].soil << " | " << fmt("%g", rows[i].moisture_pct) << " | " << fmt("%.1f", rows[i].angle_deg) << " ("
           << fmt("%.1f", rows[i].angle_min_deg) << "–" << fmt("%.1f", rows[i].angle_max_deg) << ") | "
           << fmt("%.1f", d.rounds.front().before_deg[i])
           << (d.rounds.front().before_columns[i] > 0 ? " (" + std::to_string(d.rounds.front().before_columns[i]) + " columns)" : "") << " |";
        for (const auto* R : named) md << " " << fmt("%.1f", R->after_deg[i]) << " |";
        if (joint) md << " " << fmt("%.1f", joint->joint_after_deg[i]) << " |";
        md << "\n";
    }
    md << "\n![measured vs simulated](diagnosis.png)\n";
    write_file_atomically(dir + "/diagnosis.md", md.str());

    // figure: measured (with its range) and simulated per condition, before and after
    const std::string dat = dir + "/diagnosis.dat.tmp", png = dir + "/diagnosis.png";
    {
        std::ofstream o(dat);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            o << i << " \"" << rows[i].soil << " " << fmt("%g", rows[i].moisture_pct) << "%\" " << rows[i].angle_deg << " "
              << rows[i].angle_min_deg << " " << rows[i].angle_max_deg << " " << d.rounds.front().before_deg[i];
            for (const auto* R : named) o << " " << R->after_deg[i];
            if (joint) o << " " << joint->joint_after_deg[i];
            o << "\n";
        }
    }
    {
        std::ostringstream s;
        s << "set terminal pngcairo size 1000,520 font 'sans,10'\nset output '" << png << ".tmp'\nset ylabel 'angle of repose [deg]'\n"
          << "set xtics rotate by -40 noenhanced\nset key top left\nset grid ytics\nset xrange [-0.7:" << rows.size() - 0.3 << "]\n"
          << "set title 'measured vs simulated: " << d.baseline << " before and after the named effects' noenhanced\n"
          << "plot '" << dat << "' using 1:3:4:5:xtic(2) with yerrorbars pt 7 lc rgb '#333333' title 'measured (range)', '" << dat
          << "' using 1:6 with linespoints pt 4 lc rgb '#c0392b' title 'baseline'";
        const char* colours[] = {"#1f4e9a", "#2e8b57", "#8e44ad"};
        for (std::size_t k = 0; k < named.size(); ++k)
            s << ", '" << dat << "' using 1:" << 7 + k << " with linespoints pt 6 lc rgb '" << colours[k % 3] << "' title '+ "
              << named_label(*named[k]) << "' noenhanced";
        if (joint) s << ", '" << dat << "' using 1:" << 7 + named.size() << " with linespoints pt 8 lc rgb '#d35400' title 'joint refit'";
        s << "\n";
        draw_with_gnuplot(png, s.str(), {dat});
    }
}

std::string candidates_table() {
    std::ostringstream t;
    t << "| candidate | strength: meaning | unit | range searched | plausible (yardstick; source) |\n|---|---|---|---|---|\n";
    for (const auto& c : candidates())
        t << "| " << c.name << " | " << c.meaning << " | " << c.unit << " | " << fmt("%g", c.grid.front()) << "–" << fmt("%g", c.grid.back())
          << " | " << fmt("%g", c.plausible.low) << "–" << fmt("%g", c.plausible.high) << " (" << c.plausible.yardstick << "; "
          << c.plausible.source << ") |\n";
    return t.str();
}

}  // namespace soildem
