// Suite: the exercises of the lessons (verification/lessons/*.md). Each exercise's answer is
//   1. computed with soildem's library (the two-body driver run_two_body, a law driven directly, the heap
//      measurement, or the committed study's runs),
//   2. compared with an independent closed form (verification/closed_forms.hpp, or one derived here with its
//      source), at the tolerance stated with it, and
//   3. compared with the number printed in the lesson, on the line `**Answer N.k:** ... = <number> <unit>`:
//      the text must be the computed value rounded to the digits it prints (half a unit of its last digit),
//      so the day the code and the text disagree this suite fails.
// Lesson 9 reads the committed Table 4 diagnosis (paper/diagnosis/), the code's own output.
// The LAMMPS peer run of lesson 2 is data (peer-runs/lammps_*.csv, made by peer-runs/lammps_tsuji.sh).
#define BOOST_TEST_MODULE lessons
#include "common.hpp"
#include "verification/lessons/lessons.hpp"

#include "contact_laws/parameters.hpp"
#include "repose/measure.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <vector>

using namespace soildem;
using namespace soildem::test;
namespace ls = soildem::lessons;

namespace {

// ---- the answers printed in the lessons ---------------------------------------------------------------
struct Printed {
    double value = 0;
    double half_unit = 0;  ///< half a unit of the last printed digit
};

/// The number after the first " = " on the lesson's line `**Answer <tag>:** ...`.
Printed printed_answer(const std::string& lesson, const std::string& tag) {
    const std::string path = std::string(SOILDEM_LESSONS_DIR) + "/" + lesson;
    std::ifstream in(path);
    BOOST_REQUIRE_MESSAGE(in, "cannot open lesson " << path);
    const std::string key = "**Answer " + tag + ":**";
    const std::regex number(R"(= ([-+]?[0-9]+(\.([0-9]+))?(e([-+]?[0-9]+))?))");
    std::string line;
    int found = 0;
    Printed p;
    while (std::getline(in, line)) {
        if (line.rfind(key, 0) != 0) continue;
        ++found;
        std::smatch m;
        BOOST_REQUIRE_MESSAGE(std::regex_search(line, m, number), lesson << ": no '= <number>' on the line of Answer " << tag);
        p.value = std::stod(m[1].str());
        const int decimals = m[3].matched ? static_cast<int>(m[3].length()) : 0;
        const int exponent = m[5].matched ? std::stoi(m[5].str()) : 0;
        p.half_unit = 0.5 * std::pow(10.0, exponent - decimals);
    }
    BOOST_REQUIRE_MESSAGE(found == 1, lesson << ": " << found << " lines start with " << key << " (need exactly one)");
    return p;
}

/// The computed answer, rounded to the digits the lesson prints, must be the printed number.
void check_text(double computed, const std::string& lesson, const std::string& tag) {
    const Printed p = printed_answer(lesson, tag);
    BOOST_REQUIRE_MESSAGE(computed == p.value || (p.value != 0 && p.half_unit <= 5e-3 * std::abs(p.value)),
                          "Answer " << tag << " in " << lesson << " must print at least 3 significant digits (or the exact integer): " << p.value);
    const double err = std::abs(computed - p.value);
    BOOST_TEST_MESSAGE("Answer " << tag << " (" << lesson << "): computed " << std::setprecision(8) << computed
                                 << ", printed " << p.value << " (+-" << p.half_unit << ")");
    BOOST_CHECK_MESSAGE(err <= p.half_unit * (1 + 1e-9), "Answer " << tag << " in " << lesson << " prints " << p.value
                                                                   << " but the code computes " << computed);
}

const Body kGrain = ls::grain();
const double kMass = kGrain.mass();
// the pair's constants from E, nu, R, rho (not from the library's mixing)
const double kEStar = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35);
const double kRStar = kGrain.radius / 2;
const double kMStar = cf::sphere_mass(2.5e-3, 2650) / 2;
const double kLinearK = 1.4e6 * 5e-3 / 2;  // Rocky's E d/2 for two equal spheres [N/m]

ModelChoice model(NormalId n, TangentialId t = law_id<NoFriction>, CohesionId c = law_id<NoCohesion>) {
    return {n, t, c, law_id<NoRolling>};
}
TwoBodyResult collide(const ModelChoice& m, const InteractionSpec& spec, double v) {
    return run_two_body(collision_setup(m, spec, kGrain, kGrain, v, 0, 0));
}
InteractionSpec elastic() {
    InteractionSpec s;
    s.restitution = 1;
    return s;
}

}  // namespace

