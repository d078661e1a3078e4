// The sensitivity study's files: sensitivity.md (what moves the angle, the noise floor, the time step's check,
// and which of the paper's picks survive over the plausible ranges), sensitivity.csv, sensitivity.json and
// figures/sensitivity.png. Every sentence is computed from the numbers written beside it.
#include "sensitivity.hpp"

#include "repose/output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace soildem {

namespace {
std::string num(double v, const char* fmt = "%.2f") {
    if (!std::isfinite(v)) return "–";
    char b[48];
    std::snprintf(b, sizeof b, fmt, v);
    return b;
}
nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

/// Fraction of the design's points whose heap angle lies in the cell's measured range (columns and unstable
/// runs never do: a column is not an angle of repose).
double box_hit_rate(const CombinationSensitivity& c, const MeasuredCell& cell) {
    std::size_t in = 0;
    for (std::size_t k = 0; k < c.angles.size(); ++k)
        in += c.is_heap(k) && c.angles[k] >= cell.angle_min_deg && c.angles[k] <= cell.angle_max_deg;
    return static_cast<double>(in) / static_cast<double>(c.angles.size());
}

/// Heaps no higher than one layer of spheres (the fill spread out flat): the height method's floor.
std::size_t at_floor(const CombinationSensitivity& c, double floor_deg) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < c.angles.size(); ++k) n += c.is_heap(k) && c.angles[k] <= floor_deg + 0.05;
    return n;
}

std::pair<double, double> heap_range(const CombinationSensitivity& c) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < c.angles.size(); ++k)
        if (c.is_heap(k)) {
            lo = std::min(lo, c.angles[k]);
            hi = std::max(hi, c.angles[k]);
        }
    return {lo, hi};
}

/// Every seed with an angle, heap or column: the time step's check compares the test's output as it is.
SeedStatistics all_seeds(const std::vector<double>& a) {
    std::vector<double> h;
    for (double x : a)
        if (std::isfinite(x)) h.push_back(x);
    return seed_statistics(h);
}
double shift_sd(const SeedStatistics& b, const SeedStatistics& f) {
    return std::sqrt(b.stddev * b.stddev / std::max<double>(1, b.n) + f.stddev * f.stddev / std::max<double>(1, f.n));
}

/// A pick at a cell against the best other studied combination: "best" (strictly highest fraction), "tied",
/// or "no"; and whether the lead is beyond 2 binomial standard errors of the difference (told apart).
struct Standing {
    const char* rank;
    bool told_apart;
};
Standing standing(double own, std::size_t n_own, double best_other, std::size_t n_other) {
    // each fraction shrunk by half a point towards 1/2 (Agresti-Caffo), so 0 of n and n of n still have a spread
    const auto shrunk = [](double f, std::size_t n) { return (f * n + 0.5) / (n + 1.0); };
    const double p = shrunk(own, n_own), q = shrunk(best_other, n_other);
    const double se = std::sqrt(p * (1 - p) / (n_own + 1.0) + q * (1 - q) / (n_other + 1.0));
    const char* rank = own == 0 && best_other == 0 ? "none reaches it" : own > best_other ? "best" : own == best_other ? "tied" : "no";
    return {rank, own - best_other > 2 * se};
}
}  // namespace

