// Suite: EEPA and the hysteretic spring with adhesion (contact_laws/cohesion/elasto_plastic_adhesion.hpp).
// References: the closed-form cases of ../shared/reference/table1-extras.md sections 1.5 and 3.4, computed for
// this project from Thakur et al. 2014 (EEPA) and Luding 2008 (linear), quoted to 6 digits there:
//   EEPA-NL  E* = 1e7 Pa, R* = 2.5e-3 m, n = X = 3/2, lambda_p = 1/2, f0 = 0: k1 = (4/3) E* sqrt(R*); a cycle
//            0 -> 1e-4 m -> 0 with (a) kadh = 0.2 k1, (b) kadh from w = 1 J/m^2 with a = sqrt(R* dp);
//   EEPA-L   k1 = 1e4 N/m, k2 = 5e4, kc = 1e4, 0 -> 1e-3 m -> 0;
//   HSCM-1   R = 5 mm spheres, K1 = 1.25e4 N/m, e = 0.5, rho = 2600, head-on at 1 m/s (two-body driver).
// Quasi-static cycles drive the law directly (a prescribed overlap, 2e5 steps a leg; works are trapezoidal
// sums, O(h^2) on smooth legs, so rel. 1e-5 is far above their error and far below the 6 digits quoted).
// Values read off the law at a closed-form point (F_max, F(8e-5), f_min at d_min) are compared at 1e-5
// (the notes' 6 digits).
#define BOOST_TEST_MODULE plastic_adhesion
#include "common.hpp"

#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

using Eepa = EdinburghElastoPlasticAdhesion;
using Hscm = HystereticSpringAdhesion;

Kinematics at(double s) {
    Kinematics k;
    k.s = s;
    return k;
}

template <class Law>
NormalAdhesiveForce apply(const typename Law::Params& p, typename Law::History& h, double s) {
    HystereticLinearSpring::Params pn;
    HystereticLinearSpring::History hn;
    return Law::template force<HystereticLinearSpring>(p, h, at(s), pn, hn);
}

/// A prescribed overlap path through the waypoints, `steps` steps a leg, and what it measures.
struct Cycle {
    double work_in = 0, work_out = 0;  ///< loading work and the work returned on the way back [J]
    double f_max = 0, f_min = 0;
    std::vector<double> s, f;
};
template <class Law>
Cycle drive(const typename Law::Params& p, typename Law::History& h, std::vector<double> waypoints, int steps = 200000) {
    Cycle c;
    double s_prev = waypoints.front(), f_prev = apply<Law>(p, h, s_prev).force;
    for (std::size_t leg = 1; leg < waypoints.size(); ++leg)
        for (int i = 1; i <= steps; ++i) {
            const double s = waypoints[leg - 1] + (waypoints[leg] - waypoints[leg - 1]) * i / steps;
            const double f = apply<Law>(p, h, s).force;
            const double dw = 0.5 * (f + f_prev) * (s - s_prev);
            (s > s_prev ? c.work_in : c.work_out) += s > s_prev ? dw : -dw;
            c.f_max = std::max(c.f_max, f);
            c.f_min = std::min(c.f_min, f);
            c.s.push_back(s);
            c.f.push_back(f);
            s_prev = s;
            f_prev = f;
        }
    return c;
}

PairMaterial material(double young_eff) {
    PairMaterial m;
    m.young_eff = young_eff;
    return m;
}
PairGeometry geometry(double radius_eff) {
    PairGeometry g;
    g.radius_eff = radius_eff;
    g.mass_eff = 1e-3;
    return g;
}

