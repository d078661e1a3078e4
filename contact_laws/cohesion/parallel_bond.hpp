// Parallel bond (Potyondy & Cundall 2004; equations as collected in ../shared/reference/table1-extras.md section 2).
//
// A cemented disc of radius R_b between two particles. It acts IN PARALLEL with the contact laws (normal,
// tangential, cohesion, rolling): its force and moment are added to theirs, at any overlap or gap (it needs no
// contact), from the step it forms until it breaks. Forces are zero when it forms (P&C, EDEM); it then carries a
// normal force, a shear force, a twisting and a bending moment, each an incremental linear spring.
//
// Geometry and stiffness (3D):
//   R_b = lambda min(R1, R2)   (a wall: lambda R1; pass r2 = +inf, see make_bond)
//   A = pi R_b^2,  I = pi R_b^4 / 4,  J = pi R_b^4 / 2
//   k_n, k_s: bond stiffness per unit area [Pa/m]; the springs are k_n A, k_s A [N/m] and k_n I, k_s J [N m/rad]
//   (k_n A = E A/L and k_n I = E I/L of a beam of length L = R1 + R2 if k_n = E/L; k_s A is NOT the beam's
//   12 E I/L^3: a bond is a spring bond, not a beam bond).
// Update at every step of length dt, in this order:
//   1. carry the stored vectors F_s, M_b into the current tangent plane: the minimal rotation taking the
//      previous normal onto the current one (exact, norm-preserving; for a pair turning about an axis
//      perpendicular to n it is the pair's own rotation), then a turn about n by spin_n dt, spin_n the pair's
//      mean spin about n (w1 + w2).n / 2, the part of a rigid rotation that leaves n alone;
//   2. increments  F_n += k_n A s_dot dt          (> 0 compressive, as every soildem normal force)
//                  F_s += -k_s A v_t dt           (vector in the tangent plane)
//                  M_t += -k_s J w_t dt           (scalar, about n; w_t = (w1 - w2).n, the twist rate)
//                  M_b += -k_n I w_roll dt        (vector in the tangent plane)
//   3. break check (P&C 2004; the moment factor beta of PFC >= 5, beta = 1 is P&C):
//        sigma_max = -F_n/A + beta |M_b| R_b / I    (tension positive; F_n is compressive-positive, hence -)
//        tau_max   =  |F_s|/A + beta |M_t| R_b / J
//      the bond breaks when sigma_max >= sigma_c or tau_max >= tau_c. Two variants of the notes, as options:
//      with compression_breaks (the LIGGGHTS-INL BREAKSTYLE_STRESS variant) sigma_max uses |F_n|, so a
//      compressed bond can break too; with a friction angle phi > 0 (PFC >= 5's Mohr-Coulomb strength) the
//      shear strength is tau_c - sigma tan(phi), sigma = -F_n/A tension positive (tau_c is then the cohesion c).
// Energy (the ledger): an intact bond's four springs store F_n^2/(2 k_n A) + |F_s|^2/(2 k_s A) + M_t^2/(2 k_s J)
//   + |M_b|^2/(2 k_n I); a broken one nothing (what it held is lost at the break).
// What ends a bond: only that criterion. Once broken it is broken for ever (History::broken): it returns zero
//   force and moment, and form() will not re-form it, whatever the pair does afterwards (re-approach, contact).
//   The step at which the criterion is met already returns zero (BondForce::broke_now); the mode that broke
//   it is kept (BondBreak): tension (the normal-stress criterion with F_n tensile, or bending-dominated),
//   compression (the normal-stress criterion with F_n compressive, only possible with compression_breaks),
//   shear (the shear-stress criterion). When both criteria are met at one step the larger of
//   sigma_max/sigma_c and tau_max/tau_c names the mode.
// Conventions (kinematics.hpp): n points from body 1 to body 2; s_dot = (v_c1 - v_c2).n > 0 approaching;
//   v_t the tangential velocity of body 1's contact point relative to body 2's; w_roll = (w1 - w2) without its
//   part along n. With these signs each spring resists what strains it: a pair pulled apart (s_dot < 0) gets
//   F_n < 0, and the force on body 1, -F_n n, points towards body 2; a sheared bond's F_s (on body 1, at the
//   contact point) opposes body 1's slip; a bent or twisted bond's moment (on body 1) opposes w1 - w2.
//   Body 2 receives -(normal force), -F_s at its contact point and -(moment).
// Contact point of a bond (pair_motion): on the line of centres at x1 + l1 n, l_i = R_i - s/2 (mid-way through
//   the gap or the overlap), so that l1 + l2 = |x2 - x1| and a rigidly rotating pair has no contact-point slip
//   at any s. (Lever arms R_i, which the contact laws use, give a rigid rotation Omega a slip Omega s: a bond
//   formed at a gap would pick up shear force just by turning.) Its torques on the bodies use the same arms.
// Parameters (BondSpec; InteractionSpec fields named in info.parameters): lambda = radius_multiplier (> 0, 1),
//   k_n, k_s [Pa/m] (> 0), sigma_c, tau_c [Pa] (> 0; +inf = unbreakable in that mode), beta = moment_factor
//   in [0, 1] (1), compression_breaks (false),
//   friction_angle phi [rad] in [0, pi/2) (0).
// History: bonded, broken, the mode, F_n, F_s, M_t, M_b and the previous normal.
// Source: Potyondy & Cundall 2004 (Int. J. Rock Mech. Min. Sci. 41:1329); break criterion of PFC/P&C as in the
//   notes; no code of LIGGGHTS, Kratos, LAMMPS or EDEM was used.
#pragma once

