// Suite: the two-body driver against peer codes' runs of the same head-on collision
// (peer-runs/, copied from ../shared/reference/peer-runs; LIGGGHTS-PUBLIC 3.8.0 and LAMMPS 29 Sep 2021, dt = 1 us).
//   Scenario: two spheres R = 2.5 mm, rho = 2600 kg/m^3, E = 1.4 MPa, nu = 0.35, relative speed 0.5 m/s.
//   Peer numbers are read from the CSVs (sampled every 5 us; end of contact interpolated).
//   - Hertz elastic (LIGGGHTS `hertz`): t_c, s_max, F_max, eps and the whole s(t) curve (0.5 %; curve to
//     0.5 % of s_max), and both against the closed form.
//   - Hertz eps = 0.5: LIGGGHTS damps with the unclipped alpha (Tsuji form, tension at the end); soildem clips
//     and solves alpha so eps stays exact. Comparable: the restitution (1 %). The peak overlap and force
//     differ by the ratio the dimensionless damped-Hertz ODE predicts for the two alphas (1 %); the peer
//     itself matches that ODE at the unclipped alpha (1 %).
//   - Hooke eps = 0.5 (LAMMPS `hooke`, exact LSD damping, tension allowed), k = 444.86 N/m given directly:
//     t_c, s_max, F_max, min force, eps (1 %).
//   - Hooke/hysteresis (LIGGGHTS, unloading 4 k) = HLS eps = 0.5: t_c, s_max, F_max, eps, residual overlap (1 %).
#define BOOST_TEST_MODULE peer_runs
#include "common.hpp"

#include <fstream>
#include <sstream>
#include <vector>

using namespace soildem;
using namespace soildem::test;

namespace {

constexpr double kSpeed = 0.5, kStiffness = 444.86;
const Body kGrain = soil_grain(2600);

struct Row {
    double t, s, f, v;
};

std::vector<Row> read_csv(const std::string& name) {
    std::ifstream in(std::string(SOILDEM_PEER_RUNS_DIR) + "/" + name);
    BOOST_REQUIRE_MESSAGE(in, "cannot open peer run " << name);
    std::vector<Row> rows;
    std::string line;
    std::getline(in, line);  // header t_s,overlap_m,fn_N,vrel_mps
    while (std::getline(in, line)) {
        Row r;
        char c;
        std::istringstream ss(line);
        if (ss >> r.t >> c >> r.s >> c >> r.f >> c >> r.v) rows.push_back(r);
    }
    BOOST_REQUIRE(rows.size() > 100);
    return rows;
}

struct Metrics {
    double t_start = 0, t_end = 0, max_overlap = 0, max_force = 0, min_force = 0, restitution = 0, residual = 0;
    double contact_time() const { return t_end - t_start; }
};

/// From a peer's time series: contact from the overlap's zero crossing to the force's end (interpolated: the
/// overlap's zero crossing when the force lasts that long, else the force's zero, extrapolated from the last
/// two positive samples), peaks, and the rebound speed at the end.
Metrics measure(const std::vector<Row>& rows) {
    Metrics m;
    std::size_t i = 1;
    while (i < rows.size() && rows[i].s <= 0) ++i;
    m.t_start = rows[i - 1].t + (rows[i].t - rows[i - 1].t) * (-rows[i - 1].s) / (rows[i].s - rows[i - 1].s);
    for (; i < rows.size(); ++i) {
        m.max_overlap = std::max(m.max_overlap, rows[i].s);
        m.max_force = std::max(m.max_force, rows[i].f);
        m.min_force = std::min(m.min_force, rows[i].f);
        if (rows[i].s <= 0) {  // the overlap ends with the force still on (tension allowed)
            m.t_end = rows[i - 1].t + (rows[i].t - rows[i - 1].t) * rows[i - 1].s / (rows[i - 1].s - rows[i].s);
            break;
        }
        if (rows[i].f == 0) {  // the force ended at a residual overlap
            const Row &a = rows[i - 2], &b = rows[i - 1];
            m.t_end = b.t + b.f * (b.t - a.t) / (a.f - b.f);
            m.residual = b.s + (a.s - b.s) / (a.t - b.t) * (m.t_end - b.t);
            break;
        }
    }
    m.restitution = rows.back().v / kSpeed;
    return m;
}

TwoBodyResult run(NormalId n, double eps, int record_every = 0) {
    InteractionSpec spec;
    spec.restitution = eps;
    spec.stiffness = kStiffness;  // read only by LSD and HLS
    auto setup = collision_setup(choice(n), spec, kGrain, kGrain, kSpeed, 0, 0);
    setup.record_every = record_every;
    return run_two_body(setup);
}

const double kMass = cf::harmonic(kGrain.mass(), kGrain.mass());
const double kRadius = kGrain.radius / 2;
const double kModulus = cf::effective_modulus(1.4e6, 0.35, 1.4e6, 0.35);

}  // namespace