// ---- Lesson 1: Hertz against a linear spring -------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lesson1_hertz_contact_time_and_equivalent_stiffness) {
    const std::string L = "01-hertz-vs-linear.md";
    // 1.1 Hertz contact time of two grains at 1 m/s (Johnson 1985 ch. 11).
    const double tc = collide(model(law_id<HertzSpringDashpot>), elastic(), 1.0).contact_time;
    check_rel(tc, cf::hertz_contact_time(kMStar, kRStar, kEStar, 1.0), 0.005, "1.1 Hertz t_c at 1 m/s");
    check_text(tc, L, "1.1");
    // 1.2 the equivalent linear stiffness at 1 m/s: the K whose linear spring reaches Hertz's maximum overlap,
    // by bisection on LSD's stiffness in the driver, against K = m* v^2 / s_max^2 with Hertz's
    // s_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5) (Johnson 1985 ch. 11), 0.5 %.
    const double s_hertz = collide(model(law_id<HertzSpringDashpot>), elastic(), 1.0).max_overlap;
    double lo = 1, hi = 1e5;
    for (int i = 0; i < 40; ++i) {
        InteractionSpec spec = elastic();
        spec.stiffness = std::sqrt(lo * hi);
        (collide(model(law_id<LinearSpringDashpot>), spec, 1.0).max_overlap > s_hertz ? lo : hi) = spec.stiffness;
    }
    const double k_eq = std::sqrt(lo * hi);
    check_rel(k_eq, kMStar / std::pow(cf::hertz_max_overlap(kMStar, kRStar, kEStar, 1.0), 2), 0.005, "1.2 equivalent stiffness");
    check_text(k_eq, L, "1.2");
    // ... and the default E d/2 is stiffer: its contact time pi sqrt(m*/K), 0.5 %
    const double t_lin = collide(model(law_id<LinearSpringDashpot>), elastic(), 1.0).contact_time;
    check_rel(t_lin, cf::lsd_contact_time(kMStar, kLinearK, 0), 0.005, "1.3 linear t_c at K = E d/2");
    check_text(t_lin, L, "1.3");
}

// ---- Lesson 2: restitution -------------------------------------------------------------------------------
namespace {
struct PeerRow {
    double t, s, f, v;
};
std::vector<std::vector<double>> read_csv(const std::string& name) {
    std::ifstream in(std::string(SOILDEM_PEER_RUNS_DIR) + "/" + name);
    BOOST_REQUIRE_MESSAGE(in, "cannot open peer run " << name);
    std::vector<std::vector<double>> rows;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::istringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    BOOST_REQUIRE(!rows.empty());
    return rows;
}
}  // namespace