#include "../law_info.hpp"
#include "../kinematics.hpp"
#include "../material.hpp"
#include "../tangential/tangent_plane.hpp"

#include <algorithm>
#include <cmath>

namespace soildem {

/// What one bond adds to the contact's force (on body 1).
struct BondForce {
    double normal = 0;                ///< normal force F_n [N], > 0 repulsive (on body 1: -normal n)
    Vec3 tangential = Vec3::Zero();   ///< shear force F_s on body 1 at the bond's contact point [N]
    Vec3 moment = Vec3::Zero();       ///< M_t n + M_b on body 1 [N m]; body 2 gets -moment
    bool bonded = false;              ///< the bond exists after this step
    bool broke_now = false;           ///< the bond broke at this step (and returns zero)
};

/// Which criterion ended a bond.
enum class BondBreak { none, tension, compression, shear };

/// The user's description of a bond (InteractionSpec's bond_* fields once wired).
struct BondSpec {
    double radius_multiplier = 1;          ///< lambda [-]
    double normal_stiffness = 0;           ///< k_n [Pa/m]
    double shear_stiffness = 0;            ///< k_s [Pa/m]
    double tensile_strength = kInfinity;   ///< sigma_c [Pa]
    double shear_strength = kInfinity;     ///< tau_c [Pa]
    double moment_factor = 1;              ///< beta [-]
    bool compression_breaks = false;       ///< sigma_max with |F_n| (LIGGGHTS-INL variant)
    double friction_angle = 0;             ///< phi [rad]: 0 = P&C's tau_c; > 0 PFC's c - sigma tan(phi)
};

struct ParallelBond {
    static constexpr LawInfo info{.slot = Slot::Cohesion, .name = "bond", .description = "parallel bond (Potyondy-Cundall)",
        .source = "Potyondy & Cundall 2004",
        .parameters = "bond_radius_multiplier bond_normal_stiffness bond_shear_stiffness bond_tensile_strength "
                      "bond_shear_strength bond_moment_factor bond_compression_breaks bond_friction_angle bond_formation_gap",
        .strength = "bond_tensile_strength", .table1 = "3.2", .table2 = false, .needs = kHertzianFamily,
        .parallel = true, .why = "Table 1's parallel bond model (HMB) is Hertz-Mindlin with bonding"};

