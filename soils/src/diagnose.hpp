// Finding the missing physics. `diagnose` runs a baseline combination at every measured condition, looks at
// the residuals r = phi_measured - phi_simulated (where the baseline misses most, and how r trends with each
// covariate), then for each candidate effect (soils/src/candidates.hpp) calibrates its one strength and scores
// it; it names the effect that explains the gap, adds it, re-runs, and may repeat on what is left.
//
//   prediction  phi_c(row, s): mean over seeds of the height-method angle, simulated on the candidate's grid
//               of strengths and interpolated linearly in s;
//   calibration s* = argmin SSE(s) = sum_rows (phi_meas - phi_c(row, s))^2 over the grid's range (a dense scan,
//               then GSL's Brent minimiser in the best bracket);
//   misfit      RMSE = sqrt(SSE/n);
//   BIC         n ln(SSE/n) + p ln n, p = number of calibrated strengths (the baseline's current model: 0 more);
//               delta_bic = BIC(candidate) - BIC(current model);
//   LOSO        leave one soil out: calibrate on the other soils, predict the held-out soil's rows; RMSE;
//   naming      naming_rule.hpp: the candidate of lowest BIC is named when delta_bic <= -6 ("strong" evidence,
//               Kass & Raftery 1995) and its LOSO error is below the current model's RMSE (it predicts soils it
//               was not fitted to); rivals within 2 BIC units that predict the conditions alike within the
//               data's noise make the verdict "ambiguous"; between rivals that predict differently the lower
//               LOSO error decides, among those that pass the threshold themselves; otherwise "none"; and the
//               name stands only if the new runs at s* pass the threshold too (the interpolant's minimum over
//               noisy runs is biased low: confirm_in_runs);
//   gap         RMSE over conditions of the current model, before; after, from new runs at s* (not the
//               interpolant).
// Rounds repeat with the named effect kept at its strength, until no candidate passes or `max_rounds`; from the
// second named effect on, all named strengths are refitted together (joint_refit) before the next round, and an
// effect the joint fit sets to zero is dropped (the evidence for it was another effect's). Each round also searches
// over pairs of candidates (PairSearch): a pair that beats the round's single by the threshold is named in its place.
// Before any fit (diagnose_screen.hpp): conditions measured above the test's largest angle are left out of the
// scores with the reason, a simulated column enters right-censored at its own angle (the means in before_deg,
// after_deg are these scored means), and a baseline whose runs mostly spilled or never settled is warned about. An ambiguous round proposes the measurement that would decide it
// (next_measurement.hpp).
// Every simulation goes through a RunCache, so rounds, candidates and calls share identical runs.
#pragma once

#include "candidates.hpp"
#include "conditions.hpp"
#include "diagnose_screen.hpp"
#include "next_measurement.hpp"
#include "run_cache.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace soildem {

/// One effect switched on at a strength.
struct AddedEffect {
    const Candidate* candidate = nullptr;
    double strength = 0;
};

/// The simulation of one row: conditions applied, then each effect in order, then the seed.
ReposeConfig config_for(const ReposeConfig& baseline, const Condition& row, const std::vector<AddedEffect>& effects,
                        unsigned long seed);

struct Trend {  ///< ordinary least squares of the residual on one covariate
    std::string covariate;
    double slope = 0, r2 = 0, p_value = 1;  ///< p: two-sided t test of slope = 0 (GSL), NaN with < 3 distinct values
};

struct CandidateScore {
    std::string name, refusal;      ///< refusal: why it was not tried ("" = tried)
    std::string note;               ///< e.g. the grid was cut where runs went unstable
    double strength = 0, rmse_deg = 0, bic = 0, delta_bic = 0, loso_rmse_deg = 0;
    double strength_low = NAN, strength_high = NAN;  ///< likelihood_interval of the strength
    double separation_from_best = 0;  ///< expected BIC difference from the lowest-BIC candidate (naming_rule.hpp)
    std::vector<double> grid;       ///< strengths simulated
    std::vector<std::vector<double>> grid_deg;  ///< [grid point][row] mean angle
};

