// Suite: cohesion laws.
//   constant cohesion: force-separation step F = -F_a for s > -delta_a, F_a = f_c g min(m1, m2);
//                      work to separate F_a delta_a (exact; tol 1e-4 from the quadrature);
//   linear cohesion:   F = -k_a K (s + delta_a), K = E d / 2 for two identical spheres; work k_a K delta_a^2 / 2;
//   JKR (HSD normal, eps = 1, and eps = 0.5 at a creeping rate): the JKR force-overlap curve, pull-off F_c = 1.5 pi w R*, separation at
//                      s_f with F = -(5/9) F_c, first touch F = -(8/9) F_c (tol 1 %, measured far better),
//                      energy lost per cycle W = 0.535442 F_c^(5/3) E*^(-2/3) R*^(-1/3) (1 %), and in the
//                      two-body driver sticking below / rebound above V_s with rebound speed sqrt(v^2 - V_s^2) (1 %).
#define BOOST_TEST_MODULE cohesion
#include "common.hpp"

#include <algorithm>
#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

// Two soil grains (the study's particle).
using namespace grain_pair;

Kinematics at(double s, double dt = 1e-6) {
    Kinematics k;
    k.s = s;
    k.s_dot = 0;
    k.n = Vec3::UnitX();
    k.dt = dt;
    return k;
}

/// Work to pull a cohesion law apart from s = 0 to beyond its reach: int_{-reach}^{0} -F(s) ds (midpoint rule).
template <class Law>
double separation_work(const typename Law::Params& p, double reach, int n = 200000) {
    const double lo = -1.5 * reach, ds = -lo / n;
    double w = 0;
    for (int i = 0; i < n; ++i) {
        typename Law::History h{};
        w += -Law::force(p, h, at(lo + (i + 0.5) * ds)).force * ds;
    }
    return w;
}

}  // namespace

BOOST_AUTO_TEST_CASE(constant_cohesion_curve_and_work) {
    InteractionSpec spec;
    spec.force_fraction = 2.0;
    spec.adhesive_distance = 50e-6;
    const auto p = ConstantCohesion::make(kMix, kGeom, spec);
    const double fa = 2.0 * 9.81 * kMass;  // closed form: f_c g min(m1, m2)
    const double d = 50e-6;
    ConstantCohesion::History h;
    for (double x : {-2.0, -1.001, -0.999, -0.5, -1e-3, 0.0, 0.5}) {
        const double expected = x > -1 ? -fa : 0.0;
        check_abs(ConstantCohesion::force(p, h, at(x * d)).force, expected, 1e-12 * fa,
                  "constant cohesion F at s/delta_a = " + std::to_string(x));
    }
    check_rel(separation_work<ConstantCohesion>(p, d), cf::constant_cohesion_work(fa, d), 1e-4,
              "constant cohesion: work to separate F_a delta_a");
    // Composed with LSD in contact: F = K s - F_a (s_dot = 0).
    spec.stiffness = 2e3;
    using Model = Combination<LinearSpringDashpot, NoFriction, ConstantCohesion, NoRolling>;
    const auto mp = Model::make(kMix, kGeom, spec);
    Model::History mh{};
    check_rel(Model::force(mp, mh, at(10e-6)).normal, 2e3 * 10e-6 - fa, 1e-12, "LSD + constant cohesion in contact: K s - F_a");
}

BOOST_AUTO_TEST_CASE(linear_cohesion_curve_and_work) {
    InteractionSpec spec;
    spec.stiffness_fraction = 0.1;
    spec.adhesive_distance = 20e-6;
    const auto p = LinearCohesion::make(kMix, kGeom, spec);
    const double k = 0.1 * kGrain.material.young * 2 * kGrain.radius / 2;  // k_a E d / 2 (two identical spheres)
    const double d = 20e-6;
    LinearCohesion::History h;
    for (double x : {-2.0, -1.0, -0.75, -0.5, 0.0, 0.5}) {
        const double expected = x > -1 ? -k * (x * d + d) : 0.0;
        check_abs(LinearCohesion::force(p, h, at(x * d)).force, expected, 1e-12 * k * d,
                  "linear cohesion F at s/delta_a = " + std::to_string(x));
    }
    check_rel(separation_work<LinearCohesion>(p, d), cf::linear_cohesion_work(k, d), 1e-4,
              "linear cohesion: work to separate k_a K delta_a^2/2");
}

