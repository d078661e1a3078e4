// Suite: added cohesion (liquid bridge, added JKR). Two 5 mm soil grains (E = 1.4 MPa, rho = 2650), water
// (gamma = 0.072 N/m), V = 1e-9 m^3 (s_c = 1 mm at theta = 0).
//   bridge force:   F = 2 pi R gamma cos(theta) / (1 + 2.1 S+ + 10 S+^2), S+ = (D/2) sqrt(R/V), R = 2 R*
//                   (Willett et al. 2000), F0 in contact, nothing before first touch or beyond s_c (1e-12 rel.);
//   rupture:        s_c = (1 + theta/2) V^(1/3) (Lian et al. 1993), located within one step h = 1e-4 s_c;
//   impact:         elastic HSD, no friction: rebound sqrt(v^2 - 2W/m*), W the closed-form rupture work (0.5 %);
//                   below the capture speed sqrt(2W/m*) the grains stay bound (never beyond s_c in 0.5 s);
//   not a contact:  across a bridged gap the tangential spring ends; in contact the Coulomb cap is mu (F_n + F0);
//   added JKR:      on HSD the pull-off is 1.5 pi w R* (1 %); HSD-linear-linear (k_a = 0, delta_a = 0) + added
//                   JKR reproduces HSD-linear-JKR bit for bit; refused with LSD/HLS (naming the rule) and on JKR;
//   added bond:     LSD-coulomb-none + an added constant attraction (f_b, delta_b) reproduces LSD-coulomb-constant
//                   (f_c = f_b, delta_a = delta_b) bit for bit along an approach-contact-separation path, and the
//                   work to pull the grains apart from contact is F delta_b = f_b g m delta_b (closed form, 0.1 %).
#define BOOST_TEST_MODULE liquid_bridge
#include "common.hpp"

#include <algorithm>
#include <type_traits>
#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

using namespace grain_pair;
const PairGeometry kWallGeom = sphere_wall(kGrain.radius, kMass);
const PairMaterial kWallMix = mix(kGrain.material, Material{kInfinity, 0.25, 1.0});

constexpr double kGamma = 0.072;  // water [N/m]
constexpr double kVolume = 1e-9;  // [m^3]
const double kRadius = cf::bridge_radius(kGrain.radius, kGrain.radius);  // Willett's R = 2 R* = 2.5 mm
const double kMassEff = cf::harmonic(cf::sphere_mass(kGrain.radius, 2650), cf::sphere_mass(kGrain.radius, 2650));

InteractionSpec bridge_spec(double theta = 0) {
    InteractionSpec s;
    s.restitution = 1.0;
    s.friction_static = 0;
    s.friction_dynamic = 0;
    s.bridge_surface_tension = kGamma;
    s.bridge_contact_angle = theta;
    s.bridge_volume = kVolume;
    return s;
}

Kinematics at(double s, double dt = 1e-6, Vec3 v_t = Vec3::Zero(), double s_dot = 0) {
    Kinematics k;
    k.s = s;
    k.s_dot = s_dot;
    k.n = Vec3::UnitX();
    k.v_t = v_t;
    k.dt = dt;
    return k;
}

}  // namespace

