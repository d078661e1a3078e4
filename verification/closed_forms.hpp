// Closed forms for two-body collisions, the references the verification suites (tests/) assert against.
//
// Each function is one published result, written out from its formula (see
// ../shared/reference/analytic-checks.md for the list and the sources); none calls into contact_laws/,
// so a test comparing soildem with these can fail. Notation: m* effective mass [kg], R* effective radius
// [m], E* effective modulus [Pa], v normal approach speed [m/s], s overlap [m], eps restitution.
// A sphere on a wall: m* = m, R* = R, and a rigid wall drops out of E*.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace soildem::closed_forms {

inline constexpr double pi = 3.14159265358979323846;

// ---- mixing ---------------------------------------------------------------------------------------------
/// 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 (pass E2 = INFINITY for a rigid wall) [Pa].
inline double effective_modulus(double e1, double nu1, double e2, double nu2) {
    const double c2 = std::isinf(e2) ? 0.0 : (1 - nu2 * nu2) / e2;
    return 1.0 / ((1 - nu1 * nu1) / e1 + c2);
}
/// Mass of a solid sphere [kg].
inline double sphere_mass(double radius, double density) { return density * 4.0 / 3.0 * pi * radius * radius * radius; }
/// x1 x2 / (x1 + x2): effective mass or radius of two bodies.
inline double harmonic(double a, double b) { return a * b / (a + b); }

// ---- Hertz, elastic (Hertz 1882; Johnson 1985 ch. 11) -----------------------------------------------------
/// K = (4/3) E* sqrt(R*), F = K s^(3/2) [N/m^1.5].
inline double hertz_stiffness(double e_eff, double r_eff) { return 4.0 / 3.0 * e_eff * std::sqrt(r_eff); }
/// Elastic Hertz force at overlap s [N].
inline double hertz_force(double e_eff, double r_eff, double s) {
    return s > 0 ? hertz_stiffness(e_eff, r_eff) * s * std::sqrt(s) : 0.0;
}
/// s_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) [m].
inline double hertz_max_overlap(double m_eff, double r_eff, double e_eff, double v) {
    return std::pow(15 * m_eff * v * v / (16 * e_eff * std::sqrt(r_eff)), 0.4);
}
/// F_max = (4/3) E* sqrt(R*) s_max^(3/2) [N].
inline double hertz_max_force(double m_eff, double r_eff, double e_eff, double v) {
    return hertz_force(e_eff, r_eff, hertz_max_overlap(m_eff, r_eff, e_eff, v));
}
/// t_c = 2.868266 (m*^2 / (R* E*^2 v))^(1/5) [s]  (= 2.943275 s_max / v).
inline double hertz_contact_time(double m_eff, double r_eff, double e_eff, double v) {
    return 2.868266 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
}
/// The same t_c from the other constant: 2.943275 s_max / v [s].
inline double hertz_contact_time_from_overlap(double s_max, double v) { return 2.943275 * s_max / v; }

/// Chung & Ooi (2011, Granular Matter 13:643), test 1, published values: two glass spheres R = 10 mm,
/// E = 48 GPa, nu = 0.20, rho = 2800 kg/m^3, +-10 m/s.
inline constexpr double chung_ooi_1_max_force = 10.70e3;   ///< [N]
inline constexpr double chung_ooi_1_max_overlap = 274e-6;  ///< [m]
inline constexpr double chung_ooi_1_contact_time = 40.3e-6; ///< [s]

