// Suite: the parallel bond (contact_laws/cohesion/parallel_bond.hpp), driven directly with prescribed relative
// motions (no engine). The worked example of ../shared/reference/table1-extras.md section 2.4: R1 = R2 = 5 mm,
// lambda = 1, k_n = 1e10 Pa/m, k_s = 5e9 Pa/m, so R_b = 5 mm, A = 7.85398e-5 m^2, I = 4.90874e-10 m^4,
// J = 9.81748e-10 m^4, k_n A = 7.85398e5 N/m, k_s A = 3.92699e5 N/m, k_n I = k_s J = 4.90874 N m/rad.
//   1. section and springs against the notes' table (their 6 figures: rel. 5e-6);
//   2. tension 1e-6 m, shear 1e-6 m, bending 1e-4 rad, twist 1e-4 rad, each in 1000 equal steps, and all four
//      together: forces, moments, sigma_max, tau_max (beta = 1 and 0.5), stored energy 6.38136e-7 J, and the
//      work the bodies did on the bond equal to that energy (signs: every spring resists what strains it).
//      Tolerance 1e-9 relative against the closed form (a sum of 1000 equal increments rounds to ~1e-13),
//      5e-6 against the notes' 6-figure numbers;
//   3. breaking (sigma_c = 1.2e4 Pa, tau_c = 1e4 Pa): the combined state breaks in tension, not shear; single
//      modes (tension at 1.2e-6 m, shear at 2e-6 m, bending at 2.4e-4 rad, twist at tau_c/(k_s R_b) = 4e-4 rad)
//      driven in equal steps chosen so that the threshold falls inside a step break exactly at the step
//      ceil(critical/increment), in the predicted mode; zero force afterwards, also on re-approach and after
//      form() is called again; compression does not break a P&C bond but does with compression_breaks;
//      the Mohr-Coulomb variant (c = 1e4 Pa, phi = 30 deg): shear strength 4226.50 Pa under 1e4 Pa tension
//      (the notes' figure), 15773.50 Pa under 1e4 Pa compression, each breaking at its predicted step;
//   4. the two-particle spin tests through pair_motion (the contact-point kinematics the engine will use):
//      w1 = -w2 perpendicular to n is pure bending with zero slip, w1 = w2 pure shear with slip 2 R w, a spin
//      about n twist only; each up to its break step;
//   5. frame objectivity: a bonded pair carrying F_n, F_s, M_t, M_b turned rigidly through 90 deg in steps
//      dphi = 1e-4 rad (no relative motion): |F_s|, |M_b| keep their size and turn with the pair within
//      phi dphi (derivation at the test), also about a tilted axis (through pair_motion, at a gap);
//   6. a cantilever chain of 5 bonded spheres with a tip load, integrated to rest, against the discrete chain's
//      closed form (derived at the test; not Euler-Bernoulli);
//   7. through the two-body driver (the engine's wiring: HSD-coulomb-bond, the bond formed at the start):
//      two soil grains moving apart at v0, bond k = k_n A with the defaults k_n = E/(R1 + R2): below
//      v_c = sqrt(k g_c^2/m*), g_c = sigma_c/k_n, the bond holds; above it breaks in tension and the pair
//      leaves at sqrt(v0^2 - v_c^2) (energy: the spring's k g_c^2/2 is lost with the bond), within 1 % (the
//      break lands within one step's travel beyond g_c); the largest tension sigma_c A within k v0 dt below.
#define BOOST_TEST_MODULE parallel_bond
#include "common.hpp"

#include "contact_laws/cohesion/parallel_bond.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

using Bond = ParallelBond;

constexpr double kR = 5e-3, kKn = 1e10, kKs = 5e9;
constexpr double kSigmaC = 1.2e4, kTauC = 1e4;
constexpr double kDt = 1e-6;

BondSpec example(double sigma_c = kInfinity, double tau_c = kInfinity, double beta = 1) {
    BondSpec b;
    b.normal_stiffness = kKn;
    b.shear_stiffness = kKs;
    b.tensile_strength = sigma_c;
    b.shear_strength = tau_c;
    b.moment_factor = beta;
    return b;
}

/// One step's prescribed relative motion, in the law's conventions: `approach` = s_dot dt [m] (< 0 pulls the
/// pair apart), `slip` = v_t dt [m] (body 1's contact point relative to body 2's), `bend` = w_roll dt [rad],
/// `twist` = (w1 - w2).n dt [rad]; n = x.
struct Step {
    double approach = 0;
    Vec3 slip = Vec3::Zero();
    Vec3 bend = Vec3::Zero();
    double twist = 0;
};

Kinematics kin(const Step& d, const Vec3& n = Vec3::UnitX()) {
    Kinematics k;
    k.n = n;
    k.dt = kDt;
    k.s_dot = d.approach / kDt;
    k.v_t = d.slip / kDt;
    k.w_roll = d.bend / kDt;
    return k;
}

/// A formed bond and its parameters.
struct Driven {
    Bond::Params p;
    Bond::History h;
    explicit Driven(const BondSpec& b) : p(Bond::make_bond(kR, kR, b)) { Bond::form(h, kin({})); }
    BondForce step(const Step& d) { return Bond::force(p, h, kin(d), d.twist / kDt); }
    /// `steps` equal steps; returns the last step's force.
    BondForce drive(const Step& d, int steps) {
        BondForce f;
        for (int i = 0; i < steps; ++i) f = step(d);
        return f;
    }
};

