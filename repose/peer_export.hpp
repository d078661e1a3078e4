// What `soildem export` shares between its engines (repose/lammps_export.hpp, repose/liggghts_export.hpp):
// the refusal, one table row per law with both engines' mapping, an exported deck, and the two-body case.
#pragma once

#include "contact_laws/material.hpp"
#include "contact_laws/registry.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace soildem {

/// A case the engine cannot run as soildem does; the message gives the rule (a refused combination: exit 2).
struct ExportRefused : IncompatibleModel {
    using IncompatibleModel::IncompatibleModel;
};

/// One law, what it becomes in each engine: the README's table and `soildem export table` (the one source).
struct LawMapping {
    Slot slot;
    std::string law;               ///< soildem's name
    std::string lammps_fidelity;   ///< "exact", "approximate", "exact if ..." or "none"
    std::string lammps;            ///< what it becomes in LAMMPS 29Sep2021, or why it is refused
    std::string liggghts_fidelity;
    std::string liggghts;          ///< the same for LIGGGHTS-PUBLIC 3.8.0
};
const std::vector<LawMapping>& peer_law_table();
std::string peer_law_table_markdown();

/// An exported case: the input deck, its data file (may be empty), other files (name -> text: meshes), what
/// differs, and the figures a comparison needs (JSON: the model, the coefficients, the time step and run
/// length, soildem's own figures when known).
struct PeerDeck {
    std::string input;
    std::string data;
    std::vector<std::pair<std::string, std::string>> files;
    std::vector<std::string> differences;
    nlohmann::json meta;
};

/// The two-body case of verification/two_body (collision_setup: body 2 or a wall ahead along +x): the same
/// start, velocities and time step, run for `steps`; the deck prints every step to series.txt:
/// step, body 1's force x and y, both bodies' velocity x and y, body 1's spin z.
struct CollisionCase {
    ModelChoice model;
    InteractionSpec spec;
    Material particle;
    double radius = 0, radius2 = 0;  ///< [m]; radius2 = 0: a wall
    Material wall;
    double v_normal = 0, v_tangential = 0, spin = 0, dt = 0;
    long steps = 0;
};

/// The load on a contact at mid-height of a fill of `column_height`: the weight of column_height / (2 d) spheres
/// (at least one), where an overlap-dependent soildem value becomes an engine's constant (rolling C's k_n on
/// Hertz, coulomb's viscous regularisation).
inline double reference_load(double radius, double density, double column_height) {
    const double m = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
    return m * kGravity * std::max(1.0, column_height / (4 * radius));
}

/// Whether a contact's cohesion law acts: a law at zero strength (scenario A's constant and linear cohesion,
/// JKR at w = 0) is its normal law alone, which both engines map; EEPA, HSCM-adhesion and the bond always act.
inline bool cohesion_acts(const ModelChoice& m, const InteractionSpec& s) {
    const std::string_view c = to_string(m.cohesion);
    return (c == "constant" && s.force_fraction > 0) || (c == "linear" && s.stiffness_fraction > 0) ||
           (c == "JKR" && s.work_of_adhesion > 0) || c == "bond" || c == "EEPA" || c == "HSCM-adhesion";
}

/// Whether the added-cohesion slot (cohesion/added_cohesion.hpp) is on; neither engine has a second cohesion term.
inline bool has_added_cohesion(const InteractionSpec& s) {
    return s.bridge_volume > 0 || s.added_work_of_adhesion > 0 || s.added_force_fraction > 0;
}

/// A number the engines read back to the same double.
std::string deck_number(double);

}  // namespace soildem