/// A round's search over pairs of candidates (issue 13 item 5; screen_pairs, pair_search.cpp). Two effects hidden
/// together can be mimicked by one that fits their sum, and then the greedy rounds find nothing left for a second;
/// so every pair of tried candidates of different effects is also fitted, first from the single fits alone:
///   screen   p_ab(s_a, s_b) = p_a(s_a) + p_b(s_b) - p_now  (additive, no new runs), both strengths fitted by
///            joint_refit from the single fits; BIC with two strengths more than the model going in; a pair fitted
///            with a member at its grid's zero is that member's partner alone, not a pair;
///   confirm  the best pair by the screen, when its BIC is below the round's named single's (interpolated), else the
///            model going in's, by the naming threshold: simulated at the screen's strengths and, if it beats the
///            reference in runs there (the single simulated at its strength: the runs its own confirmation makes),
///            refitted jointly in simulated runs from them (joint_refit);
///   name     the pair in the single's place when the simulated fit's BIC is still below that reference by the
///            threshold. Its strengths carry no interval and no leave-one-soil-out error (the verdict says so).
struct PairSearch {
    std::string a, b;                    ///< the best pair by the screen ("": fewer than two candidates to pair)
    double screen_strength_a = NAN, screen_strength_b = NAN, screen_rmse_deg = NAN, screen_bic = NAN;
    double screen_reference_bic = NAN;   ///< what the screen must beat: the named single's interpolated BIC, else bic_before
    double reference_bic = NAN;          ///< what the simulated pair must beat: the named single's BIC in new runs, else bic_before
    bool simulated = false;              ///< the screen passed: the joint refit was run
    double strength_a = NAN, strength_b = NAN, rmse_deg = NAN, bic = NAN;
    int passes = 0;                      ///< of the joint refit (0: the screen's point did not beat the reference)
    bool named = false;                  ///< named in the round (named_effect "a+b")
};

/// The best pair by the additive screen (PairSearch) among `scores` (those tried, with a grid); `now_deg` is the
/// model going in, per row, and `p_now` its number of calibrated strengths. Only the screen's fields are filled.
PairSearch screen_pairs(const std::vector<CandidateScore>& scores, const std::vector<double>& now_deg,
                        const std::vector<Condition>& rows, int p_now);

/// The candidate's prediction for every row at strength s: linear in s between its grid points.
std::vector<double> predict_at(const CandidateScore& c, double s);
/// BIC with unknown noise: n ln(SSE/n) + p ln n, SSE floored at n (0.01 deg)^2 so that a perfect fit stays finite.
double bic_unknown_noise(double sse, std::size_t n, int p);

struct DiagnosisRound {
    std::vector<AddedEffect> effects;       ///< the model going in (baseline + effects named before)
    std::vector<double> before_deg, before_sd_deg;  ///< per scored row
    std::vector<int> before_columns;        ///< per scored row: seeds that left a column (censored)
    double gap_before_deg = 0, bic_before = 0;
    std::size_t largest_row = 0;            ///< the row with the largest |residual|
    std::vector<Trend> trends;
    std::vector<CandidateScore> scores;
    std::string named_effect = "none";      ///< a candidate, a pair "a+b" (PairSearch), "none" or "ambiguous" (naming_rule.hpp)
    std::vector<std::string> indistinguishable;  ///< with "ambiguous": the candidates these data cannot tell apart
    double strength = NAN, delta_bic = NAN;  ///< strength: NaN for a pair (its strengths are in `joint`)
    double strength_low = NAN, strength_high = NAN;  ///< the named strength's 95 % likelihood interval
    std::vector<double> after_deg;          ///< per row, new runs with the named effect (empty if none named)
    double gap_after_deg = NAN;
    /// Step 7 of the naming rule (confirm_in_runs): the BIC of those new runs against the model going in; for a
    /// single candidate above the threshold the name is withdrawn (a pair is named on simulated runs already) (named_effect "none", `not_confirmed` the candidate; after_deg and
    /// gap_after_deg stay, as the runs that decided) and the model going on is the one that came in.
    double confirmed_delta_bic = NAN;
    std::string not_confirmed;
    /// With a second or later named effect and DiagnoseOptions::joint: every named strength refitted together
    /// (joint_refit), the model going on is the refitted one, and an effect refitted to its grid's zero is dropped.
    std::vector<AddedEffect> joint;         ///< the effects after the joint refit (empty: none was made)
    int joint_passes = 0;
    std::vector<double> joint_after_deg;    ///< per row, at the joint strengths
    double gap_joint_deg = NAN;
    std::string verdict;                    ///< one sentence: why this effect, or why none (the stop rule)
    NextMeasurement next;                   ///< with "ambiguous": the condition that would decide (next_measurement.hpp)
    PairSearch pair;                        ///< the search over pairs (not made in an ambiguous round)
};

/// Whether the round named an effect (and added it): not "none", not "ambiguous".
inline bool names_an_effect(const DiagnosisRound& R) { return R.named_effect != "none" && R.named_effect != "ambiguous"; }
/// A strength fitted to its grid's zero (the effect off): an effect the fit does not need.
bool at_grid_zero(double strength, const std::vector<double>& grid);
/// The effects a naming round added: one, or the pair (its joint strengths).
std::vector<AddedEffect> named_effects(const DiagnosisRound& R);

struct DiagnoseOptions {
    int seeds = 3;              ///< seeds per condition (1, 2, ... ; synthesize uses others)
    int jobs = 2;
    int max_rounds = 2;
    double bic_threshold = -6;  ///< name an effect only when delta_bic <= this
    double confirm_threshold = NAN;  ///< step 7: what the new runs at the named strength must pass (NaN: bic_threshold)
    bool joint = true;          ///< refit all named strengths together once a round names a second effect
    bool pairs = true;          ///< search over pairs of candidates (PairSearch)
    bool progress = true;
};
/// The bar new runs must pass (step 7, and a pair's joint refit in runs): confirm_threshold, else bic_threshold.
inline double confirm_bar(const DiagnoseOptions& o) { return std::isnan(o.confirm_threshold) ? o.bic_threshold : o.confirm_threshold; }