/// The step at which a monotonic drive of `increment` per step first reaches `critical`, ceil(critical/increment),
/// after checking that the threshold falls well inside a step (at least 5 % of a step from either end), so the
/// rounding of the sum cannot move it.
int predicted_step(double critical, double increment) {
    const double q = critical / increment;
    BOOST_REQUIRE(q - std::floor(q) > 0.05 && std::ceil(q) - q > 0.05);
    return static_cast<int>(std::ceil(q));
}

/// Drives `d` until the bond breaks (at most `cap` steps); the step index (1-based) or -1.
struct BreakRun {
    int step = -1;
    BondForce last_bonded;  ///< the force one step before the break
};
BreakRun drive_to_break(Driven& c, const Step& d, int cap) {
    BreakRun r;
    for (int i = 1; i <= cap; ++i) {
        const BondForce f = c.step(d);
        if (f.broke_now) {
            r.step = i;
            BOOST_TEST(f.normal == 0);
            BOOST_TEST(f.tangential.norm() == 0);
            BOOST_TEST(f.moment.norm() == 0);
            BOOST_TEST(!f.bonded);
            return r;
        }
        r.last_bonded = f;
    }
    return r;
}

/// After a break: no force while driving on, while re-approaching into overlap, and after form() again.
void stays_broken(Driven& c, const Step& d, const std::string& what) {
    bool zero = true;
    for (int i = 0; i < 200; ++i) {
        const BondForce f = c.step(d);
        zero = zero && f.normal == 0 && f.tangential.norm() == 0 && f.moment.norm() == 0 && !f.bonded && !f.broke_now;
    }
    Step back;  // re-approach: reverse the whole motion and push on into overlap
    back.approach = 1e-8;
    back.slip = -d.slip;
    back.bend = -d.bend;
    back.twist = -d.twist;
    Bond::form(c.h, kin({}));  // the engine may ask again when the pair touches: a broken bond does not re-form
    for (int i = 0; i < 2000; ++i) {
        const BondForce f = c.step(back);
        zero = zero && f.normal == 0 && f.tangential.norm() == 0 && f.moment.norm() == 0 && !f.bonded && !f.broke_now;
    }
    BOOST_CHECK_MESSAGE(zero && c.h.broken && !c.h.bonded, what << ": force stays zero after the break, no re-forming");
    BOOST_TEST_MESSAGE(what << ": zero force for 2200 steps after the break (driving on, re-approach, form() again)");
}

}  // namespace

BOOST_AUTO_TEST_CASE(section_and_springs_of_the_worked_example) {
    const auto p = Bond::make_bond(kR, kR, example());
    const double tol = 5e-6;  // the notes' 6 significant figures
    check_rel(p.radius, 5e-3, 1e-15, "R_b = lambda min(R1, R2) [m]");
    check_rel(p.area, 7.85398e-5, tol, "A [m^2]");
    check_rel(p.inertia, 4.90874e-10, tol, "I [m^4]");
    check_rel(p.polar, 9.81748e-10, tol, "J [m^4]");
    check_rel(p.kn_area, 7.85398e5, tol, "k_n A [N/m]");
    check_rel(p.ks_area, 3.92699e5, tol, "k_s A [N/m]");
    check_rel(p.kn_inertia, 4.90874, tol, "k_n I [N m/rad]");
    check_rel(p.ks_polar, 4.90874, tol, "k_s J [N m/rad]");
    // a wall is r2 = +inf: R_b = lambda R1; a radius multiplier scales R_b
    BondSpec b = example();
    b.radius_multiplier = 0.5;
    check_rel(Bond::make_bond(4e-3, kInfinity, b).radius, 2e-3, 1e-15, "wall bond (r2 = inf): R_b = lambda R1 [m]");
    check_rel(Bond::make_bond(4e-3, 3e-3, b).radius, 1.5e-3, 1e-15, "R_b = lambda min(R1, R2), R2 smaller [m]");
    BOOST_CHECK_THROW(Bond::make_bond(kR, 0, example()), InvalidParameter);
    BOOST_CHECK_THROW(Bond::make_bond(kR, kR, example(0)), InvalidParameter);
    b.moment_factor = 1.5;
    BOOST_CHECK_THROW(Bond::make_bond(kR, kR, b), InvalidParameter);
    // range: the tensile gap at which a bond formed at touching breaks, sigma_c/k_n
    check_rel(Bond::range(Bond::make_bond(kR, kR, example(kSigmaC, kTauC))), 1.2e-6, 1e-15, "range sigma_c/k_n [m]");
}