BOOST_AUTO_TEST_CASE(cohesion_is_conservative_in_an_elastic_impact) {
    // LSD eps = 1 plus constant or linear cohesion: the adhesive force depends on s only, so the approach gains
    // what the separation costs; restitution 1 within 0.2 % (the step of the constant force is crossed mid-step).
    for (const auto kind : {law_id<ConstantCohesion>, law_id<LinearCohesion>}) {
        InteractionSpec spec;
        spec.restitution = 1.0;
        spec.stiffness = 2e3;
        spec.force_fraction = 2.0;
        spec.stiffness_fraction = 0.1;
        spec.adhesive_distance = 20e-6;
        const auto r = run_two_body(collision_setup(choice(law_id<LinearSpringDashpot>, law_id<NoFriction>, kind), spec, kGrain,
                                                    kGrain, 0.2, 0, 0));
        check_rel(r.restitution, 1.0, 0.002, std::string("elastic impact with ") + std::string(to_string(kind)) + " cohesion");
    }
}

namespace {
constexpr double kWork = 0.05;  // work of adhesion w [J/m^2]
using JkrModel = Combination<HertzSpringDashpot, NoFriction, JohnsonKendallRoberts, NoRolling>;
InteractionSpec jkr_spec(double eps = 1.0) {
    InteractionSpec s;
    s.restitution = eps;
    s.work_of_adhesion = kWork;
    return s;
}
}  // namespace

namespace {
/// The displacement-controlled cycle gap -> 3 |s_f| -> break at restitution eps, moving at `rate` [m/s]
/// (s_dot = +rate approaching, -rate retreating, dt = step/rate): snap-in, pull-off, break, the loop's energy.
void jkr_cycle(double eps, double rate) {
    const std::string tag = "JKR eps " + format_value(eps) + ", rate " + format_value(rate) + " m/s: ";
    const double r = kGeom.radius_eff, e = kMix.young_eff;
    const double e_cf = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35), r_cf = kGrain.radius / 2;
    const double fc = cf::jkr_pull_off(kWork, r_cf), sf = cf::jkr_separation_overlap(kWork, r_cf, e_cf);
    BOOST_TEST_REQUIRE(std::abs(r / r_cf - 1) < 1e-12);
    BOOST_TEST_REQUIRE(std::abs(e / e_cf - 1) < 1e-12);

    const auto p = JkrModel::make(kMix, kGeom, jkr_spec(eps));
    const auto moving = [&](double s, double step) {
        Kinematics k = at(s, std::abs(step) / rate);
        k.s_dot = step > 0 ? rate : -rate;
        return k;
    };
    JkrModel::History h{};
    const double ds = -sf * 1e-5, top = -3 * sf;
    // approach from a gap: no force until touching, then F = -(8/9) F_c
    double first = 0, work = 0, s = 2 * sf, f_prev = 0;
    bool touched = false;
    for (; s < top; s += ds) {
        const double f = JkrModel::force(p, h, moving(s, ds)).normal;
        if (!touched && f != 0) {
            touched = true;
            first = f;
            BOOST_TEST(s >= 0);
            BOOST_TEST(s < 1.5 * ds);
        }
        if (!touched) BOOST_TEST(f == 0);
        work += 0.5 * (f + f_prev) * ds * (touched ? 1 : 0);
        f_prev = f;
    }
    check_rel(first / fc, cf::jkr_force_at_touching, 0.01, tag + "force on first touching / F_c (-8/9)");
    // unload into negative overlap until the neck breaks
    double most_tensile = 0, last_force = 0, break_overlap = 0;
    // F(s) has an infinite slope at the branch point s_f, so the last force before the break converges like
    // sqrt(step): step 1e-3 finer over the last 1 % of the way.
    for (; s > 3 * sf; s -= (s - sf < -0.01 * sf ? 1e-3 * ds : ds)) {
        const auto c = JkrModel::force(p, h, moving(s, -ds));
        if (!c.touching) {
            break_overlap = s;
            work -= 0.5 * f_prev * (s - sf < -0.01 * sf ? 1e-3 * ds : ds);
            break;
        }
        work -= 0.5 * (c.normal + f_prev) * (s - sf < -0.01 * sf ? 1e-3 * ds : ds);
        f_prev = c.normal;
        most_tensile = std::min(most_tensile, c.normal);
        last_force = c.normal;
    }
    check_rel(-most_tensile, fc, 0.01, tag + "pull-off (most tensile force) vs 1.5 pi w R*");
    check_rel(break_overlap, sf, 0.01, tag + "separation overlap s_f");
    check_rel(last_force / fc, cf::jkr_force_at_separation, 0.01, tag + "force at separation / F_c (-5/9)");
    // the energy the loop dissipates (the loading curve minus the unloading curve)
    check_rel(work, cf::jkr_energy_loss(kWork, r_cf, e_cf), 0.01, tag + "loop energy W = 0.535442 F_c^5/3 E*^-2/3 R*^-1/3");
}
}  // namespace