BOOST_AUTO_TEST_CASE(lesson2_damping_input_is_not_a_restitution) {
    const std::string L = "02-restitution.md";
    // 2.1 LAMMPS `damping tsuji` with input 0.5 (the peer run): the rebound speed over the approach speed,
    // against the dimensionless unclipped damped-Hertz impact at LAMMPS's alpha(0.5) (Antypov & Elliott 2011:
    // eps depends on alpha alone), 0.5 %.
    const auto series = read_csv("lammps_hertz_tsuji_e0.5.csv");
    const double e_lammps = series.back()[3] / 0.5;
    const double e_ode = cf::damped_hertz_impact(ls::lammps_tsuji_alpha(0.5), false).eps;
    check_rel(e_lammps, e_ode, 0.005, "2.1 LAMMPS tsuji, input 0.5: returned restitution vs the ODE at its alpha");
    check_text(e_lammps, L, "2.1");
    // every input and speed of the summary against the ODE (1 %), and speed-independent (0.1 %)
    for (const auto& row : read_csv("lammps_tsuji_summary.csv")) {
        check_rel(row[2], cf::damped_hertz_impact(ls::lammps_tsuji_alpha(row[0]), false, 1e-3).eps, 0.01,
                  "LAMMPS tsuji input " + std::to_string(row[0]) + " at " + std::to_string(row[1]) + " m/s");
        if (row[0] == 0.5) check_rel(row[2], e_lammps, 0.001, "LAMMPS tsuji 0.5: the same at " + std::to_string(row[1]) + " m/s");
    }
    // 2.2 soildem's HSD with eps = 0.5 returns 0.5 at every speed (it solves alpha for the clipped force).
    InteractionSpec spec;
    spec.restitution = 0.5;
    for (double v : {0.05, 0.5, 2.0})
        check_rel(collide(model(law_id<HertzSpringDashpot>), spec, v).restitution, 0.5, 0.01,
                  "2.2 HSD eps 0.5 at " + std::to_string(v) + " m/s");
    // 2.2 (the answer) the alpha the unclipped Tsuji form needs for 0.5: sqrt(5) (-ln e)/sqrt(pi^2 + ln^2 e)
    // (Antypov & Elliott 2011), checked on the same ODE; LAMMPS's polynomial is a factor sqrt(2) below it.
    const double alpha_u = cf::hsd_unclipped_alpha(0.5);
    check_rel(cf::damped_hertz_impact(alpha_u, false).eps, 0.5, 0.002, "alpha_u(0.5) returns 0.5 unclipped");
    check_text(alpha_u, L, "2.2");
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9})
        check_rel(ls::lammps_tsuji_alpha(e) * std::sqrt(2.0), cf::hsd_unclipped_alpha(e), 0.01,
                  "LAMMPS alpha(e) sqrt(2) vs the unclipped alpha at e = " + std::to_string(e));
    // 2.3 Walton-Braun (HLS) eps = 0.5 at 0.5 m/s: the residual overlap s0 = s_max (1 - K1/K2) (Walton & Braun
    // 1986), 1 % (the driver reads it one step late).
    const auto r = collide(model(law_id<HystereticLinearSpring>), spec, 0.5);
    check_rel(r.restitution, 0.5, 0.005, "2.3 HLS eps");
    check_rel(r.residual_overlap, cf::hls_residual_overlap(kMStar, kLinearK, kLinearK / 0.25, 0.5), 0.01, "2.3 HLS s0");
    check_text(r.residual_overlap, L, "2.3");
}

// ---- Lesson 3: friction ---------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lesson3_oblique_impact_and_masing_loop) {
    const std::string L = "03-friction.md";
    // Chung & Ooi (2011) test 4: Al-oxide sphere on an Al-alloy wall, |V| = 3.9 m/s, mu = 0.092, eps = 0.98.
    const Body ball = sphere(2.5e-3, 380e9, 0.23, 4000);
    auto impact = [&](TangentialId t, double theta_deg) {
        InteractionSpec spec;
        spec.restitution = 0.98;
        spec.friction_static = spec.friction_dynamic = 0.092;
        const double th = theta_deg * cf::pi / 180;
        auto setup = collision_setup(model(law_id<HertzSpringDashpot>, t), spec, ball, std::nullopt, 3.9 * std::cos(th),
                                     3.9 * std::sin(th), 0);
        setup.wall = Material{70e9, 0.33, 2700};
        return run_two_body(setup);
    };
    // 3.1 gross sliding at 60 deg: e_t = 1 - mu (1 + eps)/tan(theta) for every tangential law (Maw et al. 1976;
    // Chung & Ooi 2011), 1 %.
    const double et_cf = cf::oblique_tangential_restitution(0.092, 0.98, 60 * cf::pi / 180);
    double et_mindlin = 0;
    for (auto t : {law_id<CoulombLimit>, law_id<LinearSpringCoulomb>, law_id<MindlinDeresiewicz>}) {
        const double et = impact(t, 60).tangential_restitution;
        check_rel(et, et_cf, 0.01, std::string("3.1 e_t at 60 deg, ") + std::string(to_string(t)));
        if (t == law_id<MindlinDeresiewicz>) et_mindlin = et;
    }
    check_text(et_mindlin, L, "3.1");
    // Below arctan(3.5 mu (1 + eps)) = 32.5 deg the Coulomb limit (no tangential spring) ends rolling: e_t = 5/7.
    check_rel(impact(law_id<CoulombLimit>, 20).tangential_restitution, 5.0 / 7.0, 0.01, "Coulomb limit at 20 deg: 5/7");
    // 3.2 the Masing loop of `soildem force-curve --normal HSD --tangential mindlin --path tangential
    // --max-overlap 1e-4 --max-tangential 6e-5` (two grains, mu_s = 0.75): the work it dissipates per cycle,
    // the law driven as force-curve drives it (virgin to +A, then -A, then +A), against Mindlin & Deresiewicz's
    // (Johnson 1985 sec. 7.2) closed form, written in the displacement amplitude U = A/delta_max:
    // W = (24 mu^2 N^2/(5 k_t0)) [(1 - U)^(5/2) - 1 + (5U/4)(1 + (1 - U)^(3/2))], delta_max = 3 mu N/(2 k_t0).
    const double mu = 0.75, s = 1e-4, amp = 6e-5;
    const double g_star = 1.4e6 / (2 * 1.35) / (2 * (2 - 0.35));  // G* = G/(2(2 - nu)) for two equal spheres
    const double a = std::sqrt(kRStar * s), n = 4.0 / 3.0 * kEStar * std::sqrt(kRStar) * std::pow(s, 1.5);
    const double kt0 = 8 * g_star * a, delta_max = 1.5 * mu * n / kt0, u = amp / delta_max;
    const double w_cf = 24 * mu * mu * n * n / (5 * kt0) * (std::pow(1 - u, 2.5) - 1 + 1.25 * u * (1 + std::pow(1 - u, 1.5)));
    InteractionSpec spec;
    spec.restitution = 1;       // no tangential dashpot: the loop is the micro-slip alone
    spec.friction_static = mu;  // the force-curve default (mu_d 0.25 only acts in gross sliding)
    const auto p = MindlinDeresiewicz::make(mix(kGrain.material, kGrain.material),
                                            sphere_sphere(kGrain.radius, kMass, kGrain.radius, kMass), spec);
    MindlinDeresiewicz::History h{};
    const int steps = 2000;  // per amplitude, as force-curve
    auto step = [&](double d) {
        Kinematics k;
        k.n = Vec3::UnitX();
        k.s = s;
        k.dt = 1e-6;
        k.v_t = Vec3(0, d / k.dt, 0);
        return MindlinDeresiewicz::force(p, h, k, NormalLoad{n, 2 * kEStar * a}).y();
    };
    double f = 0;
    for (int i = 0; i < steps; ++i) f = step(amp / steps);
    double work = 0;
    for (int i = 0; i < 4 * steps; ++i) {
        const double d = (i < 2 * steps ? -1 : 1) * amp / steps;
        const double f_new = step(d);
        work += -0.5 * (f + f_new) * d;
        f = f_new;
    }
    BOOST_TEST_MESSAGE("3.2 U = A/delta_max = " << u);
    check_rel(work, w_cf, 1e-4, "3.2 Masing loop work");
    check_text(work, L, "3.2");
}

