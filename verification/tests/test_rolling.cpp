// Suite: a sphere on a flat floor under gravity (HSD normal with eps = 0.5, Coulomb-limit friction
// mu_s = mu_d = 0.3), started resting at its Hertz equilibrium overlap with speed v0 = 0.5 m/s along the floor.
//   no rolling resistance, no initial spin: slip ends at t = 2 v0/(7 mu g) with v = 5 v0/7 (tolerance 2 %);
//   type A (constant moment mu_r = 0.05): rolling from v0 stops after 7 v0^2/(10 mu_r g) (2 %); started
//     without spin, after the two-phase closed form slide_then_roll_stop_distance (2 %);
//   type C (elastic-plastic spring, eta_r = 1): stops at the same distance (2 %) and comes to rest without
//     rocking: after the stop the spin changes sign at most once and decays below 1e-4 v0/R.
#define BOOST_TEST_MODULE rolling
#include "common.hpp"

#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

constexpr double kG = 9.81, kMu = 0.3, kV0 = 0.5, kMuR = 0.05;
const Body kGrain = soil_grain();

TwoBodySetup floor_run(RollingId rolling, double spin, double duration) {
    TwoBodySetup s;
    s.model = choice(law_id<HertzSpringDashpot>, law_id<CoulombLimit>, law_id<NoCohesion>, rolling);
    s.spec.restitution = 0.5;
    s.spec.friction_static = s.spec.friction_dynamic = kMu;
    s.spec.rolling_friction = kMuR;
    s.first = kGrain;
    // resting at the Hertz equilibrium overlap m g = K s^(3/2) on the rigid floor z = 0
    const double k = cf::hertz_stiffness(cf::effective_modulus(1.4e6, 0.35, INFINITY, 0), kGrain.radius);
    const double s_eq = std::pow(kGrain.mass() * kG / k, 2.0 / 3.0);
    s.first.position = Vec3(0, 0, kGrain.radius - s_eq);
    s.first.velocity = Vec3(kV0, 0, 0);
    s.first.spin = Vec3(0, spin, 0);  // +y spin rolls the sphere towards +x on a floor below it
    s.second.reset();
    s.wall_point = Vec3::Zero();
    s.wall_normal = -Vec3::UnitZ();
    s.gravity = Vec3(0, 0, -kG);
    s.dt = 1e-5;  // ~400 steps per period of the resting contact's vertical oscillation
    s.duration = duration;
    s.record_every = 10;
    return s;
}

/// Distance travelled until the sphere first comes to rest (centre speed below 1e-4 v0).
double stop_distance(const TwoBodyResult& r, double* t_stop = nullptr) {
    BOOST_REQUIRE(!r.series.empty());
    double x = 0, t_prev = 0;
    for (const Sample& s : r.series) {
        x += s.tangential_velocity * (s.t - t_prev);  // the series' velocities are along +x
        t_prev = s.t;
        if (s.tangential_velocity < 1e-4 * kV0) {
            if (t_stop) *t_stop = s.t;
            return x;
        }
    }
    BOOST_ERROR("the sphere did not stop within the run");
    return x;
}

}  // namespace

BOOST_AUTO_TEST_CASE(sliding_to_rolling_without_resistance) {
    const auto r = run_two_body(floor_run(law_id<NoRolling>, 0, 0.2));
    check_rel(r.first_after.velocity.x(), cf::rolling_speed_after_slip(kV0), 0.02, "final speed vs 5 v0/7");
    check_rel(r.first_after.spin.y() * kGrain.radius, cf::rolling_speed_after_slip(kV0), 0.02, "final R w vs 5 v0/7");
    double t_roll = -1;
    for (const Sample& s : r.series)
        if (std::abs(s.tangential_velocity - s.spin * kGrain.radius) < 1e-3 * kV0) {
            t_roll = s.t;
            break;
        }
    check_rel(t_roll, cf::slip_time(kV0, kMu, kG), 0.02, "slip ends at 2 v0/(7 mu g)");
}

