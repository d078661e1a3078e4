// The naming rule (soils/src/naming_rule.hpp) case by case, on hand-made scores: a clear winner, no effect, a
// rival under the threshold that must not block the winner, a tie told apart by the held-out error, a tie the
// data cannot tell apart (ambiguous), a winner that does not predict held-out soils, nothing tried, a name its
// new runs do not confirm; and the expected separation against its closed form; the strength's likelihood
// interval against a quadratic SSE's.
#define BOOST_TEST_MODULE naming_rule
#include <boost/test/unit_test.hpp>

#include "soils/src/diagnose.hpp"  // likelihood_interval
#include "soils/src/naming_rule.hpp"

#include <cmath>

using namespace soildem;

namespace {

const std::vector<double> kSigma(6, 1.0);  // 1 deg noise at six conditions

/// A candidate whose predictions are `base` + `shift` at every condition, or + `shift` * (i - 2.5) with `slope`.
RuleCandidate cand(const std::string& name, double bic, double loso, double shift, bool slope = false) {
    RuleCandidate c{name, bic, bic, loso, {}};  // the current model's BIC taken as 0: delta_bic = bic
    for (int i = 0; i < 6; ++i) c.prediction_deg.push_back(20 + (slope ? shift * (i - 2.5) : shift));
    return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(expected_separation_closed_form) {
    // a constant difference delta at n conditions of noise sigma: D = n delta^2 / sigma^2, E = n ln(1 + delta^2/sigma^2)
    const std::vector<double> a(6, 20.0), b(6, 21.5), s(6, 0.5);
    BOOST_TEST(expected_separation(a, b, s) == 6 * std::log(1 + 9.0), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(expected_separation(a, a, s) == 0.0);
    // the noise sd: seeds' sd over k seeds and the range read as +-2 sd, added in quadrature
    const auto sd = diagnose_noise_sd({1.2, 0.0}, 2, {10, 5}, {12, 5});
    BOOST_TEST(sd[0] == std::sqrt(1.44 / 2 + 0.25), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(sd[1] == 0.01);  // floored
}

BOOST_AUTO_TEST_CASE(a_clear_winner_is_named) {
    const auto d = decide({cand("clay", -20, 3, 4), cand("walls", -8, 5, 0, true)}, -6, 6, kSigma);
    BOOST_TEST(d.named == "clay");
    BOOST_TEST(d.rival.empty());  // walls is 12 BIC units behind: no rival
}

BOOST_AUTO_TEST_CASE(weak_evidence_names_nothing) {
    const auto d = decide({cand("clay", -5, 3, 4), cand("walls", -1, 5, 1)}, -6, 6, kSigma);
    BOOST_TEST(d.named == "none");
    BOOST_TEST(d.reason.find("lowers BIC by 5.0, less than the 6") != std::string::npos, d.reason);
    // a best candidate that makes the fit worse raises the BIC: said so, not as a negative fall
    const auto worse = decide({cand("clay", 1.6, 3, 4)}, -6, 6, kSigma);
    BOOST_TEST(worse.named == "none");
    BOOST_TEST(worse.reason.find("raises BIC by 1.6") != std::string::npos, worse.reason);
}

BOOST_AUTO_TEST_CASE(a_rival_under_the_threshold_does_not_block_the_winner) {
    // clay at -7, walls at -5.5 with a better held-out error and a different pattern: walls cannot be named (it
    // fails -6), and must not block clay (the rule before this one applied -6 to walls and named nothing)
    const auto d = decide({cand("clay", -7, 4, 3), cand("walls", -5.5, 2, 2, true)}, -6, 6, kSigma);
    BOOST_TEST(d.named == "clay");
    BOOST_TEST(d.rival == "walls");
}

BOOST_AUTO_TEST_CASE(a_tie_told_apart_by_the_held_out_error) {
    // both pass, within 2 BIC, predicting differently (a shift against a slope): the lower LOSO error is named
    const auto d = decide({cand("clay", -12, 4, 3), cand("cementation", -11, 2, 2, true)}, -6, 6, kSigma);
    BOOST_TEST(d.named == "cementation");
    BOOST_TEST(d.rival == "clay");
    BOOST_TEST(d.rival_separation > 2);
}

BOOST_AUTO_TEST_CASE(a_tie_the_data_cannot_tell_apart_is_ambiguous) {
    // rolling and walls shift every condition alike (0.3 deg apart at 1 deg noise: E = 6 ln 1.09 = 0.52)
    const auto d = decide({cand("rolling", -10, 3, 3.0), cand("walls", -9, 2, 3.3), cand("clay", -2, 5, 1, true)}, -6, 6, kSigma);
    BOOST_TEST(d.named == "ambiguous");
    BOOST_TEST((d.indistinguishable == std::vector<std::string>{"rolling", "walls"}));
    BOOST_TEST(d.reason.find("cannot tell them apart") != std::string::npos, d.reason);
}

BOOST_AUTO_TEST_CASE(a_fit_that_does_not_predict_held_out_soils_is_not_named) {
    const auto d = decide({cand("clay", -12, 7, 3)}, -6, 6, kSigma);  // LOSO 7 deg >= the current 6 deg
    BOOST_TEST(d.named == "none");
    BOOST_TEST(d.reason.find("does not predict held-out soils") != std::string::npos, d.reason);
}

BOOST_AUTO_TEST_CASE(nothing_tried_names_nothing) {
    const auto d = decide({}, -6, 6, kSigma);
    BOOST_TEST(d.named == "none");
    BOOST_TEST(d.reason == "no candidate could be tried");
}

BOOST_AUTO_TEST_CASE(a_name_its_new_runs_do_not_confirm_is_withdrawn) {
    const auto named = decide({cand("walls", -9.7, 3, 4)}, -6, 6, kSigma);
    BOOST_TEST(named.named == "walls");
    // scenario B's second round: 14 conditions, gap 3.03 -> 2.53 deg in the new runs, one strength more:
    // 14 ln(2.53^2 / 3.03^2) + ln 14 = -2.41, short of -6
    const double runs = 14 * std::log(2.53 * 2.53 / (3.03 * 3.03)) + std::log(14.0);
    const auto d = confirm_in_runs(named, -9.7, runs, -6);
    BOOST_TEST(d.named == "none");
    BOOST_TEST(d.unconfirmed == "walls");
    BOOST_TEST(d.reason.find("not confirmed") != std::string::npos, d.reason);
    BOOST_TEST(confirm_in_runs(named, -9.7, std::nan(""), -6).named == "none");  // unstable runs confirm nothing
    // runs that pass, down to the threshold itself, leave the name as it was
    BOOST_TEST(confirm_in_runs(named, -9.7, -6.0, -6).named == "walls");
    BOOST_TEST(confirm_in_runs(named, -9.7, -6.0, -6).unconfirmed.empty());
    BOOST_TEST(confirm_in_runs(named, -9.7, -12.0, -6).reason == named.reason);
    // a decision that named nothing is not touched
    const auto tie = decide({cand("rolling", -10, 3, 3.0), cand("walls", -9, 2, 3.3)}, -6, 6, kSigma);
    BOOST_TEST(confirm_in_runs(tie, -10, 0, -6).named == "ambiguous");
    BOOST_TEST(confirm_in_runs(decide({}, -6, 6, kSigma), 0, 0, -6).unconfirmed.empty());
}

BOOST_AUTO_TEST_CASE(likelihood_interval_of_a_quadratic_misfit) {
    // SSE(s) = S0 + a (s - s0)^2 at n conditions: n ln(SSE/S0) = 3.84 at s0 +- sqrt(S0 (e^(3.84/n) - 1) / a)
    const double S0 = 30, a = 50, s0 = 1.3;
    const std::size_t n = 15;
    auto sse = [&](double s) { return S0 + a * (s - s0) * (s - s0); };
    const double half = std::sqrt(S0 * (std::exp(3.84 / n) - 1) / a);
    const auto [lo, hi] = likelihood_interval(sse, s0, 0, 3, n);
    BOOST_TEST(lo == s0 - half, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(hi == s0 + half, boost::test_tools::tolerance(1e-9));
    // a grid that stops inside the interval: its end is returned
    const auto [lo2, hi2] = likelihood_interval(sse, s0, 1.0, 1.5, n);
    BOOST_TEST(lo2 == 1.0);
    BOOST_TEST(hi2 == 1.5);
}

BOOST_AUTO_TEST_CASE(a_strength_interval_against_the_plausible_range) {
    // clay_cohesion is plausible up to 1.2 J/m^2 (Bo <= 10 at the wettest heavy loam, PLAUSIBLE_RANGES.md)
    const soildem::Candidate& clay = soildem::find_candidate("clay_cohesion");
    BOOST_TEST(clay.plausible.low == 0.0);
    BOOST_TEST(clay.plausible.high == 1.2);
    using soildem::Plausibility;
    BOOST_TEST((soildem::plausibility(clay, 0.7, 0.5, 0.9) == Plausibility::inside));
    BOOST_TEST((soildem::plausibility(clay, 1.1, 0.9, 1.6) == Plausibility::partly_outside));
    BOOST_TEST((soildem::plausibility(clay, 1.55, 1.3, 2.2) == Plausibility::outside));
    BOOST_TEST((soildem::plausibility(clay, 1.0, NAN, NAN) == Plausibility::inside));   // no interval: the point
    BOOST_TEST((soildem::plausibility(clay, 1.5, NAN, 1.6) == Plausibility::outside));  // a NaN end: the point there
    // every candidate's range is ordered, and its source and yardstick are stated
    for (const auto& c : soildem::candidates()) {
        BOOST_TEST(c.plausible.low < c.plausible.high);
        BOOST_TEST(!c.plausible.source.empty());
        BOOST_TEST(!c.plausible.yardstick.empty());
    }
}
