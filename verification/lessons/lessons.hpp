// The scenarios of the lessons (verification/lessons/*.md) that `soildem` has no command for, shared by the
// lesson suite (verification/tests/test_lessons.cpp, which asserts the exercises' answers) and by lesson_data
// (lesson_data.cpp, which writes the series the figures draw), so a figure and an asserted number come from one
// setup. Everything else in the lessons is a `soildem collide`, `force-curve` or `repose` command.
// SI units throughout.
#pragma once

#include "verification/two_body.hpp"

#include <cmath>
#include <vector>

namespace soildem::lessons {

constexpr double kGravity = 9.81;  ///< [m/s^2]

/// The study's soil grain: R = 2.5 mm, E = 1.4 MPa, nu = 0.35, rho = 2650 kg/m^3 (Table 3 of the seed paper).
inline Body grain() {
    Body b;
    b.radius = 2.5e-3;
    b.material = {1.4e6, 0.35, 2650};
    return b;
}

/// Lesson 4: a grain on a rigid floor (normal -z below it) tilted by `slope` [rad] (gravity tilted towards +x),
/// HSD (eps = 0.5) with the linear-spring Coulomb friction mu (a spring holds a sphere on a slope; the
/// history-free Coulomb limit lets it creep at ~ g dt), resting at its Hertz equilibrium overlap, moving at v0 along
/// +x with spin `spin` [rad/s] about +y (v0 / R: rolling without slip). Series every 10 steps of 1e-5 s.
inline TwoBodySetup floor_run(RollingId rolling, double mu_r, double v0, double spin, double slope, double duration,
                              double mu = 0.3) {
    TwoBodySetup s;
    s.model = {law_id<HertzSpringDashpot>, law_id<LinearSpringCoulomb>, law_id<NoCohesion>, rolling};
    s.spec.restitution = 0.5;
    s.spec.friction_static = s.spec.friction_dynamic = mu;
    s.spec.rolling_friction = mu_r;
    s.first = grain();
    const double e_star = s.first.material.young / (1 - s.first.material.poisson * s.first.material.poisson);
    const double k_hertz = 4.0 / 3.0 * e_star * std::sqrt(s.first.radius);
    const double s_eq = std::pow(s.first.mass() * kGravity * std::cos(slope) / k_hertz, 2.0 / 3.0);
    s.first.position = Vec3(0, 0, s.first.radius - s_eq);
    s.first.velocity = Vec3(v0, 0, 0);
    s.first.spin = Vec3(0, spin, 0);
    s.second.reset();
    s.wall_point = Vec3::Zero();
    s.wall_normal = -Vec3::UnitZ();
    s.gravity = Vec3(kGravity * std::sin(slope), 0, -kGravity * std::cos(slope));
    s.dt = 1e-5;
    s.duration = duration;
    s.record_every = 10;
    return s;
}

/// Lesson 7: a contact that lasts (two grains pressed together by a steady load P = m* g, as in a packing) on
/// soildem's LSD law (eps = 1, the default stiffness K = E d/2), integrated by velocity Verlet at step dt,
/// started 1e-6 of the static overlap off equilibrium. The law is driven directly: `collide` and `repose` refuse
/// such steps. One row per step: the overlap and the vibration's energy m* s_dot^2/2 + K (s - s_eq)^2/2.
struct HeldContactStep {
    long step;
    double overlap, energy;
};
struct HeldContact {
    double mass_eff, stiffness, static_overlap;
    std::vector<HeldContactStep> rows;
    bool lost = false;  ///< the vibration grew until the contact opened (s <= 0)
};
inline HeldContact held_linear_contact(double dt, long steps) {
    const Body g = grain();
    const PairMaterial mat = mix(g.material, g.material);
    const PairGeometry geo = sphere_sphere(g.radius, g.mass(), g.radius, g.mass());
    InteractionSpec spec;
    spec.restitution = 1;
    const auto p = LinearSpringDashpot::make(mat, geo, spec);
    HeldContact h{geo.mass_eff, p.stiffness, geo.mass_eff * kGravity / p.stiffness, {}};
    const double load = geo.mass_eff * kGravity;
    double s = (1 + 1e-6) * h.static_overlap, v = 0;
    LinearSpringDashpot::History hist;
    auto force = [&](double s_now, double v_now) {
        Kinematics k;
        k.s = s_now;
        k.s_dot = v_now;
        k.dt = dt;
        return load - LinearSpringDashpot::force(p, hist, k).force;  // d(s_dot)/dt m*
    };
    auto energy = [&] { return 0.5 * h.mass_eff * v * v + 0.5 * h.stiffness * (s - h.static_overlap) * (s - h.static_overlap); };
    double a = force(s, v) / h.mass_eff;
    h.rows.push_back({0, s, energy()});
    for (long i = 1; i <= steps; ++i) {
        v += 0.5 * dt * a;
        s += dt * v;
        a = force(s, v) / h.mass_eff;
        v += 0.5 * dt * a;
        h.rows.push_back({i, s, energy()});
        if (s <= 0) {
            h.lost = true;
            break;
        }
    }
    return h;
}

/// The polynomial LAMMPS documents for `damping tsuji` (pair granular): the damping prefactor alpha it uses
/// for a damping input e, eta_n = alpha sqrt(m* k_n) with k_n = (4/3) E* a (a fit to Tsuji et al. 1992's chart).
inline double lammps_tsuji_alpha(double e) {
    return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
           18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

}  // namespace soildem::lessons