BOOST_AUTO_TEST_CASE(bridge_force_follows_willett) {
    // worked number of the header: F0 = 2 pi (2.5e-3 m) 0.072 N/m = 1.13 mN
    check_rel(cf::bridge_contact_force(kRadius, kGamma, 0), 1.131e-3, 1e-3, "F0 of two 5 mm grains in water (1.13 mN)");
    for (const double theta : {0.0, 0.4}) {
        const auto p = LiquidBridge::make(kMix, kGeom, bridge_spec(theta));
        const double sc = cf::bridge_rupture_distance(theta, kVolume);
        const double f0 = cf::bridge_contact_force(kRadius, kGamma, theta);
        check_rel(LiquidBridge::range(p), sc, 1e-12, "bridge range = s_c at theta = " + std::to_string(theta));
        LiquidBridge::History h;
        // approach from a gap: nothing until the surfaces touch
        for (double x : {1.5, 0.9, 0.5, 0.1, 1e-3}) {
            const auto c = LiquidBridge::force(p, h, at(-x * sc));
            BOOST_TEST(c.force == 0);
            BOOST_TEST(!h.bridged);
        }
        // in contact: F0, attractive, pull-off F0, not a solid contact
        for (double s : {0.0, 1e-6, 1e-4}) {
            const auto c = LiquidBridge::force(p, h, at(s));
            check_rel(-c.force, f0, 1e-12, "bridge in contact at s = " + std::to_string(s) + " m: F0");
            BOOST_TEST(c.pull_off == -c.force);
            BOOST_TEST(!c.contact);
        }
        // retreat: Willett's curve up to s_c, then nothing
        for (double x : {1e-3, 0.01, 0.1, 0.3, 0.6, 0.9, 0.999}) {
            const double gap = x * sc;
            const auto c = LiquidBridge::force(p, h, at(-gap));
            check_rel(-c.force, cf::willett_force(kRadius, kGamma, theta, kVolume, gap), 1e-12,
                      "Willett F at D/s_c = " + std::to_string(x) + ", theta = " + std::to_string(theta));
            BOOST_TEST(c.pull_off == -c.force);
        }
        BOOST_TEST(LiquidBridge::force(p, h, at(-1.001 * sc)).force == 0);
        BOOST_TEST(!h.bridged);
        // ruptured: coming back from the gap feels nothing again until contact
        for (double x : {0.9, 0.3, 1e-3}) BOOST_TEST(LiquidBridge::force(p, h, at(-x * sc)).force == 0);
    }
    // a wall: R = 2 R1 (the harmonic mean's limit), F0 = 4 pi R1 gamma
    {
        const auto p = LiquidBridge::make(kWallMix, kWallGeom, bridge_spec());
        const double r_wall = cf::bridge_radius(kGrain.radius, INFINITY);
        LiquidBridge::History h;
        check_rel(-LiquidBridge::force(p, h, at(0)).force, 4 * cf::pi * kGrain.radius * kGamma, 1e-12, "sphere-wall F0 = 4 pi R1 gamma");
        check_rel(-LiquidBridge::force(p, h, at(-0.3e-3)).force, cf::willett_force(r_wall, kGamma, 0, kVolume, 0.3e-3), 1e-12,
                  "sphere-wall Willett F at D = 0.3 mm");
    }
    // off unless gamma > 0 and V > 0
    for (const auto& [gamma, volume] : {std::pair{0.0, kVolume}, std::pair{kGamma, 0.0}}) {
        InteractionSpec s = bridge_spec();
        s.bridge_surface_tension = gamma;
        s.bridge_volume = volume;
        const auto p = LiquidBridge::make(kMix, kGeom, s);
        LiquidBridge::History h;
        BOOST_TEST(!p.on);
        BOOST_TEST(LiquidBridge::range(p) == 0);
        BOOST_TEST(LiquidBridge::force(p, h, at(1e-5)).force == 0);
    }
}

BOOST_AUTO_TEST_CASE(bridge_ruptures_at_lian_distance) {
    struct Case {
        double theta;
        bool wall;
    };
    for (const Case& k : {Case{0.0, false}, Case{0.6, false}, Case{0.3, true}}) {
        const auto p = k.wall ? LiquidBridge::make(kWallMix, kWallGeom, bridge_spec(k.theta))
                              : LiquidBridge::make(kMix, kGeom, bridge_spec(k.theta));
        const double sc = cf::bridge_rupture_distance(k.theta, kVolume), h = 1e-4 * sc;
        LiquidBridge::History hist;
        LiquidBridge::force(p, hist, at(1e-6));  // touch
        double last_force_gap = -1, first_zero_gap = -1;
        for (long i = 0; i < 20000; ++i) {
            const double gap = i * h;
            const double f = -LiquidBridge::force(p, hist, at(-gap)).force;
            if (f > 0) last_force_gap = gap;
            else {
                first_zero_gap = gap;
                break;
            }
        }
        const std::string what = std::string(k.wall ? "sphere-wall" : "sphere-sphere") + ", theta = " + std::to_string(k.theta);
        BOOST_TEST_MESSAGE(what << ": last force at D = " << last_force_gap << " m, first zero at D = " << first_zero_gap
                                << " m, s_c = " << sc << " m, h = " << h << " m");
        BOOST_TEST(last_force_gap >= sc - h);
        BOOST_TEST(first_zero_gap > 0);
        BOOST_TEST(first_zero_gap <= sc + h);
        check_rel(last_force_gap, sc, 1.01e-4, "rupture distance (1 + theta/2) V^(1/3), " + what);
    }
}

