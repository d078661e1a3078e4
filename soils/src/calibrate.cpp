#include "calibrate.hpp"

#include "repose/output.hpp"
#include "reach.hpp"
#include "run_cache.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace soildem {

std::pair<std::string, std::vector<double>> calibration_grid(CohesionId c) {
    const char* strength = info(c).strength;  // the law's strength field and that field's grid
    if (!*strength) return {"", {}};
    return {strength, find_interaction_field(strength)->grid};
}

const char* strength_follower(const std::string& strength) {
    return strength == "bond_tensile_strength" ? "bond_shear_strength" : nullptr;
}

namespace {
double& field(InteractionSpec& s, const std::string& name) { return s.*(find_interaction_field(name)->number); }
}  // namespace

namespace {
/// The run of combination m with its strength field `name` at `value` (the follower kept at the scenario's ratio).
ReposeConfig grid_point(const ReposeConfig& base, CalibrationCurve& c, double value, unsigned long seed) {
    ReposeConfig r = base;
    r.model = c.model;
    r.model.rolling = base.model.rolling;
    r.seed = seed;
    r = resolve_law_values(r);  // the scenario's values for this law, then the grid's value of its strength
    InteractionSpec& pp = r.particle_particle;
    if (const char* follower = strength_follower(c.parameter)) {  // keeps the scenario's ratio to the strength
        c.follower = follower;
        c.follower_ratio = field(pp, follower) / field(pp, c.parameter);
        field(pp, follower) = c.follower_ratio * value;
    }
    field(pp, c.parameter) = value;
    return r;
}
}  // namespace

namespace {
/// One grid point from its seeds' runs: the mean and sd of the heaps and the point's state (calibrate.hpp).
struct GridPoint {
    double angle = 0, sd = NAN;
    std::string state;
    int heaps = 0;
};
GridPoint combine(const std::vector<double>& angles, const std::vector<std::string>& states) {
    GridPoint p;
    const SeedStatistics h = heap_statistics(angles, states);
    p.heaps = static_cast<int>(h.n);
    const bool all = h.n == angles.size();
    p.angle = all ? h.mean : seed_statistics(angles).mean;
    if (all && h.n > 1) p.sd = h.stddev;
    p.state = all ? "heap" : std::find(states.begin(), states.end(), "unstable") != states.end() ? "unstable"
              : h.n > 0                                                                        ? "mixed"
                                                                                               : states.front();
    return p;
}

/// Runs every (curve, value) on the curves' seeds and gives each its point, in the order given.
std::vector<GridPoint> run_points(const ReposeConfig& base, std::vector<CalibrationCurve>& curves,
                                  const std::vector<std::pair<std::size_t, double>>& points, RunCache& cache, int jobs,
                                  const char* label) {
    std::vector<ReposeConfig> runs;  // point by point, seed by seed
    for (const auto& [n, value] : points)
        for (int s = 0; s < curves[n].seeds; ++s) runs.push_back(grid_point(base, curves[n], value, curves[n].first_seed + s));
    std::vector<std::string> states;
    const std::vector<double> angles = simulate(runs, cache, jobs, progress_lines(label), false, &states);
    std::vector<GridPoint> out;
    std::size_t next = 0;
    for (const auto& [n, value] : points) {
        const auto seeds = static_cast<std::size_t>(curves[n].seeds);
        out.push_back(combine({angles.begin() + next, angles.begin() + next + seeds},
                              {states.begin() + next, states.begin() + next + seeds}));
        next += seeds;
    }
    return out;
}

void insert_point(CalibrationCurve& c, std::size_t at, double value, const GridPoint& p) {
    c.values.insert(c.values.begin() + at, value);
    c.angles.insert(c.angles.begin() + at, p.angle);
    c.states.insert(c.states.begin() + at, p.state);
    c.sds.insert(c.sds.begin() + at, p.sd);
    c.heaps.insert(c.heaps.begin() + at, p.heaps);
}
}  // namespace

