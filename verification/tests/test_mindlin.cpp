// Suite: the Mindlin-Deresiewicz tangential law (contact_laws/tangential/mindlin_deresiewicz.hpp) on the
// contact of Chung & Ooi's (2011) test 4: an aluminium-oxide sphere (R = 2.5 mm, E = 380 GPa, nu = 0.23,
// rho = 4000 kg/m^3) on a rigid plane, so 1/E* = (1-nu^2)/E and G* = G/(2-nu), G = E/(2(1+nu)), computed here
// from E and nu. Hertz: N = (4/3) E* sqrt(R) s^(3/2), a = sqrt(R s), k_n = 2 E* a; Mindlin: k_t0 = 8 G* a,
// slip displacement delta_max = 3 mu N/(2 k_t0). Tests 1-3 drive the law directly (restitution 1: no damping).
//   1. virgin curve at constant N: F = mu N (1 - (1 - delta/delta_max)^(3/2)), F = mu N beyond (rel. 1e-9:
//      the law evaluates this form, only the sum of the steps rounds);
//   2. Masing loop +-A at constant N: dissipated work against the closed form derived below (rel. 1e-4:
//      trapezoidal sum over 4000 steps a leg) and the loop closing on itself (rel. 1e-9);
//   3. frame objectivity: the pair turned rigidly through phi = 90 deg in steps dphi = 1e-4 rad (normal and
//      stored state together, no relative motion) keeps |F| and F turns with it: |F| - |F0| and |F - R F0|
//      within phi dphi |F0| = 1.6e-4 |F0| (each stored vector's projection onto the new plane is exact to
//      O(dphi^2) a step, so the drift after phi is O(phi dphi));
// The load-increase and load-decrease cases of Mindlin & Deresiewicz (1953) and Chung & Ooi's oblique impacts
// fail on this law (it recomputes the stored force from the whole displacement while N grows); they land with
// the incremental fix (issue 11; parked in git history, see the README's verification section).
#define BOOST_TEST_MODULE mindlin
#include "common.hpp"

#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

using Law = MindlinDeresiewicz;

constexpr double kRadius = 2.5e-3, kYoung = 380e9, kPoisson = 0.23, kDensity = 4000;
const Body kSphere = sphere(kRadius, kYoung, kPoisson, kDensity);
const Material kRigid{kInfinity, 0.25, 1.0};
// Hertz-Mindlin constants of the sphere on a rigid plane, from E and nu (not from the library's mixing)
const double kEStar = kYoung / (1 - kPoisson * kPoisson);
const double kGStar = kYoung / (2 * (1 + kPoisson)) / (2 - kPoisson);

struct Load {
    double s, a, n, kn, kt0;
};
Load hertz(double s) {
    const double a = std::sqrt(kRadius * s);
    return {s, a, 4.0 / 3.0 * kEStar * std::sqrt(kRadius) * s * std::sqrt(s), 2 * kEStar * a, 8 * kGStar * a};
}

/// The law on the sphere-plane contact, driven step by step with a prescribed tangential displacement.
struct Driven {
    Law::Params p;
    Law::History h{};
    Vec3 n = Vec3::UnitZ();
    explicit Driven(double mu) {
        InteractionSpec spec;
        spec.restitution = 1;  // no damping: the elastic law alone
        spec.friction_static = spec.friction_dynamic = mu;
        p = Law::make(mix(kSphere.material, kRigid), sphere_wall(kRadius, kSphere.mass()), spec);
    }
    /// One step: tangential displacement increment `d` [m] at overlap s; returns the force on body 1 [N].
    Vec3 step(const Vec3& d, double s) {
        const Load l = hertz(s);
        Kinematics k;
        k.n = n;
        k.s = s;
        k.dt = 1e-8;
        k.v_t = d / k.dt;
        return Law::force(p, h, k, NormalLoad{l.n, l.kn});
    }
};

double g(double u) { return 1 - std::pow(1 - u, 1.5); }

constexpr double kS0 = 1e-6;  // overlap of the constant-load tests [m]: N = 7.97 N, a = 50 um

}  // namespace

BOOST_AUTO_TEST_CASE(virgin_curve_at_constant_load) {
    const double mu = 0.3;
    const Load l = hertz(kS0);
    const double delta_max = 1.5 * mu * l.n / l.kt0;
    const Vec3 dir = Vec3(1, 2, 0).normalized();
    Driven c(mu);
    const int steps = 2400;  // to 1.2 delta_max
    const double d = 1.2 * delta_max / steps;
    for (int i = 1; i <= steps; ++i) {
        const Vec3 f = c.step(d * dir, kS0);
        if (i % 200 != 0) continue;
        const double u = i * d / delta_max;
        const double expected = u < 1 ? mu * l.n * g(u) : mu * l.n;
        check_rel(-f.dot(dir), expected, 1e-9, "virgin curve at delta/delta_max = " + std::to_string(u));
        BOOST_TEST((f + f.dot(-dir) * dir).norm() <= 1e-12 * f.norm());  // opposes the displacement
    }
}