BOOST_AUTO_TEST_CASE(constant_moment_stopping_distance) {
    const double t_stop = 7 * kV0 / (5 * kMuR * kG);
    {
        const auto r = run_two_body(floor_run(law_id<ConstantMomentRolling>, kV0 / kGrain.radius, 1.3 * t_stop));
        double t = 0;
        check_rel(stop_distance(r, &t), cf::rolling_stop_distance(kV0, kMuR, kG), 0.02,
                  "type A rolling from v0: stop distance 7 v0^2/(10 mu_r g)");
        check_rel(t, t_stop, 0.02, "type A: stop time 7 v0/(5 mu_r g)");
        check_abs(r.first_after.velocity.x(), 0, 1e-4 * kV0, "type A: at rest at the end (v)");
    }
    {
        const auto r = run_two_body(floor_run(law_id<ConstantMomentRolling>, 0, 1.3 * t_stop));
        check_rel(stop_distance(r), cf::slide_then_roll_stop_distance(kV0, kMu, kMuR, kG), 0.02,
                  "type A sliding from v0 without spin: two-phase stop distance");
    }
}

BOOST_AUTO_TEST_CASE(type_c_comes_to_rest_without_rocking) {
    const double t_stop = 7 * kV0 / (5 * kMuR * kG);
    const auto r = run_two_body(floor_run(law_id<ElasticPlasticRolling>, kV0 / kGrain.radius, 1.5 * t_stop));
    double t = 0;
    check_rel(stop_distance(r, &t), cf::rolling_stop_distance(kV0, kMuR, kG), 0.02,
              "type C rolling from v0: stop distance 7 v0^2/(10 mu_r g)");
    int sign_changes = 0, last_sign = 1;
    double peak_after = 0;
    for (const Sample& s : r.series) {
        if (s.t < t) continue;
        const double w = s.spin * kGrain.radius;
        peak_after = std::max(peak_after, std::abs(w));
        if (std::abs(w) < 1e-6 * kV0) continue;
        const int sign = w > 0 ? 1 : -1;
        if (sign != last_sign) ++sign_changes, last_sign = sign;
    }
    BOOST_TEST_MESSAGE("type C: spin sign changes after the stop " << sign_changes << ", peak |R w| after the stop "
                                                                   << peak_after << ", final R w "
                                                                   << r.first_after.spin.y() * kGrain.radius);
    BOOST_TEST(sign_changes <= 1);
    check_abs(r.first_after.spin.y() * kGrain.radius, 0, 1e-4 * kV0, "type C: final R w ~ 0");
}

BOOST_AUTO_TEST_CASE(rolling_moment_never_exceeds_full_mobilisation) {
    // Driven directly: a contact that forms while rolling fast (fresh history, w_r = 200 rad/s). Both types
    // must keep |M| <= mu_r N R_r (contact-laws.md), whatever the spring and the damping do.
    const PairMaterial mat = mix(kGrain.material, Material{kInfinity, 0.25, 1.0});
    const PairGeometry geo = sphere_wall(kGrain.radius, kGrain.mass());
    InteractionSpec spec;
    spec.rolling_friction = kMuR;
    const NormalLoad load{kGrain.mass() * kG, 400.0};
    const double limit = kMuR * load.cap * kGrain.radius;
    Kinematics k;
    k.n = -Vec3::UnitZ();
    k.s = 6e-6;
    k.dt = 1e-5;
    for (double w : {200.0, 1.0, 1e-3}) {
        k.w_roll = Vec3(0, w, 0);
        ElasticPlasticRolling::History hc{};
        const double mc = ElasticPlasticRolling::moment(ElasticPlasticRolling::make(mat, geo, spec), hc, k, load).norm();
        ConstantMomentRolling::History ha{};
        const double ma = ConstantMomentRolling::moment(ConstantMomentRolling::make(mat, geo, spec), ha, k, load).norm();
        BOOST_TEST_MESSAGE("w_r = " << w << ": |M_C|/M_max = " << mc / limit << ", |M_A|/M_max = " << ma / limit);
        BOOST_TEST(mc <= limit * (1 + 1e-12));
        BOOST_TEST(ma <= limit * (1 + 1e-12));
    }
}