std::vector<CalibrationCurve> calibration_curves(const ReposeConfig& base, const std::vector<ModelChoice>& models,
                                                 unsigned long first_seed, int seeds, int jobs, RunCache& cache) {
    std::vector<CalibrationCurve> curves;
    std::vector<std::pair<std::size_t, double>> points;  // (curve, value), curve by curve
    for (const ModelChoice& m : models) {
        const auto [name, grid] = calibration_grid(m.cohesion);
        CalibrationCurve c;
        c.id = combination_id(m);
        c.combination = to_string(m);
        c.parameter = name;
        c.model = m;
        c.table1 = paper_id(m).empty() && !c.id.empty();
        c.first_seed = first_seed;
        c.seeds = seeds;
        for (const double value : grid) points.emplace_back(curves.size(), value);
        curves.push_back(c);
    }
    const std::vector<GridPoint> grid = run_points(base, curves, points, cache, jobs, "calibrate:");
    for (std::size_t k = 0; k < points.size(); ++k) {
        CalibrationCurve& c = curves[points[k].first];
        insert_point(c, c.values.size(), points[k].second, grid[k]);
    }
    // where a heap is followed by a column (or a point where some seeds made one), one more point in between
    std::vector<std::pair<std::size_t, double>> extra;  // (curve, value)
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const CalibrationCurve& c = curves[n];
        for (std::size_t k = 1; k < c.values.size(); ++k) {
            if (!c.is_heap(k - 1) || c.is_heap(k) || c.states[k] == "unstable") continue;
            const double lo = c.values[k - 1], hi = c.values[k];
            extra.emplace_back(n, lo > 0 && hi > 4 * lo ? std::sqrt(lo * hi) : 0.5 * (lo + hi));
            break;  // the first jump only
        }
    }
    const std::vector<GridPoint> more = run_points(base, curves, extra, cache, jobs, "calibrate (refining the jumps):");
    for (std::size_t e = 0; e < extra.size(); ++e) {
        CalibrationCurve& c = curves[extra[e].first];
        const auto at = std::upper_bound(c.values.begin(), c.values.end(), extra[e].second) - c.values.begin();
        insert_point(c, static_cast<std::size_t>(at), extra[e].second, more[e]);
        ++c.refined;
    }
    return curves;
}

std::vector<Confirmation> confirm_calibration(const ReposeConfig& base, const std::vector<CalibrationCurve>& curves,
                                              const std::vector<MeasuredCell>& cells, int seeds, int jobs, RunCache& cache) {
    std::vector<Confirmation> out;
    std::vector<ReposeConfig> runs;
    for (const CalibrationCurve& c0 : curves) {
        CalibrationCurve c = c0;
        std::vector<std::size_t> reached;
        for (std::size_t k = 0; k < cells.size(); ++k)
            if (calibrate(c, cells[k].angle_mean_deg).reachable) reached.push_back(k);
        if (reached.empty()) continue;
        Confirmation f;
        f.id = c.id;
        f.cell = reached[reached.size() / 2];
        f.target_deg = cells[f.cell].angle_mean_deg;
        f.value = calibrate(c, f.target_deg).value;
        for (int s = 0; s < seeds; ++s) runs.push_back(grid_point(base, c, f.value, c.first_seed + c.seeds + s));
        out.push_back(f);
    }
    std::vector<std::string> states;
    const std::vector<double> angles = simulate(runs, cache, jobs, progress_lines("calibrate (confirming):"), false, &states);
    for (std::size_t k = 0; k < out.size(); ++k) {
        out[k].angles.assign(angles.begin() + k * seeds, angles.begin() + (k + 1) * seeds);
        out[k].states.assign(states.begin() + k * seeds, states.begin() + (k + 1) * seeds);
    }
    return out;
}

namespace {
struct Interpolant {
    const std::vector<double>* x;
    std::vector<double> y;  // monotone
    double target;
};
double residual(double v, void* p) {
    const auto* f = static_cast<const Interpolant*>(p);
    const auto& x = *f->x;
    std::size_t k = 1;
    while (k + 1 < x.size() && v > x[k]) ++k;
    const double w = (v - x[k - 1]) / (x[k] - x[k - 1]);
    return f->y[k - 1] + w * (f->y[k] - f->y[k - 1]) - f->target;
}
}  // namespace