BOOST_AUTO_TEST_CASE(single_modes_and_combined_state) {
    const int n = 1000;
    const double d = 1e-6, th = 1e-4;  // the notes' displacements and rotations
    const auto p = Bond::make_bond(kR, kR, example());
    const double tol = 1e-9, tol_notes = 5e-6;
    {
        Driven c(example());
        const BondForce f = c.drive({.approach = -d / n}, n);  // pulled apart by 1e-6 m
        check_rel(f.normal, -p.kn_area * d, tol, "tension 1e-6 m: F_n = -k_n A d [N]");
        check_rel(f.normal, -0.785398, tol_notes, "tension 1e-6 m: F_n vs notes (tensile) [N]");
        check_rel(Bond::stress(c.p, c.h).normal, 1.0e4, tol, "tension 1e-6 m: sigma_max = k_n d [Pa]");
        BOOST_TEST(f.tangential.norm() == 0);
        BOOST_TEST(f.moment.norm() == 0);
    }
    {
        Driven c(example());
        const BondForce f = c.drive({.slip = Vec3(0, d / n, 0)}, n);  // body 1 slid by +1e-6 m along y
        check_rel(f.tangential.norm(), 0.392699, tol_notes, "shear 1e-6 m: |F_s| vs notes [N]");
        check_rel(-f.tangential.y(), p.ks_area * d, tol, "shear 1e-6 m: F_s = -k_s A d y (resists the slip) [N]");
        check_rel(Bond::stress(c.p, c.h).shear, 5.0e3, tol, "shear 1e-6 m: tau_max = k_s d [Pa]");
        BOOST_TEST(f.normal == 0);
    }
    {
        Driven c(example());
        const BondForce f = c.drive({.bend = Vec3(0, 0, th / n)}, n);  // w1 - w2 along z, perpendicular to n
        check_rel(f.moment.norm(), 4.90874e-4, tol_notes, "bending 1e-4 rad: |M_b| vs notes [N m]");
        check_rel(-f.moment.z(), p.kn_inertia * th, tol, "bending 1e-4 rad: M_b = -k_n I theta z (resists) [N m]");
        check_rel(Bond::stress(c.p, c.h).normal, 5.0e3, tol, "bending 1e-4 rad: sigma_max = k_n R_b theta [Pa]");
    }
    {
        Driven c(example());
        const BondForce f = c.drive({.twist = th / n}, n);
        check_rel(f.moment.norm(), 4.90874e-4, tol_notes, "twist 1e-4 rad: |M_t| vs notes [N m]");
        check_rel(-f.moment.x(), p.ks_polar * th, tol, "twist 1e-4 rad: M_t = -k_s J theta n (resists) [N m]");
        check_rel(Bond::stress(c.p, c.h).shear, 2.5e3, tol, "twist 1e-4 rad: tau_max = k_s R_b theta [Pa]");
    }
    // all four together, the slip and the bending along oblique in-plane directions
    const Step all{.approach = -d / n, .slip = Vec3(0, 0.6, -0.8) * (d / n), .bend = Vec3(0, -0.28, 0.96) * (th / n),
                   .twist = th / n};
    for (const double beta : {1.0, 0.5}) {
        Driven c(example(kInfinity, kInfinity, beta));
        double work = 0;  // work the bodies do on the bond: minus the bond's power on them, trapezoidal (exact)
        for (int i = 0; i < n; ++i) {
            const Bond::History h0 = c.h;
            c.step(all);
            const Bond::History& h1 = c.h;
            const double fn = 0.5 * (h0.normal_force + h1.normal_force);
            const Vec3 fs = 0.5 * (h0.shear_force + h1.shear_force);
            const Vec3 mb = 0.5 * (h0.bending_moment + h1.bending_moment);
            const double mt = 0.5 * (h0.twist_moment + h1.twist_moment);
            // force on body 1 -F_n n + F_s moves with the relative displacement approach n + slip; moment
            // M_t n + M_b turns with the relative rotation twist n + bend
            work -= -fn * all.approach + fs.dot(all.slip) + mt * all.twist + mb.dot(all.bend);
        }
        const Bond::Stress s = Bond::stress(c.p, c.h);
        const std::string b = " (beta = " + std::to_string(beta).substr(0, 3) + ")";
        check_rel(s.normal, 1.0e4 + beta * 5.0e3, tol, "combined: sigma_max = k_n d + beta k_n R_b theta" + b);
        check_rel(s.shear, 5.0e3 + beta * 2.5e3, tol, "combined: tau_max = k_s d + beta k_s R_b theta" + b);
        if (beta == 1.0) {
            check_rel(s.normal, 1.5e4, tol_notes, "combined: sigma_max vs notes [Pa]");
            check_rel(s.shear, 7.5e3, tol_notes, "combined: tau_max vs notes [Pa]");
            const double e = 0.5 * (p.kn_area * d * d + p.ks_area * d * d + p.kn_inertia * th * th + p.ks_polar * th * th);
            const double stored = Bond::energy(c.p, c.h);
            check_rel(stored, e, tol, "combined: stored energy = sum k x^2/2 [J]");
            check_rel(stored, 6.38136e-7, tol_notes, "combined: stored energy vs notes [J]");
            check_rel(work, stored, tol, "combined: work done on the bond = stored energy [J]");
        } else {
            check_rel(s.normal, 1.25e4, tol_notes, "combined: sigma_max vs notes (beta 0.5) [Pa]");
            check_rel(s.shear, 6.25e3, tol_notes, "combined: tau_max vs notes (beta 0.5) [Pa]");
        }
    }
}

