// Two-body collision driver: two spheres, or a sphere and a rigid flat wall, integrated with the real
// equations of motion (translation and rotation, velocity Verlet) under any contact-law combination.
// It is the bench on which every law is checked against closed forms (tests/), and what
// `soildem collide` runs.
#pragma once

#include "../contact_laws/registry.hpp"

#include <optional>
#include <string>
#include <vector>

namespace soildem {

struct Body {
    double radius = 2.5e-3;  ///< [m]
    Material material;
    Vec3 position = Vec3::Zero();
    Vec3 velocity = Vec3::Zero();
    Vec3 spin = Vec3::Zero();  ///< angular velocity [rad/s]
    double mass() const { return material.density * 4.0 / 3.0 * M_PI * radius * radius * radius; }
    double inertia() const { return 0.4 * mass() * radius * radius; }
};

struct TwoBodySetup {
    ModelChoice model;
    InteractionSpec spec;
    Body first;
    std::optional<Body> second;  ///< empty: a rigid flat wall
    Material wall{kInfinity, 0.25, 1.0};
    Vec3 wall_point = Vec3::Zero();     ///< a point of the wall plane
    Vec3 wall_normal = Vec3::UnitX();   ///< unit normal pointing from the sphere's side into the wall
    Vec3 gravity = Vec3::Zero();        ///< [m/s^2]
    double dt = 0;                      ///< time step [s]; 0 = automatic (contact time / steps_per_contact)
    int steps_per_contact = 2000;
    double duration = 0;                ///< simulated time [s]; 0 = until the bodies separate
    double max_duration = 0;            ///< when duration = 0: give up (stuck) after this long; 0 = 50 contact times
    int record_every = 0;               ///< keep every k-th step in the time series (0 = none)
};

/// Builds the standard collision: body 2 (or the wall) ahead along +x at a small gap, body 1 approaching with
/// normal speed `v_normal` and tangential speed `v_tangential` (along +y), spin about z.
TwoBodySetup collision_setup(const ModelChoice& model, const InteractionSpec& spec, const Body& first,
                             const std::optional<Body>& second, double v_normal, double v_tangential, double spin_z);

struct Sample {
    double t, overlap, normal_force, tangential_force, normal_velocity, tangential_velocity, spin;
};

struct TwoBodyResult {
    double contact_time = 0;       ///< time with a non-zero normal force [s]
    double max_overlap = 0;        ///< [m]
    double max_normal_force = 0;   ///< [N], largest repulsive
    double min_normal_force = 0;   ///< [N], largest tensile (negative)
    double restitution = 0;        ///< normal relative speed after / before
    double tangential_restitution = 0;  ///< tangential centre-of-mass relative velocity after / before
    double rebound_spin = 0;       ///< body 1's spin after, about t x n (positive: friction rolled it forward) [rad/s]
    double residual_overlap = 0;   ///< overlap when the normal force last vanished [m]
    bool stuck = false;            ///< still in contact when the run ended
    bool bond_broke = false;       ///< a parallel bond formed at the start and broke
    double energy_before = 0, energy_after = 0;  ///< kinetic (translation + rotation) [J]
    double dt = 0;
    long steps = 0;
    Body first_after;
    std::optional<Body> second_after;
    std::vector<Sample> series;
};

/// Contact time estimate used for the automatic step (Hertz at the approach speed, or pi sqrt(m*/K)).
double estimated_contact_time(const TwoBodySetup&);

TwoBodyResult run_two_body(const TwoBodySetup&);

}  // namespace soildem