BOOST_AUTO_TEST_CASE(elastic_impact_loses_the_rupture_work) {
    const ModelChoice model = choice(law_id<HertzSpringDashpot>);
    const double w = cf::liquid_bridge_work(kRadius, kGamma, 0, kVolume);
    const double v_cap = cf::bridge_capture_speed(w, kMassEff);
    BOOST_TEST_MESSAGE("rupture work W = " << w << " J, capture speed " << v_cap << " m/s");
    // the closed form against a fine quadrature of Willett's curve (checks the algebra of the antiderivative)
    {
        const double sc = cf::bridge_rupture_distance(0, kVolume);
        const int n = 200000;
        double q = 0;
        for (int i = 0; i < n; ++i) q += cf::willett_force(kRadius, kGamma, 0, kVolume, (i + 0.5) * sc / n) * sc / n;
        check_rel(w, q, 1e-8, "rupture work: closed form vs midpoint quadrature");
    }
    for (double x : {1.5, 3.0, 6.0}) {
        const double v = x * v_cap;
        const auto r = run_two_body(collision_setup(model, bridge_spec(), kGrain, kGrain, v, 0, 0));
        BOOST_TEST(!r.stuck);
        check_rel(r.restitution * v, cf::bridge_rebound_speed(v, w, kMassEff), 0.005,
                  "bridge impact rebound speed at " + std::to_string(x) + " v_cap vs sqrt(v^2 - 2W/m*)");
    }
    // a grain on a wall: m* = m, R = 2 R1
    {
        const double w_wall = cf::liquid_bridge_work(cf::bridge_radius(kGrain.radius, INFINITY), kGamma, 0, kVolume);
        const double m = cf::sphere_mass(kGrain.radius, 2650), v = 3 * cf::bridge_capture_speed(w_wall, m);
        const auto r = run_two_body(collision_setup(model, bridge_spec(), kGrain, std::nullopt, v, 0, 0));
        BOOST_TEST(!r.stuck);
        check_rel(r.restitution * v, cf::bridge_rebound_speed(v, w_wall, m), 0.005,
                  "bridge impact on a wall at 3 v_cap vs sqrt(v^2 - 2W/m)");
    }
    // below the capture speed: bound, never beyond s_c
    for (double x : {0.7, 0.95}) {
        TwoBodySetup s = collision_setup(model, bridge_spec(), kGrain, kGrain, x * v_cap, 0, 0);
        s.max_duration = 0.5;
        s.record_every = 20;
        const auto r = run_two_body(s);
        double widest = 0;
        for (const Sample& q : r.series) widest = std::max(widest, -q.overlap);
        BOOST_TEST_MESSAGE(x << " v_cap: stuck = " << r.stuck << ", widest gap " << widest << " m in " << r.steps * r.dt
                              << " s (" << r.steps << " steps)");
        BOOST_TEST(r.stuck);
        BOOST_TEST(widest < cf::bridge_rupture_distance(0, kVolume));
        BOOST_TEST(widest > 0.1 * cf::bridge_rupture_distance(0, kVolume));  // it did swing out, and came back
    }
}

