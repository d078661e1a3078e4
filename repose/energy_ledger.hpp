// The energy ledger of a run (`soildem repose --energy`, numerics.energy_ledger): where the work done on the
// particles went. Off by default; then the engine compiles none of it into its force loop (Engine's Ledger
// template argument) and every result is what it was, bit for bit.
//
// Terms, SI (joules), each summed over the run:
//   in    W_gravity   the work of gravity, sum of m g . v dt
//         W_walls     the work of the moving walls on the particles, sum of F_wall . v_wall dt (the base is fixed;
//                     the cylinder moves during the lift)
//         E_inserted  the kinetic energy the fill brings in with each particle it inserts
//   state KE          translational + rotational kinetic energy of the live particles, at the start and the end
//         U           stored elastic energy at the end: normal, tangential, rolling springs, cohesion potentials and
//                     parallel bonds (in the cohesion term)
//                     (contact_laws/energy.hpp; the laws' headers state each closed form or approximation)
//   out   D_damping   normal dashpots, sum of F_dashpot s_dot dt
//         D_hysteresis HLS's loop, sum of F (1 - K1/K2) s_dot dt on the loading branch (EEPA, HSCM-adhesion: their
//                     normal channel as a residual, its work less nothing stored)
//         D_friction, D_rolling  each channel's work less the change of its stored energy (a residual)
//         D_cohesion  the cohesion channel's work less the change of its potential, plus JKR's snap-in and break
//                     losses (parallel bonds: their work less their springs' energy; what one held is lost at its break)
//         E_removed   the kinetic energy of particles removed (spilled below the floor, trimmed off the fill) and
//                     what their contacts stored then (a JKR neck holds a negative energy: pulling it out costs)
//   jumps  a JKR neck's stored energy appears at snap-in and vanishes at its break (in the law, or when the engine
//          ends the contact out of reach): booked as cohesion dissipation
//   balance residual = W_gravity + W_walls + E_inserted - dKE - dU - sum D - E_removed,
//           energy_balance_error = residual / (|W_gravity| + |W_walls| + E_inserted + KE_start + U_start): the
//           energy put in, or there at the start (0 in a repose run, which starts empty).
// All powers are taken at the synchronized velocities of velocity Verlet (after the step's second half kick)
// with the forces of that step, so sum F . v dt is the trapezoid rule of F along the path: the kinetic energy
// changes by exactly that (up to (dt^2/8m)|F|^2 at the ends). The residual channels (friction, rolling,
// cohesion) therefore balance by construction; what is left is the normal channel: its work less the change of
// the normal springs' energy and their stated dissipation. A time step too large for the stiffness shows there
// (contact onset and exit between steps, a stiffness that varies within a step); a negative residual is energy
// created, and a run stops (Unstable) when it exceeds the tolerance times the energy put in.
#pragma once

#include "contact_laws/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace soildem {

/// The ledger's totals at one moment (the run's JSON and HDF5 fields, `energy_*_J`).
struct EnergyTerms {
    double gravity_work = 0, wall_work = 0, inserted_kinetic = 0;
    double kinetic_start = 0, kinetic_end = 0;
    double stored_start = 0, stored_end = 0;
    double stored_normal = 0, stored_cohesion = 0, stored_tangential = 0, stored_rolling = 0;  ///< at the end
    double damping = 0, hysteresis = 0, friction = 0, rolling = 0, cohesion = 0;
    double removed_kinetic = 0;  ///< kinetic energy of the particles removed [J]
    double removed_stored = 0;   ///< what their contacts stored when they left [J] (< 0: a JKR neck's well)
    double residual = 0;       ///< in - dKE - dU - D - removed [J]
    double scale = 0;          ///< |W_gravity| + |W_walls| + E_inserted + the energy at the start (KE + U) [J]
    double balance_error = 0;  ///< residual / scale (0 when nothing was put in)
    double largest_creation = 0;  ///< the largest -residual/scale the run's checks saw (> 0: energy created)

    double input() const { return gravity_work + wall_work + inserted_kinetic; }
    double dissipated() const { return damping + hysteresis + friction + rolling + cohesion; }
};

/// One contact at the last force evaluation, as the ledger needs it (the engine's ledger path only).
struct LedgerRecord {
    bool active = false;
    bool exact = true;                 ///< the normal law states its energy (ContactEnergy::normal_exact)
    int i = -1, j = -1;                ///< j < 0: a wall
    double ri = 0, rj = 0;             ///< lever arms (a wall: rj = 0)
    Vec3 n = Vec3::UnitZ(), wall_velocity = Vec3::Zero();
    double normal_force = 0;           ///< the normal law's part [N]
    double rest_force = 0;             ///< the rest of the normal force: cohesion (or a residual normal law) [N]
    double damping_force = 0, hysteresis_force = 0;
    Vec3 tangential = Vec3::Zero(), rolling = Vec3::Zero();
    bool bond = false;                 ///< a parallel bond's force and torques beside the contact's
    Vec3 bond_force = Vec3::Zero(), bond_torque_i = Vec3::Zero(), bond_torque_j = Vec3::Zero();
    double stored[4] = {0, 0, 0, 0};   ///< normal, cohesion, tangential, rolling [J]
    double jump = 0;                   ///< ContactEnergy::jump [J] (also when the contact just ended)
};

/// The running sums (Engine owns one when the ledger is on).
class EnergyLedger {
public:
    EnergyLedger(double tolerance, std::string why) : tolerance_(tolerance), why_(std::move(why)) {}

    double tolerance() const { return tolerance_; }
    const std::string& why() const { return why_; }

