// soildem's contact laws in LAMMPS (29 Sep 2021, Debian's `lmp`): `pair_style granular` and `fix wall/gran
// granular` coefficients law by law, and two input decks built from them - a two-body collision and the
// lifted-cylinder test on a given packing (`soildem export`, cli/export_command.cpp). Research notes with the
// sources: scripts/bench/peers/MAPPING.md; the agreement measured: scripts/export/check_peers.py.
//
// Conventions (all SI):
//   tsuji damping    LAMMPS' dashpot is P(e) sqrt(m* k_n) with Tsuji's polynomial
//                    P(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6,
//                    which does not return e on a Hertz contact (0.5 -> 0.616). The deck types the input
//                    e_in = P^-1(alpha) whose dashpot is soildem's: alpha = 2 zeta(eps) for LSD, the root-found
//                    alpha(eps) for HSD, both with `limit_damping` when soildem clips the tension (HSD always,
//                    LSD with lsd_clip_tension), the unclipped alpha for JKR and DMT (LAMMPS refuses
//                    limit_damping with them). P falls from 1.2728 at e = 0 to 3e-4 at e = 1: alpha > 1.2728
//                    (eps below about 0.075 on LSD) has no input and is refused.
//   JKR              LAMMPS' gamma is the energy per surface: gamma = w / 2 (soildem's work of adhesion w).
//   walls            fix wall/gran mixes the wall's coefficients with themselves, so a wall of soildem's
//                    effective E*, G* (mixed from the particle and the wall) is typed as E = 2 E* (1 - nu^2)
//                    with nu = (4r - 1)/(2r - 1), r = G*/E*: both effective moduli exact.
//   exact            the same force law and parameters; "approximate" lists what differs; a law with no
//                    counterpart is refused (ExportRefused) with the reason.
#pragma once

#include "config.hpp"
#include "peer_export.hpp"

#include "contact_laws/material.hpp"
#include "contact_laws/registry.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace soildem {

/// Tsuji's damping polynomial P(e) as LAMMPS 29Sep2021 evaluates it (`damping tsuji`).
double tsuji_polynomial(double e);
/// The restitution input e_in with P(e_in) = alpha (bisection to 1e-15); throws ExportRefused naming `field`
/// when alpha is outside [P(1), P(0)].
double tsuji_input_for(double alpha, const std::string& field);

/// One interaction (particle-particle or particle-wall) to express in pair_style granular.
struct GranularCase {
    ModelChoice model;
    InteractionSpec spec;
    PairMaterial material;
    PairGeometry geometry;
    bool wall = false;
    double reference_overlap = 0;  ///< [m] where a constant stands for an overlap-dependent soildem value
                                   ///< (rolling C's k_n on HSD, coulomb's regularisation): see lammps_coefficients
    double dt = 0;                 ///< [s] the run's time step (coulomb's stop force m_t |v_t| / dt)
    std::string who;               ///< the interaction's name in messages ("particle_particle")
};

/// The words after `pair_coeff * *` or `fix ID all wall/gran granular`, and what differs from soildem.
struct GranularCoefficients {
    std::string words;
    std::vector<std::string> differences;  ///< empty: exact
    double restitution_input = 0;          ///< e_in typed for tsuji
};

/// The coefficients of one interaction; throws ExportRefused for a law LAMMPS 29Sep2021 has no counterpart of.
GranularCoefficients lammps_coefficients(const GranularCase&);

/// The overlap at which a static contact carries `load` [N] under the normal law (HSD: Hertz; LSD: linear).
double static_overlap(const GranularCase&, double load);

/// The two-body case (CollisionCase) as a LAMMPS deck.
PeerDeck lammps_collision_deck(const CollisionCase&);

/// The lifted-cylinder test (repose/protocol.hpp) on a packing: the cylinder and base of `config`, its laws
/// for the three interactions, its time step `dt`; the packing settles `presettle_time` with the cylinder at
/// rest (it arrives without contact history), the lift at the protocol's speed until the cylinder's bottom
/// clears the heap by lift_clearance (tested every millisecond) or reaches lift_max_height, then the final
/// settle for settle_max_time. Writes final.dump (id x y z radius) for the heap's height.
PeerDeck lammps_repose_deck(const ReposeConfig& config, const std::vector<Vec3>& position,
                              const std::vector<double>& radius, double dt, double presettle_time);

}  // namespace soildem
