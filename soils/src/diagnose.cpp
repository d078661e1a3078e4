#include "diagnose.hpp"
#include "text_format.hpp"

#include "naming_rule.hpp"
#include "repose/output.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

namespace soildem {

namespace fs = std::filesystem;

ReposeConfig config_for(const ReposeConfig& baseline, const Condition& row, const std::vector<AddedEffect>& effects,
                        unsigned long seed) {
    ReposeConfig c = apply_conditions(baseline, row);
    for (const AddedEffect& e : effects) e.candidate->apply(c, row, e.strength);
    c.seed = seed;
    validate(c);
    return c;
}

// ---- statistics ----------------------------------------------------------------------------------------

double bic_unknown_noise(double sse_value, std::size_t n, int p) {
    const double s = std::max(sse_value, n * 1e-4);
    return n * std::log(s / n) + p * std::log(static_cast<double>(n));
}

std::vector<double> predict_at(const CandidateScore& c, double s) {
    const auto& g = c.grid;
    std::size_t k = 1;
    while (k + 1 < g.size() && s > g[k]) ++k;
    const double w = g.size() < 2 ? 0 : std::clamp((s - g[k - 1]) / (g[k] - g[k - 1]), 0.0, 1.0);
    std::vector<double> out(c.grid_deg.front().size());
    for (std::size_t r = 0; r < out.size(); ++r)
        out[r] = g.size() < 2 ? c.grid_deg[0][r] : (1 - w) * c.grid_deg[k - 1][r] + w * c.grid_deg[k][r];
    return out;
}

bool at_grid_zero(double strength, const std::vector<double>& grid) { return strength == 0 && grid.front() == 0; }

std::vector<AddedEffect> named_effects(const DiagnosisRound& R) {
    if (!names_an_effect(R)) return {};
    if (R.pair.named) return {{&find_candidate(R.pair.a), R.pair.strength_a}, {&find_candidate(R.pair.b), R.pair.strength_b}};
    return {{&find_candidate(R.named_effect), R.strength}};
}

namespace {

struct Simulated {
    std::vector<double> mean, sd;  // per row
    std::vector<int> columns;      // per row: seeds that left a column
    std::vector<std::string> states;  // per distinct run (identical configurations, e.g. rows whose conditions the
    std::vector<RunHealth> health;    // model does not read, share one run: counted once)
};

/// Mean and sd over `seeds` for every row of a model. `censor`: a column scores against the row's measured angle
/// (diagnose_screen.hpp: scored_angle); otherwise every run's own angle (synthetic "measurements").
Simulated run_model(const ReposeConfig& base, const std::vector<Condition>& rows, const std::vector<AddedEffect>& effects,
                    const std::vector<unsigned long>& seeds, int jobs, RunCache& cache, const std::string& label, bool show,
                    bool unstable_is_nan, bool censor) {
    std::vector<ReposeConfig> all;
    for (const auto& row : rows)
        for (unsigned long s : seeds) all.push_back(config_for(base, row, effects, s));
    Simulated out;
    std::vector<std::string> states;
    std::vector<RunHealth> health;
    std::vector<double> a = simulate(all, cache, jobs, show ? progress_lines("diagnose: " + label) : nullptr, unstable_is_nan,
                                     &states, nullptr, &health);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (seen.insert(to_json(all[i]).dump()).second) out.states.push_back(states[i]), out.health.push_back(health[i]);
    const std::size_t n = seeds.size();
    for (std::size_t r = 0; r < rows.size(); ++r) {
        int columns = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = r * n + k;
            columns += is_column(states[i]);
            if (censor) a[i] = scored_angle(a[i], states[i], rows[r].angle_deg);
        }
        double m = 0, v = 0;
        for (std::size_t k = 0; k < n; ++k) m += a[r * n + k] / n;
        for (std::size_t k = 0; k < n; ++k) v += (a[r * n + k] - m) * (a[r * n + k] - m);
        out.mean.push_back(m);
        out.sd.push_back(n > 1 ? std::sqrt(v / (n - 1)) : 0.0);
        out.columns.push_back(columns);
    }
    return out;
}

double sse(const std::vector<Condition>& rows, const std::vector<double>& sim, const std::vector<std::size_t>& use) {
    double s = 0;
    for (std::size_t i : use) s += (rows[i].angle_deg - sim[i]) * (rows[i].angle_deg - sim[i]);
    return s;
}

std::vector<std::size_t> all_rows(std::size_t n) {
    std::vector<std::size_t> v(n);
    std::iota(v.begin(), v.end(), 0);
    return v;
}

Trend trend(const std::vector<Condition>& rows, const std::vector<double>& residual, const std::string& name) {
    Trend t;
    t.covariate = name;
    const std::size_t n = rows.size();
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) mx += rows[i].value(name) / n, my += residual[i] / n;
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = rows[i].value(name) - mx, dy = residual[i] - my;
        sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
    }
    if (!(sxx > 0) || n < 3) {
        t.p_value = NAN;
        return t;
    }
    t.slope = sxy / sxx;
    t.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 0;
    const double resid = std::max(0.0, syy - t.slope * sxy);
    const double se = std::sqrt(resid / (n - 2) / sxx);
    t.p_value = se > 0 ? 2 * gsl_cdf_tdist_Q(std::abs(t.slope / se), n - 2) : 0.0;
    return t;
}