    struct Params {
        double radius = 0;       ///< R_b [m]
        double area = 0;         ///< A [m^2]
        double inertia = 0;      ///< I [m^4]
        double polar = 0;        ///< J [m^4]
        double normal_stiffness = 0;  ///< k_n [Pa/m]
        double kn_area = 0;      ///< k_n A [N/m]
        double ks_area = 0;      ///< k_s A [N/m]
        double kn_inertia = 0;   ///< k_n I [N m/rad] (bending)
        double ks_polar = 0;     ///< k_s J [N m/rad] (twist)
        double tensile_strength = kInfinity;  ///< sigma_c [Pa]
        double shear_strength = kInfinity;    ///< tau_c [Pa]
        double moment_factor = 1;             ///< beta
        bool compression_breaks = false;
        double friction_tan = 0;              ///< tan(phi) of the Mohr-Coulomb variant (0: P&C)
        double formation_gap = 0;             ///< bonds form across gaps up to this [m]
    };

    struct History {
        bool bonded = false;
        bool broken = false;               ///< irreversible
        BondBreak mode = BondBreak::none;  ///< what broke it
        double normal_force = 0;           ///< F_n [N], > 0 compressive
        Vec3 shear_force = Vec3::Zero();   ///< F_s [N], in the tangent plane
        double twist_moment = 0;           ///< M_t [N m], about n
        Vec3 bending_moment = Vec3::Zero();  ///< M_b [N m], in the tangent plane
        Vec3 normal = Vec3::Zero();        ///< n at the previous step
    };
    /// The energy the bond's springs store at the state `h` [J] (0 when not bonded).
    static double stored(const Params& p, const History& h) {
        if (!h.bonded) return 0;
        return 0.5 * (h.normal_force * h.normal_force / p.kn_area + h.shear_force.squaredNorm() / p.ks_area +
                      h.twist_moment * h.twist_moment / p.ks_polar + h.bending_moment.squaredNorm() / p.kn_inertia);
    }

    /// The two stresses of the break criterion [Pa].
    struct Stress {
        double normal = 0;  ///< sigma_max (tension positive)
        double shear = 0;   ///< tau_max
    };

    /// The relative motion of a bonded pair of spheres, as the engine computes it.
    struct Motion {
        Kinematics k;
        double twist_rate = 0;  ///< (w1 - w2).n [rad/s]
        double spin_n = 0;      ///< (w1 + w2).n / 2 [rad/s]
        double lever_1 = 0, lever_2 = 0;  ///< l_i = R_i - s/2 [m]: torque on body i from F_s is l_i n x F_s
    };

    /// Parameters of a bond between spheres of radii r1, r2 [m]. A wall is r2 = +inf (R_b = lambda r1, the
    /// notes' particle-wall rule); r2 <= 0 is refused (0 would give R_b = 0, a bond with no section).
    static Params make_bond(double r1, double r2, const BondSpec& b) {
        require(r1 > 0 && std::isfinite(r1), "bond: r1", r1, "(0, inf)");
        require(r2 > 0, "bond: r2", r2, "(0, inf] (+inf for a wall)");
        require(b.radius_multiplier > 0 && std::isfinite(b.radius_multiplier), "bond_radius_multiplier",
                b.radius_multiplier, "(0, inf)");
        require(b.normal_stiffness > 0 && std::isfinite(b.normal_stiffness), "bond_normal_stiffness",
                b.normal_stiffness, "(0, inf) Pa/m");
        require(b.shear_stiffness > 0 && std::isfinite(b.shear_stiffness), "bond_shear_stiffness", b.shear_stiffness,
                "(0, inf) Pa/m");
        require(b.tensile_strength > 0, "bond_tensile_strength", b.tensile_strength, "(0, inf] Pa");
        require(b.shear_strength > 0, "bond_shear_strength", b.shear_strength, "(0, inf] Pa");
        require(b.moment_factor >= 0 && b.moment_factor <= 1, "bond_moment_factor", b.moment_factor, "[0, 1]");
        require(b.friction_angle >= 0 && b.friction_angle < M_PI / 2, "bond_friction_angle", b.friction_angle,
                "[0, pi/2) rad");
        Params p;
        const double r = b.radius_multiplier * std::min(r1, r2);
        const double r2b = r * r;
        p.radius = r;
        p.area = M_PI * r2b;
        p.inertia = M_PI * r2b * r2b / 4;
        p.polar = M_PI * r2b * r2b / 2;
        p.normal_stiffness = b.normal_stiffness;
        p.kn_area = b.normal_stiffness * p.area;
        p.ks_area = b.shear_stiffness * p.area;
        p.kn_inertia = b.normal_stiffness * p.inertia;
        p.ks_polar = b.shear_stiffness * p.polar;
        p.tensile_strength = b.tensile_strength;
        p.shear_strength = b.shear_strength;
        p.moment_factor = b.moment_factor;
        p.compression_breaks = b.compression_breaks;
        p.friction_tan = std::tan(b.friction_angle);
        return p;
    }