BOOST_AUTO_TEST_CASE(breaking_in_the_predicted_step_and_mode) {
    const double d = 1e-6, th = 1e-4;
    const auto p = Bond::make_bond(kR, kR, example(kSigmaC, kTauC));
    // the combined state of the notes in one step: sigma_max 1.5e4 >= 1.2e4, tau_max 7.5e3 < 1e4
    {
        Driven c(example(kSigmaC, kTauC));
        const Step all{.approach = -d, .slip = Vec3(0, d, 0), .bend = Vec3(0, 0, th), .twist = th};
        const BondForce f = c.step(all);
        BOOST_TEST(f.broke_now);
        BOOST_TEST((c.h.mode == BondBreak::tension));
        BOOST_TEST_MESSAGE("combined state (sigma 1.5e4, tau 7.5e3 Pa) in one step: breaks in tension");
        stays_broken(c, all, "combined");
        // along a proportional path in 1001 steps sigma_max = 1.5e4 i/1001 first reaches 1.2e4 at step 801,
        // where tau_max = 6.0e3 < 1e4
        Driven c2(example(kSigmaC, kTauC));
        const int n = 1001;
        const Step part{.approach = -d / n, .slip = Vec3(0, d / n, 0), .bend = Vec3(0, 0, th / n), .twist = th / n};
        const BreakRun r = drive_to_break(c2, part, 2 * n);
        check_abs(r.step, predicted_step(0.8 * n, 1.0), 0, "combined, proportional path: break step");
        BOOST_TEST((c2.h.mode == BondBreak::tension));
    }
    struct Mode {
        const char* name;
        Step step;
        double critical, increment, force_at_break;  // force_at_break: sigma_c A, tau_c A or sigma_c I/R_b
        BondBreak mode;
    };
    const double inc = 1.7e-9, rot = 1.7e-7;  // per step; thresholds fall inside steps
    const std::array<Mode, 4> modes{{
        {"tension", {.approach = -inc}, kSigmaC / kKn, inc, kSigmaC * p.area, BondBreak::tension},
        {"shear", {.slip = Vec3(0, -0.8, 0.6) * inc}, kTauC / kKs, inc, kTauC * p.area, BondBreak::shear},
        {"bending", {.bend = Vec3(0, 0.6, 0.8) * rot}, kSigmaC / (kKn * kR), rot, kSigmaC * p.inertia / kR,
         BondBreak::tension},
        {"twist", {.twist = rot}, kTauC / (kKs * kR), rot, kTauC * p.polar / kR, BondBreak::shear},
    }};
    // the notes' thresholds and critical loads
    check_rel(modes[0].critical, 1.2e-6, 1e-12, "tension threshold sigma_c/k_n [m]");
    check_rel(modes[1].critical, 2e-6, 1e-12, "shear threshold tau_c/k_s [m]");
    check_rel(modes[2].critical, 2.4e-4, 1e-12, "bending threshold sigma_c/(k_n R_b) [rad]");
    check_rel(modes[0].force_at_break, 0.942478, 5e-6, "tension: critical force sigma_c A vs notes [N]");
    check_rel(modes[1].force_at_break, 0.785398, 5e-6, "shear: critical force tau_c A vs notes [N]");
    check_rel(modes[2].force_at_break, 1.17810e-3, 5e-6, "bending: critical moment sigma_c I/R_b vs notes [N m]");
    for (const Mode& m : modes) {
        Driven c(example(kSigmaC, kTauC));
        const int expected = predicted_step(m.critical, m.increment);
        const BreakRun r = drive_to_break(c, m.step, 2 * expected);
        check_abs(r.step, expected, 0, std::string(m.name) + ": break step = ceil(critical/increment)");
        BOOST_CHECK_MESSAGE(c.h.mode == m.mode, m.name << ": break mode");
        // the last bonded step carried less than the critical load, by less than one step's increment
        const double last = std::max({std::abs(r.last_bonded.normal), r.last_bonded.tangential.norm(),
                                      r.last_bonded.moment.norm()});
        const double per_step = m.force_at_break * m.increment / m.critical;
        BOOST_TEST(last < m.force_at_break);
        BOOST_TEST(last > m.force_at_break - per_step);
        BOOST_TEST_MESSAGE(m.name << ": last load before the break " << last << ", critical " << m.force_at_break
                                  << " (one step " << per_step << ")");
        stays_broken(c, m.step, m.name);
    }
}

BOOST_AUTO_TEST_CASE(compression_breaks_only_with_the_option) {
    const double inc = 1.7e-9;
    const Step push{.approach = inc};
    {
        Driven c(example(kSigmaC, kTauC));
        const int n = 2000;  // 3.4e-6 m, nearly three times the tensile threshold
        const BondForce f = c.drive(push, n);
        BOOST_TEST(f.bonded);
        check_rel(f.normal, c.p.kn_area * n * inc, 1e-9, "P&C: compressed 3.4e-6 m, still bonded, F_n = k_n A d [N]");
    }
    {
        BondSpec b = example(kSigmaC, kTauC);
        b.compression_breaks = true;
        Driven c(b);
        const int expected = predicted_step(kSigmaC / kKn, inc);
        const BreakRun r = drive_to_break(c, push, 2 * expected);
        check_abs(r.step, expected, 0, "compression_breaks: break step in compression = ceil(sigma_c/(k_n inc))");
        BOOST_TEST((c.h.mode == BondBreak::compression));
        stays_broken(c, push, "compression");
    }
}

