// How a diagnosis round ends: the naming rule as a pure function of the tried candidates' scores
// (diagnose.hpp computes them), so each of its cases is tested on its own (soils/tests/test_naming_rule.cpp).
//
// Inputs per candidate: its BIC and delta_bic against the current model, its leave-one-soil-out RMSE, and its
// prediction at every measured condition at its calibrated strength. Per condition, the data's noise sd
//   sigma_i = sqrt(sd_sim,i^2 / k + ((max_i - min_i) / 4)^2)
// (the current model's seeds' sd over k seeds, and the measured range read as +-2 sd: diagnose_noise_sd).
//
// Whether the data can tell two candidates a, b apart at all: if one were true, the other's SSE would exceed
// its own by about D = sum_i ((p_a,i - p_b,i) / sigma_i)^2 noise variances, so the BIC difference one expects
// between them is
//   E(a, b) = n ln(1 + D / n)                                     (expected_separation)
// and E < 2 means they predict these conditions alike within the noise (Kass & Raftery 1995: below 2 BIC
// units "not worth more than a bare mention").
//
// The rule, in order:
//   1. nothing tried: "none";
//   2. b = the lowest BIC; delta_bic(b) > threshold (-6, "strong"): "none";
//   3. close = the others within 2 BIC of b (the fit cannot tell them from b);
//   4. twins = close candidates with E(b, c) < 2: "ambiguous", naming b and the twins (a name would be a guess);
//   5. the named one is b, unless a close candidate that itself passes the threshold predicts held-out soils
//      better (lower LOSO RMSE): then that one (a close candidate failing the threshold is mentioned, never
//      named, and never blocks b);
//   6. if the named one's LOSO RMSE is not below the current model's RMSE: "none" (it fits, but does not
//      predict soils it was not fitted to);
//   7. after the named one is simulated at its strength (new runs, the diagnosis's seeds): its BIC in those runs
//      against the model going in must pass the threshold too, else "none" (confirm_in_runs). Steps 2-6 score an
//      interpolant between grid points, and the lowest point of a curve through noisy runs sits below the curve
//      (the winner's curse); a run at the chosen strength was not chosen for its noise.
#pragma once

#include <string>
#include <vector>

namespace soildem {

struct RuleCandidate {
    std::string name;
    double bic = 0, delta_bic = 0, loso_rmse_deg = 0;  ///< loso NaN: a single soil, no held-out check
    std::vector<double> prediction_deg;                ///< per condition, at the calibrated strength
};

struct NamingDecision {
    std::string named = "none";                  ///< a candidate's name, "ambiguous" or "none"
    std::vector<std::string> indistinguishable;  ///< with "ambiguous": the tied candidates, lowest BIC first
    std::string rival;                           ///< a close candidate that was not named ("" if none)
    double rival_separation = 0;                 ///< E(named or b, rival)
    std::string reason;                          ///< one sentence: why this name, or why none
    std::string unconfirmed;                     ///< step 7: the name its new runs did not confirm ("" if none)
};

/// E(a, b) = n ln(1 + D/n) with D = sum ((a_i - b_i) / sigma_i)^2 (the header's formula).
double expected_separation(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& sigma);

/// A measured range [min, max] read as +-2 sd: (max - min) / 4 (the one reading of a range as noise; NaN if absent).
inline double measured_range_sd(double min_deg, double max_deg) { return (max_deg - min_deg) / 4; }

/// sigma_i = sqrt(sd_i^2 / seeds + measured_range_sd_i^2), floored at 0.01 deg.
std::vector<double> diagnose_noise_sd(const std::vector<double>& sim_sd, int seeds, const std::vector<double>& measured_min,
                                      const std::vector<double>& measured_max);

/// The rule of the header. `gap_before_deg`: the current model's RMSE; `sigma`: per condition.
NamingDecision decide(const std::vector<RuleCandidate>& tried, double bic_threshold, double gap_before_deg,
                      const std::vector<double>& sigma);

/// Step 7: `d` named an effect; `delta_bic_runs` is its BIC in new runs at its strength minus the model going in's
/// (NaN: the runs went unstable). Returns `d` if that passes `bic_threshold`, else "none" with `unconfirmed` set.
/// A decision that named nothing is returned as it is.
NamingDecision confirm_in_runs(NamingDecision d, double delta_bic_interpolated, double delta_bic_runs, double bic_threshold);

}  // namespace soildem
