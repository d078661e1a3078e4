// Suite: JKR at eps < 1, on HSD and on the hysteretic linear spring (Table 1 allows JKR with normal models 2 or
// 3; Table 2 runs it on HSD only). The law (contact_laws/cohesion/jkr.hpp): on HLS F = F_HLS(s) + F_JKR(a(s)) -
// K_hz max(s, 0)^(3/2); on HSD F = F_JKR(a) + c(a) s_dot, c(a) = alpha_u sqrt(m* K_hz) sqrt(a)/R*^(1/4).
// On HSD at eps = 0.5 (w = 0.05 J/m^2): collisions against an independent integration of m* s'' = -F(s, s')
// (RK4 at 1e-4 of the contact time; its own a(s) by bisection; its own alpha_u from the dimensionless unclipped
// Hertz collision x'' = -(x^1.5 + alpha x^0.25 x'), bisected to return 0.5): the sticking speed, the rebound
// speeds above it (1 %), and a near-zero w returning eps = 0.5 (the dashpot is HSD's, unclipped; 0.5 %).
// Scenario: two soil grains (R = 2.5 mm, E = 1.4 MPa, nu = 0.35), K1 = E d/2, eps = 0.5 (K2 = 4 K1), w = 0.5 J/m^2.
// References, computed here independently of the law (its own a(s) by bisection on s = a^2/R* - sqrt(2 pi w a/E*),
// its own Walton-Braun spring, Simpson quadrature):
//   1. displacement-controlled cycle gap -> s_max -> break: snap-in at s = 0 with F = -(8/9) F_c and the
//      break at s_f with F = -(5/9) F_c (JKR's: the spring carries no force at s <= 0); the loop's area
//      W = K1 s_max^2 (1 - K1/K2)/2 + W_JKR (the spring's loop plus the neck's; the excess over Hertz is a
//      function of s alone, so it returns on s > 0 what it took), W_JKR = 0.535442 F_c^(5/3) E*^(-2/3) R*^(-1/3);
//      the pull-off under load control, the most tensile force of the retreat, against an independent golden-
//      section minimum of the same force (the minimum is smooth, so a sampled minimum is within O(step^2)); it
//      lies in the neck (s < 0), so it is JKR's F_c = 1.5 pi w R* (logged);
//   2. collisions in the two-body driver: by the same energy balance the rebound speed v' follows from
//      m* v'^2/2 = m* v^2/2 - K1 s_max^2 (1 - K1/K2)/2 - W_JKR, with s_max from m* v^2/2 = K1 s_max^2/2 + E_x(s_max),
//      E_x(s) = int_0^s (F_JKR - K_hz s^1.5) ds (< 0); it sticks below the speed where v' = 0. Tolerance 1 %
//      (the driver's step t_c/2000 and the neck's square-root singularity at s_f).
#define BOOST_TEST_MODULE jkr
#include "common.hpp"

#include <functional>

using namespace soildem;
using namespace soildem::test;

namespace {

using namespace grain_pair;
constexpr double kWork = 0.5, kEps = 0.5;
using Model = Combination<HystereticLinearSpring, NoFriction, JohnsonKendallRoberts, NoRolling>;

InteractionSpec spec() {
    InteractionSpec s;
    s.restitution = kEps;
    s.work_of_adhesion = kWork;
    return s;
}

// ---- the independent reference ------------------------------------------------------------------------
const double kR = kGrain.radius / 2, kE = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35);
const double kK1 = 1.4e6 * 2 * kGrain.radius / 2, kK2 = kK1 / (kEps * kEps);
const double kKhz = 4.0 / 3.0 * kE * std::sqrt(kR);