    /// The bond of one pair from the interaction's fields (parameters.cpp): R1, R2 from the pair's sizes;
    /// k_n = 0 means E_b/(R1 + R2) with E_b = 2/(1/E1 + 1/E2) (Potyondy & Cundall's k_n = E/L for a beam of
    /// length L = R1 + R2 of the particles' modulus), k_s = 0 means k_n/2.5 (Kratos DEM's default ratio).
    /// Walls get a bond's parameters but no bond forms with a wall (the engine bonds particle pairs only).
    static Params make(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec) {
        const double r1 = 0.5 * g.size_1, r2 = 0.5 * g.size_2;
        const double e_b = 2 / (1 / m.young_1 + 1 / m.young_2);
        BondSpec b;
        b.radius_multiplier = spec.bond_radius_multiplier;
        b.normal_stiffness = spec.bond_normal_stiffness > 0 ? spec.bond_normal_stiffness : e_b / (r1 + r2);
        b.shear_stiffness = spec.bond_shear_stiffness > 0 ? spec.bond_shear_stiffness : b.normal_stiffness / 2.5;
        b.tensile_strength = spec.bond_tensile_strength;
        b.shear_strength = spec.bond_shear_strength;
        b.moment_factor = spec.bond_moment_factor;
        b.compression_breaks = spec.bond_compression_breaks;
        b.friction_angle = spec.bond_friction_angle;
        Params p = make_bond(r1, r2, b);
        p.formation_gap = spec.bond_formation_gap;
        return p;
    }

    /// How far beyond touching (gap, s < 0) a bond formed at touching still acts [m]: in pure tension
    /// F_n = -k_n A g, and sigma_max = k_n g reaches sigma_c at g = sigma_c/k_n; shear does not enter sigma_max
    /// and bending only adds to it, so no other loading stretches it further (+inf if sigma_c = +inf).
    /// A bond formed at a gap g0 reaches g0 + sigma_c/k_n, and the incremental F_n follows the gap only to the
    /// integration's accuracy: the engine keeps a bonded pair while History::bonded, whatever its gap, and
    /// uses this only to size its neighbour search.
    /// With the formation gap g0 added: the reach of any bond this law forms (g0 + sigma_c/k_n).
    static double range(const Params& p) { return p.formation_gap + p.tensile_strength / p.normal_stiffness; }

    /// Forms the bond with zero force and moment (EDEM / P&C). Does nothing to a bond that exists or broke.
    static void form(History& h, const Kinematics& k) {
        if (h.bonded || h.broken) return;
        h = {};
        h.bonded = true;
        h.normal = k.n;
    }

    /// The shear strength at the bond's present normal stress [Pa]: tau_c (P&C), or with a friction angle
    /// c - sigma tan(phi), c = tau_c, sigma = -F_n/A (the mean normal stress, tension positive; PFC >= 5):
    /// tension weakens the bond in shear, compression strengthens it. <= 0 breaks it at any shear.
    static double shear_strength(const Params& p, const History& h) {
        if (p.friction_tan == 0) return p.shear_strength;
        return p.shear_strength + p.friction_tan * h.normal_force / p.area;
    }

    static Stress stress(const Params& p, const History& h) {
        const double fn = p.compression_breaks ? std::abs(h.normal_force) : -h.normal_force;
        return {fn / p.area + p.moment_factor * h.bending_moment.norm() * p.radius / p.inertia,
                h.shear_force.norm() / p.area + p.moment_factor * std::abs(h.twist_moment) * p.radius / p.polar};
    }

    /// Elastic energy stored in the four springs [J].
    static double energy(const Params& p, const History& h) {
        return 0.5 * (h.normal_force * h.normal_force / p.kn_area + h.shear_force.squaredNorm() / p.ks_area +
                      h.twist_moment * h.twist_moment / p.ks_polar + h.bending_moment.squaredNorm() / p.kn_inertia);
    }