BOOST_AUTO_TEST_CASE(hertz_elastic_vs_liggghts) {
    const auto rows = read_csv("hertz_elastic_liggghts.csv");
    const Metrics peer = measure(rows);
    const auto r = run(law_id<HertzSpringDashpot>, 1.0, 1);
    check_rel(peer.contact_time(), cf::hertz_contact_time(kMass, kRadius, kModulus, kSpeed), 0.005, "LIGGGHTS t_c vs Hertz");
    check_rel(peer.max_overlap, cf::hertz_max_overlap(kMass, kRadius, kModulus, kSpeed), 0.005, "LIGGGHTS s_max vs Hertz");
    check_rel(r.contact_time, peer.contact_time(), 0.005, "soildem vs LIGGGHTS: t_c");
    check_rel(r.max_overlap, peer.max_overlap, 0.005, "soildem vs LIGGGHTS: s_max");
    check_rel(r.max_normal_force, peer.max_force, 0.005, "soildem vs LIGGGHTS: F_max");
    check_rel(r.restitution, peer.restitution, 0.005, "soildem vs LIGGGHTS: restitution");
    // s(t) aligned at the start of contact, at every peer sample inside the contact
    std::size_t j = 1;
    while (r.series[j].overlap <= 0) ++j;
    const auto& a = r.series[j - 1];
    const auto& b = r.series[j];
    const double t0 = a.t + (b.t - a.t) * (-a.overlap) / (b.overlap - a.overlap);
    double worst = 0;
    for (const Row& row : rows) {
        if (row.s <= 0) continue;
        const double t = row.t - peer.t_start + t0;
        std::size_t k = j;
        while (k + 1 < r.series.size() && r.series[k + 1].t < t) ++k;
        if (k + 1 >= r.series.size()) break;
        const auto& p = r.series[k];
        const auto& q = r.series[k + 1];
        const double s = p.overlap + (q.overlap - p.overlap) * (t - p.t) / (q.t - p.t);
        worst = std::max(worst, std::abs(s - row.s));
    }
    check_abs(worst / peer.max_overlap, 0, 0.005, "soildem vs LIGGGHTS: max |s(t) difference| / s_max over the contact");
}

