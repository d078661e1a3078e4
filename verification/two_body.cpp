#include "two_body.hpp"

#include "contact_laws/contact_time.hpp"
#include "contact_laws/parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace soildem {

TwoBodySetup collision_setup(const ModelChoice& model, const InteractionSpec& spec, const Body& first,
                             const std::optional<Body>& second, double v_normal, double v_tangential, double spin_z) {
    TwoBodySetup s;
    s.model = model;
    s.spec = spec;
    s.first = first;
    s.first.position = Vec3::Zero();
    s.first.velocity = Vec3(v_normal, v_tangential, 0);
    s.first.spin = Vec3(0, 0, spin_z);
    // Start a hair outside the cohesion's reach so the approach is free.
    const double gap = 1e-4 * first.radius + spec.adhesive_distance;
    if (second) {
        s.second = *second;
        s.second->position = Vec3(first.radius + second->radius + gap, 0, 0);
        s.second->velocity = Vec3::Zero();
        s.second->spin = Vec3::Zero();
    } else {
        s.wall_point = Vec3(first.radius + gap, 0, 0);
        s.wall_normal = Vec3::UnitX();
    }
    return s;
}

namespace {

struct Pair {
    PairMaterial material;
    PairGeometry geometry;
};

Pair pair_of(const TwoBodySetup& s) {
    if (s.second)
        return {mix(s.first.material, s.second->material),
                sphere_sphere(s.first.radius, s.first.mass(), s.second->radius, s.second->mass())};
    return {mix(s.first.material, s.wall), sphere_wall(s.first.radius, s.first.mass())};
}

double kinetic_energy(const Body& b) {
    return 0.5 * b.mass() * b.velocity.squaredNorm() + 0.5 * b.inertia() * b.spin.squaredNorm();
}

struct Frame {
    Vec3 n;        // from body 1 towards body 2 / into the wall
    double s;      // overlap
    Vec3 v_rel;    // relative velocity of the centres (1 w.r.t. 2)
};

Frame frame_of(const TwoBodySetup& s, const Body& a, const std::optional<Body>& b) {
    Frame f;
    if (b) {
        const Vec3 d = b->position - a.position;
        const double dist = d.norm();
        f.n = d / dist;
        f.s = a.radius + b->radius - dist;
        f.v_rel = a.velocity - b->velocity;
    } else {
        f.n = s.wall_normal;
        f.s = a.radius - (s.wall_point - a.position).dot(f.n);
        f.v_rel = a.velocity;
    }
    return f;
}

template <class Model>
TwoBodyResult run_model(const TwoBodySetup& setup) {
    const Pair pair = pair_of(setup);
    const typename Model::Params params = Model::make(pair.material, pair.geometry, setup.spec);
    typename Model::History history{};

    TwoBodyResult r;
    Body a = setup.first;
    std::optional<Body> b = setup.second;
    const double dt = setup.dt > 0 ? setup.dt : estimated_contact_time(setup) / setup.steps_per_contact;
    r.dt = dt;
    const double ma = a.mass(), ia = a.inertia();
    const double mb = b ? b->mass() : 0, ib = b ? b->inertia() : 0;

    const Frame start = frame_of(setup, a, b);
    const Vec3 n0 = start.n;
    const double vn_before = start.v_rel.dot(n0);
    const Vec3 vt_before = start.v_rel - vn_before * n0;
    const Vec3 t_hat = vt_before.norm() > 0 ? Vec3(vt_before.normalized()) : Vec3(n0.unitOrthogonal());
    r.energy_before = kinetic_energy(a) + (b ? kinetic_energy(*b) : 0);

    const double t_contact = estimated_contact_time(setup);
    const double approach = 10 * std::abs(start.s) / std::max(std::abs(vn_before), 1e-9);  // the free flight, 10 times over
    const bool timed = setup.duration > 0 || setup.max_duration > 0;
    const double give_up = setup.duration > 0 ? setup.duration : setup.max_duration > 0 ? setup.max_duration : 50 * t_contact + approach;
    // the bodies must have a contact time to resolve, and the run must end within 1e8 steps (a run-length
    // guard against a creeping approach or a vanishing dt)
    if (!(t_contact > 0 && std::isfinite(t_contact)))
        throw InvalidParameter("young = " + format_value(a.material.young) + " Pa, density = " + format_value(a.material.density) +
                               " kg/m^3, radius = " + format_value(a.radius) + " m: these bodies have no finite contact time (" +
                               format_value(t_contact) + " s)");
    // name what made it long: the step the user set, else a start gap widened by the cohesion's reach, else the speed
    const bool gap_made_it = !timed && approach > 50 * t_contact && setup.spec.adhesive_distance > 1e-4 * a.radius;
    require(give_up / dt <= 1e8, setup.dt > 0 ? "dt" : gap_made_it ? "adhesive-distance" : "speed",
            setup.dt > 0 ? setup.dt : gap_made_it ? setup.spec.adhesive_distance : std::abs(vn_before),
            "values that end the collision within 1e8 steps (this one: " + format_value(give_up / dt) + " steps)");
    const long max_steps = static_cast<long>(std::ceil(give_up / dt));

    Vec3 force_a = Vec3::Zero(), torque_a = Vec3::Zero(), force_b = Vec3::Zero(), torque_b = Vec3::Zero();
    bool had_force = false, ended = false;
    long force_steps = 0;
    const double bound = 0.5 * (b ? std::min(a.radius, b->radius) : a.radius);

    bool bond_formed = false;  // a parallel bond forms once, when the spheres first come within bond_formation_gap
    long step = 0;
    for (; step < max_steps; ++step) {
        // velocity Verlet: half kick, drift, forces, half kick
        a.velocity += 0.5 * dt * (force_a / ma + setup.gravity);
        a.spin += 0.5 * dt * torque_a / ia;
        a.position += dt * a.velocity;
        if (b) {
            b->velocity += 0.5 * dt * (force_b / mb + setup.gravity);
            b->spin += 0.5 * dt * torque_b / ib;
            b->position += dt * b->velocity;
        }

        const Frame f = frame_of(setup, a, b);
        if (!std::isfinite(f.s) || !a.velocity.allFinite())
            throw std::runtime_error("two-body run went unstable: NaN at t = " + std::to_string(step * dt) +
                                     " s (dt = " + std::to_string(dt) + " s)");
        if (f.s > bound)
            throw std::runtime_error("two-body run went unstable: overlap " + std::to_string(f.s) +
                                     " m exceeds half the radius at t = " + std::to_string(step * dt) +
                                     " s; lower --dt or check the stiffness");
        const Vec3 lever_b = b ? Vec3(b->radius * f.n) : Vec3::Zero();
        const Vec3 w_b = b ? b->spin : Vec3::Zero();
        const Vec3 arm_spin = b ? Vec3(a.radius * a.spin + b->radius * w_b) : Vec3(a.radius * a.spin);
        const Vec3 v_contact = f.v_rel + arm_spin.cross(f.n);
        Kinematics k;
        k.n = f.n;
        k.s = f.s;
        k.s_dot = v_contact.dot(f.n);
        k.v_t = v_contact - k.s_dot * f.n;
        const Vec3 w_rel = a.spin - w_b;
        k.w_roll = w_rel - w_rel.dot(f.n) * f.n;
        k.dt = dt;

        if constexpr (Model::has_bond) {
            if (b && !bond_formed && f.s >= -setup.spec.bond_formation_gap) {
                Model::form_bond(history, k);
                bond_formed = true;
            }
        }
        const bool bonded = Model::bonded(history);
        const bool in_reach = bonded || f.s > -Model::range(params) - 1e-12;
        ContactForce c = in_reach ? Model::force(params, history, k) : ContactForce{};
        if (!in_reach) history = {};

        force_a = -c.normal * f.n + c.tangential;
        torque_a = (a.radius * f.n).cross(c.tangential) + c.rolling_moment;
        if (b) {
            force_b = -force_a;
            torque_b = lever_b.cross(c.tangential) - c.rolling_moment;
        }
        if constexpr (Model::has_bond) {
            if (bonded && b) {  // the bond beside the contact, at its own contact point mid-gap
                const ParallelBond::Motion m =
                    ParallelBond::pair_motion(a.position, a.velocity, a.spin, a.radius, b->position, b->velocity, b->spin,
                                              b->radius, dt);
                const BondForce bf = Model::bond(params, history, m);
                if (bf.bonded) {
                    const Vec3 fa = -bf.normal * m.k.n + bf.tangential, lever = m.k.n.cross(bf.tangential);
                    force_a += fa;
                    force_b -= fa;
                    torque_a += m.lever_1 * lever + bf.moment;
                    torque_b += m.lever_2 * lever - bf.moment;
                    c.normal += bf.normal;
                    c.active = true;
                }
                r.bond_broke = r.bond_broke || bf.broke_now;
            }
        }
        a.velocity += 0.5 * dt * (force_a / ma + setup.gravity);
        a.spin += 0.5 * dt * torque_a / ia;
        if (b) {
            b->velocity += 0.5 * dt * (force_b / mb + setup.gravity);
            b->spin += 0.5 * dt * torque_b / ib;
        }

        const double t = (step + 1) * dt;
        if (c.normal != 0) {
            had_force = true;
            ++force_steps;
            r.max_normal_force = std::max(r.max_normal_force, c.normal);
            r.min_normal_force = std::min(r.min_normal_force, c.normal);
        } else if (had_force && r.residual_overlap == 0 && f.s > 0) {
            r.residual_overlap = f.s;
        }
        r.max_overlap = std::max(r.max_overlap, f.s);
        if (setup.record_every > 0 && step % setup.record_every == 0) {
            const Frame g = frame_of(setup, a, b);
            const double vn = g.v_rel.dot(g.n);
            r.series.push_back({t, f.s, c.normal, c.tangential.norm(), vn, (g.v_rel - vn * g.n).dot(t_hat),
                                a.spin.dot(t_hat.cross(n0))});
        }
        // A collision ends once the force is gone and the bodies move apart beyond the cohesion's reach.
        if (setup.duration == 0 && had_force && !c.active && k.s_dot < 0 && f.s < -Model::range(params)) {
            ended = true;
            ++step;
            break;
        }
    }
    r.steps = step;
    r.contact_time = force_steps * dt;
    r.stuck = setup.duration == 0 ? !ended : (frame_of(setup, a, b).s > -Model::range(params));
    const Frame end = frame_of(setup, a, b);
    const double vn_after = end.v_rel.dot(n0);
    const Vec3 vt_after = end.v_rel - vn_after * n0;
    r.restitution = vn_before != 0 ? -vn_after / vn_before : 0;
    r.tangential_restitution = vt_before.norm() > 0 ? vt_after.dot(t_hat) / vt_before.norm() : 0;
    r.rebound_spin = a.spin.dot(t_hat.cross(n0));
    r.energy_after = kinetic_energy(a) + (b ? kinetic_energy(*b) : 0);
    r.first_after = a;
    r.second_after = b;
    return r;
}

}  // namespace

