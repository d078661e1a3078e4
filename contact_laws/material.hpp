// Materials, the per-interaction parameters a user sets, and their mixing into one pair.
//
// Mixing rules (Johnson 1985; Rocky's linear stiffness):
//   1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2               effective Young's modulus [Pa]
//   1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2   effective shear modulus [Pa]
//   K_lin: 1/K = 1/(E1 L1) + 1/(E2 L2)                linear-model stiffness [N/m] (L = particle diameter;
//          a wall contributes E_wall * L_particle); two identical spheres give K = E d / 2.
// A rigid wall has E = +inf and drops out of every sum.
#pragma once

#include "kinematics.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <limits>
#include <stdexcept>
#include <string>

namespace soildem {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kGravity = 9.81;  ///< [m/s^2], used by the constant cohesion force fraction

/// An elastic solid: a particle species or a wall (fields: parameters.cpp).
struct Material {
    double young = 1.4e6;    // Table 3
    double poisson = 0.35;   // Table 3
    double density = 2650;   // not given by the paper
};

/// Everything a user may set about one kind of interaction (particle-particle or particle-wall), with its
/// default. Units, ranges and help: parameters.cpp (one table); which law reads what: the laws' `info`.
struct InteractionSpec {
    double restitution = 0.5;
    double friction_static = 0.75;   // Table 3 soil-soil
    double friction_dynamic = 0.25;  // Table 3 soil-soil
    double stiffness = 0;
    double tangential_stiffness_ratio = 1.0;
    double hls_floor = 0.0;
    bool lsd_clip_tension = false;
    double force_fraction = 0.0;
    double stiffness_fraction = 0.0;
    double adhesive_distance = 0.0;
    double work_of_adhesion = 0.0;
    // EEPA and HSCM-adhesion (cohesion/elasto_plastic_adhesion.hpp)
    double eepa_exponent = 1.5;
    double eepa_adhesion_exponent = 1.5;
    double plasticity_ratio = 0.0;
    double adhesion_stiffness_ratio = 0.0;
    double plastic_overlap_range = 0.0;
    double pull_off_force = 0.0;
    // parallel bond (cohesion/parallel_bond.hpp)
    double bond_radius_multiplier = 1.0;
    double bond_normal_stiffness = 0.0;
    double bond_shear_stiffness = 0.0;
    double bond_tensile_strength = 1e4;
    double bond_shear_strength = 1e4;
    double bond_moment_factor = 1.0;
    bool bond_compression_breaks = false;
    double bond_friction_angle = 0.0;  ///< rad; > 0: Mohr-Coulomb shear strength tau_c - sigma tan(phi)
    double bond_formation_gap = 0.0;
    double rolling_friction = 0.0;
    double rolling_damping_ratio = 1.0;
    // Added cohesion (cohesion/added_cohesion.hpp), on top of the combination's own cohesion; 0 = off.
    double bridge_surface_tension = 0.0;
    double bridge_contact_angle = 0.0;
    double bridge_volume = 0.0;
    double added_work_of_adhesion = 0.0;
    double added_force_fraction = 0.0;
    double added_adhesive_distance = 0.0;
};

/// Elastic constants of a pair, mixed once.
struct PairMaterial {
    double young_eff = 0;   ///< E* [Pa]
    double shear_eff = 0;   ///< G* [Pa]
    double young_1 = 0, young_2 = 0;  ///< E1, E2 for the linear stiffness [Pa]
};

inline PairMaterial mix(const Material& a, const Material& b) {
    auto inv_e = [](const Material& m) { return std::isinf(m.young) ? 0.0 : (1 - m.poisson * m.poisson) / m.young; };
    auto inv_g = [](const Material& m) {
        return std::isinf(m.young) ? 0.0 : 2 * (2 - m.poisson) * (1 + m.poisson) / m.young;
    };
    PairMaterial p;
    p.young_eff = 1.0 / (inv_e(a) + inv_e(b));
    p.shear_eff = 1.0 / (inv_g(a) + inv_g(b));
    p.young_1 = a.young;
    p.young_2 = b.young;
    return p;
}

/// Linear-model stiffness K = 1/(1/(E1 L1) + 1/(E2 L2)) [N/m], or the user's K when given.
inline double linear_stiffness(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec) {
    if (spec.stiffness > 0) return spec.stiffness;
    const double c1 = std::isinf(m.young_1) ? 0.0 : 1.0 / (m.young_1 * g.size_1);
    const double c2 = std::isinf(m.young_2) ? 0.0 : 1.0 / (m.young_2 * g.size_2);
    return 1.0 / (c1 + c2);
}

/// Geometry of two solid spheres (radius [m], mass [kg]).
inline PairGeometry sphere_sphere(double r1, double m1, double r2, double m2) {
    PairGeometry g;
    g.radius_eff = r1 * r2 / (r1 + r2);
    g.mass_eff = m1 * m2 / (m1 + m2);
    const double i1 = 0.4 * m1 * r1 * r1, i2 = 0.4 * m2 * r2 * r2;
    g.mass_tangential = 1.0 / (1 / m1 + 1 / m2 + r1 * r1 / i1 + r2 * r2 / i2);
    g.inertia_rolling = 1.0 / (1 / (i1 + m1 * r1 * r1) + 1 / (i2 + m2 * r2 * r2));
    g.rolling_radius = g.radius_eff;
    g.mass_min = std::min(m1, m2);
    g.size_1 = 2 * r1;
    g.size_2 = 2 * r2;
    return g;
}

/// Geometry of a solid sphere against a flat wall that does not move in response.
inline PairGeometry sphere_wall(double r, double m) {
    PairGeometry g;
    g.radius_eff = r;
    g.mass_eff = m;
    const double i = 0.4 * m * r * r;
    g.mass_tangential = 1.0 / (1 / m + r * r / i);
    g.inertia_rolling = i + m * r * r;
    g.rolling_radius = r;
    g.mass_min = m;
    g.size_1 = 2 * r;
    g.size_2 = 2 * r;
    return g;
}

/// A field as the user wrote it: "who.name" (a configuration file's dotted path), or for who = "" the
/// command-line flag "name-with-dashes".
inline std::string field_label(const std::string& who, std::string name) {
    if (!who.empty()) return who + "." + name;
    for (char& c : name) c = c == '_' ? '-' : c;
    return name;
}

/// Error for a parameter outside its allowed range; the message names the field, value and range.
struct InvalidParameter : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// A value as short text that keeps small numbers readable (1e-09, not 0.000000).
inline std::string format_value(double value) {
    std::ostringstream out;
    out << std::setprecision(6) << value;
    return out.str();
}

inline void require(bool ok, const std::string& field, double value, const std::string& allowed) {
    if (!ok) {
        throw InvalidParameter(field + " = " + format_value(value) + " is outside the allowed range " + allowed);
    }
}

}  // namespace soildem