BOOST_AUTO_TEST_CASE(hertz_damped_vs_liggghts) {
    const Metrics peer = measure(read_csv("hertz_e0.5_liggghts.csv"));
    const auto r = run(law_id<HertzSpringDashpot>, 0.5);
    const double k = cf::hertz_stiffness(kModulus, kRadius), S = cf::hertz_length_scale(kMass, k, kSpeed);
    const auto unclipped = cf::damped_hertz_impact(cf::hsd_unclipped_alpha(0.5), false);
    const auto clipped = cf::damped_hertz_impact(cf::hsd_clipped_alpha(0.5), true);
    // the ODE itself: elastic limit, and the restitution of each rule
    const auto elastic = cf::damped_hertz_impact(0, false);
    check_rel(elastic.x_max, std::pow(1.25, 0.4), 1e-6, "dimensionless ODE: elastic x_max = (5/4)^(2/5)");
    check_rel(elastic.tau_c, 2.943275 * elastic.x_max, 1e-5, "dimensionless ODE: elastic tau_c = 2.943275 x_max");
    check_rel(unclipped.eps, 0.5, 1e-4, "dimensionless ODE: unclipped alpha gives eps = 0.5");
    check_rel(clipped.eps, 0.5, 1e-3, "dimensionless ODE: clipped alpha gives eps = 0.5");
    // the peer is the unclipped law
    check_rel(peer.restitution, 0.5, 0.01, "LIGGGHTS restitution");
    check_rel(peer.max_overlap, unclipped.x_max * S, 0.01, "LIGGGHTS s_max vs unclipped-alpha ODE");
    check_rel(peer.contact_time(), unclipped.tau_c * S / kSpeed, 0.01, "LIGGGHTS t_c vs unclipped-alpha ODE");
    check_rel(peer.max_force, unclipped.f_max * k * std::pow(S, 1.5), 0.01, "LIGGGHTS F_max vs unclipped-alpha ODE");
    // soildem: what is comparable, and the difference the two alphas predict
    check_rel(r.restitution, peer.restitution, 0.01, "soildem vs LIGGGHTS: restitution");
    check_rel(r.max_overlap / peer.max_overlap, clipped.x_max / unclipped.x_max, 0.01,
              "soildem/LIGGGHTS s_max ratio vs the ODE's clipped/unclipped ratio");
    check_rel(r.max_normal_force / peer.max_force, clipped.f_max / unclipped.f_max, 0.01,
              "soildem/LIGGGHTS F_max ratio vs the ODE's clipped/unclipped ratio");
    check_rel(r.contact_time, clipped.tau_c * S / kSpeed, 0.01, "soildem t_c vs clipped-alpha ODE");
    BOOST_TEST(r.min_normal_force >= 0);
    BOOST_TEST(peer.min_force < 0);
}

BOOST_AUTO_TEST_CASE(hooke_damped_vs_lammps) {
    const Metrics peer = measure(read_csv("hooke_e0.5_lammps.csv"));
    const auto r = run(law_id<LinearSpringDashpot>, 0.5);
    check_rel(r.contact_time, peer.contact_time(), 0.01, "soildem vs LAMMPS hooke: t_c");
    check_rel(r.max_overlap, peer.max_overlap, 0.01, "soildem vs LAMMPS hooke: s_max");
    check_rel(r.max_normal_force, peer.max_force, 0.01, "soildem vs LAMMPS hooke: F_max");
    check_rel(r.min_normal_force, peer.min_force, 0.01, "soildem vs LAMMPS hooke: most tensile force at the end");
    check_rel(r.restitution, peer.restitution, 0.01, "soildem vs LAMMPS hooke: restitution");
    check_rel(peer.contact_time(), cf::lsd_contact_time(kMass, kStiffness, cf::lsd_damping_ratio(0.5)), 0.01,
              "LAMMPS hooke t_c vs pi/w_d");
}

BOOST_AUTO_TEST_CASE(hysteresis_vs_liggghts) {
    const Metrics peer = measure(read_csv("hooke_hysteresis_e0.5_liggghts.csv"));
    const auto r = run(law_id<HystereticLinearSpring>, 0.5);
    check_rel(r.contact_time, peer.contact_time(), 0.01, "soildem HLS vs LIGGGHTS hooke/hysteresis: t_c");
    check_rel(r.max_overlap, peer.max_overlap, 0.01, "soildem HLS vs LIGGGHTS hooke/hysteresis: s_max");
    check_rel(r.max_normal_force, peer.max_force, 0.01, "soildem HLS vs LIGGGHTS hooke/hysteresis: F_max");
    check_rel(r.restitution, peer.restitution, 0.01, "soildem HLS vs LIGGGHTS hooke/hysteresis: restitution");
    check_rel(r.residual_overlap, peer.residual, 0.01, "soildem HLS vs LIGGGHTS hooke/hysteresis: residual overlap");
    check_rel(peer.contact_time(), cf::hls_contact_time(kMass, kStiffness, 4 * kStiffness), 0.01,
              "LIGGGHTS hooke/hysteresis t_c vs Walton-Braun");
}