CalibrationEntry calibrate(const CalibrationCurve& all, double target) {
    CalibrationEntry e;
    CalibrationCurve c;  // the heaps only
    for (std::size_t k = 0; k < all.values.size(); ++k)
        if (all.is_heap(k)) {
            c.values.push_back(all.values[k]);
            c.angles.push_back(all.angles[k]);
            c.sds.push_back(k < all.sds.size() ? all.sds[k] : NAN);
        }
    if (c.values.size() < 2) return e;
    Interpolant f{&c.values, c.angles, target};
    for (std::size_t k = 1; k < f.y.size(); ++k) f.y[k] = std::max(f.y[k], f.y[k - 1]);  // monotone envelope
    if (target < f.y.front() || target > f.y.back()) return e;
    // bracket: the first grid interval whose ends straddle the target
    std::size_t k = 1;
    while (k < f.y.size() && f.y[k] < target) ++k;
    double lo = c.values[k - 1], hi = c.values[std::min(k, f.y.size() - 1)];
    const std::size_t kh = std::min(k, f.y.size() - 1);
    e.slope = c.values[kh] > c.values[k - 1] ? (f.y[kh] - f.y[k - 1]) / (c.values[kh] - c.values[k - 1]) : 0;
    {  // the curve's standard error between its two bracketing points: their pooled sd over sqrt(seeds)
        double ss = 0;
        int n = 0;
        for (const double sd : {c.sds[k - 1], c.sds[kh]})
            if (std::isfinite(sd)) ss += sd * sd, ++n;
        if (n) e.se_deg = std::sqrt(ss / n / all.seeds);
    }
    if (f.y[k - 1] == target) {
        e.reachable = true;
        e.value = lo;
        return e;
    }
    gsl_function fn{&residual, &f};
    gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_set_error_handler_off();
    if (gsl_root_fsolver_set(s, &fn, lo, hi) == GSL_SUCCESS) {
        for (int i = 0; i < 100; ++i) {
            gsl_root_fsolver_iterate(s);
            lo = gsl_root_fsolver_x_lower(s);
            hi = gsl_root_fsolver_x_upper(s);
            if (gsl_root_test_interval(lo, hi, 0, 1e-10) == GSL_SUCCESS) break;
        }
        e.reachable = true;
        e.value = gsl_root_fsolver_root(s);
    }
    gsl_root_fsolver_free(s);
    return e;
}