// Masing loop, derived: virgin F(d) = mu N g(d/delta_max); from +A (F* = mu N g(U), U = A/delta_max) the
// branch down is F* - 2 mu N g((A - d)/(2 delta_max)), the branch up its mirror. The loop's area is
//   W = int_{-A}^{A} (F_up - F_down) dd = -4 A F* + 8 mu N delta_max int_0^U g
//     = (24 mu^2 N^2/(5 k_t0)) [ (1 - U)^(5/2) - 1 + (5 U/4)(1 + (1 - U)^(3/2)) ],
// which is Mindlin & Deresiewicz's (Johnson 1985, sec. 7.2) W = (9 mu^2 N^2/(10 a G*)) [1 - (1 - q)^(5/3)
// - (5 q/6)(1 + (1 - q)^(2/3))] in the force amplitude q = F*/(mu N), with a G* = k_t0/8. It is O(U^3).
BOOST_AUTO_TEST_CASE(masing_loop_dissipates_the_mindlin_deresiewicz_work) {
    const double mu = 0.3;
    const Load l = hertz(kS0);
    const double delta_max = 1.5 * mu * l.n / l.kt0;
    for (const double U : {0.2, 0.5, 0.9}) {
        const double amp = U * delta_max;
        const double expected = 24 * mu * mu * l.n * l.n / (5 * l.kt0) *
                                (std::pow(1 - U, 2.5) - 1 + 1.25 * U * (1 + std::pow(1 - U, 1.5)));
        Driven c(mu);
        const int leg = 4000;
        Vec3 f = Vec3::Zero();
        for (int i = 0; i < leg / 2; ++i) f = c.step(Vec3(amp / (leg / 2), 0, 0), kS0);  // virgin to +A
        const Vec3 f_start = f;
        double work = 0;  // work done on the contact by the driver: -F . d (F acts on the moving body)
        for (int i = 0; i < 2 * leg; ++i) {
            const double d = (i < leg ? -2 : 2) * amp / leg;
            const Vec3 f_new = c.step(Vec3(d, 0, 0), kS0);
            work += -0.5 * (f.x() + f_new.x()) * d;
            f = f_new;
        }
        const std::string what = "Masing loop at A/delta_max = " + std::to_string(U);
        check_rel(work, expected, 1e-4, what + ": dissipated work [J]");
        check_rel(f.x(), f_start.x(), 1e-9, what + ": force back at +A closes the loop");
    }
}

BOOST_AUTO_TEST_CASE(rigid_rotation_of_the_pair_turns_the_force_with_it) {
    const double mu = 0.3;
    const Load l = hertz(kS0);
    const double delta_max = 1.5 * mu * l.n / l.kt0;
    Driven c(mu);
    // a state with a turning point off the current direction: virgin along (1,1,0), then back along -x
    const Vec3 out = Vec3(1, 1, 0).normalized() * (0.6 * delta_max / 500);
    for (int i = 0; i < 500; ++i) c.step(out, kS0);
    Vec3 f0 = Vec3::Zero();
    for (int i = 0; i < 300; ++i) f0 = c.step(Vec3(-0.3 * delta_max / 300, 0, 0), kS0);
    BOOST_REQUIRE(c.h.branch);
    // turn the pair rigidly about an in-plane axis: the normal and the stored state turn, nothing slides
    const Vec3 axis = Vec3(1, -0.5, 0).normalized();
    const double dphi = 1e-4;
    const int steps = static_cast<int>(std::round(cf::pi / 2 / dphi));
    double worst_size = 0, worst_dir = 0;
    for (int i = 1; i <= steps; ++i) {
        const Eigen::AngleAxisd turn(i * dphi, axis);
        c.n = turn * Vec3::UnitZ();
        const Vec3 f = c.step(Vec3::Zero(), kS0);
        worst_size = std::max(worst_size, std::abs(f.norm() / f0.norm() - 1));
        worst_dir = std::max(worst_dir, (f - turn * f0).norm() / f0.norm());
    }
    const double drift = steps * dphi * dphi;  // O(phi dphi), see the header
    check_abs(worst_size, 0, drift, "rigid rotation through 90 deg: largest relative change of |F|");
    check_abs(worst_dir, 0, drift, "rigid rotation through 90 deg: largest |F - R F0|/|F0|");
}