// ---- Lesson 4: rolling resistance -----------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lesson4_rolling_to_rest_and_on_a_slope) {
    const std::string L = "04-rolling.md";
    const double g = ls::kGravity, v0 = 0.1, mu_r = 0.05, r = kGrain.radius;
    // 4.1 type A, rolling at v0 = 0.1 m/s without slip: stops after 7 v0^2/(10 mu_r g) (Ai et al. 2011), 2 %.
    const double t_stop = 7 * v0 / (5 * mu_r * g);
    const auto run = run_two_body(ls::floor_run(law_id<ConstantMomentRolling>, mu_r, v0, v0 / r, 0, 1.2 * t_stop));
    double x = 0, t_prev = 0, stop = -1;
    for (const Sample& s : run.series) {
        x += s.tangential_velocity * (s.t - t_prev);
        t_prev = s.t;
        if (s.tangential_velocity < 1e-4 * v0) {
            stop = x;
            break;
        }
    }
    BOOST_REQUIRE(stop > 0);
    check_rel(stop, cf::rolling_stop_distance(v0, mu_r, g), 0.02, "4.1 type A stop distance");
    check_text(stop, L, "4.1");
    // 4.2 a slope of 10 deg, mu_r = 0.1, rolling downhill: a = (5/7) g (sin b - mu_r cos b) (derived in the
    // lesson: m a = m g sin b - F, (2/5) m R^2 a/R = F R - mu_r N R), from the speed gained in 0.2 s, 1 %.
    const double beta = 10 * cf::pi / 180, mu_r2 = 0.1, t = 0.2, v_start = 0.01;
    const auto slope = run_two_body(ls::floor_run(law_id<ConstantMomentRolling>, mu_r2, v_start, v_start / r, beta, t));
    const double accel = (slope.first_after.velocity.x() - v_start) / t;
    check_rel(accel, 5.0 / 7.0 * g * (std::sin(beta) - mu_r2 * std::cos(beta)), 0.01, "4.2 acceleration on the slope");
    check_text(accel, L, "4.2");
    // ... and below arctan(mu_r) = 5.7 deg a type C sphere released at rest is held: its rolling spring winds
    // up (a few tens of um of roll) and it stops (speed < 1e-9 m/s after 0.5 s, where it would roll at
    // (5/7) g sin b t = 3 m/s without rolling resistance);
    // a smooth sphere (no rolling resistance) accelerates at (5/7) g sin b on any slope.
    const double gentle = 5 * cf::pi / 180;
    const auto held = run_two_body(ls::floor_run(law_id<ElasticPlasticRolling>, mu_r2, 0, 0, gentle, 0.5));
    BOOST_TEST_MESSAGE("type C at rest on 5 deg, mu_r 0.1: moved " << held.first_after.position.x() << " m, speed "
                                                                << held.first_after.velocity.x() << " m/s");
    BOOST_TEST(std::abs(held.first_after.position.x()) < 1e-4);
    BOOST_TEST(std::abs(held.first_after.velocity.x()) < 1e-9);
    const auto smooth = run_two_body(ls::floor_run(law_id<NoRolling>, 0, 0, 0, gentle, t));
    check_rel(smooth.first_after.velocity.x() / t, 5.0 / 7.0 * g * std::sin(gentle), 0.01, "smooth sphere on 5 deg");
}