nlohmann::json to_json(const SensitivityStudy& st) {
    nlohmann::json j;
    j["scenario"] = st.scenario;
    j["trajectories"] = st.options.trajectories;
    j["levels"] = st.options.levels;
    j["seeds"] = st.options.seeds;
    j["design_seed"] = st.options.design_seed;
    j["runs"] = st.runs;
    j["made_now"] = st.made;
    j["single_layer_deg"] = st.floor_deg;
    j["made_by"] = {{"wall_time_s", st.made_by.wall_s}, {"runs_made", st.made_by.runs}};
    j["combinations"] = nlohmann::json::array();
    for (const CombinationSensitivity& c : st.combinations) {
        nlohmann::json cj{{"id", c.id}, {"combination", c.combination}};
        cj["seed_sd_deg"] = number_or_null(c.seed_sd);
        cj["seed_sd_pooled"] = c.seed_sd_pooled;
        cj["noise_mu_star"] = c.noise.mu_star;
        cj["noise_upper95"] = c.noise.upper95;
        cj["column_fraction"] = c.column_fraction;
        cj["single_layer_heaps"] = at_floor(c, st.floor_deg);
        cj["particle_steps"] = number_or_null(c.cost.particle_steps);
        cj["wall_s"] = number_or_null(c.cost.wall_s);
        const SeedStatistics b = all_seeds(c.base), f = all_seeds(c.fine);
        cj["base_angles_deg"] = c.base;
        cj["base_states"] = c.base_states;
        cj["half_dt_angles_deg"] = c.fine;
        cj["half_dt_states"] = c.fine_states;
        cj["half_dt_shift_deg"] = number_or_null(f.mean - b.mean);
        cj["half_dt_shift_sd_deg"] = number_or_null(shift_sd(b, f));
        cj["point_angles_deg"] = c.angles;
        cj["point_states"] = c.states;
        cj["factors"] = nlohmann::json::array();
        for (std::size_t i = 0; i < c.factors.size(); ++i) {
            const OpenChoice& f = c.factors[i];
            nlohmann::json fj{{"name", f.name}, {"what", f.what}, {"unit", f.unit}, {"low", f.lo}, {"high", f.hi},
                              {"scale", f.log_scale ? "log" : "linear"}, {"source", f.source}};
            const MorrisIndex& m = c.indices[i];
            fj["mu_deg"] = number_or_null(m.mu);
            fj["mu_star_deg"] = number_or_null(m.mu_star);
            fj["mu_star_se_deg"] = number_or_null(m.mu_star_se);
            fj["sigma_deg"] = number_or_null(m.sigma);
            fj["steps"] = m.steps;
            fj["steps_with_a_column"] = m.skipped;
            fj["noise_mu_star_deg"] = c.factor_noise[i].mu_star;
            fj["noise_upper95_deg"] = c.factor_noise[i].upper95;
            fj["above_noise"] = std::isfinite(m.mu_star) && m.mu_star > c.factor_noise[i].upper95;
            cj["factors"].push_back(fj);
        }
        j["combinations"].push_back(cj);
    }
    return j;
}