BOOST_AUTO_TEST_CASE(bridge_is_not_a_solid_contact) {
    using Model = Combination<HertzSpringDashpot, LinearSpringCoulomb, NoCohesion, NoRolling>;
    InteractionSpec spec = bridge_spec();
    spec.friction_static = spec.friction_dynamic = 0.3;
    const auto p = Model::make(kMix, kGeom, spec);
    Model::History h{};
    const double f0 = cf::bridge_contact_force(kRadius, kGamma, 0);
    const double e_eff = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35), r_eff = kGrain.radius / 2;
    // in contact, sliding: |F_t| = mu (F_n + F0) = mu (F_total + 2 F0)
    const double s = 2e-5;
    const auto c = Model::force(p, h, at(s, 1e-6, Vec3(0, 10.0, 0)));
    BOOST_TEST(c.touching);
    check_rel(c.normal, cf::hertz_force(e_eff, r_eff, s) - f0, 1e-12, "HSD + bridge in contact: K s^1.5 - F0");
    check_rel(c.tangential.norm(), 0.3 * (cf::hertz_force(e_eff, r_eff, s) + f0), 1e-12,
              "Coulomb cap with a bridge: mu (F_n + F0)");
    // across a bridged gap: a force, no contact, the tangential spring is gone
    const double gap = 0.4e-3;
    const auto g = Model::force(p, h, at(-gap, 1e-6, Vec3(0, 10.0, 0)));
    BOOST_TEST(!g.touching);
    BOOST_TEST(g.active);
    check_rel(-g.normal, cf::willett_force(kRadius, kGamma, 0, kVolume, gap), 1e-12, "bridged gap: Willett force");
    BOOST_TEST(g.tangential.norm() == 0);
    BOOST_TEST(h.tangential.force.norm() == 0);
    BOOST_TEST(h.added.bridge.bridged);
    // back in contact with a slow tangential motion: the spring starts afresh (K_t v_t dt)
    const auto b = Model::force(p, h, at(s, 1e-6, Vec3(0, 1e-4, 0)));
    const double kt = 2 * e_eff * std::sqrt(r_eff * s);  // r_K = 1 times HSD's tangent stiffness 2 E* a
    check_rel(b.tangential.norm(), kt * 1e-4 * 1e-6, 1e-9, "tangential spring restarts after a bridged gap");
    // no bridge: range and forces of the plain combination
    const auto plain = Model::make(kMix, kGeom, InteractionSpec{});
    BOOST_TEST(!plain.added.on);
    BOOST_TEST(Model::range(plain) == 0);
}

namespace {
constexpr double kWork = 0.05;  // work of adhesion w [J/m^2]
}

