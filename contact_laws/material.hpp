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

/// An elastic solid: a particle species or a wall.
struct Material {
    double young = 1.4e6;    ///< Young's modulus E [Pa] (+inf: rigid); Table 3: 1.4 MPa
    double poisson = 0.35;   ///< Poisson's ratio nu, in (-1, 0.5]; Table 3: 0.35
    double density = 2650;   ///< [kg/m^3] (walls: unused); not given by the paper
};

/// Everything a user may set about one kind of interaction (particle-particle or particle-wall).
/// Each law reads the fields it needs; unused fields are ignored.
struct InteractionSpec {
    double restitution = 0.5;          ///< coefficient of restitution eps in (0, 1] (LSD, HSD, HLS, Mindlin damping)
    double friction_static = 0.75;     ///< mu_s, >= 0 (Table 3 soil-soil 0.75)
    double friction_dynamic = 0.25;    ///< mu_d, >= 0 (Table 3 soil-soil 0.25)
    double stiffness = 0;              ///< normal stiffness K of LSD/HLS [N/m]; 0 = from E*L (Rocky)
    double tangential_stiffness_ratio = 1.0; ///< r_K = K_t/K_n of the linear spring Coulomb limit
    double hls_floor = 0.0;            ///< lambda of HLS: unloading force floor lambda*K_nl*s (0 = Walton-Braun)
    bool lsd_clip_tension = false;     ///< LSD: clip the force at 0 (damping then solved for exact eps)
    double force_fraction = 0.0;       ///< f_c of constant cohesion: F_a = f_c g min(m1,m2)
    double stiffness_fraction = 0.0;   ///< k_a of linear cohesion: F_a = k_a K_lin (s + delta_a)
    double adhesive_distance = 0.0;    ///< delta_a [m]: constant/linear cohesion act while the gap < delta_a
    double work_of_adhesion = 0.0;     ///< w [J/m^2] of JKR (w = 2 gamma for a surface energy gamma per surface)
    double rolling_friction = 0.0;     ///< mu_r, rolling resistance coefficient (dimensionless, R_r = R*)
    double rolling_damping_ratio = 1.0; ///< eta_r of type C rolling (fraction of critical damping)
    // Added cohesion (cohesion/added_cohesion.hpp), on top of the combination's own cohesion; 0 = off.
    double bridge_surface_tension = 0.0; ///< gamma [N/m] of a pendular liquid bridge (water 0.072); 0 = no bridge
    double bridge_contact_angle = 0.0;   ///< theta [rad] of the liquid on the solid, in [0, pi/2)
    double bridge_volume = 0.0;          ///< V [m^3] of liquid in one bridge; 0 = no bridge
    double added_work_of_adhesion = 0.0; ///< w [J/m^2] of an added JKR adhesion (HSD only, not on top of JKR)
    double added_force_fraction = 0.0;   ///< f_b of an added constant attraction (cementation bonds): F = f_b g min(m1,m2)
    double added_adhesive_distance = 0.0; ///< delta_b [m]: the added constant attraction acts while the gap < delta_b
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

inline void validate(const Material& m, const std::string& who) {
    require(m.young > 0, who + ".young", m.young, "(0, inf] Pa");
    require(m.poisson > -1 && m.poisson <= 0.5, who + ".poisson", m.poisson, "(-1, 0.5]");
    require(m.density > 0 && std::isfinite(m.density), who + ".density", m.density, "(0, inf) kg/m^3");
}

inline void validate(const InteractionSpec& s, const std::string& who) {
    require(s.restitution > 0 && s.restitution <= 1, who + ".restitution", s.restitution, "(0, 1]");
    require(s.friction_static >= 0 && std::isfinite(s.friction_static), who + ".friction_static", s.friction_static, "[0, inf)");
    require(s.friction_dynamic >= 0 && s.friction_dynamic <= s.friction_static + 1e-15, who + ".friction_dynamic",
            s.friction_dynamic, "[0, friction_static]");
    require(s.stiffness >= 0 && std::isfinite(s.stiffness), who + ".stiffness", s.stiffness, "[0, inf) N/m (0 = from E*L)");
    require(s.tangential_stiffness_ratio > 0, who + ".tangential_stiffness_ratio", s.tangential_stiffness_ratio, "(0, inf)");
    require(s.hls_floor >= 0 && s.hls_floor < 1, who + ".hls_floor", s.hls_floor, "[0, 1)");
    require(s.force_fraction >= 0, who + ".force_fraction", s.force_fraction, "[0, inf)");
    require(s.stiffness_fraction >= 0 && s.stiffness_fraction <= 1, who + ".stiffness_fraction", s.stiffness_fraction, "[0, 1]");
    require(s.adhesive_distance >= 0, who + ".adhesive_distance", s.adhesive_distance, "[0, inf) m");
    require(s.work_of_adhesion >= 0, who + ".work_of_adhesion", s.work_of_adhesion, "[0, inf) J/m^2");
    require(s.rolling_friction >= 0, who + ".rolling_friction", s.rolling_friction, "[0, inf)");
    require(s.rolling_damping_ratio >= 0, who + ".rolling_damping_ratio", s.rolling_damping_ratio, "[0, inf)");
    require(s.bridge_surface_tension >= 0 && std::isfinite(s.bridge_surface_tension), who + ".bridge_surface_tension",
            s.bridge_surface_tension, "[0, inf) N/m (0 = no bridge)");
    require(s.bridge_contact_angle >= 0 && s.bridge_contact_angle < M_PI / 2, who + ".bridge_contact_angle",
            s.bridge_contact_angle, "[0, pi/2) rad");
    require(s.bridge_volume >= 0 && std::isfinite(s.bridge_volume), who + ".bridge_volume", s.bridge_volume,
            "[0, inf) m^3 (0 = no bridge)");
    require(s.added_work_of_adhesion >= 0 && std::isfinite(s.added_work_of_adhesion), who + ".added_work_of_adhesion",
            s.added_work_of_adhesion, "[0, inf) J/m^2 (0 = off)");
    require(s.added_force_fraction >= 0 && std::isfinite(s.added_force_fraction), who + ".added_force_fraction",
            s.added_force_fraction, "[0, inf) (0 = off)");
    require(s.added_adhesive_distance >= 0 && std::isfinite(s.added_adhesive_distance), who + ".added_adhesive_distance",
            s.added_adhesive_distance, "[0, inf) m");
}

/// The liquid of one bridge must be less than the smaller particle's volume (radius r_min [m]).
inline void validate_bridge_volume(const InteractionSpec& s, double r_min, const std::string& who) {
    const double v_min = 4.0 / 3.0 * M_PI * r_min * r_min * r_min;
    require(s.bridge_volume < v_min, who + ".bridge_volume", s.bridge_volume,
            "[0, " + format_value(v_min) + ") m^3 (below the smaller particle's volume)");
}

}  // namespace soildem
