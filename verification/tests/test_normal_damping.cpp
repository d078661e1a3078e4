// Suite: dissipative normal laws, head-on sphere-wall and sphere-sphere impacts.
//   LSD default rule (contact while s > 0, tension allowed): damped oscillator, eps(zeta) and t_c = pi/w_d;
//   LSD clip rule (lsd_clip_tension): realised eps = requested, t_c from Schwager & Poeschel (2007);
//   HLS: Walton & Braun (1986) eps = sqrt(k1/k2), s0 = s_max (1 - k1/k2), t_c = (pi/2)(sqrt(m*/k1) + sqrt(m*/k2));
//   HSD: restitution-exact damping, eps independent of v over 0.01 .. 10 m/s.
//   Tolerances: 0.5 % (LSD, HLS), 1 % (HSD), as the issue states.
#define BOOST_TEST_MODULE normal_damping
#include "common.hpp"

#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {
const std::vector<double> kEps{0.2, 0.5, 0.8, 0.9};
constexpr double kStiffness = 2.0e3;  // [N/m], given directly (spec.stiffness)

std::string label(const char* what, double eps, double v = -1) {
    std::string s = std::string(what) + " eps = " + std::to_string(eps);
    if (v > 0) s += ", v = " + std::to_string(v);
    return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(lsd_default_rule_tension_allowed) {
    // Sphere (soil grain) on a rigid wall, k = 2 kN/m, v = 0.5 m/s. Contact lasts while s > 0.
    const Body b = soil_grain();
    for (double eps : kEps) {
        InteractionSpec spec;
        spec.restitution = eps;
        spec.stiffness = kStiffness;
        const auto r = run_two_body(collision_setup(choice(law_id<LinearSpringDashpot>), spec, b, std::nullopt, 0.5, 0, 0));
        const double zeta = cf::lsd_damping_ratio(eps);
        check_rel(cf::lsd_restitution(zeta), eps, 1e-12, label("closed form self-check eps(zeta(eps))", eps));
        check_rel(r.restitution, eps, 0.005, label("LSD default: restitution", eps));
        check_rel(r.contact_time, cf::lsd_contact_time(b.mass(), kStiffness, zeta), 0.005,
                  label("LSD default: t_c = pi/w_d", eps));
        check_rel(r.max_overlap, cf::lsd_max_overlap(b.mass(), kStiffness, zeta, 0.5), 0.005,
                  label("LSD default: s_max", eps));
        BOOST_TEST(r.min_normal_force < 0);  // the dashpot pulls at the end of contact
    }
}

BOOST_AUTO_TEST_CASE(lsd_clip_rule_no_tension) {
    const Body b = soil_grain();
    // Self-check of the closed form against the number quoted in analytic-checks.md: the unclipped zeta for
    // eps = 0.5 gives 0.550 once clipped.
    check_abs(cf::lsd_clipped_restitution(cf::lsd_damping_ratio(0.5)), 0.550, 0.0005,
              "clipped restitution at the unclipped zeta(0.5)");
    for (double eps : kEps) {
        InteractionSpec spec;
        spec.restitution = eps;
        spec.stiffness = kStiffness;
        spec.lsd_clip_tension = true;
        const auto r = run_two_body(collision_setup(choice(law_id<LinearSpringDashpot>), spec, b, std::nullopt, 0.5, 0, 0));
        const double zeta = cf::lsd_clipped_damping_ratio(eps);
        check_rel(r.restitution, eps, 0.005, label("LSD clip: restitution = requested", eps));
        check_rel(r.contact_time, cf::lsd_clipped_contact_time(b.mass(), kStiffness, zeta), 0.005,
                  label("LSD clip: t_c (Schwager & Poeschel)", eps));
        BOOST_TEST(r.min_normal_force >= 0);
    }
}

BOOST_AUTO_TEST_CASE(hls_walton_braun_speed_independent) {
    // Two soil grains, k1 = 2 kN/m, k2 = k1/eps^2, three speeds.
    const Body b = soil_grain();
    const double m = cf::harmonic(b.mass(), b.mass());
    for (double eps : kEps) {
        for (double v : {0.05, 0.5, 2.0}) {
            InteractionSpec spec;
            spec.restitution = eps;
            spec.stiffness = kStiffness;
            const double k2 = kStiffness / (eps * eps);
            // The driver reports s0 at the first step after the force vanished, late by <= one step
            // (v dt); 20000 steps per contact keep that below 0.1 % of s0 even for eps = 0.9.
            auto setup = collision_setup(choice(law_id<HystereticLinearSpring>), spec, b, b, v, 0, 0);
            setup.steps_per_contact = 20000;
            const auto r = run_two_body(setup);
            check_rel(r.restitution, cf::hls_restitution(kStiffness, k2), 0.005, label("HLS: eps = sqrt(k1/k2)", eps, v));
            check_rel(r.max_overlap, cf::hls_max_overlap(m, kStiffness, v), 0.005, label("HLS: s_max", eps, v));
            check_rel(r.residual_overlap, cf::hls_residual_overlap(m, kStiffness, k2, v), 0.005,
                      label("HLS: residual overlap s0", eps, v));
            check_rel(r.contact_time, cf::hls_contact_time(m, kStiffness, k2), 0.005, label("HLS: t_c", eps, v));
        }
    }
}

BOOST_AUTO_TEST_CASE(hsd_restitution_exact_over_speeds) {
    // Glass sphere on a rigid wall, eps in {0.2, 0.5, 0.8, 0.9}, v = 0.01 .. 10 m/s.
    const Body g = glass();
    for (double eps : kEps) {
        for (double v : {0.01, 0.1, 1.0, 10.0}) {
            InteractionSpec spec;
            spec.restitution = eps;
            const auto r = run_two_body(collision_setup(choice(law_id<HertzSpringDashpot>), spec, g, std::nullopt, v, 0, 0));
            check_rel(r.restitution, eps, 0.01, label("HSD: restitution = requested", eps, v));
            BOOST_TEST(r.min_normal_force >= 0);
        }
    }
}
