// The vector pair loops (repose/simd/) against the scalar loop on the same runs: every vector-ready model poured
// into the reduced case and then 2000 steps at rest, once per loop this CPU has. The reference is the scalar
// loop itself, and the tolerance is zero: the packs compute each lane with the scalar operations in the scalar
// order, so positions, velocities and angular velocities must agree in every bit (memcmp, which also tells -0.0
// from +0.0), and so must the step, contact and list-rebuild counts and the peak impact and overlap.
// A CPU without AVX2 runs only the scalar cases (and says so).
#define BOOST_TEST_MODULE pair_loop
#include <boost/test/unit_test.hpp>

#include "contact_laws/laws.hpp"
#include "reduced_case.hpp"
#include "repose/build_info.hpp"
#include "repose/pair_math.hpp"
#include "repose/simd/pair_kernel.hpp"
#include "repose/config.hpp"
#include "repose/repose.hpp"
#include "repose/simd/pair_loop.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace soildem;

namespace {

std::vector<PairLoop> vector_loops() {
    std::vector<PairLoop> v;
    for (PairLoop l : {PairLoop::avx2, PairLoop::avx512})
        if (pair_loop_supported(l)) v.push_back(l);
    if (v.empty()) BOOST_TEST_MESSAGE("this CPU (or build) has no vector pair loop: only the scalar cases run");
    return v;
}

/// The reduced case for `model` ("+C": with rolling C), with cohesion reaching across a 0.2 mm gap (pairs that
/// pull without touching).
ReposeConfig case_for(std::string model) {
    ReposeConfig c = test::reduced_case();
    const bool rolling = model.ends_with("+C");
    if (rolling) model.resize(model.size() - 2);
    c.model = parse_combination(model);
    if (rolling) c.model.rolling = law_id<ElasticPlasticRolling>;
    c.particle_particle.rolling_friction = 0.2;
    c.particle_base.rolling_friction = 0.2;
    c.particle_cylinder.rolling_friction = 0.2;
    c.particle_particle.force_fraction = 0.5;
    c.particle_particle.stiffness_fraction = 0.05;
    c.particle_particle.adhesive_distance = 0.2e-3;
    c.numerics.benchmark_steps = 2000;
    return c;
}

ReposeResult run_with(PairLoop loop, const ReposeConfig& c) {
    set_pair_loop(loop);
    ReposeResult r = run_repose(c);
    set_pair_loop(PairLoop::scalar);
    return r;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void check_identical(const ReposeResult& scalar, const ReposeResult& vector, const std::string& what) {
    BOOST_TEST_CONTEXT(what) {
        BOOST_TEST(scalar.pair_loop == "scalar");
        BOOST_TEST(scalar.steps == vector.steps);
        BOOST_TEST(scalar.contacts == vector.contacts);
        BOOST_TEST(scalar.neighbour_rebuilds == vector.neighbour_rebuilds);
        BOOST_TEST(scalar.fill_peak_impact_speed == vector.fill_peak_impact_speed);
        BOOST_TEST(scalar.fill_peak_overlap_fraction == vector.fill_peak_overlap_fraction);
        BOOST_TEST(scalar.position.size() > 50u);
        BOOST_TEST(same_bits(scalar.fill_position, vector.fill_position));
        BOOST_TEST(same_bits(scalar.position, vector.position));
        BOOST_TEST(same_bits(scalar.velocity, vector.velocity));
        BOOST_TEST(same_bits(scalar.angular_velocity, vector.angular_velocity));
    }
}

// ---- the kernel alone, lane by lane, against the scalar arithmetic on contrived contacts ------------------------
// The runs above meet few edge cases; here every lane is drawn from a mix that includes them: pairs beyond reach,
// within the cohesion's gap, exactly touching (s = 0, not a contact), at rest relative to each other (v_t exactly
// 0: the Coulomb law's speed == 0 branch), sticking and sliding, separating fast enough for the Hertz dashpot to
// pull (the clip to 0), and -0.0 components. The reference is what Engine::pair_contact computes for the pair.

constexpr double kR = 2.5e-3, kRho = 2650;
const double kMass = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;

/// A random history for each law: vectors of magnitude 1e-9 to 1e-3 (N or N m: below and beyond the limits),
/// stiffnesses 0-400 N/m (below and above the current one), flags either way.
template <class Histories>
void randomise(Histories& h, std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-1, 1);
    for_each_history_field(h, [&](auto& x, int) {
        using X = std::remove_cvref_t<decltype(x)>;
        if constexpr (std::is_same_v<X, Vec3>) x = Vec3(u(g), u(g), u(g)) * std::pow(10.0, -6 + 3 * u(g));
        else if constexpr (std::is_same_v<X, bool>) x = u(g) > 0;
        else x = 200 * (1 + u(g));
    });
}

template <class Model, int W>
PairBlockFor<Model, W> random_block(std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> kind(0, 7);
    PairBlockFor<Model, W> b{};
    for (int l = 0; l < W; ++l) {
        Vec3 d(u(g), u(g), u(g));
        const int k = kind(g);
        const double gap = k == 0 ? 1e-3 : k == 1 ? 0.1e-3 : k == 2 ? 0.0 : -0.05e-3 * (1 + u(g));  // > 0 apart
        d *= (2 * kR + gap) / d.norm();
        if (k == 2) d = Vec3(0, 0, 2 * kR);  // exactly touching
        Vec3 dv(u(g), u(g), u(g)), wi(u(g), u(g), u(g)), wj(u(g), u(g), u(g));
        dv *= 0.3;
        wi *= 50;
        wj *= 50;
        if (k == 3) dv = wi = wj = Vec3(0.0, -0.0, 0.0);  // no relative motion at all
        if (k == 4) dv = -2.0 * d.normalized();            // separating at 2 m/s: the dashpot pulls
        for (int c = 0; c < 3; ++c) {
            b.d[c][l] = d[c];
            b.dv[c][l] = dv[c];
            b.wi[c][l] = wi[c];
            b.wj[c][l] = wj[c];
        }
        b.ri[l] = kR;
        b.rj[l] = kR;
        typename Model::LawHistories h{};
        if (k != 5) randomise(h, g);  // and some fresh contacts
        put_histories(h, b, l);
    }
    return b;
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// Blocks through pair_kernel<Model, W>, each lane compared with the scalar arithmetic; returns the lanes that
/// were active (so the caller can see the cases were met).
template <class Model, int W>
long compare_kernel(const InteractionSpec& spec, int blocks, long& mismatches) {
    const typename Model::Params p = Model::make(mix(Material{1.4e6, 0.35, kRho}, Material{1.4e6, 0.35, kRho}),
                                                 sphere_sphere(kR, kMass, kR, kMass), spec);
    const double dt = 2e-5, range = Model::range(p);
    std::mt19937_64 g(7);
    long active = 0;
    for (int n = 0; n < blocks; ++n) {
        PairBlockFor<Model, W> b = random_block<Model, W>(g);
        const PairBlockFor<Model, W> in = b;
        AddedCohesion::History added{};
        pair_kernel<Model, W>(p, range, dt, added, b);
        for (int l = 0; l < W; ++l) {
            const Vec3 d(in.d[0][l], in.d[1][l], in.d[2][l]), dv(in.dv[0][l], in.dv[1][l], in.dv[2][l]);
            const Vec3 wi(in.wi[0][l], in.wi[1][l], in.wi[2][l]), wj(in.wj[0][l], in.wj[1][l], in.wj[2][l]);
            const double dist2 = d.squaredNorm(), reach = kR + kR + range;
            const bool within = !(dist2 >= reach * reach);
            mismatches += within != bool(b.reach >> l & 1u);
            if (!within) continue;
            const Kinematics kin = pair_kinematics<double>(d, dist2, kR, kR, dv, wi, wj, dt);
            typename Model::LawHistories hs{};
            take_histories(hs, in, l);
            AddedCohesion::History as{};
            const ContactForce c = Model::force(p, hs, as, kin);
            PairBlockFor<Model, W> left{};  // the history the scalar law left, staged as the kernel left its own
            put_histories(hs, left, l);
            for (int r = 0; r < history_lane_doubles<Model>(); ++r) mismatches += !same(left.history[r][l], b.history[r][l]);
            mismatches += !same(kin.s_dot, b.s_dot[l]);
            mismatches += c.active != bool(b.active >> l & 1u);
            if (!c.active) continue;
            ++active;
            Vec3 force, torque_i, torque_j;
            double ratio;
            pair_load<double>(kin, c, kR, kR, force, torque_i, torque_j, ratio);
            for (int k = 0; k < 3; ++k)
                mismatches += !same(force[k], b.force[k][l]) + !same(torque_i[k], b.torque_i[k][l]) +
                              !same(torque_j[k], b.torque_j[k][l]);
            mismatches += !same(ratio, b.overlap_ratio[l]);
        }
    }
    return active;
}

template <class Model>
void check_kernels(const InteractionSpec& spec, const std::string& what) {
    for (PairLoop loop : vector_loops()) {
        long mismatches = 0, active = 0;
        if (loop == PairLoop::avx2) active = compare_kernel<Model, 4>(spec, 5000, mismatches);
        else active = compare_kernel<Model, 8>(spec, 2500, mismatches);
        BOOST_TEST_CONTEXT(what << " on " << pair_loop_name(loop)) {
            BOOST_TEST(mismatches == 0);
            BOOST_TEST(active > 5000);  // of 20 000 lanes, about 5/8 within reach
        }
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_kernels_compute_each_lane_as_the_scalar_loop_does) {
    InteractionSpec spec;
    spec.friction_static = 0.5;
    spec.friction_dynamic = 0.4;
    spec.stiffness_fraction = 0.05;
    spec.force_fraction = 0.5;
    spec.adhesive_distance = 0.2e-3;
    spec.rolling_friction = 0.2;
    check_kernels<Combination<HertzSpringDashpot, CoulombLimit, LinearCohesion, NoRolling>>(spec, "HSD-coulomb-linear");
    check_kernels<Combination<HertzSpringDashpot, LinearSpringCoulomb, LinearCohesion, ElasticPlasticRolling>>(
        spec, "HSD-linear-linear + C");
    check_kernels<Combination<LinearSpringDashpot, LinearSpringCoulomb, ConstantCohesion, NoRolling>>(spec, "LSD-linear-constant");
    check_kernels<Combination<HertzSpringDashpot, CoulombLimit, NoCohesion, ElasticPlasticRolling>>(spec, "HSD-coulomb-none + C");
    check_kernels<Combination<HertzSpringDashpot, CoulombLimit, ConstantCohesion, NoRolling>>(spec, "HSD-coulomb-constant");
    check_kernels<Combination<LinearSpringDashpot, CoulombLimit, NoCohesion, NoRolling>>(spec, "LSD-coulomb-none");
    spec.lsd_clip_tension = true;
    check_kernels<Combination<LinearSpringDashpot, CoulombLimit, LinearCohesion, NoRolling>>(spec, "LSD-coulomb-linear, clipped");
    spec.adhesive_distance = 0;  // constant cohesion at contact only
    check_kernels<Combination<LinearSpringDashpot, CoulombLimit, ConstantCohesion, NoRolling>>(spec, "LSD-coulomb-constant at contact");
}

BOOST_AUTO_TEST_CASE(every_vector_ready_model_matches_the_scalar_loop_bit_for_bit) {
    const std::vector<PairLoop> loops = vector_loops();
    for (const char* normal : {"LSD", "HSD"})
    for (const char* tangential : {"coulomb", "linear"})
    for (const char* cohesion : {"none", "constant", "linear"})
    for (const char* rolling : {"", "+C"}) {
        const std::string model = std::string(normal) + "-" + tangential + "-" + cohesion + rolling;
        const ReposeConfig c = case_for(model);
        const ReposeResult scalar = run_with(PairLoop::scalar, c);
        for (PairLoop loop : loops) {
            const ReposeResult vector = run_with(loop, c);
            BOOST_TEST(vector.pair_loop == pair_loop_name(loop));
            check_identical(scalar, vector, model + " on " + pair_loop_name(loop));
        }
    }
}

BOOST_AUTO_TEST_CASE(the_linear_spring_clipped_in_tension_matches_too) {
    ReposeConfig c = case_for("LSD-coulomb-linear");
    c.particle_particle.lsd_clip_tension = true;
    const ReposeResult scalar = run_with(PairLoop::scalar, c);
    for (PairLoop loop : vector_loops()) check_identical(scalar, run_with(loop, c), std::string("clipped on ") + pair_loop_name(loop));
}

BOOST_AUTO_TEST_CASE(two_threads_on_the_vector_loop_match_one_thread_scalar) {
    ReposeConfig c = case_for("HSD-linear-linear+C");
    const ReposeResult scalar = run_with(PairLoop::scalar, c);
    c.numerics.threads = 2;
    for (PairLoop loop : vector_loops()) {
        const ReposeResult vector = run_with(loop, c);
        BOOST_TEST(vector.threads == 2);
        check_identical(scalar, vector, std::string("two threads on ") + pair_loop_name(loop));
    }
}

BOOST_AUTO_TEST_CASE(runs_the_kernels_do_not_cover_take_the_scalar_loop) {
    const std::vector<PairLoop> loops = vector_loops();
    if (loops.empty()) return;
    ReposeConfig spread = case_for("HSD-coulomb-linear");  // several species: the kernel broadcasts one
    spread.geometry.size_spread = 0.2;
    spread.numerics.benchmark_steps = 10;
    ReposeConfig ledger = case_for("HSD-coulomb-linear");
    ledger.numerics.benchmark_steps = 10;
    ledger.numerics.energy_ledger = true;
    ReposeConfig mindlin = ledger;  // a law not yet vector-ready
    mindlin.numerics.energy_ledger = false;
    mindlin.model = parse_combination("HSD-mindlin-linear");
    for (const ReposeConfig* c : {&spread, &ledger, &mindlin}) BOOST_TEST(run_with(loops.back(), *c).pair_loop == "scalar");
}

BOOST_AUTO_TEST_CASE(the_build_label_names_the_processs_pair_loop) {
    const std::string label = build_label();
    BOOST_TEST(label.find(std::string("pair loop ") + build_info().pair_loop) != std::string::npos);
    BOOST_TEST(pair_loop_supported(PairLoop::scalar));
    BOOST_CHECK_THROW(set_pair_loop(static_cast<PairLoop>(7)), InvalidParameter);
}
