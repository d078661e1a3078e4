// Suite: Hertz elastic impact (HSD with eps = 1).
//   Model: Hertz (1882) closed forms for s_max, F_max, t_c (analytic-checks.md); Chung & Ooi (2011) test 1.
//   Tolerances: 1 % against the closed forms and the published values; the exponent of t_c(v) within
//   0.2 % of -1/5 over 0.01 .. 10 m/s.
#define BOOST_TEST_MODULE hertz_elastic
#include "common.hpp"

#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

InteractionSpec elastic() {
    InteractionSpec s;
    s.restitution = 1.0;
    return s;
}

struct Expected {
    double m, r, e;
};

Expected pair_of(const Body& a, const std::optional<Body>& b) {
    if (b)
        return {cf::harmonic(a.mass(), b->mass()), cf::harmonic(a.radius, b->radius),
                cf::effective_modulus(a.material.young, a.material.poisson, b->material.young, b->material.poisson)};
    return {a.mass(), a.radius, cf::effective_modulus(a.material.young, a.material.poisson, INFINITY, 0)};
}

}  // namespace

BOOST_AUTO_TEST_CASE(chung_ooi_test1_glass_spheres) {
    // Two glass spheres at +-10 m/s: the driver moves body 1 at 20 m/s against body 2 at rest (same relative motion).
    const Body g = glass();
    const auto setup = collision_setup(choice(law_id<HertzSpringDashpot>), elastic(), g, g, 20.0, 0, 0);
    const auto r = run_two_body(setup);
    const Expected p = pair_of(g, g);
    const double v = 20.0;
    check_rel(r.max_overlap, cf::hertz_max_overlap(p.m, p.r, p.e, v), 0.01, "s_max vs Hertz");
    check_rel(r.max_normal_force, cf::hertz_max_force(p.m, p.r, p.e, v), 0.01, "F_max vs Hertz");
    check_rel(r.contact_time, cf::hertz_contact_time(p.m, p.r, p.e, v), 0.01, "t_c vs Hertz");
    check_rel(r.contact_time, cf::hertz_contact_time_from_overlap(cf::hertz_max_overlap(p.m, p.r, p.e, v), v), 0.01,
              "t_c vs 2.943275 s_max/v");
    check_rel(r.max_overlap, cf::chung_ooi_1_max_overlap, 0.01, "s_max vs Chung & Ooi 274 um");
    check_rel(r.max_normal_force, cf::chung_ooi_1_max_force, 0.01, "F_max vs Chung & Ooi 10.70 kN");
    check_rel(r.contact_time, cf::chung_ooi_1_contact_time, 0.01, "t_c vs Chung & Ooi 40.3 us");
    check_rel(r.restitution, 1.0, 1e-3, "elastic: rebound speed = approach speed");
    BOOST_TEST(!r.stuck);
}

BOOST_AUTO_TEST_CASE(contact_time_scales_as_v_to_minus_one_fifth) {
    // Sphere-sphere and sphere-wall, v = 0.01 .. 10 m/s: each t_c within 1 % of 2.868266 (m*^2/(R* E*^2 v))^(1/5),
    // and the log-log slope between the ends within 0.2 % of -1/5.
    const Body g = glass();
    const std::vector<double> speeds{0.01, 0.1, 1.0, 10.0};
    for (const bool wall : {false, true}) {
        const std::optional<Body> other = wall ? std::nullopt : std::optional<Body>(g);
        const Expected p = pair_of(g, other);
        std::vector<double> tc;
        for (double v : speeds) {
            const auto r = run_two_body(collision_setup(choice(law_id<HertzSpringDashpot>), elastic(), g, other, v, 0, 0));
            check_rel(r.contact_time, cf::hertz_contact_time(p.m, p.r, p.e, v), 0.01,
                      std::string(wall ? "sphere-wall" : "sphere-sphere") + " t_c at v = " + std::to_string(v));
            check_rel(r.max_overlap, cf::hertz_max_overlap(p.m, p.r, p.e, v), 0.01,
                      std::string(wall ? "sphere-wall" : "sphere-sphere") + " s_max at v = " + std::to_string(v));
            tc.push_back(r.contact_time);
        }
        for (std::size_t i = 1; i < speeds.size(); ++i) {
            const double slope = std::log(tc[i] / tc[i - 1]) / std::log(speeds[i] / speeds[i - 1]);
            check_rel(slope, -0.2, 0.002, std::string(wall ? "sphere-wall" : "sphere-sphere") + " d ln t_c / d ln v, decade " +
                                             std::to_string(i));
        }
        const double slope = std::log(tc.back() / tc.front()) / std::log(speeds.back() / speeds.front());
        check_rel(slope, -0.2, 0.002, std::string(wall ? "sphere-wall" : "sphere-sphere") + " slope over three decades");
    }
}