    /// Turns a stored tangent-plane vector from the plane normal to `from` into the plane normal to `to`
    /// (minimal rotation, Rodrigues: v + w x v + w x (w x v)/(1 + c), w = from x to, c = from.to), then about
    /// `to` by `spin` [rad].
    static void carry(Vec3& v, const Vec3& from, const Vec3& to, double spin) {
        const double c = from.dot(to);
        if (c > -0.5) {
            const Vec3 w = from.cross(to);
            const Vec3 wv = w.cross(v);
            v += wv + w.cross(wv) / (1 + c);
        }
        if (spin != 0) v = std::cos(spin) * v + std::sin(spin) * to.cross(v);
        rotate_onto_plane(v, to);  // rounding only (and a normal that jumped by more than 120 degrees)
    }

    /// One step of a bonded pair: k from the engine (or pair_motion), twist_rate = (w1 - w2).n [rad/s],
    /// spin_n = (w1 + w2).n / 2 [rad/s] (0 when the pair does not spin about n).
    static BondForce force(const Params& p, History& h, const Kinematics& k, double twist_rate, double spin_n = 0) {
        if (!h.bonded) return {};
        carry(h.shear_force, h.normal, k.n, spin_n * k.dt);
        carry(h.bending_moment, h.normal, k.n, spin_n * k.dt);
        h.normal = k.n;
        h.normal_force += p.kn_area * k.s_dot * k.dt;
        h.shear_force -= p.ks_area * k.dt * k.v_t;
        h.twist_moment -= p.ks_polar * twist_rate * k.dt;
        h.bending_moment -= p.kn_inertia * k.dt * k.w_roll;
        const Stress s = stress(p, h);
        const double tau_c = shear_strength(p, h);
        const bool sheared = s.shear >= tau_c;
        const double rn = s.normal / p.tensile_strength, rs = tau_c > 0 ? s.shear / tau_c : kInfinity;
        if (s.normal >= p.tensile_strength || sheared) {
            const BondBreak mode = rs > rn ? BondBreak::shear
                                   : (p.compression_breaks && h.normal_force > 0) ? BondBreak::compression
                                                                                   : BondBreak::tension;
            h = {};
            h.broken = true;
            h.mode = mode;
            BondForce out;
            out.broke_now = true;
            return out;
        }
        BondForce out;
        out.normal = h.normal_force;
        out.tangential = h.shear_force;
        out.moment = h.twist_moment * k.n + h.bending_moment;
        out.bonded = true;
        return out;
    }

    /// Relative motion of two spheres (centres x_i, velocities v_i, spins w_i, radii r_i) in the conventions
    /// above: n = (x2 - x1)/|x2 - x1|, s = r1 + r2 - |x2 - x1|, contact-point velocities
    /// v_ci = v_i + w_i x (+-l_i n) with l_i = r_i - s/2, so v_c1 - v_c2 = v1 - v2 + (l1 w1 + l2 w2) x n.
    static Motion pair_motion(const Vec3& x1, const Vec3& v1, const Vec3& w1, double r1, const Vec3& x2,
                              const Vec3& v2, const Vec3& w2, double r2, double dt) {
        Motion m;
        const Vec3 d = x2 - x1;
        const double dist = d.norm();
        m.k.n = d / dist;
        m.k.s = r1 + r2 - dist;
        m.k.dt = dt;
        m.lever_1 = r1 - m.k.s / 2;
        m.lever_2 = r2 - m.k.s / 2;
        const Vec3 vc = v1 - v2 + (m.lever_1 * w1 + m.lever_2 * w2).cross(m.k.n);
        m.k.s_dot = vc.dot(m.k.n);
        m.k.v_t = vc - m.k.s_dot * m.k.n;
        const Vec3 w = w1 - w2;
        m.twist_rate = w.dot(m.k.n);
        m.k.w_roll = w - m.twist_rate * m.k.n;
        m.spin_n = 0.5 * (w1 + w2).dot(m.k.n);
        return m;
    }
};

}  // namespace soildem