BOOST_AUTO_TEST_CASE(added_jkr_on_hsd) {
    const double e_cf = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35), r_cf = kGrain.radius / 2;
    const double fc = cf::jkr_pull_off(kWork, r_cf), sf = cf::jkr_separation_overlap(kWork, r_cf, e_cf);
    {
        using Model = Combination<HertzSpringDashpot, NoFriction, NoCohesion, NoRolling>;
        InteractionSpec spec;
        spec.restitution = 1.0;
        spec.added_work_of_adhesion = kWork;
        const auto p = Model::make(kMix, kGeom, spec);
        check_rel(Model::range(p), -sf, 1e-12, "added JKR: range = -s_f");
        Model::History h{};
        const double ds = -sf * 1e-4;
        double s = 0.5 * sf;
        BOOST_TEST(Model::force(p, h, at(s)).normal == 0);  // nothing before touching
        for (s = 0; s < -3 * sf; s += ds) Model::force(p, h, at(s));
        double most_tensile = 0, break_overlap = 0;
        for (; s > 3 * sf; s -= ds) {
            const auto c = Model::force(p, h, at(s));
            if (!c.touching) {
                break_overlap = s;
                break;
            }
            most_tensile = std::min(most_tensile, c.normal);
        }
        check_rel(-most_tensile, fc, 0.01, "HSD + added JKR: pull-off vs 1.5 pi w R*");
        check_rel(break_overlap, sf, 0.01, "HSD + added JKR: separation overlap s_f");
    }
    {
        // HSD-linear-linear with k_a = 0, delta_a = 0 adds nothing of its own: + added JKR = HSD-linear-JKR without
        // damping (eps = 1), to rounding (the slot evaluates F_JKR, the added JKR K s^1.5 + (F_JKR - K s^1.5)).
        // With damping they differ by design: the added JKR lays JKR's excess on HSD's clipped dashpot, the
        // slot has its own unclipped one that also damps the neck (jkr.hpp). The tangential forces differ too: the
        // slot hands the tangential law JKR's stiffness 2 E* a, the added JKR HSD's 2 E* sqrt(R* s).
        using Added = Combination<HertzSpringDashpot, LinearSpringCoulomb, LinearCohesion, NoRolling>;
        using Jkr = Combination<HertzSpringDashpot, LinearSpringCoulomb, JohnsonKendallRoberts, NoRolling>;
        InteractionSpec a, j;
        a.restitution = j.restitution = 1.0;
        a.stiffness_fraction = 0;
        a.adhesive_distance = 0;
        a.added_work_of_adhesion = kWork;
        j.work_of_adhesion = kWork;
        const auto pa = Added::make(kMix, kGeom, a);
        const auto pj = Jkr::make(kMix, kGeom, j);
        BOOST_TEST(Added::range(pa) == Jkr::range(pj));
        Added::History ha{};
        Jkr::History hj{};
        std::vector<double> path;
        for (double x = -0.5; x < 3; x += 0.01) path.push_back(-x * sf);  // s/|s_f|: from a gap into contact,
        for (double x = 3; x > -1.5; x -= 0.01) path.push_back(-x * sf);  // out through the neck to a break
        long compared = 0, differ = 0;
        double prev = path.front();
        for (double s : path) {
            const Kinematics k = at(s, 1e-6, Vec3(0, 2e-3, 0), (s - prev) / 1e-6);
            prev = s;
            const auto fa = Added::force(pa, ha, k);
            const auto fj = Jkr::force(pj, hj, k);
            ++compared;
            if (!(std::abs(fa.normal - fj.normal) <= 1e-12 * fc && fa.touching == fj.touching && fa.active == fj.active))
                ++differ;
        }
        BOOST_TEST_MESSAGE("HSD-linear-linear + added JKR vs HSD-linear-JKR: " << differ << " of " << compared
                                                                               << " steps differ");
        BOOST_TEST(differ == 0);
    }
}

BOOST_AUTO_TEST_CASE(added_bond_is_constant_cohesion) {
    using Added = Combination<LinearSpringDashpot, CoulombLimit, NoCohesion, NoRolling>;
    using Constant = Combination<LinearSpringDashpot, CoulombLimit, ConstantCohesion, NoRolling>;
    const double fb = 3.0, db = 2.5e-4;
    InteractionSpec a, c;
    a.added_force_fraction = c.force_fraction = fb;
    a.added_adhesive_distance = c.adhesive_distance = db;
    const auto pa = Added::make(kMix, kGeom, a);
    const auto pc = Constant::make(kMix, kGeom, c);
    BOOST_TEST(Added::range(pa) == Constant::range(pc));
    Added::History ha{};
    Constant::History hc{};
    long differ = 0, compared = 0;
    double work = 0, prev = 2e-5;
    for (double s = -4e-4; s < 2e-5; s += 1e-7) {  // approach, then back out to beyond delta_b
        const Kinematics k = at(s, 1e-6, Vec3(0, 1e-3, 0), 0.1);
        const auto fa = Added::force(pa, ha, k), fc = Constant::force(pc, hc, k);
        differ += !(fa.normal == fc.normal && fa.tangential == fc.tangential && fa.active == fc.active);
        ++compared;
    }
    for (double s = 2e-5; s > -4e-4; s -= 1e-8) {
        const Kinematics k = at(s, 1e-6, Vec3(0, 1e-3, 0), -0.1);
        const auto fa = Added::force(pa, ha, k), fc = Constant::force(pc, hc, k);
        differ += !(fa.normal == fc.normal && fa.tangential == fc.tangential && fa.active == fc.active);
        ++compared;
        if (s < 0) work += -std::min(0.0, fa.normal) * (prev - s);  // pull against the attraction across the gap
        prev = s;
    }
    BOOST_TEST_MESSAGE("LSD-coulomb-none + added bond vs LSD-coulomb-constant: " << differ << " of " << compared << " differ");
    BOOST_TEST(differ == 0);
    const double closed = fb * 9.81 * kMass * db;  // a step of height f_b g m and width delta_b
    check_rel(work, closed, 1e-3, "work to separate the bond from contact: f_b g m delta_b");
}