struct Diagnosis {
    std::string baseline;                   ///< combination name
    std::vector<Condition> rows;            ///< the conditions scored (the given ones less `excluded`); rounds index these
    std::vector<ExcludedCondition> excluded;  ///< out of the test's reach, with the reason
    double reach_deg = 0;                   ///< the test's largest angle (diagnose_screen.hpp)
    double bic_threshold = -6;              ///< DiagnoseOptions::bic_threshold it was made with
    double confirm_threshold = -6;          ///< the threshold step 7 applied (DiagnoseOptions::confirm_threshold, NaN resolved)
    std::vector<std::string> baseline_warnings;  ///< the baseline's runs are not valid heaps (diagnose_screen.hpp)
    std::vector<DiagnosisRound> rounds;     ///< the last has named_effect "none" unless max_rounds stopped it
    double wall_time_s = 0;
    std::size_t runs_made = 0, runs_reused = 0;
};

/// The 95 % profile-likelihood interval of a one-strength fit with unknown noise: the strengths s around the best
/// s* with n ln(SSE(s) / SSE(s*)) <= 3.84 (chi-square, one degree of freedom; SSE floored at n (0.01 deg)^2 as in
/// the BIC), searched within [lo, hi]; where the set reaches an end of [lo, hi], that end is returned (the grid
/// does not bound it there).
std::pair<double, double> likelihood_interval(const std::function<double(double)>& sse, double best, double lo, double hi,
                                              std::size_t n);

/// The conditions a diagnosis scores: `given` less those out of the baseline's reach (listed in `*excluded`, with
/// the reason); throws std::invalid_argument when fewer than 3 are left (checked before anything is run or written).
std::vector<Condition> scored_conditions(const ReposeConfig& baseline, const std::vector<Condition>& given,
                                         std::vector<ExcludedCondition>* excluded = nullptr);

/// A joint refit of several effects' strengths (issue 13 item 5): coordinate descent, each effect in turn
/// recalibrated on its grid (predictions from `predict` at that grid point with the others at their current
/// strengths; the same interpolation and minimiser as a single candidate's; grid points whose runs went unstable
/// (NaN) are left out, and an effect with fewer than two points left keeps its strength), passes until no
/// strength moves by more than `tolerance` of its grid's range or `max_passes` is reached. `predict(strengths)`: per row. For SSE
/// surfaces linear in each strength the descent converges to the joint least squares; each pass costs the sum of
/// the grids' sizes in calls to `predict`.
struct JointRefit {
    std::vector<double> strengths;  ///< per effect, after the last pass
    int passes = 0;
    bool converged = false;
    std::vector<double> prediction_deg;  ///< predict(strengths), per row
    double rmse_deg = NAN;
};
JointRefit joint_refit(const std::vector<std::vector<double>>& grids, std::vector<double> start,
                       const std::function<std::vector<double>(const std::vector<double>&)>& predict,
                       const std::vector<Condition>& rows, int max_passes = 3, double tolerance = 0.02);

Diagnosis diagnose(const ReposeConfig& baseline, const std::vector<Condition>& rows,
                   const std::vector<const Candidate*>& candidates, const DiagnoseOptions&, RunCache&);

/// The figures as JSON (diagnose_output.cpp): named_effect, strength, gap_before_deg, gap_after_deg, delta_bic (of
/// the first round), largest_disagreement, candidates (first round's scores), rounds (everything), residual_trends,
/// excluded_conditions, baseline_warnings, censoring, next_measurement (of the last round; null unless ambiguous).
nlohmann::json to_json(const Diagnosis&);

/// diagnosis.md, diagnosis.json, diagnosis.csv (per scored condition: measured, before, after) and diagnosis.png
/// (measured vs simulated, before and after) into `dir`, atomically.
void write_diagnosis(const std::string& dir, const Diagnosis&, const std::string& command);

/// The candidate effects' table as Markdown (name, meaning, strength unit, range) for reports.
std::string candidates_table();

/// "Measured" data by simulation: the baseline with `hidden` effects on, at every row's conditions, mean over
/// `sim_seeds` seeds 1000 n + 1, 1000 n + 2, ... (never the diagnosis's seeds 1, 2, ...), plus Gaussian noise
/// of sd `noise_deg` (GSL, seeded with n). angle_min/max_deg = angle -+ max(2 noise, seeds' sd).
std::vector<Condition> synthesize(const ReposeConfig& baseline, std::vector<Condition> rows,
                                  const std::vector<AddedEffect>& hidden, double noise_deg, unsigned long n,
                                  int sim_seeds, int jobs, RunCache&);

}  // namespace soildem
