// soildem's contact laws in LIGGGHTS-PUBLIC 3.8.0 (Debian's `liggghts`): `pair_style gran` and `fix wall/gran`,
// law by law, and the two decks of `soildem export` (cli/export_command.cpp) for it. Research notes with the
// sources: scripts/bench/peers/MAPPING.md; the agreement measured: scripts/export/check_peers.py --engine liggghts.
//
// Conventions (all SI):
//   materials    LIGGGHTS keeps one model for all pairs and its coefficients per atom type (youngsModulus,
//                poissonsRatio) or type pair (restitution, friction, ...): type 1 is the particles, 2 the
//                cylinder (or the wall of a collision), 3 the base; it mixes E* and G* as soildem does. A
//                rigid wall (E = inf) is typed as 1e15 Pa.
//   restitution  `model hertz`'s dashpot is sqrt(5) |beta(e)| sqrt(m* K_hz) s^(1/4) sdot: soildem's with
//                alpha = sqrt(5) |beta|, so the deck types e_in = exp(-pi alpha / sqrt(5 - alpha^2)) for soildem's
//                clipped alpha, with `limitForce on` (soildem's clip); LIGGGHTS refuses e_in <= 0.05.
//                `hooke/stiffness` with `absolute_damping on` takes the dashpot itself: gamman_abs = 2 zeta sqrt(m* K).
//   switches     soft_particles yes below E = 5 MPa, hard_particles yes above 1 GPa (else LIGGGHTS refuses them).
#pragma once

#include "config.hpp"
#include "peer_export.hpp"

#include <vector>

namespace soildem {

/// The two-body case (CollisionCase) as a LIGGGHTS deck (series.txt as the LAMMPS deck writes it).
PeerDeck liggghts_collision_deck(const CollisionCase&);

/// The lifted-cylinder test on a packing (as lammps_repose_deck; the cylinder and the base are STL meshes
/// written beside the deck, the lift ends on the same test, run in 1 ms pieces).
PeerDeck liggghts_repose_deck(const ReposeConfig& config, const std::vector<Vec3>& position, const std::vector<double>& radius,
                              double dt, double presettle_time);

}  // namespace soildem