namespace {
/// "0.0031 ± 0.0008" -> "0.003 ± 0.001": the spread to one significant figure, the value to the same place;
/// without a spread, two significant figures.
std::string with_precision(double v, double spread) {
    char b[64];
    if (!(spread > 0) || !std::isfinite(spread)) {
        std::snprintf(b, sizeof b, "%#.2g", v);  // '#': 2.0 stays "2.0", two figures
        if (b[std::strlen(b) - 1] == '.') b[std::strlen(b) - 1] = 0;  // "12." -> "12"
        return b;
    }
    int place = static_cast<int>(std::floor(std::log10(spread)));  // the spread's leading digit
    if (std::round(spread / std::pow(10.0, place)) >= 10) ++place;  // 0.00099 rounds to 0.001, not 0.0010
    const double unit = std::pow(10.0, place);
    const int decimals = std::max(0, -place);
    std::snprintf(b, sizeof b, "%.*f ± %.*f", decimals, std::round(v / unit) * unit, decimals, std::round(spread / unit) * unit);
    return b;
}

/// figures/calibration.png: one small panel per curve, the heaps' seeds' mean ± sd, the other points as open marks,
/// the test's largest angle (reach_deg: 42.7° for the paper's 60 mm fill) dashed.
void write_calibration_figure(const std::string& dir, const std::vector<CalibrationCurve>& curves) {
    if (curves.empty()) return;
    std::filesystem::create_directories(dir + "/figures");
    const std::string data = dir + "/figures/calibration.dat.tmp";
    std::ostringstream dat, gp;
    for (const auto& c : curves) {
        for (std::size_t k = 0; k < c.values.size(); ++k)  // value, heap angle, sd, other angle
            dat << c.values[k] << " " << (c.is_heap(k) ? c.angles[k] : NAN) << " "
                << (k < c.sds.size() && std::isfinite(c.sds[k]) ? c.sds[k] : 0) << " " << (c.is_heap(k) ? NAN : c.angles[k]) << "\n";
        dat << "\n\n";
    }
    write_file_atomically(data, dat.str());
    const int cols = 6, rows = static_cast<int>((curves.size() + cols - 1) / cols);
    char fmt_cap[16];  // the paper's geometry, which the study's scenarios keep
    std::snprintf(fmt_cap, sizeof fmt_cap, "%.1f", reach_deg(ReposeConfig{}));
    gp << "set terminal pngcairo size 1500," << 230 * rows << " font 'sans,8' noenhanced\nset output '" << dir
       << "/figures/calibration.png.tmp'\nset multiplot layout " << rows << "," << cols
       << " title 'calibration curves: height-method angle [deg] against the cohesion parameter (filled: heaps, mean ± seeds sd; "
          "open: columns or unstable; dashed: the " << fmt_cap << " deg cap)'\nset yrange [0:46]\nset grid\nset key off\nset offsets graph 0.05, graph 0.05, 0, 0\nset samples 2\n";
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const auto [lo, hi] = std::minmax_element(curves[n].values.begin(), curves[n].values.end());
        gp << (*lo > 0 && *hi > 20 * *lo ? "set logscale x\n" : "unset logscale x\n");  // the JKR grids span two decades
        gp << "set title '" << curves[n].id << " " << curves[n].combination << "'\nset xlabel '" << curves[n].parameter << "'\nplot '"
           << data << "' index " << n << " using 1:2:3 with yerrorlines pt 7 lc 1, '' index " << n
           << " using 1:4 with points pt 6 lc 7, " << fmt_cap << " with lines dt 2 lc 0\n";
    }
    gp << "unset multiplot\n";
    draw_with_gnuplot(dir + "/figures/calibration.png", gp.str(), {data});
}

}  // namespace

