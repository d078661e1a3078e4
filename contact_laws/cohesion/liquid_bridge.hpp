// Pendular liquid bridge between two spheres or a sphere and a wall (capillary cohesion of a moist soil).
//
// Force (Willett, Adams, Johnson & Seville 2000, Langmuir 16:9396, their closed-form approximation for
// equal spheres), across a gap D = -s >= 0:
//   F = F0 / (1 + 2.1 S+ + 10 S+^2),   S+ = (D/2) sqrt(R/V),   F0 = 2 pi R gamma cos(theta)
//   R = 2 R1 R2/(R1 + R2) = 2 R*   (Willett's radius for unequal spheres; R* = PairGeometry::radius_eff).
//   A wall is the limit R2 -> inf of that harmonic mean: R = 2 R1 (= 2 R*, as sphere_wall sets R* = R1),
//   i.e. the sphere-plane force 4 pi R1 gamma cos(theta) at contact (Derjaguin), twice the equal-sphere one.
// In contact (s >= 0) the force is the gap-0 value F0 (attractive), so it is continuous through s = 0.
// Rupture distance (Lian, Thornton & Adams 1993, J Colloid Interface Sci 161:138):
//   s_c = (1 + theta/2) V^(1/3).
// Hysteresis: the bridge forms only when the surfaces touch (s >= 0) and ruptures once the gap exceeds s_c;
//   approaching surfaces feel nothing before they touch. Work to rupture from contact:
//   W = int_0^{s_c} F dD = F0 2 sqrt(V/R) (2/sqrt(35.59)) [atan((20 x + 2.1)/sqrt(35.59))]_0^{x_c},
//   x_c = (s_c/2) sqrt(R/V)  (closed_forms.hpp: liquid_bridge_work).
// Parameters: gamma surface tension [N/m] (water 0.072), theta contact angle [rad] in [0, pi/2),
//   V liquid volume of one bridge [m^3]. A bridge exists only if gamma > 0 and V > 0 (otherwise the law is
//   off: no force, range 0).
// Worked number: 5 mm spheres (R* = 1.25 mm, R = 2.5 mm), water, theta = 0: F0 = 2 pi (2.5e-3) 0.072 = 1.13 mN;
//   with V = 1e-9 m^3, s_c = 1 mm.
// Conventions: the force is attractive (returned < 0); pull_off = F, so the Coulomb cap becomes
//   mu (F_total + 2 F) = mu (F_n + F) (as for constant cohesion). A bridge is not a solid contact
//   (contact = false): across a bridged gap the tangential and rolling histories end.
// History: whether the bridge exists.
#pragma once

#include "../kinematics.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct LiquidBridge {
    static constexpr const char* name = "bridge";
    struct Params {
        bool on = false;       ///< gamma > 0 and V > 0
        double force = 0;      ///< F0 = 2 pi R gamma cos(theta), R = 2 R* [N]
        double scale = 0;      ///< S+ per metre of gap: sqrt(R/V)/2 [1/m]
        double rupture = 0;    ///< s_c = (1 + theta/2) V^(1/3) [m] (0 when off)
    };
    struct History {
        bool bridged = false;
    };

    static Params make(const PairMaterial&, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        const double gamma = spec.bridge_surface_tension, theta = spec.bridge_contact_angle, v = spec.bridge_volume;
        if (!(gamma > 0 && v > 0)) return p;
        const double r = 2 * g.radius_eff;
        p.on = true;
        p.force = 2 * M_PI * r * gamma * std::cos(theta);
        p.scale = 0.5 * std::sqrt(r / v);
        p.rupture = (1 + 0.5 * theta) * std::cbrt(v);
        return p;
    }
    static double range(const Params& p) { return p.rupture; }

    static CohesionForce force(const Params& p, History& h, const Kinematics& k) {
        if (!p.on) return {};
        if (k.s >= 0) {
            h.bridged = true;  // forms on touching
            return {-p.force, p.force, false};
        }
        if (!h.bridged) return {};
        const double gap = -k.s;
        if (gap > p.rupture) {
            h.bridged = false;
            return {};
        }
        const double x = gap * p.scale;
        const double f = p.force / (1 + 2.1 * x + 10 * x * x);
        return {-f, f, false};
    }
};

}  // namespace soildem
