// The energy ledger (repose/energy_ledger.hpp) against closed forms on tiny engine set-ups, its creation check,
// and a reduced repose run with it on and off. Each test: the scenario, the closed form, a stated tolerance.
#define BOOST_TEST_MODULE energy
#include <boost/test/unit_test.hpp>

#include "contact_laws/laws.hpp"
#include "repose/engine.hpp"
#include "repose/output.hpp"
#include "repose/repose.hpp"
#include "repose/timing_fields.hpp"
#include "reduced_case.hpp"

#include <cmath>
#include <iomanip>
#include <string>

using namespace soildem;

namespace {

constexpr double kR = 2.5e-3, kRho = 2650, kG = 9.81;
const double kMass = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
const Material kSoil{1.4e6, 0.35, kRho}, kSteel{2.0e11, 0.3, 7800};

/// Soil spheres of radius kR on a steel base, the cylinder taken away, the ledger on (checked every step).
template <class Model>
Engine<Model> engine_with(Particles p, double dt, Vec3 gravity, const InteractionSpec& spec, double tolerance = 1) {
    Engine<Model> e(std::move(p), {Model::make(mix(kSoil, kSoil), sphere_sphere(kR, kMass, kR, kMass), spec)},
                    {Model::make(mix(kSoil, kSteel), sphere_wall(kR, kMass), spec)},
                    {Model::make(mix(kSoil, kSteel), sphere_wall(kR, kMass), spec)}, 1, dt, 0.5e-3, 0.5, gravity);
    e.cylinder().present = false;
    e.base().radius = 0.1;
    e.enable_energy_ledger(tolerance, "the test's time step", 1);
    e.prime();
    return e;
}

using Elastic = Combination<LinearSpringDashpot, NoFriction, NoCohesion, NoRolling>;
using Sliding = Combination<LinearSpringDashpot, CoulombLimit, NoCohesion, NoRolling>;

/// Two spheres approaching head-on at `speed` each along x, no gravity, run until well apart.
EnergyTerms head_on(double restitution, double steps_per_contact, double speed = 0.5) {
    InteractionSpec spec;
    spec.restitution = restitution;
    const double k = linear_stiffness(mix(kSoil, kSoil), sphere_sphere(kR, kMass, kR, kMass), spec);
    const double t_c = M_PI * std::sqrt(0.5 * kMass / k);
    Particles p;
    p.add(Vec3(-kR - 0.25e-3, 0, 0.05), kR, kRho, 0);
    p.add(Vec3(kR + 0.25e-3, 0, 0.05), kR, kRho, 0);
    p.v[0] = Vec3(speed, 0, 0);
    p.v[1] = Vec3(-speed, 0, 0);
    const double dt = t_c / steps_per_contact;
    Engine<Elastic> e = engine_with<Elastic>(p, dt, Vec3::Zero(), spec);
    const long steps = static_cast<long>((0.5e-3 / speed + 3 * t_c) / dt);  // to contact, through it, apart
    for (long s = 0; s < steps; ++s) e.step();
    BOOST_REQUIRE(e.particles().v[0].x() < 0);  // they bounced
    BOOST_REQUIRE(e.contacts() == 0);           // and are apart
    return e.energy_terms();
}

}  // namespace

BOOST_AUTO_TEST_CASE(an_elastic_collision_dissipates_nothing_and_balances_to_the_onset_bound) {
    // LSD at eps = 1: no dashpot, so the damping term is exactly 0. Velocity Verlet moves a linear spring's
    // energy exactly along the path (the trapezoid rule is exact for a linear force); what remains is the step
    // at which the contact starts and the one at which it ends: the spring starts at s1 > 0 after a step from
    // s0 < 0, storing K s1^2/2 for the work K s1 (s1 - s0)/2, an error K s1 |s0|/2 <= K (v dt)^2/8 (s1 + |s0| =
    // v dt), the same at the exit. Bound: |residual| <= K v^2 dt^2/4 = (w dt)^2/2 (m* v^2/2), w = sqrt(K/m*),
    // with m* v^2/2 the whole kinetic energy here (the centre of mass at rest).
    for (double per_contact : {20.0, 50.0, 200.0}) {
        const EnergyTerms t = head_on(1.0, per_contact);
        const double w_dt = M_PI / per_contact;
        const double bound = 0.5 * w_dt * w_dt * t.kinetic_start;
        BOOST_TEST_MESSAGE(std::setprecision(9) << "t_c/dt = " << per_contact << ": residual " << t.residual << " J, bound " << bound
                                       << " J, KE " << t.kinetic_start << " -> " << t.kinetic_end << " J");
        BOOST_TEST(t.damping == 0.0);
        BOOST_TEST(t.hysteresis == 0.0);
        BOOST_TEST(t.friction == 0.0);
        BOOST_TEST(t.stored_end == 0.0);
        BOOST_TEST(std::abs(t.residual) <= bound);
        BOOST_TEST(std::abs(t.kinetic_end - t.kinetic_start) <= bound);  // what the residual measures
    }
}

