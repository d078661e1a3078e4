// What a diagnosis scores, the measurement it proposes, the candidates' alternative mappings and the joint refit,
// case by case on hand-made numbers (no simulation): soils/src/diagnose_screen.hpp, next_measurement.hpp,
// candidates.hpp, diagnose.hpp (joint_refit on an analytic response). Each expected value is worked out in the
// comment beside it.
#define BOOST_TEST_MODULE diagnose_screen
#include <boost/test/unit_test.hpp>

#include "soils/src/candidates.hpp"
#include "soils/src/diagnose.hpp"
#include "soils/src/diagnose_screen.hpp"
#include "soils/src/next_measurement.hpp"

#include <cmath>

using namespace soildem;

namespace {
Condition row(const std::string& soil, double moisture, double angle, double lo, double hi) {
    Condition c;
    c.soil = soil;
    c.moisture_pct = moisture;
    c.angle_deg = angle;
    c.angle_min_deg = lo;
    c.angle_max_deg = hi;
    return c;
}
}  // namespace

BOOST_AUTO_TEST_CASE(reach_is_the_standing_fill) {
    ReposeConfig c;  // the paper's: 60 mm fill on a 130 mm base, atan(120/130) = 42.709 deg
    BOOST_TEST(reach_deg(c) == std::atan(0.12 / 0.13) * 180 / M_PI, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(reach_deg(c) == 42.709, boost::test_tools::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(only_a_range_wholly_above_the_reach_is_left_out) {
    // Table 4's heavy loam at 28.5 %: 58.8 (57.5-60.3) deg, wholly above 42.7: out. A range straddling the reach
    // (41-44) stays, and so does one below.
    const std::vector<Condition> rows = {row("heavy loam", 28.5, 58.8, 57.5, 60.3), row("loam", 20, 42.5, 41, 44),
                                         row("sandy loam", 10, 15.1, 14, 16)};
    const auto out = out_of_reach(rows, 42.709);
    BOOST_TEST_REQUIRE(out.size() == 1u);
    BOOST_TEST(out[0].index == 0u);
    BOOST_TEST(out[0].row.soil == "heavy loam");
    BOOST_TEST(out[0].reason.find("42.7") != std::string::npos);
    BOOST_TEST(out[0].reason.find("57.5–60.3") != std::string::npos);
    // without a range, the angle itself decides and is what the reason names
    const auto bare = out_of_reach({row("x", 10, 50, NAN, NAN)}, 42.709);
    BOOST_TEST_REQUIRE(bare.size() == 1u);
    BOOST_TEST(bare[0].reason.find("measured 50.0°") != std::string::npos, bare[0].reason);
    BOOST_TEST(bare[0].reason.find("nan") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_column_is_right_censored_at_its_own_angle) {
    BOOST_TEST(is_column("standing_column"));
    BOOST_TEST(is_column("sagged_column"));
    BOOST_TEST(!is_column("heap"));
    BOOST_TEST(!is_column(""));  // a journal line from before heap_state: its own angle
    // a column showing 31 deg against a measured 35: its angle is at least 31, so 35 is consistent: no error
    BOOST_TEST(scored_angle(31.0, "sagged_column", 35.0) == 35.0);
    // against a measured 25 it is 6 deg too steep at the least, as a heap at 31 would be
    BOOST_TEST(scored_angle(31.0, "standing_column", 25.0) == 31.0);
    BOOST_TEST(scored_angle(31.0, "heap", 35.0) == 31.0);
    BOOST_TEST(scored_angle(31.0, "standing_column", NAN) == 31.0);  // nothing measured: what it shows
}

BOOST_AUTO_TEST_CASE(baseline_warnings_count_what_the_journal_knows) {
    // Scenario A's baseline as its issue reports it: 657-796 of ~970 spilled (68-82 %), no settle at rest.
    std::vector<RunHealth> runs = {{657.0 / 970, 0}, {796.0 / 970, 0}};
    auto w = baseline_warnings(runs, {"heap", "heap"});
    BOOST_TEST_REQUIRE(w.size() == 2u);
    BOOST_TEST(w[0].find("2 of 2 runs") != std::string::npos);
    BOOST_TEST(w[0].find("mean 75 %") != std::string::npos);  // (67.7 + 82.1) / 2 = 74.9
    BOOST_TEST(w[1].find("2 of 2 runs") != std::string::npos);
    // one of two spilled most: not "most runs" (more than half), and a settled pair: nothing to say
    runs = {{0.7, 1}, {0.1, 1}};
    BOOST_TEST(baseline_warnings(runs, {"heap", "heap"}).empty());
    // unknown health (old journal lines) says nothing; three columns of four do
    w = baseline_warnings({{}, {}, {}, {}}, {"standing_column", "sagged_column", "standing_column", "heap"});
    BOOST_TEST_REQUIRE(w.size() == 1u);
    BOOST_TEST(w[0].find("3 of 4 runs") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(proposals_change_one_covariate_of_the_median_row) {
    std::vector<Condition> rows = {row("a", 10, 20, 19, 21), row("b", 16, 30, 29, 31), row("c", 30, 25, 23, 27)};
    for (auto& r : rows) r.covariates = {{"clay_pct", 30}, {"wall_roughness", 0.4}};
    BOOST_TEST(median_row(rows) == 2u);  // angles 20, 30, 25: the median is 25, row c
    const auto p = proposals(rows[2], 5e-3, true);
    // diameter 4 and 6.25 mm (0.8x, 1.25x of the baseline's 5 mm: the row has none), roughness 1.6 (0.4 is the
    // row's own), moisture 5 (30 is the row's own), clay 5 and 60: 6 proposals
    BOOST_TEST_REQUIRE(p.size() == 6u);
    BOOST_TEST(p[0].covariate == "particle_diameter_m");
    BOOST_TEST(p[0].value == 4e-3, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(p[0].row.covariate("particle_diameter_m", 0) == 4e-3, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(p[2].covariate == "wall_roughness");
    BOOST_TEST(p[2].value == 1.6);
    BOOST_TEST(p[2].row.covariate("wall_roughness", 0) == 1.6);
    BOOST_TEST(p[3].covariate == "moisture_pct");
    BOOST_TEST(p[3].row.moisture_pct == 5);
    BOOST_TEST(p[3].row.covariate("clay_pct", 0) == 30);  // the rest of the row as it was
    BOOST_TEST(std::isnan(p[3].row.angle_deg));           // not measured
    BOOST_TEST(proposals(rows[2], 5e-3, false).size() == 4u);  // no clay column: no other soil proposed
}

BOOST_AUTO_TEST_CASE(measurement_sd_is_the_median_range_over_four) {
    const std::vector<Condition> rows = {row("a", 1, 0, 0, 2), row("b", 1, 0, 0, 4), row("c", 1, 0, 0, 40)};
    BOOST_TEST(measurement_sd(rows) == 1.0);  // ranges 2, 4, 40: median 4, / 4
}

BOOST_AUTO_TEST_CASE(the_next_measurement_is_where_two_tied_candidates_differ_most) {
    // two proposals, three candidates. Proposal 0: 20, 21, 20.5 deg (largest pair 1 deg); proposal 1: 20, 20, 26
    // (6 deg between a and c, and between b and c). sd 1 over 4 seeds, sigma_m 0.5:
    // noise = sqrt((1 + 1)/4 + 0.25) = sqrt(0.75) = 0.8660; z = 6 / 0.8660 = 6.928 for (a, c), the first pair found.
    std::vector<Proposal> props(2);
    props[0].covariate = "wall_roughness";
    props[1].covariate = "clay_pct";
    props[1].value = 60;
    const std::vector<std::string> names = {"a", "b", "c"};
    const std::vector<std::vector<double>> mean = {{20, 21, 20.5}, {20, 20, 26}}, sd = {{1, 1, 1}, {1, 1, 1}};
    const NextMeasurement m = choose_next_measurement(props, names, mean, sd, 4, 0.5);
    BOOST_TEST_REQUIRE(m.found);
    BOOST_TEST(m.proposal.covariate == "clay_pct");
    BOOST_TEST(m.candidate_a == "a");
    BOOST_TEST(m.candidate_b == "c");
    BOOST_TEST(m.difference_deg == 6.0);
    BOOST_TEST(m.z == 6 / std::sqrt(0.75), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(m.decisive);
    BOOST_TEST(m.predicted_deg == mean[1]);
    // a difference of 1 deg against that noise (z = 1.15) is found but not decisive
    const NextMeasurement weak = choose_next_measurement({props[0]}, names, {mean[0]}, {sd[0]}, 4, 0.5);
    BOOST_TEST(weak.found);
    BOOST_TEST(!weak.decisive);
    BOOST_TEST(weak.z == 1 / std::sqrt(0.75), boost::test_tools::tolerance(1e-12));
    // one candidate, or no proposal: nothing to choose
    BOOST_TEST(!choose_next_measurement(props, {"a"}, {{20}, {20}}, {{1}, {1}}, 4, 0.5).found);
    BOOST_TEST(!choose_next_measurement({}, names, {}, {}, 4, 0.5).found);
}

BOOST_AUTO_TEST_CASE(alternative_mappings_of_clay_cohesion) {
    // f = x e^(1 - x), x = moisture/20 %: 0 dry, 1 at the optimum, 2/e at twice it
    BOOST_TEST(moisture_optimum_factor(0) == 0.0);
    BOOST_TEST(moisture_optimum_factor(20) == 1.0);
    BOOST_TEST(moisture_optimum_factor(40) == 2 * std::exp(-1.0), boost::test_tools::tolerance(1e-15));
    // the wettest heavy loam (52.5 % clay, 28.5 %) at s = 1 J/m^2: clay x moisture 1.75 x 1.425 = 2.494 J/m^2; the
    // optimum 1.75 x 1.425 e^(-0.425) = 1.630; clay alone 1.75
    Condition r;
    r.moisture_pct = 28.5;
    r.covariates = {{"clay_pct", 52.5}};
    const auto w = [&](const char* name, const Condition& row) {
        ReposeConfig c;
        c.model = parse_combination("HSD-coulomb-constant");
        find_candidate(name).apply(c, row, 1.0);
        return c.particle_particle.added_work_of_adhesion;
    };
    BOOST_TEST(w("clay_cohesion", r) == 1.75 * 1.425, boost::test_tools::tolerance(1e-14));
    BOOST_TEST(w("clay_cohesion_optimum", r) == 1.75 * 1.425 * std::exp(-0.425), boost::test_tools::tolerance(1e-14));
    BOOST_TEST(w("clay_cohesion_clay_only", r) == 1.75, boost::test_tools::tolerance(1e-14));
    r.moisture_pct = 20;  // at the optimum the three mappings agree
    BOOST_TEST(w("clay_cohesion_optimum", r) == w("clay_cohesion", r), boost::test_tools::tolerance(1e-14));
    BOOST_TEST(w("clay_cohesion_clay_only", r) == w("clay_cohesion", r), boost::test_tools::tolerance(1e-14));
    // one effect, three mappings; "all" tries the primary five, "all+mappings" seven
    BOOST_TEST(effect_of(find_candidate("clay_cohesion_optimum")) == "clay_cohesion");
    BOOST_TEST(effect_of(find_candidate("clay_cohesion")) == "clay_cohesion");
    BOOST_TEST(parse_candidates("all").size() == 5u);
    BOOST_TEST(parse_candidates("all+mappings").size() == 7u);
    // their plausible ceilings: Bo = 3.46 s f <= 10 at the largest f over Table 4's conditions (PLAUSIBLE_RANGES.md),
    // f from the mappings themselves; each ceiling is that bound to two significant figures (within 5 %: clay
    // cohesion's 1.16 is written 1.2, the mappings' 1.66 and 1.65 are written 1.65)
    const auto table4 = read_conditions(SOILDEM_SOILS_DIR "/data/table4_conditions.csv");
    for (const char* name : {"clay_cohesion", "clay_cohesion_optimum", "clay_cohesion_clay_only"}) {
        double f = 0;
        for (const auto& c : table4) f = std::max(f, w(name, c));  // w at s = 1 is f
        const double bound = 10 / (3.46 * f), ceiling = find_candidate(name).plausible.high;
        BOOST_TEST(std::abs(ceiling - bound) <= 0.05 * bound, name << ": " << ceiling << " vs " << bound);
    }
}

namespace {
// A response linear in two strengths, p_i = 10 + 3 s1 x_i + 2 s2: linear interpolation on any grid is exact, so the
// joint refit must find the joint least squares, here the strengths the "measurements" were made with.
struct Linear {
    std::vector<double> x;
    std::vector<double> operator()(const std::vector<double>& s) const {
        std::vector<double> p;
        for (double xi : x) p.push_back(10 + 3 * s[0] * xi + 2 * s[1]);
        return p;
    }
};
std::vector<Condition> measured_by(const Linear& f, double s1, double s2) {
    std::vector<Condition> rows;
    for (double a : f({s1, s2})) rows.push_back(row("s", 10, a, a - 0.5, a + 0.5));
    return rows;
}
const std::vector<std::vector<double>> kGrids = {{0, 0.25, 0.5, 1}, {0, 0.5, 1, 2}};
}  // namespace

BOOST_AUTO_TEST_CASE(joint_refit_finds_the_joint_least_squares) {
    // x = 0..5: the two directions correlate (cos 0.83), so each pass leaves 0.68 of the error; a greedy start
    // (s1 = 0.8 took part of s2's effect, s2 = 0) reaches (0.5, 1.0) to 1e-6 in a few dozen passes
    const Linear f{{0, 1, 2, 3, 4, 5}};
    const auto rows = measured_by(f, 0.5, 1.0);
    const JointRefit j = joint_refit(kGrids, {0.8, 0}, f, rows, 200, 1e-9);
    BOOST_TEST(j.converged);
    BOOST_TEST(j.strengths[0] == 0.5, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(j.strengths[1] == 1.0, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(j.rmse_deg < 1e-5);
    // three passes (the default) land where exact coordinate descent does after three passes: for this linear model
    // each step has a closed form, s1 = sum x (m - 10 - 2 s2) / (3 sum x^2), s2 = (mean m - 10 - 3 s1 mean x) / 2
    const JointRefit three = joint_refit(kGrids, {0.8, 0}, f, rows);
    BOOST_TEST(three.passes == 3);
    double s1 = 0.8, s2 = 0, sxm = 0, sxx = 0, mean_m = 0, mean_x = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double x = f.x[i], m = rows[i].angle_deg;
        sxm += x * (m - 10), sxx += x * x, mean_m += m / rows.size(), mean_x += x / rows.size();
    }
    for (int pass = 0; pass < 3; ++pass) {
        s1 = (sxm - 2 * s2 * mean_x * rows.size()) / (3 * sxx);
        s2 = (mean_m - 10 - 3 * s1 * mean_x) / 2;
    }
    BOOST_TEST(three.strengths[0] == s1, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(three.strengths[1] == s2, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(joint_refit_leaves_out_unstable_grid_points) {
    // the runs at s2 = 2 went unstable (NaN): the line is fitted on the other three points and still finds 1.0; an
    // effect whose every point but one is unstable keeps its strength
    const Linear f{{-2.5, -1.5, -0.5, 0.5, 1.5, 2.5}};
    const auto rows = measured_by(f, 0.5, 1.0);
    const auto unstable_at = [&](double bad) {
        return [&f, bad](const std::vector<double>& s) {
            std::vector<double> p = f(s);
            if (s[1] >= bad) p[0] = NAN;
            return p;
        };
    };
    const JointRefit j = joint_refit(kGrids, {0.8, 0}, unstable_at(2), rows, 10, 1e-6);
    BOOST_TEST(j.strengths[1] == 1.0, boost::test_tools::tolerance(1e-6));
    const JointRefit k = joint_refit(kGrids, {0.8, 0.7}, unstable_at(0.5), rows, 10, 1e-6);
    BOOST_TEST(k.strengths[1] == 0.7);  // one stable point (0) left: not fitted, not dropped
}

BOOST_AUTO_TEST_CASE(joint_refit_of_orthogonal_effects_takes_one_pass) {
    // x centred (-2.5..2.5): the directions are orthogonal, the first pass is exact and the second (counted) moves
    // nothing
    const Linear f{{-2.5, -1.5, -0.5, 0.5, 1.5, 2.5}};
    const auto rows = measured_by(f, 0.5, 1.0);
    const JointRefit j = joint_refit(kGrids, {0.8, 0}, f, rows, 10, 1e-6);
    BOOST_TEST(j.converged);
    BOOST_TEST(j.passes == 2);
    BOOST_TEST(j.strengths[0] == 0.5, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(j.strengths[1] == 1.0, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(joint_refit_stays_on_the_grids) {
    // data made with s2 = 3, beyond its grid's end 2: s2 stops at 2, s1 then takes what it can of the rest
    const Linear f{{-2.5, -1.5, -0.5, 0.5, 1.5, 2.5}};
    const JointRefit j = joint_refit(kGrids, {0.5, 1}, f, measured_by(f, 0.5, 3.0), 10, 1e-6);
    BOOST_TEST(j.strengths[1] == 2.0);
    BOOST_TEST(j.strengths[0] == 0.5, boost::test_tools::tolerance(1e-6));  // orthogonal: unaffected
}

namespace {
/// A tried candidate whose every grid point predicts `now + s * direction` (linear in s, so the additive screen is exact).
CandidateScore linear_score(const std::string& name, const std::vector<double>& direction, double now, double fitted) {
    CandidateScore c;
    c.name = name;
    c.grid = find_candidate(name).grid;
    for (double g : c.grid) {
        std::vector<double> p;
        for (double x : direction) p.push_back(now + g * x);
        c.grid_deg.push_back(p);
    }
    c.strength = fitted;
    return c;
}
}  // namespace

BOOST_AUTO_TEST_CASE(pair_screen_finds_two_effects_from_their_single_fits) {
    // six rows, the model going in at 10 deg everywhere; rolling shifts every row by 2 s, clay by s x_r
    // (x = 0..5), capillary by s (2 + x_r + (-1)^r), and clay's optimum mapping by s x_r as well. The data: rolling
    // 0.2 + clay 0.7, so 10.4 + 0.7 x. The single fits start far off (rolling at its grid's end 0.35, clay at 0):
    // the screen must pick (rolling, clay), never pair clay with its own alternative mapping (one effect), and
    // reach 0.2 and 0.7: the directions correlate (cos 0.83), so each coordinate pass leaves 0.68 of the error
    // and the 1e-4 stopping step leaves at most ~2e-4 of a grid's range (0.35, 4): 1e-3 of the range is asserted.
    const std::vector<double> x = {0, 1, 2, 3, 4, 5}, uniform(6, 2.0);
    std::vector<double> capillary;
    for (std::size_t r = 0; r < x.size(); ++r) capillary.push_back(2 + x[r] + (r % 2 ? -1.0 : 1.0));
    std::vector<Condition> rows;
    for (double xi : x) rows.push_back(row("s", 10, 10 + 2 * 0.2 + 0.7 * xi, 9, 20));
    const std::vector<CandidateScore> scores = {linear_score("rolling_resistance", uniform, 10, 0.35),
                                                linear_score("capillary_cohesion", capillary, 10, 0.3),
                                                linear_score("clay_cohesion", x, 10, 0),
                                                linear_score("clay_cohesion_optimum", x, 10, 0.7)};
    const PairSearch p = screen_pairs(scores, std::vector<double>(6, 10.0), rows, 0);
    BOOST_TEST(p.a == "rolling_resistance");
    BOOST_TEST(p.b == "clay_cohesion");  // not clay_cohesion_optimum, which fits as well: scores' order decides a tie
    BOOST_TEST(std::abs(p.screen_strength_a - 0.2) <= 1e-3 * 0.35);
    BOOST_TEST(std::abs(p.screen_strength_b - 0.7) <= 1e-3 * 4);
    // a fit to below 1e-3 deg RMSE: SSE < 6e-6, under the BIC's floor of n (0.01 deg)^2 = 6e-4, so its BIC is the
    // floor's, n ln(1e-4) + 2 ln n = -51.68 (two strengths more than the model going in)
    BOOST_TEST(p.screen_rmse_deg < 1e-3);
    BOOST_TEST(p.screen_bic == 6 * std::log(1e-4) + 2 * std::log(6.0), boost::test_tools::tolerance(1e-12));
    // one candidate alone (or one effect in two mappings) has no pair
    BOOST_TEST(screen_pairs({scores[2], scores[3]}, std::vector<double>(6, 10.0), rows, 0).a.empty());
}