struct FitProblem {
    const CandidateScore* c;
    const std::vector<Condition>* rows;
    const std::vector<std::size_t>* use;
};
double fit_sse(double s, void* p) {
    const auto* f = static_cast<const FitProblem*>(p);
    return sse(*f->rows, predict_at(*f->c, s), *f->use);
}

/// argmin over [grid front, back] of the SSE on `use`: a dense scan, then Brent in the best bracket.
double calibrate_strength(const CandidateScore& c, const std::vector<Condition>& rows, const std::vector<std::size_t>& use) {
    FitProblem prob{&c, &rows, &use};
    const double lo = c.grid.front(), hi = c.grid.back();
    const int n = 400;
    int best = 0;
    double fbest = INFINITY;
    for (int i = 0; i <= n; ++i) {
        const double f = fit_sse(lo + (hi - lo) * i / n, &prob);
        if (f < fbest) fbest = f, best = i;
    }
    if (best == 0 || best == n) return lo + (hi - lo) * best / n;  // the optimum is at the range's end
    double a = lo + (hi - lo) * (best - 1) / n, b = lo + (hi - lo) * (best + 1) / n, x = lo + (hi - lo) * best / n;
    gsl_set_error_handler_off();
    gsl_function fn{&fit_sse, &prob};
    gsl_min_fminimizer* m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (gsl_min_fminimizer_set(m, &fn, x, a, b) == GSL_SUCCESS) {
        for (int it = 0; it < 100; ++it) {
            gsl_min_fminimizer_iterate(m);
            a = gsl_min_fminimizer_x_lower(m);
            b = gsl_min_fminimizer_x_upper(m);
            if (gsl_min_test_interval(a, b, 1e-9 * (hi - lo), 0) == GSL_SUCCESS) break;
        }
        x = gsl_min_fminimizer_x_minimum(m);
    }
    gsl_min_fminimizer_free(m);
    return x;
}

/// The proposal that would tell an ambiguous round's tied candidates apart (next_measurement.hpp): each tied
/// candidate at its calibrated strength, on top of the model going in, at every proposed condition.
NextMeasurement find_next_measurement(const ReposeConfig& baseline, const std::vector<Condition>& rows,
                                      const std::vector<AddedEffect>& effects, const DiagnosisRound& R,
                                      const std::vector<unsigned long>& seeds, const DiagnoseOptions& o, RunCache& cache) {
    const bool with_clay = std::all_of(rows.begin(), rows.end(), [](const Condition& r) { return std::isfinite(r.covariate("clay_pct", NAN)); });
    const std::vector<Proposal> props = proposals(rows[median_row(rows)], baseline.geometry.particle_diameter, with_clay);
    std::vector<Condition> at;
    for (const auto& p : props) at.push_back(p.row);
    std::vector<std::vector<double>> mean(props.size()), sd(props.size());
    for (const std::string& name : R.indistinguishable) {
        const auto score = std::find_if(R.scores.begin(), R.scores.end(), [&](const CandidateScore& c) { return c.name == name; });
        auto with = effects;
        with.push_back({&find_candidate(name), score->strength});
        const Simulated sim = run_model(baseline, at, with, seeds, o.jobs, cache, "next measurement: " + name, o.progress, true, true);
        for (std::size_t p = 0; p < props.size(); ++p) mean[p].push_back(sim.mean[p]), sd[p].push_back(sim.sd[p]);
    }
    return choose_next_measurement(props, R.indistinguishable, mean, sd, static_cast<int>(seeds.size()), measurement_sd(rows));
}