// ---- Lesson 5: cohesion ---------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lesson5_jkr_pull_off_and_sticking_speed) {
    const std::string L = "05-cohesion.md";
    // surface energy gamma = 0.05 J/m^2 per surface: the work of adhesion of the pair is w = 2 gamma
    const double gamma = 0.05, w = 2 * gamma;
    InteractionSpec spec = elastic();
    spec.work_of_adhesion = w;
    // 5.1 pull-off of two grains, driven quasi-statically: load to 20 um, retreat past the neck's end; the most
    // tensile force against F_c = 1.5 pi w R* (Johnson, Kendall & Roberts 1971), 0.5 %.
    using Jkr = Combination<HertzSpringDashpot, NoFriction, JohnsonKendallRoberts, NoRolling>;
    const auto p = Jkr::make(mix(kGrain.material, kGrain.material), sphere_sphere(kGrain.radius, kMass, kGrain.radius, kMass), spec);
    Jkr::History h{};
    double f_min = 0;
    const double s_max = 20e-6, ds = 1e-9;
    Kinematics k;
    k.n = Vec3::UnitX();
    k.dt = 1e-6;
    for (double s = 0; s <= s_max; s += ds) {
        k.s = s;
        Jkr::force(p, h, k);
    }
    for (double s = s_max; s > -2 * std::abs(cf::jkr_separation_overlap(w, kRStar, kEStar)); s -= ds) {
        k.s = s;
        const auto c = Jkr::force(p, h, k);
        f_min = std::min(f_min, c.normal);
        if (!c.active) break;
    }
    check_rel(-f_min, cf::jkr_pull_off(w, kRStar), 0.005, "5.1 JKR pull-off");
    check_text(-f_min, L, "5.1");
    // 5.2 the sticking speed V_s, from one rebound in the driver at v = 0.03 m/s: V_s = sqrt(v^2 - v'^2) (the
    // energy balance of an elastic JKR impact), against V_s = sqrt(2 W/m*), W = 0.535442 F_c^(5/3) E*^(-2/3)
    // R*^(-1/3) (Thornton & Ning 1998's energy, the constant re-derived in analytic-checks.md), 1 %.
    const double v = 0.03;
    const auto r = collide(model(law_id<HertzSpringDashpot>, law_id<NoFriction>, law_id<JohnsonKendallRoberts>), spec, v);
    BOOST_REQUIRE(!r.stuck);
    const double vs = std::sqrt(v * v - std::pow(r.restitution * v, 2));
    check_rel(vs, cf::jkr_sticking_velocity(w, kRStar, kEStar, kMStar), 0.01, "5.2 JKR sticking speed");
    check_text(vs, L, "5.2");
}