BOOST_AUTO_TEST_CASE(a_damped_collision_dissipates_the_restitution_loss_in_its_dashpot) {
    // LSD at eps = 0.5: the dashpot dissipates m* v^2 (1 - eps^2)/2 (v the approach speed). The run's realised
    // restitution differs from eps by the time step's discretisation (O(dt/t_c)); at t_c/dt = 200 the tolerance
    // is 0.5 % of the closed form. The ledger's own balance is held to the onset bound of the elastic case.
    const double eps = 0.5, speed = 0.5;
    const EnergyTerms t = head_on(eps, 200, speed);
    const double m_eff = 0.5 * kMass, v = 2 * speed;
    const double expected = 0.5 * m_eff * v * v * (1 - eps * eps);
    BOOST_TEST_MESSAGE(std::setprecision(9) << "dashpot " << t.damping << " J, closed form " << expected << " J, residual " << t.residual << " J");
    BOOST_TEST(std::abs(t.damping - expected) <= 5e-3 * expected);
    const double w_dt = M_PI / 200;
    BOOST_TEST(std::abs(t.residual) <= 0.5 * w_dt * w_dt * t.kinetic_start);
}

BOOST_AUTO_TEST_CASE(a_sliding_sphere_ends_rolling_and_friction_takes_two_sevenths) {
    // A sphere set down on the base (at its static overlap) sliding at v0 without spin, Coulomb friction mu, no
    // rolling resistance: friction slows the slip until the contact point sticks; the angular momentum about the
    // contact point is kept, so it rolls on at v = 5/7 v0 and friction has dissipated m v0^2/2 - (m v^2/2 +
    // I w^2/2) = (2/7) m v0^2/2. Tolerance 1e-3 of each (the contact's small normal oscillation and the
    // last step of slip).
    InteractionSpec spec;
    spec.friction_static = spec.friction_dynamic = 0.3;
    const double v0 = 0.5, dt = 1e-5;
    const double k = linear_stiffness(mix(kSoil, kSteel), sphere_wall(kR, kMass), spec);
    Particles p;
    p.add(Vec3(0, 0, kR - kMass * kG / k), kR, kRho, 0);
    p.v[0] = Vec3(v0, 0, 0);
    Engine<Sliding> e = engine_with<Sliding>(p, dt, Vec3(0, 0, -kG), spec);
    const double t_roll = 2 * v0 / (7 * 0.3 * kG);
    for (long s = 0; s < static_cast<long>(2 * t_roll / dt); ++s) e.step();
    const EnergyTerms t = e.energy_terms();
    const double expected = 2.0 / 7.0 * 0.5 * kMass * v0 * v0;
    BOOST_TEST_MESSAGE(std::setprecision(9) << "speed " << e.particles().v[0].x() << " m/s (5/7 v0 = " << 5.0 / 7.0 * v0 << "), friction "
                                << t.friction << " J, closed form " << expected << " J, damping " << t.damping
                                << " J, residual " << t.residual << " J");
    BOOST_TEST(std::abs(e.particles().v[0].x() - 5.0 / 7.0 * v0) <= 1e-3 * v0);
    BOOST_TEST(std::abs(t.friction - expected) <= 1e-3 * expected);
    BOOST_TEST(std::abs(t.residual) <= 1e-3 * expected);
}

BOOST_AUTO_TEST_CASE(in_free_fall_gravity_does_the_kinetic_energy_gained) {
    // A sphere falling 0.2 s from rest, touching nothing: velocity Verlet is exact for a constant force, so
    // gravity's work (its trapezoid sum) is m g times the drop and equals the kinetic energy gained, both to the
    // rounding of 20000 steps' sums (~2e4 x 1e-16; tolerance 1e-10 relative).
    Particles p;
    p.add(Vec3(0, 0, 1.0), kR, kRho, 0);
    Engine<Elastic> e = engine_with<Elastic>(p, 1e-5, Vec3(0, 0, -kG), InteractionSpec{});
    for (int s = 0; s < 20000; ++s) e.step();
    const EnergyTerms t = e.energy_terms();
    const double drop = 1.0 - e.particles().x[0].z();
    BOOST_TEST_MESSAGE(std::setprecision(9) << "gravity " << t.gravity_work << " J, m g drop " << kMass * kG * drop << " J, KE " << t.kinetic_end);
    BOOST_TEST(t.gravity_work == kMass * kG * drop, boost::test_tools::tolerance(1e-10));
    BOOST_TEST(t.gravity_work == t.kinetic_end - t.kinetic_start, boost::test_tools::tolerance(1e-10));
    BOOST_TEST(std::abs(t.balance_error) <= 1e-10);
}

