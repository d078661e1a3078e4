// What the energy ledger (repose/energy_ledger.hpp, `soildem repose --energy`) reads about one contact at one
// step. The laws' force functions are untouched: a law that can state its energy has a separate `energy` (normal
// laws, JKR), `stored` (tangential and rolling springs) or `potential` (additive cohesion) function, and
// Combination::force<true> calls them after the force; with the ledger off they are never compiled in.
//
// How the ledger uses them (SI, joules and watts):
//   normal      the power N s_dot of the part `normal_force` of the normal force splits into the change of
//               `stored_normal` (the elastic energy, a closed form in s or in the law's history), the dashpot's
//               `damping_force` s_dot and the hysteresis' `hysteresis_force` s_dot. What is left over is the
//               balance error: this channel is where a too-large time step creates energy.
//   jump        stored normal energy that appears or vanishes at an event of the step without any work (JKR's
//               snap-in at s = 0 and its neck's break at s_f): booked as cohesion dissipation, -jump.
//   cohesion, tangential, rolling
//               these channels' dissipation is their work minus the change of their stored energy (a residual:
//               it includes what a spring holds when its contact ends, and any integration error of the channel).
#pragma once

namespace soildem {

/// A normal law's (or a normal-replacing cohesion law's) energy terms at its current state.
struct NormalEnergy {
    double stored = 0;            ///< elastic energy [J]
    double damping_force = 0;     ///< the dashpot's part of the force [N]; dissipates damping_force * s_dot
    double hysteresis_force = 0;  ///< the part dissipated on the current hysteretic branch [N]
    double stiffness = 0;         ///< elastic tangent stiffness [N/m] (the rolling spring's scale)
    double jump = 0;              ///< stored energy appeared (> 0) or vanished (< 0) by an event at this step [J]
};

/// One contact's terms for the ledger (Combination::force<true>).
struct ContactEnergy {
    double normal_force = 0;      ///< the part of ContactForce::normal the normal terms describe [N]; the rest
                                  ///< (additive and added cohesion) is the cohesion channel's
    double damping_force = 0, hysteresis_force = 0;  ///< [N], see NormalEnergy
    double stored_normal = 0, stored_cohesion = 0, stored_tangential = 0, stored_rolling = 0;  ///< [J]
    double jump = 0;              ///< [J], see NormalEnergy
    bool normal_exact = false;    ///< false: the normal law states no energy (EEPA, HSCM-adhesion); its channel is
                                  ///< then booked as a residual (hysteresis), like the cohesion channel
};

}  // namespace soildem