void write_sensitivity(const std::string& dir, const SensitivityStudy& st, const std::vector<MeasuredCell>& cells,
                       const std::vector<PaperRecommendation>& table6) {
    namespace fs = std::filesystem;
    fs::create_directories(fs::path(dir) / "figures");
    const SensitivityOptions& o = st.options;
    RunCost total;
    for (const auto& c : st.combinations) total += c.cost;
    const double steps = std::isfinite(total.particle_steps) ? total.particle_steps : 0;
    const double wall = std::isfinite(total.wall_s) ? total.wall_s : 0;
    std::ostringstream md, csv;
    md << "# Sensitivity of the angle to the choices the paper leaves open\n\n"
       << "Scenario `" << st.scenario << "`; Morris elementary effects (soils/src/morris.hpp), " << o.trajectories
       << " trajectories on " << o.levels << " levels (step Δ = " << num(st.combinations.empty() ? 0 : st.combinations[0].design.delta, "%.3f")
       << " of each range), one seed per trajectory; the scenario's values at " << o.seeds << " seeds for the noise floor, and the "
       << "same seeds at half the time step. " << st.runs << " full-scale runs, " << num(steps, "%.3g") << " particle-steps, "
       << num(wall / 60, "%.0f") << " min of single-thread run time summed over the runs; the calls that made them took "
       << num(st.made_by.wall_s / 60, "%.0f") << " min of wall time for " << st.made_by.runs << " runs (made_by.json; "
       << "several jobs at once, on the machine that made the journal).\n\n"
       << "μ* is the mean |elementary effect|: the angle's change [°] as the choice goes across its whole plausible range, "
       << "other choices anywhere in theirs. σ large against μ* means the effect depends on the other choices (interactions "
       << "or a curve). A heap that stood or sagged as a column has no angle of repose: its steps are left out (counted), and "
       << "the fraction of the box's points that made a column is given apart. A choice is **above noise** when μ* exceeds "
       << "the 95 % upper limit of what the seeds' scatter alone gives (two independent runs of sd s differ by N(0, 2s²), "
       << "so noise gives μ* = 2s/(Δ√π)), at the number of steps that choice's μ* averages. The two ends of a step share their "
       << "trajectory's seed; a collapsing heap is chaotic, so any change of a parameter is a fresh draw (no run of the study "
       << "stayed bit-identical across a change of its inputs), and the ends are taken as independent — were they correlated, "
       << "the floor would be an upper bound. s comes from the scenario's " << o.seeds << " seeds and is itself uncertain by "
       << "about a third: a choice within that of its limit is not told apart from noise.\n\n"
       << "The ranges and their sources: soils/data/OPEN_CHOICE_RANGES.md.\n\n";
    csv << "id,combination,factor,low,high,scale,mu_deg,mu_star_deg,mu_star_se_deg,sigma_deg,steps,steps_with_a_column,"
           "noise_mu_star_deg,noise_upper95_deg,above_noise\n";
    for (const CombinationSensitivity& c : st.combinations) {
        const SeedStatistics b = heap_statistics(c.base, c.base_states), ball = all_seeds(c.base), f = all_seeds(c.fine);
        const auto [lo, hi] = heap_range(c);
        md << "## " << c.id << " " << c.combination << "\n\n"
           << "Scenario values: " << (b.n ? num(b.mean) + " ± " + num(b.stddev) + "° over " + std::to_string(b.n) + " seeds (heaps)"
                                          : "no heap in " + std::to_string(c.base.size()) + " seeds (columns)")
           << "; noise floor μ* " << num(c.noise.mu_star) << "°, 95 % limit " << num(c.noise.upper95)
           << "° at the median number of steps (each choice's own limit in the table)"
           << (c.seed_sd_pooled ? " (from the seeds' sd pooled over the other combinations, " + num(c.seed_sd) + "°: its own seeds made no heaps)" : "")
           << ". Over the box: "
           << num(100 * c.column_fraction, "%.0f") << " % of the " << c.angles.size() << " points made a column";
        if (std::isfinite(lo)) md << ", the heaps' angles span " << num(lo, "%.1f") << "–" << num(hi, "%.1f") << "°";
        if (const std::size_t flat = at_floor(c, st.floor_deg))
            md << ", and " << flat << (flat == 1 ? " heap" : " heaps") << " spread to a single layer (" << num(st.floor_deg, "%.1f")
               << "°, the height method's floor, where an effect that flattens further cannot show)";
        md << ". Half the time step (every seed, columns included): " << num(ball.mean) << " ± " << num(ball.stddev) << "° → "
           << num(f.mean) << " ± " << num(f.stddev) << "°, a shift of " << num(f.mean - ball.mean, "%+.2f") << "° against its sd "
           << num(shift_sd(ball, f)) << "°. Cost: " << num(c.cost.particle_steps, "%.3g") << " particle-steps, " << num(c.cost.wall_s / 60, "%.1f") << " min.\n\n"
           << "| choice | plausible range | μ* ± se [°] | μ [°] | σ [°] | steps (with a column) | noise limit [°] | above noise |\n"
           << "|---|---|---|---|---|---|---|---|\n";
        for (std::size_t i = 0; i < c.factors.size(); ++i) {
            const OpenChoice& fc = c.factors[i];
            const MorrisIndex& m = c.indices[i];
            const NoiseFloor& nf = c.factor_noise[i];
            const bool above = std::isfinite(m.mu_star) && m.mu_star > nf.upper95;
            md << "| " << fc.name << " | " << num(fc.lo, "%g") << "–" << num(fc.hi, "%g") << (*fc.unit ? std::string(" ") + fc.unit : "")
               << (fc.log_scale ? " (log)" : "") << " | " << num(m.mu_star) << " ± " << num(m.mu_star_se) << " | " << num(m.mu, "%+.2f")
               << " | " << num(m.sigma) << " | " << m.steps << " (" << m.skipped << ") | " << num(nf.upper95) << " | "
               << (above ? "**yes**" : "no") << " |\n";
            csv << c.id << "," << c.combination << "," << fc.name << "," << fc.lo << "," << fc.hi << "," << (fc.log_scale ? "log" : "linear")
                << "," << m.mu << "," << m.mu_star << "," << m.mu_star_se << "," << m.sigma << "," << m.steps << "," << m.skipped << ","
                << nf.mu_star << "," << nf.upper95 << "," << above << "\n";
        }
        md << "\n";
    }
    // the paper's picks among the studied combinations, over the plausible box
    md << "## Which of the paper's picks survive over the plausible ranges\n\n"
       << "For each Table 6 row naming a studied combination and each measured cell it covers: the fraction of the box's "
       << "design points (a " << o.levels << "-level grid sample of the plausible ranges, not a uniform one) whose heap angle lies in "
       << "the cell's measured range, for every studied combination. The pick's standing: best (the highest fraction of the "
       << "studied combinations), tied (shares it), no (another is higher), none reaches it (every fraction 0).\n\n"
       << "| paper's pick | cell | measured [°] |";
    for (const auto& c : st.combinations) md << " " << c.id << " |";
    md << " the pick's standing | told apart (> 2 se) |\n|---|---|---|";
    for (std::size_t k = 0; k <= st.combinations.size() + 1; ++k) md << "---|";
    md << "\n";
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < st.combinations.size(); ++k) index[st.combinations[k].combination] = k;
    int rows = 0, survived = 0, told = 0, nobody = 0;
    for (const PaperRecommendation& r : table6) {
        const auto it = index.find(r.combination);
        if (it == index.end()) continue;
        for (const MeasuredCell& cell : cells) {
            if (!r.covers(cell)) continue;
            const double own = box_hit_rate(st.combinations[it->second], cell);
            double best_other = 0;
            std::size_t n_other = 1;
            md << "| " << st.combinations[it->second].id << " | " << cell.soil << " " << cell.moisture_band << " | "
               << num(cell.angle_min_deg, "%.1f") << "–" << num(cell.angle_max_deg, "%.1f") << " |";
            for (std::size_t k = 0; k < st.combinations.size(); ++k) {
                const double p = box_hit_rate(st.combinations[k], cell);
                if (k != it->second && p >= best_other) {
                    best_other = p;
                    n_other = st.combinations[k].angles.size();
                }
                md << " " << num(p) << " |";
            }
            const Standing sd = standing(own, st.combinations[it->second].angles.size(), best_other, n_other);
            md << " " << sd.rank << " | " << (sd.told_apart ? "yes" : "no") << " |\n";
            const std::string rank = sd.rank;
            nobody += rank == "none reaches it";
            ++rows;
            survived += rank == "best" || rank == "tied";
            told += sd.told_apart;
        }
    }
    md << "\nThe paper's pick has the highest fraction, or shares it, in " << survived << " of " << rows << " (pick, cell) pairs ("
       << nobody << " reached by no studied combination anywhere in the box), and leads the best other studied combination by "
       << "more than two standard errors of the difference in " << told << " of them (binomial, each fraction shrunk by half a "
       << "point; the points of one trajectory share a seed and all but one coordinate, so they are not independent and this "
       << "standard error is a lower bound).\n\n"
       << "Cells the studied combinations reach anywhere in the box (a fraction above 0):\n\n";
    for (const auto& c : st.combinations) {
        int reached = 0;
        for (const MeasuredCell& cell : cells) reached += box_hit_rate(c, cell) > 0;
        md << "- " << c.id << " " << c.combination << ": " << reached << " of " << cells.size() << " cells\n";
    }
    // the figure: mu* per choice, one colour per combination, the noise limit as a dash
    const std::string data = (fs::path(dir) / "figures" / "sensitivity.dat.tmp").string();
    // one column per choice; the cohesion strengths (each law's own field) share one
    const auto group = [](const OpenChoice& f) {
        return std::string(f.source) == "cohesion strength" ? std::string("cohesion strength") : std::string(f.name);
    };
    std::vector<std::string> names;
    for (const auto& c : st.combinations)
        for (const auto& fc : c.factors)
            if (std::find(names.begin(), names.end(), group(fc)) == names.end()) names.emplace_back(group(fc));
    std::ostringstream dat, gp;
    const double width = 0.8 / std::max<std::size_t>(1, st.combinations.size());
    for (std::size_t n = 0; n < st.combinations.size(); ++n) {
        const auto& c = st.combinations[n];
        for (std::size_t i = 0; i < c.factors.size(); ++i) {
            const double x = static_cast<double>(std::find(names.begin(), names.end(), group(c.factors[i])) - names.begin()) - 0.4 + width * (n + 0.5);
            dat << x << " " << (std::isfinite(c.indices[i].mu_star) ? c.indices[i].mu_star : 0) << " "
                << (std::isfinite(c.indices[i].mu_star_se) ? 2 * c.indices[i].mu_star_se : 0) << " " << c.factor_noise[i].upper95 << "\n";
        }
        dat << "\n\n";
    }
    write_file_atomically(data, dat.str());
    gp << "set terminal pngcairo size 1100,520 font 'sans,10' noenhanced\nset output '" << dir << "/figures/sensitivity.png.tmp'\n"
       << "set title 'Morris mu* of the angle over the plausible ranges (bars: 2 se; dashes: noise 95 % limit)'\n"
       << "set ylabel 'mu* [deg per range]'\nset grid ytics\nset key outside right\nset xrange [-0.6:" << names.size() - 0.4 << "]\nset yrange [0:*]\nset xtics (";
    for (std::size_t i = 0; i < names.size(); ++i) gp << (i ? ", " : "") << "'" << names[i] << "' " << i;
    gp << ")\nplot ";
    for (std::size_t n = 0; n < st.combinations.size(); ++n)
        gp << (n ? ", " : "") << "'" << data << "' index " << n << " using 1:2:3 with yerrorbars lw 2 pt 7 lc " << n + 1 << " title '"
           << st.combinations[n].id << "', '' index " << n << " using 1:4:(" << width / 2 << ") with xerrorbars pt 0 lc " << n + 1
           << " dt 2 notitle";
    gp << "\n";
    draw_with_gnuplot(dir + "/figures/sensitivity.png", gp.str(), {data});
    write_file_atomically(dir + "/sensitivity.md", md.str());
    write_file_atomically(dir + "/sensitivity.csv", csv.str());
    write_file_atomically(dir + "/sensitivity.json", to_json(st).dump(1) + "\n");
}

}  // namespace soildem