BOOST_AUTO_TEST_CASE(a_time_step_too_large_for_the_stiffness_stops_the_run) {
    // An elastic sphere bouncing on the base: at t_c/dt = 2.5 (w dt = 1.26) velocity Verlet's energy while in
    // contact exceeds the start's by up to (w dt/2)^2 = 40 % of the spring's, so the check (every step, tolerance
    // 1 %) stops the run and names the cause; at the repose default (t_c/dt = 25, at most 0.4 % at the peak) it
    // runs through its bounces. (Between, from t_c/dt = 3 to 10, it stops within a few bounces: the creation
    // sampled at a step depends on where in the contact the step falls.)
    const auto bounce = [](double per_contact) {
        InteractionSpec spec;
        spec.restitution = 1;
        const double k = linear_stiffness(mix(kSoil, kSteel), sphere_wall(kR, kMass), spec);
        const double t_c = M_PI * std::sqrt(kMass / k);
        Particles p;
        p.add(Vec3(0, 0, kR + 2e-3), kR, kRho, 0);
        Engine<Elastic> e = engine_with<Elastic>(p, t_c / per_contact, Vec3(0, 0, -kG), spec, 0.01);
        std::string message;
        try {
            for (int s = 0; s < static_cast<int>(0.1 / e.dt()); ++s) e.step();
        } catch (const Unstable& u) {
            message = u.what();
        }
        BOOST_TEST_MESSAGE(std::setprecision(9) << "t_c/dt = " << per_contact << ": largest creation " << e.energy_terms().largest_creation
                                       << (message.empty() ? "" : ", stopped: " + message));
        return message;
    };
    const std::string stopped = bounce(2.5);
    BOOST_TEST(stopped.find("energy was created") != std::string::npos);
    BOOST_TEST(stopped.find("the test's time step") != std::string::npos);
    BOOST_TEST(bounce(25).empty());
}