double rmse(const std::vector<Condition>& rows, const std::vector<double>& sim) {
    return std::sqrt(sse(rows, sim, all_rows(rows.size())) / rows.size());
}

/// The pair search's confirmation (PairSearch), on top of the model going in: the screened pair simulated at the
/// screen's strengths and, if it beats the simulated reference there, refitted jointly; named when the refit still
/// beats it by the threshold. `reference`: the named single at its strength (null: the model going in, whose BIC is
/// the round's bic_before) -- simulated, so that runs are compared with runs, not with an interpolant.
void confirm_pair(const ReposeConfig& baseline, const std::vector<Condition>& rows, const std::vector<AddedEffect>& effects,
                  const std::vector<unsigned long>& seeds, const DiagnoseOptions& o, RunCache& cache, int p_now,
                  const AddedEffect* reference, double bic_before, PairSearch& P) {
    const Candidate& A = find_candidate(P.a);
    const Candidate& B = find_candidate(P.b);
    if (reference) {  // the runs the single's confirmation makes if it is named: no run is wasted
        auto with = effects;
        with.push_back(*reference);
        const auto m = run_model(baseline, rows, with, seeds, o.jobs, cache, "confirm " + reference->candidate->name, o.progress, true, true).mean;
        P.reference_bic = std::all_of(m.begin(), m.end(), [](double x) { return std::isfinite(x); })
                              ? bic_unknown_noise(sse(rows, m, all_rows(rows.size())), rows.size(), p_now + 1)
                              : double(INFINITY);
    } else {
        P.reference_bic = bic_before;
    }
    const auto predict = [&](const std::vector<double>& s) {
        auto with = effects;
        with.push_back({&A, s[0]});
        with.push_back({&B, s[1]});
        return run_model(baseline, rows, with, seeds, o.jobs, cache, "pair " + P.a + "+" + P.b, o.progress, true, true).mean;
    };
    const auto bic_of = [&](const std::vector<double>& p) {
        if (!std::all_of(p.begin(), p.end(), [](double x) { return std::isfinite(x); })) return double(INFINITY);
        return bic_unknown_noise(sse(rows, p, all_rows(rows.size())), rows.size(), p_now + 2);
    };
    P.simulated = true;
    // the screen's own point first (one model's runs): where it does not beat the reference, the screen misled and the
    // joint refit (a few hundred runs) is not made
    const std::vector<double> at_screen = predict({P.screen_strength_a, P.screen_strength_b});
    if (bic_of(at_screen) - P.reference_bic > o.bic_threshold) {
        P.strength_a = P.screen_strength_a;
        P.strength_b = P.screen_strength_b;
        P.rmse_deg = rmse(rows, at_screen);
        P.bic = bic_of(at_screen);
        return;
    }
    const JointRefit J = joint_refit({A.grid, B.grid}, {P.screen_strength_a, P.screen_strength_b}, predict, rows);
    P.strength_a = J.strengths[0];
    P.strength_b = J.strengths[1];
    P.passes = J.passes;
    P.rmse_deg = J.rmse_deg;
    P.bic = bic_of(J.prediction_deg);
    const bool both = !at_grid_zero(P.strength_a, A.grid) && !at_grid_zero(P.strength_b, B.grid);
    // named on these runs, so they must pass the bar any new runs must (step 7); a member refitted to zero: the single suffices
    P.named = both && P.bic - P.reference_bic <= confirm_bar(o);
}