// ---- Lesson 6: liquid bridges ---------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lesson6_liquid_bridge) {
    const std::string L = "06-liquid-bridges.md";
    // water (gamma = 0.072 N/m, theta = 0), a bridge of V = 1e-10 m^3 (0.1 mm^3) between two grains
    InteractionSpec spec = elastic();
    spec.bridge_surface_tension = 0.072;
    spec.bridge_volume = 1e-10;
    const PairGeometry geo = sphere_sphere(kGrain.radius, kMass, kGrain.radius, kMass);
    const auto p = LiquidBridge::make(mix(kGrain.material, kGrain.material), geo, spec);
    // 6.1 Bond number of the bridge at contact: F0/(m g), F0 = 2 pi R gamma cos(theta), R = 2R1R2/(R1+R2)
    // (Willett et al. 2000), 1e-9
    LiquidBridge::History h{};
    Kinematics k;
    k.s = 0;
    const double f0 = -LiquidBridge::force(p, h, k).force;
    const double bo = f0 / (kMass * ls::kGravity);
    check_rel(f0, cf::bridge_contact_force(cf::bridge_radius(2.5e-3, 2.5e-3), 0.072, 0), 1e-9, "6.1 bridge F0");
    check_text(bo, L, "6.1");
    // 6.2 rupture distance: the largest gap at which the bridge (formed on touching) still pulls, by bisection
    // on the law, against Lian et al. (1993) s_c = (1 + theta/2) V^(1/3), 1e-9.
    double lo = 0, hi = 1e-2;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        LiquidBridge::History hb{};
        Kinematics kt;
        kt.s = 0;
        LiquidBridge::force(p, hb, kt);  // touch: the bridge forms
        kt.s = -mid;
        (LiquidBridge::force(p, hb, kt).force < 0 ? lo : hi) = mid;
    }
    check_rel(lo, cf::bridge_rupture_distance(0, 1e-10), 1e-9, "6.2 rupture distance");
    check_text(lo, L, "6.2");
    // 6.3 the capture speed of two grains meeting head-on (HSD eps = 1 plus the bridge), from one rebound at
    // 0.12 m/s: v_c = sqrt(v^2 - v'^2), against sqrt(2 W/m*) with W the Willett force integrated to s_c, 1 %.
    const double v = 0.12;
    const auto r = collide(model(law_id<HertzSpringDashpot>), spec, v);
    BOOST_REQUIRE(!r.stuck);
    const double vc = std::sqrt(v * v - std::pow(r.restitution * v, 2));
    check_rel(vc, cf::bridge_capture_speed(cf::liquid_bridge_work(cf::bridge_radius(2.5e-3, 2.5e-3), 0.072, 0, 1e-10), kMStar),
              0.01, "6.3 capture speed");
    check_text(vc, L, "6.3");
    // 6.4 the grain diameter at which a water bridge's Bond number is 1, by bisection on the law's F0 over the
    // weight, against Bo = 3 gamma/(2 rho g r^2) = 1 -> d = sqrt(6 gamma/(rho g)), 1e-9.
    lo = 1e-4, hi = 1e-1;
    for (int i = 0; i < 200; ++i) {
        const double d = 0.5 * (lo + hi), m = cf::sphere_mass(d / 2, 2650);
        LiquidBridge::History hd{};
        Kinematics kd;
        const auto pd = LiquidBridge::make(PairMaterial{}, sphere_sphere(d / 2, m, d / 2, m), spec);
        (-LiquidBridge::force(pd, hd, kd).force / (m * ls::kGravity) > 1 ? lo : hi) = d;
    }
    check_rel(lo, std::sqrt(6 * 0.072 / (2650 * ls::kGravity)), 1e-9, "6.4 diameter where Bo = 1");
    check_text(lo, L, "6.4");
}