BOOST_AUTO_TEST_CASE(added_jkr_refused_without_hertz_or_on_jkr) {
    InteractionSpec spec;
    spec.added_work_of_adhesion = kWork;
    auto message = [&](auto model_tag) -> std::string {
        using Model = typename decltype(model_tag)::type;
        try {
            Model::make(kMix, kGeom, spec);
        } catch (const InvalidParameter& e) {
            BOOST_TEST_MESSAGE("refused: " << e.what());
            return e.what();
        }
        return "";
    };
    using Lsd = Combination<LinearSpringDashpot, LinearSpringCoulomb, LinearCohesion, NoRolling>;
    using Hls = Combination<HystereticLinearSpring, CoulombLimit, ConstantCohesion, NoRolling>;
    using Jkr = Combination<HertzSpringDashpot, MindlinDeresiewicz, JohnsonKendallRoberts, NoRolling>;
    for (const std::string& m : {message(std::type_identity<Lsd>{}), message(std::type_identity<Hls>{})}) {
        BOOST_TEST(m.find("added_work_of_adhesion") != std::string::npos);
        BOOST_TEST(m.find(normal_rule_text(AddedCohesion::jkr_info)) != std::string::npos);
    }
    // the rule quoted is the registry's own
    BOOST_TEST(broken_rule(choice(law_id<LinearSpringDashpot>, law_id<NoFriction>, law_id<JohnsonKendallRoberts>)).value_or("") ==
               std::string(normal_rule_text(JohnsonKendallRoberts::info)));
    const std::string on_jkr = message(std::type_identity<Jkr>{});
    BOOST_TEST(on_jkr.find("already replaces the elastic force") != std::string::npos);
    BOOST_TEST(on_jkr.find("raise work_of_adhesion") != std::string::npos);
    // through the two-body driver too, and the parameter ranges
    BOOST_CHECK_THROW(run_two_body(collision_setup(choice(law_id<LinearSpringDashpot>), spec, kGrain, kGrain, 0.2, 0, 0)),
                      InvalidParameter);
    auto refused = [](const InteractionSpec& s, const std::string& field) {
        try {
            run_two_body(collision_setup(choice(law_id<HertzSpringDashpot>), s, kGrain, kGrain, 0.2, 0, 0));
        } catch (const InvalidParameter& e) {
            BOOST_TEST_MESSAGE("refused: " << e.what());
            return std::string(e.what()).find(field) != std::string::npos;
        }
        return false;
    };
    InteractionSpec bad = bridge_spec();
    bad.bridge_contact_angle = 1.6;
    BOOST_TEST(refused(bad, "contact.bridge_contact_angle"));
    bad = bridge_spec();
    bad.bridge_volume = 1.1 * 4.0 / 3.0 * cf::pi * std::pow(kGrain.radius, 3);  // more liquid than a grain
    BOOST_TEST(refused(bad, "contact.bridge_volume"));
    bad = bridge_spec();
    bad.bridge_surface_tension = -1;
    BOOST_TEST(refused(bad, "contact.bridge_surface_tension"));
    bad = InteractionSpec{};
    bad.added_work_of_adhesion = -1;
    BOOST_TEST(refused(bad, "contact.added_work_of_adhesion"));
}