BOOST_AUTO_TEST_CASE(the_jkr_potential_is_the_integral_of_its_force) {
    // JKR's stored energy (cohesion/jkr.hpp): dU/ds = F_JKR along the stable branch (central differences, 1e-6
    // relative), and the snap-in and break values the header states.
    InteractionSpec spec;
    spec.work_of_adhesion = 9.5;
    const JohnsonKendallRoberts::Params p =
        JohnsonKendallRoberts::make(mix(kSoil, kSoil), sphere_sphere(kR, kMass, kR, kMass), spec);
    for (double s : {0.8 * p.separation, 0.3 * p.separation, 0.0, 1e-6, 1e-5, 5e-5}) {
        const double h = 1e-4 * std::abs(p.separation);
        const auto u = [&](double at) { return JohnsonKendallRoberts::potential(p, JohnsonKendallRoberts::contact_root(p, at)); };
        const double slope = (u(s + h) - u(s - h)) / (2 * h);
        const double force = JohnsonKendallRoberts::jkr_force(p, JohnsonKendallRoberts::contact_radius(p, s));
        BOOST_TEST_MESSAGE(std::setprecision(9) << "s = " << s << " m: dU/ds " << slope << " N, F " << force << " N");
        BOOST_TEST(slope == force, boost::test_tools::tolerance(1e-6));
    }
    const double e = p.young_eff, c3 = p.c * p.c * p.c, r = p.radius_eff;
    BOOST_TEST(JohnsonKendallRoberts::potential(p, p.x_touch) == -0.3 * p.x_touch * e * c3 * r, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(JohnsonKendallRoberts::potential(p, p.x_branch) == 0.05 * p.x_branch * e * c3 * r, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(a_reduced_run_with_the_ledger_is_the_run_without_it_plus_its_fields) {
    // The ledger reads the run, it does not steer it: every result field but the timings is the same, bit for bit,
    // and the ledger's fields appear only with it. The balance closes to 1 % of the energy put in; on two threads
    // every field, the ledger's included, is the one-thread run's.
    ReposeConfig c = test::reduced_case();
    c.model = parse_combination("LSD-linear-constant");
    c.model.rolling = parse_law<Slot::Rolling>("C");
    const nlohmann::json off = result_json(run_repose(c));
    c.numerics.energy_ledger = true;
    const ReposeResult r = run_repose(c);
    const nlohmann::json on = result_json(r);
    for (const auto& [key, value] : off.items())  // (the ledger's run takes the scalar pair loop: all else equal)
        if (!is_timing_field(key) && !is_provenance_field(key)) BOOST_TEST(on.at(key) == value, key);
    BOOST_TEST(!off.contains("energy_balance_error"));
    BOOST_REQUIRE(on.contains("energy_balance_error"));
    BOOST_TEST_MESSAGE(std::setprecision(9) << "balance error " << on["energy_balance_error"] << ", gravity " << on["energy_gravity_work_J"]
                                        << " J, damping " << on["energy_normal_damping_J"] << " J, friction "
                                        << on["energy_friction_J"] << " J");
    BOOST_TEST(std::abs(on["energy_balance_error"].get<double>()) <= 0.01);
    BOOST_TEST(r.energy->gravity_work > 0);
    BOOST_TEST(r.energy->damping > 0);
    BOOST_TEST(r.energy->friction > 0);
    // the ledger sums in record order, so two threads give the same terms to the bit
    c.numerics.threads = 2;
    const nlohmann::json two = result_json(run_repose(c));
    for (const auto& [key, value] : on.items())
        if (!is_timing_field(key)) BOOST_TEST(two.at(key) == value, key);
}

BOOST_AUTO_TEST_CASE(a_jkr_collision_loses_the_loop_energy_to_cohesion) {
    // HSD + JKR (w = 9.5 J/m^2), eps = 1 so no dashpot, no friction: two spheres meeting at 0.6 m/s snap in at s = 0
    // and bounce apart, the neck breaking at s_f. The loop's loss is -U(a_0) + U(a_f) = (0.3 x_0 + 0.05 x_f) E* c^3 R*
    // (cohesion/jkr.hpp), booked as cohesion; the kinetic energy lost is that loss. Tolerances: 1 % for the loss (the
    // break is booked at the last step's neck, just past s_f); the balance to 1e-3 of the kinetic energy at
    // dt = 5e-7 s (it falls with dt: 1.7e-3 at 2e-6 s).
    using Jkr = Combination<HertzSpringDashpot, NoFriction, JohnsonKendallRoberts, NoRolling>;
    InteractionSpec spec;
    spec.restitution = 1;
    spec.work_of_adhesion = 9.5;
    const double speed = 0.3, dt = 5e-7;
    Particles p;
    p.add(Vec3(-kR - 0.05e-3, 0, 0.05), kR, kRho, 0);
    p.add(Vec3(kR + 0.05e-3, 0, 0.05), kR, kRho, 0);
    p.v[0] = Vec3(speed, 0, 0);
    p.v[1] = Vec3(-speed, 0, 0);
    Engine<Jkr> e = engine_with<Jkr>(p, dt, Vec3::Zero(), spec);
    for (long s = 0; s < static_cast<long>(0.01 / dt); ++s) e.step();
    BOOST_REQUIRE(e.contacts() == 0);  // apart again
    const EnergyTerms t = e.energy_terms();
    const JohnsonKendallRoberts::Params j =
        JohnsonKendallRoberts::make(mix(kSoil, kSoil), sphere_sphere(kR, kMass, kR, kMass), spec);
    const double loop = (0.3 * j.x_touch + 0.05 * j.x_branch) * j.young_eff * j.c * j.c * j.c * j.radius_eff;
    BOOST_TEST_MESSAGE(std::setprecision(9) << "cohesion " << t.cohesion << " J, loop " << loop << " J, KE lost " << t.kinetic_start - t.kinetic_end
                                   << " J, residual " << t.residual << " J");
    BOOST_TEST(std::abs(t.cohesion - loop) <= 0.01 * loop);
    BOOST_TEST(t.damping == 0.0);
    BOOST_TEST(std::abs(t.residual) <= 1e-3 * t.kinetic_start);
}

BOOST_AUTO_TEST_CASE(intact_bonds_hold_their_springs_energy_and_the_run_balances) {
    // Reduced case, HSD-coulomb-bond with bonds of 1 MPa (they hold a standing column, test_fill.cpp): at the end the
    // intact bonds' springs store energy (cohesion/parallel_bond.hpp), counted in the stored cohesion term; the
    // balance closes to 1 % of the energy put in.
    ReposeConfig c = test::reduced_case();
    c.model = parse_combination("HSD-coulomb-bond");
    c.particle_particle.bond_tensile_strength = c.particle_particle.bond_shear_strength = 1e6;
    c.numerics.energy_ledger = true;
    const ReposeResult r = run_repose(c);
    BOOST_TEST_MESSAGE(std::setprecision(9) << "bonds " << r.bonds_formed << " formed, " << r.bonds_intact << " intact; stored "
                                            << r.energy->stored_cohesion << " J, balance error " << r.energy->balance_error);
    BOOST_REQUIRE(r.bonds_intact > 0);
    BOOST_TEST(r.energy->stored_cohesion > 0);
    BOOST_TEST(std::abs(r.energy->balance_error) <= 0.01);
}