void write_calibration(const std::string& dir, const std::vector<CalibrationCurve>& curves,
                       const std::vector<MeasuredCell>& cells, const std::string& scenario, double wall_now, std::size_t made,
                       std::size_t reused, const std::vector<Confirmation>& confirmed) {
    std::filesystem::create_directories(dir);
    const double wall = record_made_by(dir + "/calibration.json", wall_now, made, reused).wall_s;
    std::ostringstream md, csv;
    char buf[64];
    int non_monotone = 0, most = 0, fewest = static_cast<int>(cells.size()), many = 0;
    double w_lo = INFINITY, w_hi = -INFINITY;
    const int seeds = curves.empty() ? 1 : curves.front().seeds;
    const unsigned long first = curves.empty() ? 1 : curves.front().first_seed;
    const std::string seeds_text = seeds == 1 ? "seed " + std::to_string(first)
                                              : "seeds " + std::to_string(first) + "–" + std::to_string(first + seeds - 1);
    md << "# Calibration map\n\nScenario `" << scenario << "`, " << seeds_text << " at every grid point, " << curves.size()
       << " combinations; wall time " << static_cast<long>(wall) << " s. For each combination the cohesion parameter "
       << "was run on a grid; the table gives the value whose angle (monotone envelope, interpolated, GSL Brent) equals "
       << "the cell's measured mean, or – when no value in the grid's physical range reaches it. " << (seeds > 1 ? "A point's angle is its seeds' mean (± their sd). " : "")
       << "A grid point marked (column) sagged or stood as a column instead of forming a heap, one marked (k of n heaps) did "
       << "so on the other seeds: it is left out of the curve.";
    bool any_table1 = false;
    for (const auto& c : curves) any_table1 |= c.table1;
    if (any_table1)
        md << " The rows after \"Table 1, not in Table 2\" are the combinations the seed's Table 1 allows beyond its Table 2 "
              "(the paper has no values for them); each varies its law's strength field.";
    std::map<std::string, std::string> followed;  // "follower = r x parameter" -> the ids it applies to
    for (const auto& c : curves)
        if (!c.follower.empty()) {
            std::snprintf(buf, sizeof buf, "%g", c.follower_ratio);
            std::string& ids = followed[c.follower + " = " + buf + " × " + c.parameter];
            ids += (ids.empty() ? "" : ", ") + c.id;
        }
    for (const auto& [rule, ids] : followed)
        md << " " << ids << ": " << rule << " at every grid point (the scenario's ratio; varied alone, the strength would "
           << "not matter once the bonds broke at the scenario's other strength).";
    md << "\n\n## The curves (height-method angle, deg)\n\n| id | parameter | values → angles |\n|---|---|---|\n";
    int beyond_scatter = 0;  // drops larger than twice their standard error
    // the nine after the 17, under a row of their own
    auto label_row = [&](std::size_t k, int columns) {
        if (curves[k].table1 && (k == 0 || !curves[k - 1].table1)) {
            md << "| *Table 1, not in Table 2* |";
            for (int i = 1; i < columns; ++i) md << " |";
            md << "\n";
        }
    };
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const auto& c = curves[n];
        label_row(n, 3);
        md << "| " << c.id << " | " << c.parameter << " | ";
        std::size_t highest = c.values.size();  // the highest heap so far: a heap below it breaks monotony
        const auto sd = [&](std::size_t k) { return k < c.sds.size() ? c.sds[k] : NAN; };
        for (std::size_t k = 0; k < c.values.size(); ++k) {
            static const std::string unknown;  // a curve made by hand may have no states (then every point is a heap)
            const std::string& st = k < c.states.size() ? c.states[k] : unknown;
            std::string mark = c.is_heap(k) ? "" : st == "unstable" ? " (unstable)" : st.empty() ? " (state unknown)" : " (column)";
            if (st == "mixed") mark = " (" + std::to_string(c.heaps[k]) + " of " + std::to_string(c.seeds) + " heaps)";
            const bool drop = c.is_heap(k) && highest < c.values.size() && c.angles[k] < c.angles[highest];
            if (drop && std::isfinite(sd(k)) && std::isfinite(sd(highest)))
                beyond_scatter += c.angles[highest] - c.angles[k] > 2 * std::sqrt((sd(k) * sd(k) + sd(highest) * sd(highest)) / c.seeds);
            if (c.is_heap(k) && (highest == c.values.size() || c.angles[k] > c.angles[highest])) highest = k;
            non_monotone += drop;
            std::snprintf(buf, sizeof buf, "%g → %.1f", c.values[k], c.angles[k]);
            md << (k ? "; " : "") << buf;
            if (c.is_heap(k) && std::isfinite(sd(k))) {
                std::snprintf(buf, sizeof buf, " ± %.1f", sd(k));
                md << buf;
            }
            md << mark << (drop ? " ↓" : "");
        }
        md << " |\n";
    }
    int refined = 0;
    for (const auto& c : curves) refined += c.refined;
    if (refined)
        md << "\n" << refined << " curves got one more point, between their last heap and first column (the midpoint, geometric "
              "across more than a factor 4), to locate the jump to half its grid interval.\n";
    if (seeds > 1)
        md << "\n↓: a heap below an earlier heap of its curve (" << non_monotone << " points; " << beyond_scatter << " of them by more "
           << "than twice the difference's standard error, √((s₁² + s₂²)/" << seeds << ")): the curve is not monotone there; the "
           << "monotone envelope the calibration uses reads the others as the seeds' scatter.\n";
    else
        md << "\n↓: a heap below an earlier heap of its curve (" << non_monotone << " points): the curve is not monotone there; "
           << "one seed per point, so a drop may be the seeds' scatter, and the monotone envelope the calibration uses is an "
           << "assumption, not a measurement.\n";
    md << "\n## Value matching each measured cell\n\n"
       << (seeds > 1 ? "v ± δ: δ = se / slope, se = s / √" + std::to_string(seeds) + " the curve's standard error (s the pooled "
                         "seeds' sd of the two grid points around the value) and the slope the curve's where it meets the cell's mean. "
                         "Each value is printed to δ's first digit, and (flat) marks a value on a flat stretch of the envelope.\n\n"
                     : std::string("Values to two significant figures (one seed per point: no standard error).\n\n"))
       << "| id |";
    for (const auto& cell : cells) md << " " << cell.soil << " " << cell.moisture_band << " |";
    md << " cells reached |\n|---|";
    for (std::size_t k = 0; k <= cells.size(); ++k) md << "---|";
    md << "\n";
    csv << "id,combination,parameter,soil,moisture_band,reachable,value,value_se\n";
    for (std::size_t n = 0; n < curves.size(); ++n) {
        const auto& c = curves[n];
        label_row(n, static_cast<int>(cells.size()) + 2);
        md << "| " << c.id << " |";
        int reached = 0;
        for (const auto& cell : cells) {
            const CalibrationEntry e = calibrate(c, cell.angle_mean_deg);
            const double se = e.se_deg;
            const double delta = std::isfinite(se) && e.slope > 0 ? se / e.slope : std::isfinite(se) ? INFINITY : NAN;
            md << " " << (!e.reachable ? std::string("–") : std::isinf(delta) ? with_precision(e.value, NAN) + " (flat)"
                                                                             : with_precision(e.value, delta)) << " |";
            reached += e.reachable;
            if (e.reachable && c.combination.find("-JKR") != std::string::npos) {  // JKR's own w (EEPA reads it too)
                w_lo = std::min(w_lo, e.value);
                w_hi = std::max(w_hi, e.value);
            }
            csv << c.id << "," << c.combination << "," << c.parameter << "," << cell.soil << "," << cell.moisture_band << ","
                << e.reachable << "," << (e.reachable ? e.value : NAN) << "," << (e.reachable ? delta : NAN) << "\n";
        }
        md << " " << reached << " / " << cells.size() << " |\n";
        most = std::max(most, reached);
        fewest = std::min(fewest, reached);
        many += reached + 2 >= static_cast<int>(cells.size());
    }
    int confirmed_in = 0, confirmed_near = 0, confirmed_n = 0;
    if (!confirmed.empty()) {
        md << "\n## The calibrated values, run again\n\nFor each combination that reaches a cell: its value for the middle one "
              "of the cells it reaches, run on " << confirmed.front().angles.size() << " fresh seeds (from " << first + seeds
           << "; the map's points are " << seeds_text << "). Near: the seeds' mean within 2 standard errors (sd/√n) of the cell's mean.\n\n"
              "| id | cell | value | cell's mean (range) [°] | fresh seeds, mean ± sd [°] | heaps | mean inside the range | near |\n"
              "|---|---|---|---|---|---|---|---|\n";
        for (const Confirmation& f : confirmed) {
            const SeedStatistics s = heap_statistics(f.angles, f.states);
            const MeasuredCell& cell = cells[f.cell];
            const bool all_heaps = s.n == f.angles.size() && s.n > 0;
            const bool inside = all_heaps && s.mean >= cell.angle_min_deg && s.mean <= cell.angle_max_deg;
            const bool near = all_heaps && s.n > 1 && std::fabs(s.mean - f.target_deg) <= 2 * s.stddev / std::sqrt(static_cast<double>(s.n));
            ++confirmed_n;
            confirmed_in += inside;
            confirmed_near += near;
            std::snprintf(buf, sizeof buf, "%.1f (%.1f–%.1f)", f.target_deg, cell.angle_min_deg, cell.angle_max_deg);
            md << "| " << f.id << " | " << cell.soil << " " << cell.moisture_band << " | " << with_precision(f.value, NAN) << " | " << buf
               << " | ";
            std::snprintf(buf, sizeof buf, "%.1f ± %.1f", s.mean, s.stddev);
            md << (s.n == 0 ? std::string("–") : std::string(buf)) << " | " << s.n << " / " << f.angles.size() << " | "
               << (inside ? "yes" : "no") << " | " << (near ? "yes" : "no") << " |\n";
        }
    }
    md << "\n## What the map says\n\n- Tuning its one cohesion parameter, each combination reaches " << fewest << "–" << most
       << " of the " << cells.size() << " measured cells, " << many << " of the " << curves.size() << " at least "
       << cells.size() - 2 << (2 * many > static_cast<int>(curves.size())
                                  ? ": agreement with a soil after calibration says little about a contact model.\n"
                                  : ".\n");
    if (confirmed_n)
        md << "- Run again on fresh seeds at its calibrated value, a combination's mean angle lands inside the cell's measured "
              "range in " << confirmed_in << " of " << confirmed_n << " cases, within two standard errors of the cell's mean in "
           << confirmed_near << ": read a calibrated value with its ± and this check, not as a point.\n";
    bool jkr_columns = true;  // every JKR curve's point at Table 3's w is a column
    for (const auto& c : curves)
        for (std::size_t k = 0; k < c.values.size(); ++k)
            if (c.combination.find("-JKR") != std::string::npos && c.values[k] == kTable3SurfaceEnergy)
                jkr_columns = jkr_columns && !c.is_heap(k);
    if (w_lo <= w_hi)
        md << "- The JKR combinations meet the cells they reach at w = " << with_precision(w_lo, NAN) << "–" << with_precision(w_hi, NAN)
           << " J/m², " << with_precision(kTable3SurfaceEnergy / w_hi, NAN) << "–" << with_precision(kTable3SurfaceEnergy / w_lo, NAN)
           << " times below Table 3's " << kTable3SurfaceEnergy << " J/m²"
           << (jkr_columns ? ", at which every JKR curve's fill stood or sagged as a column.\n" : ".\n");
    md << "\n![the curves](figures/calibration.png)\n\nThe curves, point by point: calibration_points.csv.\n";
    write_calibration_figure(dir, curves);
    write_file_atomically(dir + "/calibration.md", md.str());
    write_file_atomically(dir + "/calibration.csv", csv.str());
    std::ostringstream points;
    points << "id,combination,parameter,value,seeds,heaps,state,angle_mean_deg,angle_sd_deg\n";
    for (const auto& c : curves)
        for (std::size_t k = 0; k < c.values.size(); ++k)
            points << c.id << "," << c.combination << "," << c.parameter << "," << c.values[k] << "," << c.seeds << ","
                   << (k < c.heaps.size() ? c.heaps[k] : c.seeds) << "," << (k < c.states.size() ? c.states[k] : "heap") << ","
                   << c.angles[k] << "," << (k < c.sds.size() ? c.sds[k] : NAN) << "\n";
    write_file_atomically(dir + "/calibration_points.csv", points.str());
}