// ---- Lesson 7: time step --------------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lesson7_time_step) {
    const std::string L = "07-time-step.md";
    // 7.1 the largest step `collide` accepts for two grains (HSD, eps = 1) at 0.5 m/s: t_c/10, t_c Hertz's
    // (Johnson 1985), 0.5 %; a step 1 % above it is refused, 1 % below it runs.
    auto setup = collision_setup(model(law_id<HertzSpringDashpot>), elastic(), kGrain, kGrain, 0.5, 0, 0);
    const double bound = estimated_contact_time(setup) / 10;
    check_rel(bound, cf::hertz_contact_time(kMStar, kRStar, kEStar, 0.5) / 10, 0.005, "7.1 collide's bound");
    check_text(bound, L, "7.1");
    setup.dt = 1.01 * bound;
    BOOST_CHECK_THROW(run_two_body(setup), InvalidParameter);
    setup.dt = 0.99 * bound;
    BOOST_CHECK_NO_THROW(run_two_body(setup));
    // 7.2 a lasting linear contact (lessons.hpp: held_linear_contact) above velocity Verlet's stable step
    // dt_c = 2 sqrt(m*/K): the vibration grows each step by |lambda|, lambda the larger root of
    // lambda^2 - (2 - (w dt)^2) lambda + 1 = 0 (the Verlet map of a harmonic oscillator), here at dt = 1.1 dt_c;
    // measured over steps 10 -> 12 (two steps: lambda < 0 alternates the sign; by step 10 the other root 1/lambda
    // has died out), 1e-6.
    const auto probe = ls::held_linear_contact(1e-6, 1);
    check_rel(probe.stiffness, kLinearK, 1e-12, "7.2 K = E d/2");
    const double dt_c = 2 * std::sqrt(probe.mass_eff / probe.stiffness);
    const auto run = ls::held_linear_contact(1.1 * dt_c, 12);
    BOOST_REQUIRE(!run.lost);
    const double s_eq = run.static_overlap;
    const double growth = std::sqrt(std::abs(run.rows[12].overlap - s_eq) / std::abs(run.rows[10].overlap - s_eq));
    const double b = 2 - std::pow(1.1 * 2, 2), lambda = (std::abs(b) + std::sqrt(b * b - 4)) / 2;
    check_rel(growth, lambda, 1e-6, "7.2 growth per step at 1.1 dt_c");
    check_text(growth, L, "7.2");
    // ... and at 0.9 dt_c the vibration's energy stays within a bounded band (no growth) over 10 000 steps
    const auto stable = ls::held_linear_contact(0.9 * dt_c, 10000);
    double e_max = 0;
    for (const auto& row : stable.rows) e_max = std::max(e_max, row.energy);
    BOOST_TEST_MESSAGE("0.9 dt_c: largest energy / initial " << e_max / stable.rows[0].energy);
    BOOST_TEST(!stable.lost);
    BOOST_TEST(e_max < 10 * stable.rows[0].energy);
    // 7.3 how many steps a grain-grain impact at 0.1 m/s lasts at the committed study's repose step (3.1.2,
    // scenario B, seed 1): the driver run at that dt, against Hertz's t_c / dt, within one step (the driver
    // counts whole steps with a force: ~48 here, so one step is 2.1 %; the earlier 1 % was one step in ~100).
    std::ifstream in(std::string(SOILDEM_PAPER_DIR) + "/table3_with_choices/sweep/runs/3.1.2_HSD-linear-linear_seed1.json");
    BOOST_REQUIRE(in);
    const double dt = nlohmann::json::parse(in).at("results").at("dt_s").get<double>();
    auto impact = collision_setup(model(law_id<HertzSpringDashpot>), elastic(), kGrain, kGrain, 0.1, 0, 0);
    impact.dt = dt;
    const auto r = run_two_body(impact);
    const double steps = r.contact_time / dt;
    const double exact = cf::hertz_contact_time(kMStar, kRStar, kEStar, 0.1) / dt;
    check_rel(steps, exact, 1 / exact, "7.3 steps per contact");
    check_text(steps, L, "7.3");
}

// ---- Lesson 8: the repose test --------------------------------------------------------------------------
BOOST_AUTO_TEST_CASE(lesson8_what_a_layer_is_worth) {
    const std::string L = "08-repose-test.md";
    const double d = 5e-3, D = 0.13;
    // 8.1 a single layer: 5 mm spheres resting on the base in a square lattice over the whole base; the heap
    // measurement's height H and arctan(2H/D) (the paper's definition) against arctan(2 d/D), 1e-9.
    std::vector<Vec3> pos;
    std::vector<double> rad;
    for (double x = -0.06; x <= 0.06 + 1e-9; x += d)
        for (double y = -0.06; y <= 0.06 + 1e-9; y += d)
            if (x * x + y * y < 0.06 * 0.06) pos.emplace_back(x, y, d / 2), rad.push_back(d / 2);
    HeapGeometry geo;
    const auto m = measure_heap(pos, rad, geo, 0);
    check_rel(m.angle_height_deg, std::atan(2 * d / D) * 180 / cf::pi, 1e-9, "8.1 one layer");
    check_text(m.angle_height_deg, L, "8.1");
    // 8.2 the committed study, scenario B, HSD-linear-linear (3.1.2), 5 seeds: each run's angle is arctan(2H/D)
    // of its own H (1e-9); the mean angle, and H in particle layers.
    double sum_angle = 0, sum_layers = 0;
    int n = 0;
    for (int seed = 1; seed <= 5; ++seed) {
        std::ifstream in(std::string(SOILDEM_PAPER_DIR) + "/table3_with_choices/sweep/runs/3.1.2_HSD-linear-linear_seed" +
                         std::to_string(seed) + ".json");
        BOOST_REQUIRE(in);
        const auto res = nlohmann::json::parse(in).at("results");
        const double h = res.at("heap_height_m").get<double>(), angle = res.at("angle_height_deg").get<double>();
        check_rel(angle, std::atan(2 * h / D) * 180 / cf::pi, 1e-9, "8.2 seed " + std::to_string(seed) + ": arctan(2H/D)");
        sum_angle += angle, sum_layers += h / d, ++n;
    }
    check_text(sum_angle / n, L, "8.2");
    check_text(sum_layers / n, L, "8.3");
    // one more layer on that heap: arctan(2(H + d)/D) - arctan(2H/D) against the linearised (2d/D) cos^2(phi), 5 %
    const double h_mean = sum_layers / n * d, phi = std::atan(2 * h_mean / D);
    const double step = (std::atan(2 * (h_mean + d) / D) - phi) * 180 / cf::pi;
    check_rel(step, 2 * d / D * std::pow(std::cos(phi), 2) * 180 / cf::pi, 0.05, "8.4 one more layer");
    check_text(step, L, "8.4");
}