    /// One record's powers [W] at the synchronized velocities of its bodies (j's: the wall's, and 0 spin).
    void add(const LedgerRecord& r, const Vec3& vi, const Vec3& wi, const Vec3& vj, const Vec3& wj) {
        const Vec3 v_rel = vi - vj + (r.ri * wi + r.rj * wj).cross(r.n);
        const double s_dot = v_rel.dot(r.n);
        power_[normal] += r.normal_force * s_dot;
        power_[r.exact ? cohesion : residual_normal] += r.rest_force * s_dot;
        power_[damping] += r.damping_force * s_dot;
        power_[hysteresis] += r.hysteresis_force * s_dot;
        power_[tangential] -= r.tangential.dot(v_rel);  // the force on i, at i's contact point
        power_[rolling] -= r.rolling.dot(wi - wj);       // +M on i, -M on j
        if (r.bond) power_[cohesion] -= r.bond_force.dot(vi - vj) + r.bond_torque_i.dot(wi) + r.bond_torque_j.dot(wj);
        if (r.j < 0) power_[walls] += (r.tangential - (r.normal_force + r.rest_force) * r.n).dot(r.wall_velocity);
    }
    void add_gravity_power(double p) { power_[gravity] += p; }
    /// Closes a pass: its powers count for `weight` [s] (dt; dt/2 for the first), and the last one's second half
    /// (dt/2 after now, the trapezoid's share of the next step) is left out of terms().
    void end_pass(double weight, double dt) {
        for (int c = 0; c < kChannels; ++c) {
            total_[c] += weight * power_[c];
            ahead_[c] = 0.5 * dt * power_[c];
            power_[c] = 0;
        }
    }
    /// Work done outside the passes: gravity over a placed particle's first half step [J].
    void add_gravity_work(double w) { total_[gravity] += w; }
    void add_inserted(double e) { inserted_ += e; }
    /// A particle removed: its kinetic energy and what its contacts stored, per channel [J].
    void add_removed(double kinetic, const double (&stored)[4]) {
        removed_ += kinetic;
        for (int c = 0; c < 4; ++c) removed_stored_[c] += stored[c];
    }
    void add_jump(double e) { jumps_ += e; }
    /// The stored energies of every contact at the last force evaluation.
    void set_stored(double normal_j, double cohesion_j, double tangential_j, double rolling_j) {
        stored_[0] = normal_j;
        stored_[1] = cohesion_j;
        stored_[2] = tangential_j;
        stored_[3] = rolling_j;
    }
    void start(double kinetic) {
        kinetic_start_ = kinetic;
        for (int c = 0; c < 4; ++c) stored_start_[c] = stored_[c];
    }

    /// The totals now, with the live particles' kinetic energy `kinetic`.
    EnergyTerms terms(double kinetic) const {
        const auto work = [&](int c) { return total_[c] - ahead_[c]; };
        EnergyTerms t;
        t.gravity_work = work(gravity);
        t.wall_work = work(walls);
        t.inserted_kinetic = inserted_;
        t.removed_kinetic = removed_;
        t.removed_stored = removed_stored_[0] + removed_stored_[1] + removed_stored_[2] + removed_stored_[3];
        t.kinetic_start = kinetic_start_;
        t.kinetic_end = kinetic;
        t.stored_normal = stored_[0];
        t.stored_cohesion = stored_[1];
        t.stored_tangential = stored_[2];
        t.stored_rolling = stored_[3];
        t.stored_end = stored_[0] + stored_[1] + stored_[2] + stored_[3];
        t.stored_start = stored_start_[0] + stored_start_[1] + stored_start_[2] + stored_start_[3];
        t.damping = work(damping);
        t.hysteresis = work(hysteresis) + work(residual_normal);  // a residual normal law: nothing stored counted
        // a residual channel's removed contacts left with their particle, not dissipated
        t.friction = work(tangential) - (stored_[2] - stored_start_[2]) - removed_stored_[2];
        t.rolling = work(rolling) - (stored_[3] - stored_start_[3]) - removed_stored_[3];
        // the jumps are part of the stored normal energy's change but no work: what appeared was taken from the
        // cohesion's loss, what vanished was lost
        t.cohesion = work(cohesion) - (stored_[1] - stored_start_[1]) - removed_stored_[1] - jumps_;
        t.residual = t.input() - (t.kinetic_end - t.kinetic_start) - (t.stored_end - t.stored_start) - t.dissipated() -
                     t.removed_kinetic - t.removed_stored;
        t.scale = std::abs(t.gravity_work) + std::abs(t.wall_work) + t.inserted_kinetic + t.kinetic_start + t.stored_start;
        t.balance_error = t.scale > 0 ? t.residual / t.scale : 0.0;
        t.largest_creation = largest_creation_;
        return t;
    }
    /// A check: the energy created so far (-residual) as a fraction of the energy put in; remembers the largest.
    double check(double kinetic) {
        const EnergyTerms t = terms(kinetic);
        const double created = t.scale > 0 ? -t.residual / t.scale : 0.0;
        largest_creation_ = std::max(largest_creation_, created);
        return created;
    }

private:
    enum Channel { gravity, walls, normal, cohesion, residual_normal, tangential, rolling, damping, hysteresis, kChannels };
    double tolerance_;
    std::string why_;
    double power_[kChannels] = {}, total_[kChannels] = {}, ahead_[kChannels] = {};
    double inserted_ = 0, removed_ = 0, jumps_ = 0;
    double kinetic_start_ = 0;
    double stored_[4] = {0, 0, 0, 0}, stored_start_[4] = {0, 0, 0, 0};  // normal, cohesion, tangential, rolling
    double removed_stored_[4] = {0, 0, 0, 0};  // what removed particles' contacts held
    double largest_creation_ = 0;
};

}  // namespace soildem