BOOST_AUTO_TEST_CASE(mohr_coulomb_shear_strength) {
    // PFC >= 5's variant (notes 2.3, 2.4): c = 1e4 Pa, phi = 30 deg; under a tensile sigma = 1e4 Pa the shear
    // strength is c - sigma tan(phi) = 4226.50 Pa (the notes' figure), under a compressive 1e4 Pa c + sigma
    // tan(phi) = 15773.50 Pa. The bond is first pulled (or pushed) by 1e-6 m (sigma = k_n 1e-6 = 1e4 Pa, below
    // sigma_c = 1.2e4), then sheared in equal steps: it breaks in shear at the step ceil(tau/(k_s inc)).
    const double phi = M_PI / 6, c = kTauC, inc = 1.7e-9, sigma = 1e4;
    check_rel(c - sigma * std::tan(phi), 4226.50, 5e-6, "Mohr-Coulomb: c - sigma tan(phi) vs notes [Pa]");
    for (const double sign : {-1.0, 1.0}) {  // -1: pulled (tension), +1: pushed (compression)
        BondSpec b = example(kSigmaC, c);
        b.friction_angle = phi;
        Driven bond(b);
        bond.drive({.approach = sign * 1e-8}, 100);
        const double tau_c = c + sign * sigma * std::tan(phi);
        check_rel(Bond::shear_strength(bond.p, bond.h), tau_c, 1e-9,
                  std::string(sign < 0 ? "tension" : "compression") + ": shear strength c -/+ sigma tan(phi) [Pa]");
        const int expected = predicted_step(tau_c / kKs, inc);
        const BreakRun r = drive_to_break(bond, {.slip = Vec3(0, 0.6, 0.8) * inc}, 2 * expected);
        check_abs(r.step, expected, 0, std::string(sign < 0 ? "tension" : "compression") +
                                           ": shear break step = ceil(tau_c/(k_s inc))");
        BOOST_TEST((bond.h.mode == BondBreak::shear));
    }
    {  // phi = 0 is P&C's tau_c at any normal stress
        Driven bond(example(kSigmaC, c));
        bond.drive({.approach = -1e-8}, 100);
        BOOST_TEST(Bond::shear_strength(bond.p, bond.h) == c);
    }
}