/// "; <what> lies wholly / reaches outside the plausible ..." for a strength not inside its candidate's range, else "".
std::string plausibility_clause(const Candidate& c, double strength, double low, double high, const std::string& what) {
    const Plausibility where = plausibility(c, strength, low, high);
    if (where == Plausibility::inside) return "";
    return "; " + what + (where == Plausibility::outside ? " lies wholly" : " reaches") + " outside the plausible " +
           fmt("%g", c.plausible.low) + "–" + fmt("%g", c.plausible.high) + " " + c.unit + " (" + c.plausible.yardstick + ")" +
           (where == Plausibility::outside ? ": a fit only at an implausible strength says that something else is missing or "
                                             "that the mapping from conditions is wrong"
                                           : "");
}

/// One clause for the verdict.
std::string describe(const NextMeasurement& m) {
    if (!m.found) return "no condition to propose";
    const Condition& r = m.proposal.row;
    std::string s = "the next measurement: " + m.proposal.experiment + " (" + m.proposal.covariate + " = " + fmt("%g", m.proposal.value) +
                    ", from " + r.soil + " at " + fmt("%g", r.moisture_pct) + " % moisture), where " + m.candidate_a + " predicts " +
                    fmt("%.1f", m.predicted_a_deg) + " deg and " + m.candidate_b + " " + fmt("%.1f", m.predicted_b_deg) + " deg (" +
                    fmt("%+.1f", m.difference_deg) + " deg, z = " + fmt("%.1f", m.z) + ")";
    if (!m.decisive) s += ": below z = 2, so not even the best proposed condition would separate them reliably";
    return s;
}

}  // namespace

std::pair<double, double> likelihood_interval(const std::function<double(double)>& sse, double best, double lo, double hi,
                                              std::size_t n) {
    const double floor = static_cast<double>(n) * 1e-4;
    const double limit = std::max(sse(best), floor) * std::exp(3.84 / static_cast<double>(n));
    auto inside = [&](double s) { return std::max(sse(s), floor) <= limit; };
    auto edge = [&](double end) {  // from best towards `end`: the last strength inside
        const int steps = 400;
        double in = best;
        for (int k = 1; k <= steps; ++k) {
            const double s = best + (end - best) * k / steps;
            if (!inside(s)) {
                double out = s;
                for (int it = 0; it < 60; ++it) {
                    const double mid = 0.5 * (in + out);
                    (inside(mid) ? in : out) = mid;
                }
                return in;
            }
            in = s;
        }
        return end;
    };
    return {edge(lo), edge(hi)};
}

JointRefit joint_refit(const std::vector<std::vector<double>>& grids, std::vector<double> start,
                       const std::function<std::vector<double>(const std::vector<double>&)>& predict,
                       const std::vector<Condition>& rows, int max_passes, double tolerance) {
    JointRefit out;
    const std::vector<std::size_t> use = all_rows(rows.size());
    for (out.passes = 1; out.passes <= max_passes; ++out.passes) {
        double moved = 0;
        for (std::size_t e = 0; e < grids.size(); ++e) {
            CandidateScore line;  // effect e on its grid, the others where they are; a point with unstable runs left out
            for (double g : grids[e]) {
                std::vector<double> s = start;
                s[e] = g;
                const std::vector<double> p = predict(s);
                if (std::all_of(p.begin(), p.end(), [](double x) { return std::isfinite(x); }))
                    line.grid.push_back(g), line.grid_deg.push_back(p);
            }
            if (line.grid.size() < 2) continue;  // nothing to fit on: the strength stays
            const double now = calibrate_strength(line, rows, use);
            moved = std::max(moved, std::abs(now - start[e]) / (grids[e].back() - grids[e].front()));
            start[e] = now;
        }
        if (moved <= tolerance) {
            out.converged = true;
            break;
        }
    }
    out.passes = std::min(out.passes, max_passes);
    out.strengths = start;
    out.prediction_deg = predict(start);
    out.rmse_deg = rmse(rows, out.prediction_deg);
    return out;
}

