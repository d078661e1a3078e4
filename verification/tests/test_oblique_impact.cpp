// Suite: oblique impact of a sphere on a flat wall, every tangential law (linear spring Coulomb limit,
// Coulomb limit, Mindlin-Deresiewicz) with HSD, and the linear and Coulomb laws also with LSD (clip rule,
// so the friction cap never sees a tensile load) and HLS.
//   Scenario: Chung & Ooi (2011) test 4: aluminium-oxide sphere R = 2.5 mm (E = 380 GPa, nu = 0.23,
//   rho = 4000 kg/m^3) on an aluminium-alloy wall (E = 70 GPa, nu = 0.33), |V| = 3.9 m/s, mu_s = mu_d = 0.092.
//   Model 1 (gross sliding, v_t/v_n >= (7/2) mu (1 + eps), eps = 0.98): e_t = 1 - mu (1+eps)/tan(theta),
//   R w' = (5/2) mu (1+eps) v_n; tolerance 1 %.
//   Model 2 (eps = 1, theta = 5 .. 85 deg): kinetic energy after <= before; tolerance 1e-6 E (integration noise).
#define BOOST_TEST_MODULE oblique_impact
#include "common.hpp"

#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

constexpr double kMu = 0.092, kSpeed = 3.9;
const Body kSphere = sphere(2.5e-3, 380e9, 0.23, 4000);
const Material kWall{70e9, 0.33, 2700};

struct Law {
    NormalId normal;
    TangentialId tangential;
};
const std::vector<Law> kLaws{{law_id<HertzSpringDashpot>, law_id<LinearSpringCoulomb>},  {law_id<HertzSpringDashpot>, law_id<CoulombLimit>},
                             {law_id<HertzSpringDashpot>, law_id<MindlinDeresiewicz>}, {law_id<LinearSpringDashpot>, law_id<LinearSpringCoulomb>},
                             {law_id<LinearSpringDashpot>, law_id<CoulombLimit>}, {law_id<HystereticLinearSpring>, law_id<LinearSpringCoulomb>},
                             {law_id<HystereticLinearSpring>, law_id<CoulombLimit>}};

TwoBodyResult impact(const Law& law, double eps, double theta_deg, double mu = kMu) {
    InteractionSpec spec;
    spec.restitution = eps;
    spec.friction_static = spec.friction_dynamic = mu;
    spec.lsd_clip_tension = true;
    const double th = theta_deg * cf::pi / 180;
    auto setup = collision_setup(choice(law.normal, law.tangential), spec, kSphere, std::nullopt, kSpeed * std::cos(th),
                                 kSpeed * std::sin(th), 0);
    setup.wall = kWall;
    return run_two_body(setup);
}

std::string name(const Law& law, double theta) {
    return to_string(ModelChoice{law.normal, law.tangential, law_id<NoCohesion>, law_id<NoRolling>}) + " at " +
           std::to_string(static_cast<int>(theta)) + " deg";
}

}  // namespace

BOOST_AUTO_TEST_CASE(gross_sliding_tangential_restitution_and_spin) {
    const double eps = 0.98;
    const double threshold = std::atan(cf::gross_sliding_ratio(kMu, eps)) * 180 / cf::pi;
    BOOST_TEST_MESSAGE("gross sliding above " << threshold << " deg");
    BOOST_TEST(std::abs(threshold - 32.5) < 0.1);  // the value quoted for test 4
    for (const Law& law : kLaws) {
        for (double theta : {40.0, 50.0, 60.0, 70.0, 80.0}) {
            BOOST_REQUIRE(theta > threshold);
            const auto r = impact(law, eps, theta);
            const double th = theta * cf::pi / 180, vn = kSpeed * std::cos(th);
            check_rel(r.restitution, eps, 0.01, name(law, theta) + ": normal restitution");
            check_rel(r.tangential_restitution, cf::oblique_tangential_restitution(kMu, eps, th), 0.01,
                      name(law, theta) + ": e_t = 1 - mu(1+eps)/tan(theta)");
            check_rel(r.rebound_spin * kSphere.radius, cf::oblique_rebound_surface_speed(kMu, eps, vn), 0.01,
                      name(law, theta) + ": R w' = (5/2) mu (1+eps) v_n");
        }
    }
}

BOOST_AUTO_TEST_CASE(elastic_oblique_impact_gains_no_energy) {
    // test 4's mu = 0.092, and a rough mu = 0.5 that keeps most angles in partial slip (tangential compliance)
    for (const double mu : {kMu, 0.5}) {
        for (const Law& law : kLaws) {
            double worst = -1;
            int worst_theta = 0;
            for (int theta = 5; theta <= 85; theta += 5) {
                const auto r = impact(law, 1.0, theta, mu);
                const double gain = (r.energy_after - r.energy_before) / r.energy_before;
                if (gain > worst) worst = gain, worst_theta = theta;
                BOOST_CHECK_MESSAGE(gain <= 1e-6, name(law, theta) << ", mu = " << mu << ": kinetic energy grew by " << gain
                                                                   << " of E0");
            }
            BOOST_TEST_MESSAGE(name(law, worst_theta) << ", mu = " << mu
                                                      << ": largest relative energy change (E'-E)/E over 5..85 deg = "
                                                      << worst << " (tol +1e-6)");
        }
    }
}