namespace {
/// A normal-law time estimate (contact_time.hpp) for the setup's pair at its approach speed (at least 0.05 m/s).
template <class Estimate>
double estimated(const TwoBodySetup& s, Estimate estimate) {
    const Pair pair = pair_of(s);
    const Frame f = frame_of(s, s.first, s.second);
    const double v = std::max({std::abs(f.v_rel.dot(f.n)), f.v_rel.norm(), 0.05});
    return estimate(s.model, pair.material, pair.geometry, s.spec, v);
}
}  // namespace

double estimated_contact_time(const TwoBodySetup& s) { return estimated(s, contact_time_estimate); }

TwoBodyResult run_two_body(const TwoBodySetup& setup) {
    validate(setup.first.material, "body1");
    if (setup.second) validate(setup.second->material, "body2");
    validate(setup.spec, "contact");
    require(setup.first.radius > 0, "radius", setup.first.radius, "(0, inf) m");
    if (setup.second) require(setup.second->radius > 0, "radius2", setup.second->radius, "(0, inf) m");
    validate_bridge_volume(setup.spec, setup.second ? std::min(setup.first.radius, setup.second->radius) : setup.first.radius,
                           "contact");
    require(setup.dt >= 0, "dt", setup.dt, "[0, inf) s (0 = automatic)");
    if (setup.dt > 0) {
        // at least 10 steps per contact and 5 on its shortest branch (the same bound as repose/time_step.cpp)
        const double bound = std::min(estimated_contact_time(setup) / 10, estimated(setup, shortest_branch_time_estimate) / 5);
        require(setup.dt <= bound, "dt", setup.dt,
                "(0, " + format_value(bound) + "] s: at least 10 steps per contact and 5 on its stiffest branch (stable bound)");
    }
    return dispatch(setup.model, [&]<class Model>() { return run_model<Model>(setup); });
}

}  // namespace soildem