// ---- linear spring-dashpot, m* s'' + c s' + k s = 0 --------------------------------------------------------
/// zeta = -ln eps / sqrt(pi^2 + ln^2 eps): the damping ratio that returns eps when the contact ends at s = 0.
inline double lsd_damping_ratio(double eps) {
    const double l = std::log(eps);
    return -l / std::sqrt(pi * pi + l * l);
}
/// eps = exp(-pi zeta / sqrt(1 - zeta^2)) (contact ending at s = 0, tension allowed).
inline double lsd_restitution(double zeta) { return std::exp(-pi * zeta / std::sqrt(1 - zeta * zeta)); }
/// t_c = pi / w_d, w_d = w0 sqrt(1 - zeta^2), w0 = sqrt(k/m*) [s] (contact ending at s = 0).
inline double lsd_contact_time(double m_eff, double k, double zeta) {
    return pi / (std::sqrt(k / m_eff) * std::sqrt(1 - zeta * zeta));
}
/// s_max = (v/w0) exp(-(zeta/sqrt(1-zeta^2)) arctan(sqrt(1-zeta^2)/zeta)) [m].
inline double lsd_max_overlap(double m_eff, double k, double zeta, double v) {
    const double w0 = std::sqrt(k / m_eff), r = std::sqrt(1 - zeta * zeta);
    return zeta == 0 ? v / w0 : v / w0 * std::exp(-(zeta / r) * std::atan(r / zeta));
}
/// Contact ending when the force K s + C s' reaches 0 (no tension; Schwager & Poeschel 2007), in units of
/// 1/w0: beta = zeta w0, w = w0 sqrt(1 - zeta^2), t_c = [pi - arctan(2 beta w / (w^2 - beta^2))] / w
/// (the arctan taken in (0, pi), i.e. atan2, which continues the formula past beta = w0/sqrt(2)).
inline double lsd_clipped_contact_time(double m_eff, double k, double zeta) {
    const double w0 = std::sqrt(k / m_eff), beta = zeta * w0, w = w0 * std::sqrt(1 - zeta * zeta);
    return (pi - std::atan2(2 * beta * w, w * w - beta * beta)) / w;
}
/// eps = exp(-beta t_c) for the clipped contact (independent of k, m*: computed with w0 = 1).
inline double lsd_clipped_restitution(double zeta) { return std::exp(-zeta * lsd_clipped_contact_time(1, 1, zeta)); }
/// The damping ratio for which the clipped contact returns eps (bisection; eps > e^-2).
inline double lsd_clipped_damping_ratio(double eps) {
    if (!(eps > std::exp(-2.0) && eps <= 1)) throw std::domain_error("clipped LSD: eps must lie in (e^-2, 1]");
    double lo = 0, hi = 1 - 1e-12;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (lsd_clipped_restitution(mid) > eps ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// ---- Walton-Braun hysteretic linear spring (loading k1, unloading k2) -------------------------------------
inline double hls_restitution(double k1, double k2) { return std::sqrt(k1 / k2); }
/// s_max = v sqrt(m*/k1) [m].
inline double hls_max_overlap(double m_eff, double k1, double v) { return v * std::sqrt(m_eff / k1); }
/// s0 = s_max (1 - k1/k2) [m].
inline double hls_residual_overlap(double m_eff, double k1, double k2, double v) {
    return hls_max_overlap(m_eff, k1, v) * (1 - k1 / k2);
}
/// t_c = (pi/2)(sqrt(m*/k1) + sqrt(m*/k2)) [s].
inline double hls_contact_time(double m_eff, double k1, double k2) {
    return pi / 2 * (std::sqrt(m_eff / k1) + std::sqrt(m_eff / k2));
}

// ---- Hertz with Tsuji-type damping F = K s^(3/2) + alpha sqrt(m* K) s^(1/4) s' -----------------------------
/// alpha = sqrt(5) (-ln eps) / sqrt(pi^2 + ln^2 eps) (no clip; Antypov & Elliott 2011). eps is independent of v.
inline double hsd_unclipped_alpha(double eps) {
    const double l = std::log(eps);
    return std::sqrt(5.0) * -l / std::sqrt(pi * pi + l * l);
}

/// One damped Hertz impact in dimensionless form (semi-analytic: the ODE has no closed-form solution for
/// alpha > 0). With s = S x, t = T tau, S = (m* v^2/K)^(2/5), T = S/v, the impact is
///   x'' = -f,  f = x^(3/2) + alpha x^(1/4) x',  x(0) = 0, x'(0) = 1,
/// one equation for every speed and material (so eps is independent of v). `clip`: f >= 0 and the contact
/// ends when f returns to 0 (no tension); otherwise it ends at x = 0. Integrated with RK4, step h.
/// Elastic check: x_max = (5/4)^(2/5), tau_c = 2.943275 x_max, f_max = x_max^(3/2).
struct DampedHertzImpact {
    double x_max = 0;   ///< s_max / S
    double f_max = 0;   ///< F_max / (K S^(3/2))
    double tau_c = 0;   ///< t_c / T
    double eps = 0;     ///< restitution
};
inline DampedHertzImpact damped_hertz_impact(double alpha, bool clip, double h = 1e-4) {
    auto force = [&](double x, double v) {
        if (x <= 0) return 0.0;
        const double f = x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v;
        return clip && f < 0 ? 0.0 : f;
    };
    DampedHertzImpact r;
    double x = 0, v = 1, t = 0;
    for (long i = 0; i < 100000000L; ++i) {
        const double k1x = v, k1v = -force(x, v);
        const double k2x = v + 0.5 * h * k1v, k2v = -force(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        const double k3x = v + 0.5 * h * k2v, k3v = -force(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        const double k4x = v + h * k3v, k4v = -force(x + h * k3x, v + h * k3v);
        const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        const double fn = force(xn, vn);
        // end of contact, located inside the step by linear interpolation
        if (xn <= 0) {
            r.tau_c = t + h * x / (x - xn);
            r.eps = -(v + (vn - v) * x / (x - xn));
            return r;
        }
        if (clip && vn < 0 && fn <= 0) {
            const double f0 = force(x, v);
            r.tau_c = t + h * f0 / (f0 - (xn * std::sqrt(xn) + alpha * std::sqrt(std::sqrt(xn)) * vn));
            r.eps = -vn;
            return r;
        }
        x = xn, v = vn, t += h;
        r.x_max = std::max(r.x_max, x);
        r.f_max = std::max(r.f_max, fn);
    }
    throw std::runtime_error("damped_hertz_impact: no end of contact");
}
/// Length and time scales of the dimensionless impact: S = (m* v^2 / K)^(2/5) [m], T = S / v [s].
inline double hertz_length_scale(double m_eff, double k_hertz, double v) { return std::pow(m_eff * v * v / k_hertz, 0.4); }
/// alpha for which the clipped impact returns eps (bisection on damped_hertz_impact).
inline double hsd_clipped_alpha(double eps) {
    double lo = hsd_unclipped_alpha(eps), hi = 4 * lo + 1;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (damped_hertz_impact(mid, true, 4e-4).eps > eps ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// ---- JKR (Johnson, Kendall & Roberts 1971); w = work of adhesion [J/m^2] ----------------------------------
/// Overlap at contact radius a: s = a^2/R* - sqrt(2 pi w a / E*) [m].
inline double jkr_overlap(double a, double w, double r_eff, double e_eff) {
    return a * a / r_eff - std::sqrt(2 * pi * w * a / e_eff);
}
/// Force at contact radius a: F = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3) [N] (negative = tensile).
inline double jkr_force(double a, double w, double r_eff, double e_eff) {
    return 4 * e_eff * a * a * a / (3 * r_eff) - std::sqrt(8 * pi * w * e_eff * a * a * a);
}
/// Pull-off force under force control F_c = 1.5 pi w R* [N].
inline double jkr_pull_off(double w, double r_eff) { return 1.5 * pi * w * r_eff; }
/// Separation overlap under displacement control s_f = -(3/4)(pi^2 w^2 R*/E*^2)^(1/3) [m] (F = -(5/9) F_c there).
inline double jkr_separation_overlap(double w, double r_eff, double e_eff) {
    return -0.75 * std::cbrt(pi * pi * w * w * r_eff / (e_eff * e_eff));
}
inline constexpr double jkr_force_at_separation = -5.0 / 9.0;  ///< F(s_f) / F_c
inline constexpr double jkr_force_at_touching = -8.0 / 9.0;    ///< F(s = 0) / F_c on first touching
/// Energy lost in one elastic JKR impact W = 0.535442 F_c^(5/3) E*^(-2/3) R*^(-1/3) [J].
inline double jkr_energy_loss(double w, double r_eff, double e_eff) {
    const double fc = jkr_pull_off(w, r_eff);
    return 0.535442 * std::pow(fc, 5.0 / 3.0) * std::pow(e_eff, -2.0 / 3.0) * std::pow(r_eff, -1.0 / 3.0);
}
/// Critical (sticking) velocity V_s = 1.0348 (F_c^5 / (m*^3 E*^2 R*))^(1/6) = sqrt(2 W / m*) [m/s].
inline double jkr_sticking_velocity(double w, double r_eff, double e_eff, double m_eff) {
    const double fc = jkr_pull_off(w, r_eff);
    return 1.0348 * std::pow(std::pow(fc, 5) / (m_eff * m_eff * m_eff * e_eff * e_eff * r_eff), 1.0 / 6.0);
}
/// Rebound speed of an elastic JKR impact above V_s (energy balance): sqrt(v^2 - V_s^2) [m/s].
inline double jkr_rebound_speed(double v, double v_s) { return std::sqrt(v * v - v_s * v_s); }

// ---- constant and linear cohesion ------------------------------------------------------------------------
/// Work to separate against a constant force F_a acting over the adhesive distance delta_a: F_a delta_a [J].
inline double constant_cohesion_work(double force, double distance) { return force * distance; }
/// Work to separate from s = 0 against F_a = k (s + delta_a): k delta_a^2 / 2 [J].
inline double linear_cohesion_work(double stiffness, double distance) { return 0.5 * stiffness * distance * distance; }

// ---- pendular liquid bridge (Willett et al. 2000, Langmuir 16:9396; Lian, Thornton & Adams 1993) ----------
// R = 2 R1 R2/(R1 + R2) (2 R1 against a wall), gamma surface tension [N/m], theta contact angle [rad],
// V bridge volume [m^3], D gap [m].
/// Willett's radius of an unequal pair: 2 R1 R2/(R1 + R2) [m] (R2 = INFINITY: a wall, 2 R1).
inline double bridge_radius(double r1, double r2) { return std::isinf(r2) ? 2 * r1 : 2 * r1 * r2 / (r1 + r2); }
/// Force at contact (gap 0): F0 = 2 pi R gamma cos(theta) [N].
inline double bridge_contact_force(double r, double gamma, double theta) { return 2 * pi * r * gamma * std::cos(theta); }
/// Willett's closed form: F = F0 / (1 + 2.1 S+ + 10 S+^2), S+ = (D/2) sqrt(R/V) [N] (attractive).
inline double willett_force(double r, double gamma, double theta, double volume, double gap) {
    const double x = 0.5 * gap * std::sqrt(r / volume);
    return bridge_contact_force(r, gamma, theta) / (1 + 2.1 * x + 10 * x * x);
}
/// Lian et al.'s rupture distance s_c = (1 + theta/2) V^(1/3) [m].
inline double bridge_rupture_distance(double theta, double volume) { return (1 + 0.5 * theta) * std::cbrt(volume); }
/// Work to rupture from contact W = int_0^{s_c} F dD [J]: with x = S+, dD = 2 sqrt(V/R) dx and
/// int dx/(10 x^2 + 2.1 x + 1) = (2/sqrt(35.59)) atan((20 x + 2.1)/sqrt(35.59))  (35.59 = 4*10*1 - 2.1^2):
/// W = F0 2 sqrt(V/R) (2/sqrt(35.59)) [atan((20 x_c + 2.1)/sqrt(35.59)) - atan(2.1/sqrt(35.59))],
/// x_c = (s_c/2) sqrt(R/V).
inline double liquid_bridge_work(double r, double gamma, double theta, double volume) {
    const double q = std::sqrt(35.59);
    const double xc = 0.5 * bridge_rupture_distance(theta, volume) * std::sqrt(r / volume);
    const double integral = 2 / q * (std::atan((20 * xc + 2.1) / q) - std::atan(2.1 / q));
    return bridge_contact_force(r, gamma, theta) * 2 * std::sqrt(volume / r) * integral;
}
/// An elastic impact that forms a bridge rebounds at sqrt(v^2 - 2 W/m*) above the capture speed sqrt(2 W/m*)
/// [m/s] (the bridge acts only on the way out: it forms on touching); below it the bodies stay bound.
inline double bridge_capture_speed(double work, double m_eff) { return std::sqrt(2 * work / m_eff); }
inline double bridge_rebound_speed(double v, double work, double m_eff) { return std::sqrt(v * v - 2 * work / m_eff); }

// ---- oblique impact of a solid sphere (I = 2/5 m R^2) on a flat wall, gross sliding -----------------------
/// Gross sliding through the whole contact when v_t/v_n >= (7/2) mu (1 + eps).
inline double gross_sliding_ratio(double mu, double eps) { return 3.5 * mu * (1 + eps); }
/// Tangential restitution v_t'/v_t = 1 - mu (1 + eps) / tan(theta), theta from the normal.
inline double oblique_tangential_restitution(double mu, double eps, double theta) {
    return 1 - mu * (1 + eps) / std::tan(theta);
}
/// Rebound spin as a surface speed R w' = (5/2) mu (1 + eps) v_n [m/s].
inline double oblique_rebound_surface_speed(double mu, double eps, double v_n) { return 2.5 * mu * (1 + eps) * v_n; }

// ---- a solid sphere on a flat floor under gravity g ----------------------------------------------------------
/// Sliding at v0 without spin, no rolling resistance: slip ends at v = 5 v0 / 7.
inline double rolling_speed_after_slip(double v0) { return 5.0 * v0 / 7.0; }
/// ... at t = 2 v0 / (7 mu g) [s].
inline double slip_time(double v0, double mu, double g) { return 2 * v0 / (7 * mu * g); }
/// Rolling without slip from v0 against a constant moment mu_r N R: stops after 7 v0^2 / (10 mu_r g) [m].
inline double rolling_stop_distance(double v0, double mu_r, double g) { return 7 * v0 * v0 / (10 * mu_r * g); }
/// Starting to slide at v0 without spin against friction mu and a constant rolling moment mu_r N R
/// (mu > mu_r): v' = -mu g, R w' = (5/2)(mu - mu_r) g until v = R w at t1 = v0 / ((7/2 mu - 5/2 mu_r) g),
/// then rolling decelerating at (5/7) mu_r g. Total distance to rest [m].
inline double slide_then_roll_stop_distance(double v0, double mu, double mu_r, double g) {
    const double t1 = v0 / ((3.5 * mu - 2.5 * mu_r) * g);
    const double v1 = v0 - mu * g * t1;
    return v0 * t1 - 0.5 * mu * g * t1 * t1 + rolling_stop_distance(v1, mu_r, g);
}

}  // namespace soildem::closed_forms