InteractionSpec eepa_nl() {
    InteractionSpec s;
    s.eepa_exponent = 1.5;
    s.eepa_adhesion_exponent = 1.5;
    s.plasticity_ratio = 0.5;
    return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(eepa_nonlinear_cycle_with_a_given_adhesion_stiffness) {
    InteractionSpec spec = eepa_nl();
    spec.adhesion_stiffness_ratio = 0.2;
    const Eepa::Params p = Eepa::make(material(1e7), geometry(2.5e-3), spec);
    check_rel(p.k1, 6.6667e5, 1e-5, "k1 = (4/3) E* sqrt(R*) [N/m^1.5]");
    check_rel(p.k2_hat, 1.3333e6, 1e-4, "k2 = k1/(1 - lambda_p)");
    Eepa::History h;
    const Cycle up = drive<Eepa>(p, h, {0, 1e-4});
    check_rel(up.f_max, 0.666667, 1e-5, "F_max [N]");
    check_rel(std::pow(h.plastic_n, 1 / 1.5), 6.29961e-5, 1e-5, "dp = lambda_p^(2/3) d_max [m]");
    Eepa::History h8 = h;
    check_rel(apply<Eepa>(p, h8, 8e-5).force, 0.287389, 1e-5, "F on unloading at 8e-5 m [N]");
    Eepa::History hp = h;
    check_abs(apply<Eepa>(p, hp, std::pow(h.plastic_n, 1 / 1.5)).force, 0, 1e-12, "F = 0 at dp on unloading [N]");
    // the branch switch and the pull-off: d* = dp (k2/(k2 + kadh))^(1/n), f_min = -kadh d*^X
    const double dp = std::pow(0.5, 1 / 1.5) * 1e-4, k1 = 4.0 / 3.0 * 1e7 * std::sqrt(2.5e-3), k2 = 2 * k1, kadh = 0.2 * k1;
    const double d_switch = dp * std::pow(k2 / (k2 + kadh), 1 / 1.5), f_min = -kadh * std::pow(d_switch, 1.5);
    check_rel(d_switch, 5.91178e-5, 1e-5, "d* [m]");
    check_rel(f_min, -0.0606061, 1e-5, "f_min (closed form) [N]");
    Eepa::History hs = h;
    check_rel(apply<Eepa>(p, hs, d_switch).force, f_min, 1e-9, "F at d* [N]");
    const Cycle down = drive<Eepa>(p, h, {1e-4, 0});
    // sampled every 5e-10 m: never below f_min, and within the k2 branch's slope times a step of it
    check_abs(down.f_min, f_min, 1.5 * k2 * std::sqrt(dp) * 5e-10, "f_min over the sampled unloading [N]");
    BOOST_TEST(down.f_min >= f_min * (1 + 1e-12));
    check_rel(up.work_in, 2.66667e-5, 1e-5, "work in, loading [J]");
    check_rel(down.work_out, 1.03138e-5, 1e-5, "work returned [J]");
    check_rel(up.work_in - down.work_out, 1.63529e-5, 1e-5, "dissipated per cycle [J]");
}

BOOST_AUTO_TEST_CASE(eepa_morrissey_adhesion_grows_with_the_plastic_area) {
    InteractionSpec spec = eepa_nl();
    spec.work_of_adhesion = 1;
    const Eepa::Params p = Eepa::make(material(1e7), geometry(2.5e-3), spec);
    Eepa::History h;
    const Cycle up = drive<Eepa>(p, h, {0, 1e-4});
    check_rel(h.k_adh, 3750.75, 1e-5, "kadh = -f_min/d_min^X (a = sqrt(R* dp)) [N/m^1.5]");
    // f_min = -(3/2) pi w sqrt(R* dp), d_min^n = dp^n + f_min/k2: the closed forms, then the law there
    const double k2 = 2 * p.k1;
    const auto f_min_of = [](double dp) { return -1.5 * M_PI * 1.0 * std::sqrt(2.5e-3 * dp); };
    const auto d_min_of = [&](double dp) { return std::pow(std::pow(dp, 1.5) + f_min_of(dp) / k2, 1 / 1.5); };
    const double dp1 = std::pow(0.5, 1 / 1.5) * 1e-4, dp2 = 2 * dp1;
    check_rel(f_min_of(dp1), -1.87011e-3, 1e-5, "f_min = -(3/2) pi w a, a = sqrt(R* dp) [N]");
    check_rel(d_min_of(dp1), 6.28782e-5, 1e-5, "d_min [m]");
    Eepa::History hm = h;
    check_rel(apply<Eepa>(p, hm, d_min_of(dp1)).force, f_min_of(dp1), 1e-9, "F at d_min [N]");
    Eepa::History hd = h;
    const Cycle down = drive<Eepa>(p, hd, {1e-4, 0});
    check_abs(down.f_min, f_min_of(dp1), 1.5 * k2 * std::sqrt(dp1) * 5e-10, "f_min over the sampled unloading [N]");
    check_rel(up.work_in - down.work_out, 1.48487e-5, 1e-5, "dissipated per cycle [J]");
    // reloading to twice the overlap from inside the contact: |f_min| grows by sqrt(2) (f_min ~ a ~ sqrt(dp))
    drive<Eepa>(p, h, {1e-4, 6.3e-5});  // unload onto the k2 line, still in contact (dp = 6.29961e-5 m)
    drive<Eepa>(p, h, {6.3e-5, 2e-4});
    check_rel(std::pow(h.plastic_n, 1 / 1.5), dp2, 1e-9, "dp after reloading to 2e-4 m");
    Eepa::History h2 = h;
    const double f2 = apply<Eepa>(p, h2, d_min_of(dp2)).force;
    check_rel(f2 / f_min_of(dp1), std::sqrt(2.0), 1e-9, "|f_min| after reloading to 2 d_max / before");
    drive<Eepa>(p, h, {2e-4, 0});
    BOOST_TEST(h.k_adh == 0);  // the contact ended at s = 0: forgotten
}

BOOST_AUTO_TEST_CASE(linear_eepa_and_hscm_adhesion_are_luding_and_agree_bit_for_bit) {
    InteractionSpec spec;
    spec.stiffness = 1e4;
    spec.restitution = std::sqrt(1e4 / 5e4);  // k2 = k1/eps^2 = 5e4
    spec.adhesion_stiffness_ratio = 1;        // kc = 1e4
    spec.eepa_exponent = 1;
    spec.eepa_adhesion_exponent = 1;
    const PairMaterial m = material(1e7);
    const PairGeometry g = geometry(2.5e-3);
    const Eepa::Params pe = Eepa::make(m, g, spec);
    const Hscm::Params ph = Hscm::make(m, g, spec);
    Eepa::History he;
    Hscm::History hh;
    const std::vector<double> path{0, 1e-3, 5e-4, 8e-4, 2e-4, 1.2e-3, 0};
    const Cycle ce = drive<Eepa>(pe, he, path, 20000), ch = drive<Hscm>(ph, hh, path, 20000);
    long differ = 0;
    for (std::size_t i = 0; i < ce.f.size(); ++i) differ += ce.f[i] != ch.f[i];
    BOOST_TEST_MESSAGE("EEPA (n = X = 1) vs HSCM-adhesion (phi_f = 0): " << differ << " of " << ce.f.size() << " forces differ");
    BOOST_TEST(differ == 0);
    // Luding's closed forms (table1-extras 1.5, EEPA-L)
    Hscm::History h;
    const Cycle up = drive<Hscm>(ph, h, {0, 1e-3});
    check_rel(up.f_max, 10, 1e-9, "F_max [N]");
    check_rel(h.plastic_n, 8e-4, 1e-9, "dp = d_max (1 - k1/k2) [m]");
    const double d_star = 5e4 * 8e-4 / (5e4 + 1e4);
    check_rel(d_star, 6.6667e-4, 1e-5, "d* = k2 dp/(k2 + kc) [m]");
    Hscm::History hs = h;
    check_rel(apply<Hscm>(ph, hs, d_star).force, -6.66667, 1e-5, "f_min = -kc d* [N]");
    const Cycle down = drive<Hscm>(ph, h, {1e-3, 0});
    check_abs(down.f_min, -1e4 * d_star, 5e4 * 5e-9, "f_min over the sampled unloading [N]");
    check_rel(up.work_in, 5e-3, 1e-5, "W_in [J]");
    check_rel(down.work_out, -1.66667e-3, 1e-5, "W_returned [J]");
    check_rel(up.work_in - down.work_out, 6.66667e-3, 1e-5, "W_diss [J]");
}

BOOST_AUTO_TEST_CASE(hscm_unloading_stiffness_grows_with_the_largest_overlap) {
    // Luding 2008: k2(d_max) = k1 + (k2_hat - k1) d_max/d*_max below d*_max = k2_hat/(k2_hat - k1) phi_f 2 R*
    InteractionSpec spec;
    spec.stiffness = 1e4;
    spec.restitution = std::sqrt(0.2);  // k2_hat = 5e4
    spec.plastic_overlap_range = 0.05;
    const Hscm::Params p = Hscm::make(material(1e7), geometry(2.5e-3), spec);
    const double star = 5e4 / 4e4 * 0.05 * 5e-3;  // 3.125e-4 m
    check_rel(p.overlap_star, star, 1e-12, "d*_max [m]");
    for (double d_max : {1e-4, 2e-4, 5e-4}) {
        const double k2 = d_max >= star ? 5e4 : 1e4 + 4e4 * d_max / star;
        const double residual = d_max * (1 - 1e4 / k2);
        Hscm::History h;
        drive<Hscm>(p, h, {0, d_max}, 20000);
        check_rel(h.k2, k2, 1e-9, "k2 at d_max = " + std::to_string(d_max));
        Hscm::History hr = h;
        check_abs(apply<Hscm>(p, hr, residual).force, 0, 1e-9, "F = 0 at the residual overlap d_max (1 - k1/k2(d_max))");
        Hscm::History hu = h;
        check_rel(apply<Hscm>(p, hu, 0.5 * (d_max + residual)).force, 0.5 * k2 * (d_max - residual), 1e-9,
                  "unloading on k2(d_max)");
    }
}

BOOST_AUTO_TEST_CASE(hscm_collision_residual_overlap_restitution_contact_time_and_adhesion) {
    // HSCM-1: two R = 5 mm spheres, K1 = 1.25e4 N/m, e = 0.5 (K2 = 5e4), rho = 2600, head-on at 1 m/s
    Body b = sphere(5e-3, 1e7, 0.3, 2600);
    InteractionSpec spec;
    spec.stiffness = 1.25e4;
    spec.restitution = 0.5;
    const ModelChoice hscm = choice(law_id<HystereticLinearSpring>, law_id<NoFriction>, law_id<Hscm>);
    const TwoBodyResult r = run_two_body(collision_setup(hscm, spec, b, b, 1.0, 0, 0));
    check_rel(r.max_overlap, 2.33354e-4, 1e-5, "d_max = v sqrt(m*/K1) [m]");
    // the driver records the overlap at the step the force vanishes: within one step's travel, e v dt
    check_abs(r.residual_overlap, 1.75016e-4, 0.5 * 1.0 * r.dt + 1e-9, "residual overlap d_max (1 - K1/K2) [m]");
    check_rel(r.restitution, 0.5, 1e-4, "e = sqrt(K1/K2)");
    check_rel(r.contact_time, 5.49828e-4, 1e-3, "t_c = (pi/2)(sqrt(m*/K1) + sqrt(m*/K2)) [s]");
    // with kc = 0.2 K1 the adhesive branch keeps part of the returned energy: e^2 = W_returned / W_in with
    // W_returned = K1 d_max (d_max - dp)/2 - K2 (dp - d*)^2/2 - kc d*^2/2, d* = K2 dp/(K2 + kc)
    spec.adhesion_stiffness_ratio = 0.2;
    const TwoBodyResult a = run_two_body(collision_setup(hscm, spec, b, b, 1.0, 0, 0));
    const double k1 = 1.25e4, k2 = 5e4, kc = 0.2 * k1, m_eff = 0.5 * b.mass();
    const double d_max = std::sqrt(m_eff / k1), dp = d_max * (1 - k1 / k2), d_star = k2 * dp / (k2 + kc);
    const double w_in = 0.5 * m_eff, w_out = 0.5 * k1 * d_max * (d_max - dp) - 0.5 * k2 * (dp - d_star) * (dp - d_star) -
                                             0.5 * kc * d_star * d_star;
    check_rel(a.restitution, std::sqrt(w_out / w_in), 1e-3, "e with the adhesive branch (work to separate)");
    check_rel(-a.min_normal_force, kc * d_star, 1e-3, "largest pull kc d* [N]");
}

BOOST_AUTO_TEST_CASE(eepa_plasticity_from_restitution_returns_it) {
    // lambda_p solved from eps (header): an adhesion-free Hertzian-EEPA collision returns eps
    Body b = soil_grain();
    InteractionSpec spec;
    spec.restitution = 0.5;
    const double lambda = Eepa::plasticity_for(0.5, 1.5);
    check_rel(Eepa::energy_ratio(lambda, 1.5), 0.25, 1e-12, "W_out/W_in at the solved lambda_p");
    check_rel(Eepa::plasticity_for(0.5, 1.0), 0.75, 1e-12, "lambda_p = 1 - eps^2 for n = 1");
    const ModelChoice eepa = choice(law_id<HystereticLinearSpring>, law_id<NoFriction>, law_id<Eepa>);
    for (double v : {0.1, 1.0}) {
        const TwoBodyResult r = run_two_body(collision_setup(eepa, spec, b, b, v, 0, 0));
        check_rel(r.restitution, 0.5, 1e-3, "EEPA-NL restitution at " + std::to_string(v) + " m/s");
    }
}

BOOST_AUTO_TEST_CASE(eepa_needs_the_hysteretic_normal_law) {
    for (NormalId n : {law_id<LinearSpringDashpot>, law_id<HertzSpringDashpot>}) {
        const ModelChoice c = choice(n, law_id<CoulombLimit>, law_id<Eepa>);
        BOOST_TEST(broken_rule(c).value_or("") == normal_rule_text(Eepa::info));
    }
    BOOST_TEST(!broken_rule(choice(law_id<HystereticLinearSpring>, law_id<CoulombLimit>, law_id<Hscm>)));
    BOOST_TEST(normal_rule_text(Eepa::info).find("requires the hysteretic normal model (HLS)") != std::string::npos);
}