namespace {

/// Two touching spheres on the x axis with spins w1, w2 (centres at rest), as pair_motion sees them.
Bond::Motion spinning(const Vec3& w1, const Vec3& w2) {
    return Bond::pair_motion(Vec3::Zero(), Vec3::Zero(), w1, kR, Vec3(2 * kR, 0, 0), Vec3::Zero(), w2, kR, kDt);
}

struct SpinCase {
    const char* name;
    Vec3 w1, w2;
};

/// Drives the bond with a constant motion until it breaks; checks the linear response at step `probe`.
int spin_to_break(const Bond::Motion& m, int cap, int probe, const std::function<void(const BondForce&)>& at_probe,
                  Bond::History& h, const Bond::Params& p) {
    Bond::form(h, m.k);
    for (int i = 1; i <= cap; ++i) {
        const BondForce f = Bond::force(p, h, m.k, m.twist_rate, m.spin_n);
        if (i == probe) at_probe(f);
        if (f.broke_now) return i;
    }
    return -1;
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_particle_spin_tests) {
    const auto p = Bond::make_bond(kR, kR, example(kSigmaC, kTauC));
    const int probe = 500;
    const double t = probe * kDt;
    {
        // opposite spins perpendicular to n: the contact points move together, pure bending 2 w t
        const double w = 0.085;  // 2 w dt = 1.7e-7 rad a step
        const auto m = spinning(Vec3(0, 0, w), Vec3(0, 0, -w));
        check_abs(m.k.v_t.norm(), 0, 0, "opposite spins: contact slip |v_t| [m/s]");
        check_abs(m.k.s_dot, 0, 0, "opposite spins: s_dot [m/s]");
        check_abs(m.twist_rate, 0, 0, "opposite spins: twist rate [rad/s]");
        check_rel(m.k.w_roll.z(), 2 * w, 1e-15, "opposite spins: w_roll = 2 w [rad/s]");
        Bond::History h;
        const int step = spin_to_break(m, 10000, probe, [&](const BondForce& f) {
            check_rel(-f.moment.z(), p.kn_inertia * 2 * w * t, 1e-9, "opposite spins: M_b = -k_n I 2 w t [N m]");
            check_abs(f.tangential.norm(), 0, 0, "opposite spins: no shear force [N]");
            check_abs(f.moment.x(), 0, 0, "opposite spins: no twist moment [N m]");
        }, h, p);
        check_abs(step, predicted_step(kSigmaC / (kKn * kR), 2 * w * kDt), 0, "opposite spins: break step (bending)");
        BOOST_TEST((h.mode == BondBreak::tension));
    }
    {
        // equal spins: the contact points slide past each other at 2 R w, pure shear
        const double w = 0.17;  // 2 R w dt = 1.7e-9 m a step
        const auto m = spinning(Vec3(0, 0, w), Vec3(0, 0, w));
        check_rel(m.k.v_t.y(), 2 * kR * w, 1e-15, "equal spins: slip v_t = 2 R w along z x n [m/s]");
        check_abs(m.k.w_roll.norm(), 0, 0, "equal spins: w_roll [rad/s]");
        check_abs(m.twist_rate, 0, 0, "equal spins: twist rate [rad/s]");
        Bond::History h;
        const int step = spin_to_break(m, 10000, probe, [&](const BondForce& f) {
            check_rel(-f.tangential.y(), p.ks_area * 2 * kR * w * t, 1e-9, "equal spins: F_s = -k_s A 2 R w t [N]");
            check_abs(f.moment.norm(), 0, 0, "equal spins: no moment [N m]");
        }, h, p);
        check_abs(step, predicted_step(kTauC / kKs, 2 * kR * w * kDt), 0, "equal spins: break step (shear)");
        BOOST_TEST((h.mode == BondBreak::shear));
    }
    {
        // body 1 spins about n: twist only
        const double w = 0.17;  // 1.7e-7 rad a step
        const auto m = spinning(Vec3(w, 0, 0), Vec3::Zero());
        check_abs(m.k.v_t.norm(), 0, 0, "spin about n: slip [m/s]");
        check_abs(m.k.w_roll.norm(), 0, 0, "spin about n: w_roll [rad/s]");
        check_rel(m.twist_rate, w, 1e-15, "spin about n: twist rate [rad/s]");
        Bond::History h;
        const int step = spin_to_break(m, 10000, probe, [&](const BondForce& f) {
            check_rel(-f.moment.x(), p.ks_polar * w * t, 1e-9, "spin about n: M_t = -k_s J w t [N m]");
            check_abs(f.tangential.norm(), 0, 0, "spin about n: no shear force [N]");
            check_abs(f.moment.y() * f.moment.y() + f.moment.z() * f.moment.z(), 0, 0, "spin about n: no bending");
        }, h, p);
        check_abs(step, predicted_step(kTauC / (kKs * kR), w * kDt), 0, "spin about n: break step (twist)");
        BOOST_TEST((h.mode == BondBreak::shear));
    }
}

// Rigid rotation of a bonded pair. Per step the pair turns by dphi about a fixed axis a; the law carries its
// stored vectors by the minimal rotation n_prev -> n (angle dphi |a_perp|, about a_perp = a - (a.n) n) and
// then by dphi (a.n) about n. Both maps are exact rotations, so |F_s| and |M_b| change by rounding only; the
// composition differs from the pair's rotation R(a, dphi) by a turn about n of at most dphi^2 |a_perp||a.n|/2
// (the commutator of the two generators), so after phi = 90 deg the direction error is at most
// (phi/dphi) dphi^2/4 = phi dphi/4 (|a_perp||a.n| <= 1/2); the bound asserted is phi dphi = 1.6e-4 for both
// (as test_mindlin's). It is crude: one step is symmetric under the reflection through the plane of a and the
// step's mid-normal, so its error is odd in dphi, O(dphi^3), and the drift O(phi dphi^2) ~ 1e-8 (5e-10 measured).
// For a perpendicular to n the composition is R(a, dphi) exactly (rounding measured).
BOOST_AUTO_TEST_CASE(rigid_rotation_turns_the_bond_with_the_pair) {
    const auto p = Bond::make_bond(kR, kR, example());
    const double dphi = 1e-4;
    const int steps = static_cast<int>(std::round(cf::pi / 2 / dphi));
    const double bound = steps * dphi * dphi;
    // a loaded bond: tension, shear, twist and bending, n = z
    auto loaded = [&](const Vec3& n0) {
        Bond::History h;
        Kinematics k;
        k.n = n0;
        k.dt = kDt;
        Bond::form(h, k);
        k.s_dot = -1e-3;
        k.v_t = Vec3(0.3, -0.7, 0) * 1e-3;
        k.w_roll = Vec3(-0.4, -0.2, 0) * 0.1;
        for (int i = 0; i < 1000; ++i) Bond::force(p, h, k, 0.05);
        return h;
    };
    // 1. about an axis perpendicular to n (the law driven with the turning normal only)
    {
        Bond::History h = loaded(Vec3::UnitZ());
        const Bond::History h0 = h;
        const Vec3 axis = Vec3(1, -0.5, 0).normalized();
        double size = 0, dir = 0, normal = 0;
        for (int i = 1; i <= steps; ++i) {
            const Eigen::AngleAxisd turn(i * dphi, axis);
            Kinematics k;
            k.n = turn * Vec3::UnitZ();
            k.dt = kDt;
            const BondForce f = Bond::force(p, h, k, 0, 0);
            const Vec3 m0 = h0.twist_moment * Vec3::UnitZ() + h0.bending_moment;
            size = std::max({size, std::abs(f.tangential.norm() / h0.shear_force.norm() - 1),
                             std::abs(h.bending_moment.norm() / h0.bending_moment.norm() - 1)});
            dir = std::max({dir, (f.tangential - turn * h0.shear_force).norm() / h0.shear_force.norm(),
                            (f.moment - turn * m0).norm() / m0.norm()});
            normal = std::max({normal, std::abs(f.normal / h0.normal_force - 1), std::abs(h.twist_moment / h0.twist_moment - 1)});
        }
        check_abs(size, 0, bound, "rigid rotation 90 deg, axis perpendicular to n: largest change of |F_s|, |M_b|");
        check_abs(dir, 0, bound, "rigid rotation 90 deg, axis perpendicular to n: largest |F - R F0|/|F0|, |M - R M0|/|M0|");
        check_abs(normal, 0, 0, "rigid rotation: F_n and M_t unchanged (rel.)");
    }
    // 2. about a tilted axis, through pair_motion: two spheres at a gap of R/10 orbiting the midpoint with
    //    w1 = w2 = Omega a and v_i = Omega a x (x_i - c); the pair's spin about n is Omega (a.n)
    {
        const Vec3 n0 = Vec3::UnitZ();
        Bond::History h = loaded(n0);
        const Bond::History h0 = h;
        const Vec3 axis = Vec3(1, -0.5, 0.8).normalized();
        const double omega = dphi / kDt, gap = 0.1 * kR;
        const Vec3 c = Vec3(0.01, -0.02, 0.03);
        const Vec3 r1 = -(kR + gap / 2) * n0, r2 = (kR + gap / 2) * n0;  // centres relative to c
        double size = 0, dir = 0, slip = 0;
        for (int i = 1; i <= steps; ++i) {
            const Eigen::AngleAxisd turn(i * dphi, axis);
            const Vec3 x1 = c + turn * r1, x2 = c + turn * r2, w = omega * axis;
            const auto m = Bond::pair_motion(x1, w.cross(x1 - c), w, kR, x2, w.cross(x2 - c), w, kR, kDt);
            slip = std::max({slip, m.k.v_t.norm() / (omega * kR), std::abs(m.k.s_dot) / (omega * kR),
                             m.k.w_roll.norm() / omega, std::abs(m.twist_rate) / omega});
            const BondForce f = Bond::force(p, h, m.k, m.twist_rate, m.spin_n);
            const Vec3 m0 = h0.twist_moment * n0 + h0.bending_moment;
            size = std::max({size, std::abs(f.tangential.norm() / h0.shear_force.norm() - 1),
                             std::abs(h.bending_moment.norm() / h0.bending_moment.norm() - 1),
                             std::abs(f.normal / h0.normal_force - 1)});
            dir = std::max({dir, (f.tangential - turn * h0.shear_force).norm() / h0.shear_force.norm(),
                            (f.moment - turn * m0).norm() / m0.norm()});
        }
        // rounding of positions of size 0.03 m against R = 5 mm
        check_abs(slip, 0, 1e-12, "rigid rotation at a gap of R/10: relative motion pair_motion sees (per Omega R, Omega)");
        check_abs(size, 0, bound, "rigid rotation 90 deg, tilted axis: largest change of |F_s|, |M_b|, F_n");
        check_abs(dir, 0, bound, "rigid rotation 90 deg, tilted axis: largest |F - R F0|/|F0|, |M - R M0|/|M0|");
        // with the contact laws' lever arms R_i instead of R_i - s/2 the same rotation slips at Omega s |a x n|
        BOOST_TEST_MESSAGE("(lever arms R_i would slip at Omega s |a x n| = " << omega * gap * axis.cross(n0).norm()
                                                                             << " m/s here)");
    }
}

// Cantilever: N equal spheres (radius R) on the x axis at x_i = 2 R i, touching, bonded i -- i+1 at their
// contact points x = (2i + 1) R; sphere 0 clamped (no translation, no rotation), a load P along y at the centre
// of sphere N-1. Small displacements y_i, rotations theta_i about z. Bond j (body 1 = sphere j, body 2 = j+1,
// n = x): contact-point slip (z x n = y) delta_j = y_j - y_{j+1} + R (theta_j + theta_{j+1}), shear force on
// sphere j+1 +k_s A delta_j y, bending rotation theta_j - theta_{j+1}, moment on j+1 +k_n I (theta_j - theta_{j+1}) z.
// Equilibrium of the spheres j+1 .. N-1 (the load P at x = 2R(N-1); the bond's force acts at its contact point):
//   forces:              k_s A delta_j + P = 0                      ->  y_{j+1} - y_j = R (theta_j + theta_{j+1}) + P/(k_s A)
//   moments about x_j^c: k_n I (theta_j - theta_{j+1}) + L_j P = 0  ->  theta_{j+1} - theta_j = L_j P/(k_n I),
//   L_j = 2R(N-1) - (2j+1)R = (2N - 3 - 2j) R.
// For N = 5: theta = (0, 7, 12, 15, 16) R P/(k_n I) and the tip deflection
//   y_tip = sum_j [R (theta_j + theta_{j+1}) + P/(k_s A)] = 84 R^2 P/(k_n I) + 4 P/(k_s A):
// a bending part from the rotational springs in series (a continuous Euler-Bernoulli beam of EI = k_n I 2R and
// length 8R would give 512/6 = 85.3 in place of 84) plus (N-1) shear springs k_s A in series (k_s A is not the
// beam's 12 E I/L^3; a beam has no such term). The bond's geometric nonlinearity (n turns with the chain, the normal
// spring picks up ~theta P) changes this by O(theta_tip^2) ~ 3e-10 relative at theta_tip = 1.6e-5 rad.
// The integrator: leapfrog with mass-proportional viscous damping (forces and torques -c m v, -c I w); the law
// integrates its springs with the same half-step velocities that move the positions, so the bond state is the
// closed form's function of the displacements. Stopped when every free sphere's unbalanced force is below
// 1e-12 P and its torque below 1e-12 P R; the deflection's residual error is then ~1e-12 relative (the tip
// compliance times the residual). Tolerance 1e-7: the geometric term with margin.
BOOST_AUTO_TEST_CASE(cantilever_chain_of_bonds) {
    constexpr int n = 5;
    const double density = 2650, load = 1e-3;  // P [N]
    const double mass = cf::sphere_mass(kR, density), inertia = 0.4 * mass * kR * kR;
    const auto p = Bond::make_bond(kR, kR, example());
    // closed form
    std::array<double, n> theta{}, y{};
    for (int j = 0; j + 1 < n; ++j) {
        theta[j + 1] = theta[j] + (2 * n - 3 - 2 * j) * kR * load / p.kn_inertia;
        y[j + 1] = y[j] + kR * (theta[j] + theta[j + 1]) + load / p.ks_area;
    }
    check_rel(y[n - 1], 84 * kR * kR * load / p.kn_inertia + 4 * load / p.ks_area, 1e-12,
              "closed form: the recursion equals 84 R^2 P/(k_n I) + 4 P/(k_s A)");

    // the time step: the stiffest mode is below 2 sqrt(2 (k_n I + k_s A R^2)/I_sphere) rad/s (a sphere's rotation
    // against both neighbours, coupled) ~ 6.5e4 rad/s; dt = 5e-6 s keeps w dt < 0.35. Damping c ~ 2 w_1 of the
    // first bending mode, w_1 ~ sqrt(k_tip/m_chain/4) (k_tip = P/y_tip).
    const double dt = 5e-6;
    const double w1 = std::sqrt(load / y[n - 1] / (0.25 * (n - 1) * mass));
    const double c = 2 * w1;
    std::vector<Vec3> x(n), v(n, Vec3::Zero()), w(n, Vec3::Zero());
    std::vector<double> angle(n, 0.0);
    for (int i = 0; i < n; ++i) x[i] = Vec3(2 * kR * i, 0, 0);
    std::vector<Bond::History> h(n - 1);
    for (int j = 0; j + 1 < n; ++j)
        Bond::form(h[j], Bond::pair_motion(x[j], v[j], w[j], kR, x[j + 1], v[j + 1], w[j + 1], kR, dt).k);
    std::vector<Vec3> f(n), t(n);
    const Vec3 tip_load(0, load, 0);
    double residual = 1;
    long step = 0;
    const long cap = 2000000;
    for (; step < cap; ++step) {
        // forces at x^n from the bond states, updated with the velocities v^{n-1/2} that moved x^{n-1} to x^n
        for (int i = 0; i < n; ++i) f[i] = t[i] = Vec3::Zero();
        f[n - 1] += tip_load;
        for (int j = 0; j + 1 < n; ++j) {
            const auto m = Bond::pair_motion(x[j], v[j], w[j], kR, x[j + 1], v[j + 1], w[j + 1], kR, dt);
            const BondForce b = Bond::force(p, h[j], m.k, m.twist_rate, m.spin_n);
            const Vec3 on1 = -b.normal * m.k.n + b.tangential;
            f[j] += on1;
            f[j + 1] -= on1;
            t[j] += (m.lever_1 * m.k.n).cross(b.tangential) + b.moment;
            t[j + 1] += (m.lever_2 * m.k.n).cross(b.tangential) - b.moment;
        }
        residual = 0;
        for (int i = 1; i < n; ++i) residual = std::max({residual, f[i].norm() / load, t[i].norm() / (load * kR)});
        if (residual < 1e-12) break;
        for (int i = 1; i < n; ++i) {
            v[i] = ((1 - 0.5 * c * dt) * v[i] + dt * f[i] / mass) / (1 + 0.5 * c * dt);
            w[i] = ((1 - 0.5 * c * dt) * w[i] + dt * t[i] / inertia) / (1 + 0.5 * c * dt);
            x[i] += dt * v[i];
            angle[i] += dt * w[i].z();
        }
    }
    BOOST_TEST_MESSAGE("cantilever: at rest after " << step << " steps (" << step * dt << " s), residual " << residual);
    BOOST_REQUIRE(residual < 1e-12);
    check_rel(x[n - 1].y(), y[n - 1], 1e-7, "cantilever of 5 bonded spheres: tip deflection [m]");
    check_rel(angle[n - 1], theta[n - 1], 1e-7, "cantilever: tip rotation 16 R P/(k_n I) [rad]");
    check_rel(x[2].y(), y[2], 1e-7, "cantilever: middle sphere's deflection [m]");
    // the clamp's bond carries the whole shear P and the moment L_0 P = 7 R P
    const Bond::Stress s0 = Bond::stress(p, h[0]);
    check_rel(h[0].shear_force.norm(), load, 1e-7, "cantilever: shear force in the clamp's bond = P [N]");
    check_rel(h[0].bending_moment.norm(), 7 * kR * load, 1e-7, "cantilever: bending moment in the clamp's bond = 7 R P [N m]");
    BOOST_TEST_MESSAGE("cantilever: clamp bond sigma_max " << s0.normal << " Pa, tau_max " << s0.shear << " Pa");
    const double beam = load * std::pow(2 * kR * (n - 1), 3) / (3 * kKn * 2 * kR * p.inertia);
    BOOST_TEST_MESSAGE("(for scale: an Euler-Bernoulli beam of E = k_n 2R, I, L = 8R would deflect " << beam << " m)");
}

BOOST_AUTO_TEST_CASE(a_bonded_pair_pulled_apart_breaks_at_its_strength) {
    const Body grain = soil_grain();
    InteractionSpec spec;
    spec.bond_formation_gap = 1e-5;  // the setup starts the pair 1e-4 R apart; the bond forms at the first step
    const ModelChoice model{law_id<HertzSpringDashpot>, law_id<CoulombLimit>, law_id<ParallelBond>, law_id<NoRolling>};
    const double m_eff = 0.5 * grain.mass(), k_n = 1.4e6 / (2 * grain.radius);
    const double k = k_n * M_PI * grain.radius * grain.radius, g_c = spec.bond_tensile_strength / k_n;
    const double v_c = std::sqrt(k * g_c * g_c / m_eff);
    BOOST_TEST_MESSAGE("bond spring " << k << " N/m, breaking stretch " << g_c << " m, escape speed " << v_c << " m/s");
    const TwoBodyResult slow = run_two_body(collision_setup(model, spec, grain, grain, -0.7 * v_c, 0, 0));
    BOOST_TEST(!slow.bond_broke);
    BOOST_TEST(slow.stuck);
    for (double x : {1.2, 2.0, 4.0}) {
        const TwoBodyResult r = run_two_body(collision_setup(model, spec, grain, grain, -x * v_c, 0, 0));
        BOOST_TEST(r.bond_broke);
        check_rel(-r.restitution, std::sqrt(1 - 1 / (x * x)), 1e-2,
                  "speed after the break / before at " + std::to_string(x) + " v_c");
        // the last tension before the break is short of sigma_c A by at most one step's stretch, k v dt
        check_abs(-r.min_normal_force, k * g_c, k * x * v_c * r.dt, "largest bond tension k g_c = sigma_c A [N]");
        BOOST_TEST(-r.min_normal_force <= k * g_c * (1 + 1e-12));
    }
}