BOOST_AUTO_TEST_CASE(lesson9_is_the_effect_real) {
    const std::string L = "09-is-the-effect-real.md";
    std::ifstream in(std::string(SOILDEM_PAPER_DIR) + "/diagnosis/table4_HSD-coulomb-linear_scenarioB/diagnosis.json");
    BOOST_REQUIRE(in);
    const auto round = nlohmann::json::parse(in).at("rounds").at(1);  // the committed diagnosis's round 2
    BOOST_REQUIRE(round.at("not_confirmed") == "wall_friction");
    const double n = static_cast<double>(round.at("before_deg").size());
    BOOST_REQUIRE(n == 14);
    const double r0 = round.at("gap_before_deg").get<double>(), r_runs = round.at("gap_after_deg").get<double>();
    // 9.1 the diagnosis's BIC of its new runs against the closed form n ln(r1^2/r0^2) + ln n (Schwarz 1978), 1e-9
    const double runs_bic = round.at("confirmed_delta_bic").get<double>();
    check_rel(runs_bic, n * std::log(r_runs * r_runs / (r0 * r0)) + std::log(n), 1e-9, "9.1 the runs' delta BIC");
    BOOST_TEST(runs_bic > -6);  // short of strong evidence: the reason the name was withdrawn
    check_text(runs_bic, L, "9.1");
    // 9.2 the RMSE the interpolant promised, r0 exp((dBIC - ln n)/(2n)), against the diagnosis's own rmse_deg, 1e-9
    nlohmann::json walls;
    for (const auto& c : round.at("candidates"))
        if (c.at("name") == "wall_friction") walls = c;
    BOOST_REQUIRE(walls.is_object());
    const double promised = r0 * std::exp((walls.at("delta_bic").get<double>() - std::log(n)) / (2 * n));
    check_rel(promised, walls.at("rmse_deg").get<double>(), 1e-9, "9.2 the interpolant's RMSE");
    check_text(promised, L, "9.2");
    // 9.3 the interpolant's noise variance at the fitted strength, between the grid points around it:
    // (1 - t)^2 + t^2, against a Monte Carlo of two independent unit-variance grid points mixed (1 %)
    const auto grid = walls.at("grid").get<std::vector<double>>();
    const double s = walls.at("strength").get<double>();
    const auto hi = std::upper_bound(grid.begin(), grid.end(), s);
    BOOST_REQUIRE(hi != grid.begin() && hi != grid.end());
    const double t = (s - *(hi - 1)) / (*hi - *(hi - 1));
    const double fraction = (1 - t) * (1 - t) + t * t;
    std::mt19937_64 rng(9);
    std::normal_distribution<double> noise;
    double sum2 = 0;
    const int samples = 400000;
    for (int k = 0; k < samples; ++k) {
        const double mixed = (1 - t) * noise(rng) + t * noise(rng);
        sum2 += mixed * mixed;
    }
    check_rel(sum2 / samples, fraction, 0.01, "9.3 Monte Carlo of the interpolated noise");
    check_text(fraction, L, "9.3");
}