// eps = 1 (no dashpot) and eps = 0.5 (the study's) at a creeping 1e-6 m/s, where the dashpot's force is ~1e-4
// F_c: the quasi-static JKR results must hold at eps < 1 too (before JKR had its own unclipped dashpot, HSD's
// clip at eps < 1 capped the neck's pull).
BOOST_AUTO_TEST_CASE(jkr_quasi_static_load_unload) {
    jkr_cycle(1.0, 1e-6);
    jkr_cycle(0.5, 1e-6);
    const double e_cf = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35), r_cf = kGrain.radius / 2;
    const double fc = cf::jkr_pull_off(kWork, r_cf);
    const auto p = JkrModel::make(kMix, kGeom, jkr_spec());
    // the force-overlap curve: for contact radii on the stable branch, F(s(a)) = F_JKR(a)
    const double a0 = std::cbrt(9 * cf::pi * kWork * r_cf * r_cf / (2 * e_cf));  // zero-load radius
    for (double x : {0.4, 0.5, 0.63, 0.8, 1.0, 1.3, 1.8}) {
        const double a = x * a0;
        JkrModel::History fresh{};
        JkrModel::force(p, fresh, at(0));  // touch first: the neck exists
        const double f = JkrModel::force(p, fresh, at(cf::jkr_overlap(a, kWork, r_cf, e_cf))).normal;
        check_abs(f / fc, cf::jkr_force(a, kWork, r_cf, e_cf) / fc, 1e-9, "JKR curve F/F_c at a/a0 = " + std::to_string(x));
    }
}

BOOST_AUTO_TEST_CASE(jkr_sticking_velocity) {
    const double e_cf = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35), r_cf = kGrain.radius / 2;
    const double m_cf = kMass / 2;
    const double vs = cf::jkr_sticking_velocity(kWork, r_cf, e_cf, m_cf);
    // the two expressions of V_s agree: sqrt(2 W / m*)
    check_rel(vs, std::sqrt(2 * cf::jkr_energy_loss(kWork, r_cf, e_cf) / m_cf), 1e-4, "V_s = sqrt(2W/m*) consistency");
    BOOST_TEST_MESSAGE("V_s = " << vs << " m/s");
    const ModelChoice jkr = choice(law_id<HertzSpringDashpot>, law_id<NoFriction>, law_id<JohnsonKendallRoberts>);
    {
        const auto r = run_two_body(collision_setup(jkr, jkr_spec(), kGrain, kGrain, 0.7 * vs, 0, 0));
        BOOST_TEST_MESSAGE("0.7 V_s: stuck = " << r.stuck << ", restitution " << r.restitution);
        BOOST_TEST(r.stuck);
    }
    {
        const auto r = run_two_body(collision_setup(jkr, jkr_spec(), kGrain, kGrain, 0.95 * vs, 0, 0));
        BOOST_TEST_MESSAGE("0.95 V_s: stuck = " << r.stuck);
        BOOST_TEST(r.stuck);
    }
    for (double x : {1.05, 1.5, 3.0}) {
        const double v = x * vs;
        const auto r = run_two_body(collision_setup(jkr, jkr_spec(), kGrain, kGrain, v, 0, 0));
        BOOST_TEST(!r.stuck);
        check_rel(r.restitution * v, cf::jkr_rebound_speed(v, vs), 0.01,
                  "JKR rebound speed at " + std::to_string(x) + " V_s vs sqrt(v^2 - V_s^2)");
        // on the way out the overlap passes the force-controlled pull-off point, so the most tensile force is -F_c
        check_rel(-r.min_normal_force, cf::jkr_pull_off(kWork, r_cf), 0.01,
                  "JKR impact: most tensile force vs F_c at " + std::to_string(x) + " V_s");
    }
}