// ---- the workflow ------------------------------------------------------------------------------------------

std::vector<Condition> scored_conditions(const ReposeConfig& baseline, const std::vector<Condition>& given,
                                         std::vector<ExcludedCondition>* excluded) {
    const double reach = reach_deg(baseline);
    const std::vector<ExcludedCondition> out = out_of_reach(given, reach);
    std::vector<Condition> rows;
    for (std::size_t i = 0, e = 0; i < given.size(); ++i) {
        if (e < out.size() && out[e].index == i) ++e;
        else rows.push_back(given[i]);
    }
    if (rows.size() < 3)
        throw std::invalid_argument("diagnose needs at least 3 measured conditions within the test's reach (got " +
                                    std::to_string(rows.size()) + " of " + std::to_string(given.size()) + "; above " +
                                    fmt("%.1f", reach) + " deg no run of this geometry can follow)");
    if (excluded) *excluded = out;
    return rows;
}

Diagnosis diagnose(const ReposeConfig& baseline, const std::vector<Condition>& given,
                   const std::vector<const Candidate*>& cands, const DiagnoseOptions& o, RunCache& cache) {
    require(o.seeds >= 1 && o.seeds <= 100, "seeds", o.seeds, "[1, 100]");
    require(o.max_rounds >= 1 && o.max_rounds <= 5, "rounds", o.max_rounds, "[1, 5]");
    Diagnosis d;
    d.baseline = to_string(baseline.model);
    d.bic_threshold = o.bic_threshold;
    d.confirm_threshold = confirm_bar(o);
    d.reach_deg = reach_deg(baseline);
    d.rows = scored_conditions(baseline, given, &d.excluded);
    const std::vector<Condition>& rows = d.rows;
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t made0 = cache.made(), reused0 = cache.reused();
    std::vector<unsigned long> seeds;
    for (int k = 1; k <= o.seeds; ++k) seeds.push_back(k);
    std::vector<std::string> soils;
    for (const auto& r : rows)
        if (std::find(soils.begin(), soils.end(), r.soil) == soils.end()) soils.push_back(r.soil);
    const std::size_t n = rows.size();

    std::vector<AddedEffect> effects;
    Simulated current = run_model(baseline, rows, effects, seeds, o.jobs, cache, "baseline", o.progress, false, true);
    d.baseline_warnings = baseline_warnings(current.health, current.states);
    for (int round = 1; round <= o.max_rounds; ++round) {
        DiagnosisRound R;
        const Simulated going_in = current;
        R.effects = effects;
        R.before_deg = current.mean;
        R.before_sd_deg = current.sd;
        R.before_columns = current.columns;
        R.gap_before_deg = rmse(rows, current.mean);
        const int p_now = static_cast<int>(effects.size());
        R.bic_before = bic_unknown_noise(sse(rows, current.mean, all_rows(n)), n, p_now);
        std::vector<double> residual(n);
        for (std::size_t i = 0; i < n; ++i) residual[i] = rows[i].angle_deg - current.mean[i];
        for (std::size_t i = 0; i < n; ++i)
            if (std::abs(residual[i]) > std::abs(residual[R.largest_row])) R.largest_row = i;
        for (const auto& name : covariate_names(rows)) R.trends.push_back(trend(rows, residual, name));

        for (const Candidate* c : cands) {
            CandidateScore s;
            s.name = c->name;
            const auto added = std::find_if(effects.begin(), effects.end(),
                                            [&](const AddedEffect& e) { return effect_of(*e.candidate) == effect_of(*c); });
            if (added != effects.end())
                s.refusal = added->candidate == c ? "already added" : "its effect is already added, as " + added->candidate->name;
            else
                s.refusal = c->refusal(baseline, rows);
            if (!s.refusal.empty()) {
                R.scores.push_back(s);
                continue;
            }
            for (double g : c->grid) {
                auto with = effects;
                with.push_back({c, g});
                const auto m = run_model(baseline, rows, with, seeds, o.jobs, cache, c->name + " " + fmt("%g", g), o.progress, true, true).mean;
                if (std::any_of(m.begin(), m.end(), [](double x) { return std::isnan(x); })) {
                    s.note = "runs went unstable at strength " + fmt("%g", g) + ": the search stops below it";
                    break;  // stronger effects only get worse
                }
                s.grid.push_back(g);
                s.grid_deg.push_back(m);
            }
            if (s.grid.size() < 2) {
                s.refusal = s.note.empty() ? "fewer than two grid points" : s.note;
                R.scores.push_back(s);
                continue;
            }
            s.strength = calibrate_strength(s, rows, all_rows(n));
            std::tie(s.strength_low, s.strength_high) = likelihood_interval(
                [&](double x) { return sse(rows, predict_at(s, x), all_rows(n)); }, s.strength, s.grid.front(), s.grid.back(), n);
            const std::vector<double> pred = predict_at(s, s.strength);
            s.rmse_deg = rmse(rows, pred);
            s.bic = bic_unknown_noise(sse(rows, pred, all_rows(n)), n, p_now + 1);
            s.delta_bic = s.bic - R.bic_before;
            // leave one soil out: fit on the others, predict the held-out soil
            double loso = 0;
            for (const auto& soil : soils) {
                std::vector<std::size_t> fit, held;
                for (std::size_t i = 0; i < n; ++i) (rows[i].soil == soil ? held : fit).push_back(i);
                if (fit.empty()) continue;
                loso += sse(rows, predict_at(s, calibrate_strength(s, rows, fit)), held);
            }
            s.loso_rmse_deg = soils.size() > 1 ? std::sqrt(loso / n) : NAN;
            R.scores.push_back(s);
        }
        // the naming rule (naming_rule.hpp), on the tried candidates' predictions at their strengths
        std::vector<RuleCandidate> tried;
        for (const auto& s : R.scores)
            if (s.refusal.empty()) tried.push_back({s.name, s.bic, s.delta_bic, s.loso_rmse_deg, predict_at(s, s.strength)});
        std::vector<double> lo, hi;
        for (const auto& row : rows) lo.push_back(row.angle_min_deg), hi.push_back(row.angle_max_deg);
        const std::vector<double> sigma = diagnose_noise_sd(current.sd, o.seeds, lo, hi);
        if (!tried.empty()) {  // `tried` holds the tried scores in order: each one's separation from the lowest BIC
            const auto best = std::min_element(tried.begin(), tried.end(), [](auto& a, auto& b) { return a.bic < b.bic; });
            std::size_t t = 0;
            for (auto& s : R.scores)
                if (s.refusal.empty()) s.separation_from_best = expected_separation(best->prediction_deg, tried[t++].prediction_deg, sigma);
        }
        const NamingDecision decision = decide(tried, o.bic_threshold, R.gap_before_deg, sigma);
        R.indistinguishable = decision.indistinguishable;
        // what a naming round adds, confirmed in new runs: the model going on
        const auto add_and_confirm = [&](DiagnosisRound& round, const std::vector<AddedEffect>& added) {
            effects.insert(effects.end(), added.begin(), added.end());
            current = run_model(baseline, rows, effects, seeds, o.jobs, cache, "confirm " + round.named_effect, o.progress, false, true);
            round.after_deg = current.mean;
            round.gap_after_deg = rmse(rows, current.mean);
        };
        if (o.pairs && decision.named != "ambiguous") {
            R.pair = screen_pairs(R.scores, current.mean, rows, p_now);
            const auto single = std::find_if(R.scores.begin(), R.scores.end(), [&](const CandidateScore& c) { return c.name == decision.named; });
            const bool has_single = single != R.scores.end();  // the decision named a candidate
            R.pair.screen_reference_bic = has_single ? single->bic : R.bic_before;
            if (!R.pair.a.empty() && R.pair.screen_bic - R.pair.screen_reference_bic <= o.bic_threshold) {
                const AddedEffect named = has_single ? AddedEffect{&find_candidate(single->name), single->strength} : AddedEffect{};
                confirm_pair(baseline, rows, effects, seeds, o, cache, p_now, has_single ? &named : nullptr, R.bic_before, R.pair);
            }
        }
        if (R.pair.named) {
            const PairSearch& P = R.pair;
            R.named_effect = P.a + "+" + P.b;
            R.delta_bic = P.bic - R.bic_before;
            add_and_confirm(R, named_effects(R));
            R.joint = effects;
            R.joint_passes = P.passes;
            R.joint_after_deg = current.mean;
            R.gap_joint_deg = R.gap_after_deg;
            R.verdict = "the pair " + P.a + " " + fmt("%.3g", P.strength_a) + " + " + P.b + " " + fmt("%.3g", P.strength_b) +
                        ", fitted jointly (" + std::to_string(P.passes) + " passes of simulated runs from the additive screen's " +
                        fmt("%.3g", P.screen_strength_a) + ", " + fmt("%.3g", P.screen_strength_b) + "): BIC " +
                        fmt("%+.1f", P.bic - P.reference_bic) + " against " +
                        (decision.named == "none" ? std::string("the model going in") : "the best single, " + decision.named) +
                        ", delta BIC " + fmt("%.1f", R.delta_bic) + "; gap " + fmt("%.2f", R.gap_before_deg) + " -> " +
                        fmt("%.2f", R.gap_after_deg) + " deg in new runs; no interval or held-out error for a pair's strengths";
            for (const AddedEffect& e : named_effects(R))
                R.verdict += plausibility_clause(*e.candidate, e.strength, NAN, NAN, e.candidate->name + " at " + fmt("%.3g", e.strength));
        } else if (decision.named == "none" || decision.named == "ambiguous") {
            R.named_effect = decision.named;
            R.verdict = decision.reason;
            if (decision.named == "ambiguous") {
                R.next = find_next_measurement(baseline, rows, effects, R, seeds, o, cache);
                R.verdict += "; " + describe(R.next);
            }
        } else {
            auto score = [&](const std::string& name) {
                return &*std::find_if(R.scores.begin(), R.scores.end(), [&](const CandidateScore& c) { return c.name == name; });
            };
            const CandidateScore* best = score(decision.named);
            const CandidateScore* second = decision.rival.empty() ? nullptr : score(decision.rival);
            R.named_effect = best->name;
            R.strength = best->strength;
            R.strength_low = best->strength_low;
            R.strength_high = best->strength_high;
            R.delta_bic = best->delta_bic;
            add_and_confirm(R, named_effects(R));
            R.verdict = best->name + " at " + fmt("%.4g", best->strength) + ": delta BIC " + fmt("%.1f", best->delta_bic) +
                        ", LOSO RMSE " + fmt("%.2f", best->loso_rmse_deg) + " deg; gap " + fmt("%.2f", R.gap_before_deg) +
                        " -> " + fmt("%.2f", R.gap_after_deg) + " deg in new runs" +
                        (second ? "; " + second->name + " fits about as well (BIC " + fmt("%+.1f", second->bic - best->bic) +
                                      ", LOSO RMSE " + fmt("%.2f", second->loso_rmse_deg) + " deg) but predicts these conditions " +
                                      "differently (expected separation " + fmt("%.1f", decision.rival_separation) +
                                      " BIC units): the held-out error decides; a condition that moves one and not the other "
                                      "would settle it"
                                : std::string());
            R.verdict += plausibility_clause(find_candidate(best->name), best->strength, best->strength_low, best->strength_high, "its strength");
        }
        // step 7 of the naming rule: the new runs at the named strength must pass the threshold too (a pair was named on
        // simulated runs already: its delta BIC is theirs, recorded, not judged twice)
        if (names_an_effect(R)) {
            const int p = p_now + static_cast<int>(named_effects(R).size());
            R.confirmed_delta_bic = bic_unknown_noise(sse(rows, current.mean, all_rows(n)), n, p) - R.bic_before;
            NamingDecision as_named;
            as_named.named = R.named_effect;
            const NamingDecision c =
                R.pair.named ? as_named : confirm_in_runs(as_named, R.delta_bic, R.confirmed_delta_bic, d.confirm_threshold);
            if (c.unconfirmed.empty()) {
                R.verdict += "; confirmed in new runs (delta BIC " + fmt("%.1f", R.confirmed_delta_bic) + ")";
            } else {  // the model going on is the one that came in
                R.not_confirmed = c.unconfirmed;
                R.named_effect = c.named;
                R.verdict = c.reason + ". What it had promised: " + R.verdict;
                R.strength = R.strength_low = R.strength_high = R.delta_bic = NAN;
                effects.resize(static_cast<std::size_t>(p_now));
                current = going_in;
            }
        }
        // effects named in earlier rounds: refit them together with this round's (a pair alone was already fitted jointly)
        if (names_an_effect(R) && !R.effects.empty() && o.joint) {
            std::vector<std::vector<double>> grids;
            std::vector<double> start;
            for (const AddedEffect& e : effects) grids.push_back(e.candidate->grid), start.push_back(e.strength);
            const auto predict = [&](const std::vector<double>& s) {
                auto with = effects;
                for (std::size_t k = 0; k < with.size(); ++k) with[k].strength = s[k];
                return run_model(baseline, rows, with, seeds, o.jobs, cache, "joint refit", o.progress, true, true).mean;
            };
            const JointRefit J = joint_refit(grids, start, predict, rows);
            std::string moved;
            std::vector<AddedEffect> kept;
            for (std::size_t k = 0; k < effects.size(); ++k) {
                moved += (k ? ", " : "") + effects[k].candidate->name + " " + fmt("%.3g", effects[k].strength) + " -> " + fmt("%.3g", J.strengths[k]);
                if (at_grid_zero(J.strengths[k], grids[k])) moved += " (dropped: the joint fit needs none of it)";
                else kept.push_back({effects[k].candidate, J.strengths[k]});
            }
            effects = kept;
            R.joint = effects;
            R.joint_passes = J.passes;
            // the model going on: the refitted one (the last pass's runs, from the cache; new runs if an effect was dropped)
            current = run_model(baseline, rows, effects, seeds, o.jobs, cache, "joint refit", o.progress, false, true);
            R.joint_after_deg = current.mean;
            R.gap_joint_deg = rmse(rows, current.mean);
            R.verdict += "; joint refit of all named strengths (" + std::to_string(J.passes) + (J.converged ? " passes" : " passes, not converged") +
                         "): " + moved + ", gap " + fmt("%.2f", R.gap_joint_deg) + " deg";
        }
        const bool stop = R.named_effect == "none" || R.named_effect == "ambiguous";
        d.rounds.push_back(std::move(R));
        if (stop) break;
    }
    d.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    d.runs_made = cache.made() - made0;
    d.runs_reused = cache.reused() - reused0;
    return d;
}

// ---- synthetic data ---------------------------------------------------------------------------------------

std::vector<Condition> synthesize(const ReposeConfig& baseline, std::vector<Condition> rows, const std::vector<AddedEffect>& hidden,
                                  double noise_deg, unsigned long n, int sim_seeds, int jobs, RunCache& cache) {
    require(noise_deg >= 0 && noise_deg <= 20, "noise-deg", noise_deg, "[0, 20] deg");
    require(sim_seeds >= 1 && sim_seeds <= 100, "seeds", sim_seeds, "[1, 100]");
    std::vector<unsigned long> seeds;
    for (int k = 1; k <= sim_seeds; ++k) seeds.push_back(1000 * n + k);
    const Simulated sim = run_model(baseline, rows, hidden, seeds, jobs, cache, "synthesize", false, false, false);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, n);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double a = sim.mean[i] + (noise_deg > 0 ? gsl_ran_gaussian(rng, noise_deg) : 0.0);
        const double half = std::max(2 * noise_deg, sim.sd[i]);
        rows[i].angle_deg = a;
        rows[i].angle_min_deg = a - half;
        rows[i].angle_max_deg = a + half;
    }
    gsl_rng_free(rng);
    return rows;
}

}  // namespace soildem