nlohmann::json calibration_json(const std::vector<CalibrationCurve>& curves, const std::vector<MeasuredCell>& cells) {
    nlohmann::json out = nlohmann::json::array();
    const auto finite = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    for (const auto& c : curves) {
        nlohmann::json j{{"id", c.id}, {"combination", c.combination}, {"parameter", c.parameter}, {"seeds", c.seeds},
                         {"first_seed", c.first_seed}, {"values", c.values}, {"states", c.states}, {"heaps", c.heaps}};
        j["angle_mean_deg"] = nlohmann::json::array();
        j["angle_sd_deg"] = nlohmann::json::array();
        for (std::size_t k = 0; k < c.values.size(); ++k) {
            j["angle_mean_deg"].push_back(finite(c.angles[k]));
            j["angle_sd_deg"].push_back(finite(k < c.sds.size() ? c.sds[k] : NAN));
        }
        for (const auto& cell : cells) {
            const CalibrationEntry e = calibrate(c, cell.angle_mean_deg);
            j["cells"].push_back({{"soil", cell.soil}, {"moisture_band", cell.moisture_band}, {"target_deg", cell.angle_mean_deg},
                                  {"reachable", e.reachable}, {"value", e.reachable ? finite(e.value) : nlohmann::json(nullptr)},
                                  {"slope_deg_per_unit", finite(e.slope)}, {"curve_se_deg", finite(e.se_deg)}});
        }
        out.push_back(j);
    }
    return out;
}

}  // namespace soildem