/// Contact radius on the stable branch at overlap s >= s_f, by bisection (s(a) rises for a > a_b).
double radius_at(double s) {
    const double a_b = std::cbrt(M_PI * kWork * kR * kR / (8 * kE));  // ds/da = 0
    double lo = a_b, hi = 1e-2;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (cf::jkr_overlap(mid, kWork, kR, kE) < s ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
double excess(double s) { return cf::jkr_force(radius_at(s), kWork, kR, kE) - kKhz * std::pow(std::max(s, 0.0), 1.5); }
/// The retreat from s_max: Walton-Braun unloading line K2 (s - s0), s0 = s_max (1 - K1/K2), plus the excess.
double retreat_force(double s, double s_max) {
    return std::max(0.0, kK2 * (s - s_max * (1 - kK1 / kK2))) + excess(s);
}
double simpson(const std::function<double(double)>& f, double a, double b, int n = 2000) {
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(a + i * h);
    return sum * h / 3;
}
/// s_max of a collision at v: m* v^2/2 = K1 s^2/2 + E_x(s) (bisection; the right side rises past s ~ 0).
double max_overlap(double v) {
    const double m = kGeom.mass_eff, target = 0.5 * m * v * v;
    double lo = 0, hi = 10 * v * std::sqrt(m / kK1);
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * kK1 * mid * mid + simpson(excess, 0, mid, 400) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
double rebound_speed(double v) {
    const double m = kGeom.mass_eff, s = max_overlap(v);
    const double left = 0.5 * m * v * v - 0.5 * kK1 * s * s * (1 - kK1 / kK2) - cf::jkr_energy_loss(kWork, kR, kE);
    return left > 0 ? std::sqrt(2 * left / m) : 0;
}

// ---- the independent reference for JKR on HSD ------------------------------------------------------------
constexpr double kWorkHsd = 0.05;
/// alpha of the unclipped dimensionless Hertz dashpot returning eps (RK4 of x'' = -(x^1.5 + alpha x^0.25 x')).
double unclipped_restitution(double alpha) {
    double x = 0, v = 1;
    const double h = 1e-4;
    const auto acc = [alpha](double x, double v) { return x <= 0 ? 0.0 : -(std::pow(x, 1.5) + alpha * std::pow(x, 0.25) * v); };
    for (int i = 0; i < 10000000; ++i) {
        const double a1 = acc(x, v), a2 = acc(x + 0.5 * h * v, v + 0.5 * h * a1);
        const double a3 = acc(x + 0.5 * h * (v + 0.5 * h * a1), v + 0.5 * h * a2);
        const double a4 = acc(x + h * (v + 0.5 * h * a2), v + h * a3);
        x += h * (v + h / 6 * (a1 + a2 + a3));
        v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        if (x <= 0 && v < 0) return -v;
    }
    return 0;
}
double unclipped_alpha(double eps) {
    double lo = 0, hi = 5;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (unclipped_restitution(mid) > eps ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
/// A JKR-on-HSD collision at v from first touching: the rebound speed at the neck's break, or 0 if it sticks.
double hsd_rebound(double v, double w, double alpha) {
    const double m = kGeom.mass_eff, c = alpha * std::sqrt(m * kKhz) / std::pow(kR, 0.25);
    const double a_b = std::cbrt(M_PI * w * kR * kR / (8 * kE)), s_f = cf::jkr_separation_overlap(w, kR, kE);
    const auto radius = [&](double s) {
        double lo = a_b, hi = 1e-2;
        for (int i = 0; i < 100; ++i) {
            const double mid = 0.5 * (lo + hi);
            (cf::jkr_overlap(mid, w, kR, kE) < s ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const auto acc = [&](double s, double sd) {
        const double a = radius(s);
        return -(cf::jkr_force(a, w, kR, kE) + c * std::sqrt(a) * sd) / m;
    };
    const double t_c = 2.868266 * std::pow(m * m / (kR * kE * kE * v), 0.2), h = 1e-4 * t_c;
    double s = 0, sd = v;
    bool leaving = false;  // once it moves out, turning back in before the break means it sticks
    for (long i = 0; i < static_cast<long>(200 * t_c / h); ++i) {
        const double a1 = acc(s, sd), a2 = acc(s + 0.5 * h * sd, sd + 0.5 * h * a1);
        const double a3 = acc(s + 0.5 * h * (sd + 0.5 * h * a1), sd + 0.5 * h * a2);
        const double a4 = acc(s + h * (sd + 0.5 * h * a2), sd + h * a3);
        s += h * (sd + h / 6 * (a1 + a2 + a3));
        sd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        if (s < s_f) return -sd;
        if (sd < 0) leaving = true;
        else if (leaving) return 0;
    }
    return 0;
}

Kinematics at(double s) {
    Kinematics k;
    k.s = s;
    k.n = Vec3::UnitX();
    return k;
}

}  // namespace

BOOST_AUTO_TEST_CASE(jkr_on_hls_is_allowed_and_jkr_on_lsd_refused) {
    BOOST_TEST(!broken_rule(choice(law_id<HystereticLinearSpring>, law_id<CoulombLimit>, law_id<JohnsonKendallRoberts>)));
    BOOST_TEST(broken_rule(choice(law_id<LinearSpringDashpot>, law_id<CoulombLimit>, law_id<JohnsonKendallRoberts>))
                   .value_or("") == normal_rule_text(JohnsonKendallRoberts::info));
    BOOST_TEST(combination_id(choice(law_id<HystereticLinearSpring>, law_id<CoulombLimit>, law_id<JohnsonKendallRoberts>)) ==
               "2.2.3");
}

BOOST_AUTO_TEST_CASE(jkr_on_hls_quasi_static_cycle) {
    BOOST_TEST_REQUIRE(std::abs(kGeom.radius_eff / kR - 1) < 1e-12);
    const double fc = cf::jkr_pull_off(kWork, kR), sf = cf::jkr_separation_overlap(kWork, kR, kE);
    const auto p = Model::make(kMix, kGeom, spec());
    check_rel(p.normal.k_load, kK1, 1e-12, "K1 = E d/2");
    Model::History h{};
    const double s_max = -20 * sf, ds = s_max * 1e-5;
    double s = 2 * sf, f_prev = 0, work = 0, first = 0;
    bool touched = false;
    for (; s < s_max; s += ds) {
        const double f = Model::force(p, h, at(s)).normal;
        if (!touched && f != 0) touched = true, first = f;
        if (touched) work += 0.5 * (f + f_prev) * ds;
        f_prev = f;
    }
    check_rel(first / fc, cf::jkr_force_at_touching, 1e-3, "snap-in force on touching / F_c (-8/9)");
    const double top = s;
    double most_tensile = 0, s_at_most = 0, last = 0, broke_at = 0;
    for (; s > 3 * sf;) {
        const double step = s - sf < -0.01 * sf ? 1e-3 * ds : ds;
        s -= step;
        const auto c = Model::force(p, h, at(s));
        if (!c.touching) {
            broke_at = s;
            work -= 0.5 * f_prev * step;
            break;
        }
        work -= 0.5 * (c.normal + f_prev) * step;
        f_prev = last = c.normal;
        if (c.normal < most_tensile) most_tensile = c.normal, s_at_most = s;
    }
    check_rel(broke_at, sf, 1e-3, "the neck breaks at s_f");
    check_rel(last / fc, cf::jkr_force_at_separation, 1e-2, "force at the break / F_c (-5/9)");
    const double loop = 0.5 * kK1 * top * top * (1 - kK1 / kK2) + cf::jkr_energy_loss(kWork, kR, kE);
    check_rel(work, loop, 1e-2, "loop area vs Walton-Braun's + JKR's");
    // load-controlled pull-off: golden-section minimum of the reference retreat force over [s_f, s0]
    double lo = sf, hi = top * (1 - kK1 / kK2);
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (int i = 0; i < 200; ++i) {
        const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
        (retreat_force(x1, top) < retreat_force(x2, top) ? hi : lo) = (retreat_force(x1, top) < retreat_force(x2, top) ? x2 : x1);
    }
    const double s_pull = 0.5 * (lo + hi), f_pull = retreat_force(s_pull, top);
    BOOST_TEST_MESSAGE("pull-off on HLS " << -f_pull << " N at s = " << s_pull << " m; JKR's F_c " << fc << " N");
    check_rel(most_tensile, f_pull, 1e-6, "pull-off (most tensile force) vs the independent minimum");
    check_rel(s_at_most, s_pull, 1e-2, "overlap of the pull-off");
}

BOOST_AUTO_TEST_CASE(jkr_on_hls_collisions_stick_and_rebound_by_the_energy_balance) {
    const ModelChoice c = choice(law_id<HystereticLinearSpring>, law_id<NoFriction>, law_id<JohnsonKendallRoberts>);
    // the sticking speed of the reference: v' = 0
    double lo = 1e-4, hi = 1;
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (rebound_speed(mid) > 0 ? hi : lo) = mid;
    }
    const double v_stick = 0.5 * (lo + hi);
    BOOST_TEST_MESSAGE("sticking speed on HLS at eps 0.5: " << v_stick << " m/s (JKR on an elastic Hertz contact: "
                                                             << cf::jkr_sticking_velocity(kWork, kR, kE, kGeom.mass_eff) << ")");
    BOOST_TEST(run_two_body(collision_setup(c, spec(), kGrain, kGrain, 0.95 * v_stick, 0, 0)).stuck);
    for (double x : {1.1, 1.5, 3.0}) {
        const double v = x * v_stick;
        const TwoBodyResult r = run_two_body(collision_setup(c, spec(), kGrain, kGrain, v, 0, 0));
        BOOST_TEST(!r.stuck);
        check_rel(r.restitution * v, rebound_speed(v), 1e-2, "rebound speed at " + std::to_string(x) + " v_stick");
    }
}

BOOST_AUTO_TEST_CASE(jkr_on_hsd_at_eps_half_against_an_independent_integration) {
    const ModelChoice c = choice(law_id<HertzSpringDashpot>, law_id<NoFriction>, law_id<JohnsonKendallRoberts>);
    const double alpha = unclipped_alpha(0.5);
    check_rel(HertzSpringDashpot::damping_coefficient(0.5, false), alpha, 1e-4, "alpha_u(0.5) of the unclipped dashpot");
    InteractionSpec s;
    s.restitution = 0.5;
    // a vanishing neck: the law is HSD's dashpot without its clip, returning eps
    s.work_of_adhesion = 1e-7;
    check_rel(run_two_body(collision_setup(c, s, kGrain, kGrain, 1.0, 0, 0)).restitution, 0.5, 5e-3, "eps at w -> 0");
    s.work_of_adhesion = kWorkHsd;
    double lo = 1e-3, hi = 2;
    for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (hsd_rebound(mid, kWorkHsd, alpha) > 0 ? hi : lo) = mid;
    }
    const double v_stick = 0.5 * (lo + hi);
    BOOST_TEST_MESSAGE("JKR on HSD, eps 0.5, w " << kWorkHsd << ": sticking speed " << v_stick << " m/s (eps 1: "
                                                 << cf::jkr_sticking_velocity(kWorkHsd, kR, kE, kGeom.mass_eff) << ")");
    BOOST_TEST(run_two_body(collision_setup(c, s, kGrain, kGrain, 0.9 * v_stick, 0, 0)).stuck);
    for (double x : {1.2, 2.0, 4.0}) {
        const double v = x * v_stick;
        const TwoBodyResult r = run_two_body(collision_setup(c, s, kGrain, kGrain, v, 0, 0));
        BOOST_TEST(!r.stuck);
        check_rel(r.restitution * v, hsd_rebound(v, kWorkHsd, alpha), 1e-2, "HSD rebound speed at " + std::to_string(x) + " v_stick");
    }
}
