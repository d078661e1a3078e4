// The vector pair loops (repose/simd/) against the scalar loop on the same runs: every vector-ready model poured
// into the reduced case and then 2000 steps at rest, once per loop this CPU has. The reference is the scalar
// loop itself, and the tolerance is zero: the packs compute each lane with the scalar operations in the scalar
// order, so positions, velocities and angular velocities must agree in every bit (memcmp, which also tells -0.0
// from +0.0), and so must the step, contact and list-rebuild counts and the peak impact and overlap.
// A CPU without AVX2 runs only the scalar cases (and says so).
#define BOOST_TEST_MODULE pair_loop
#include <boost/test/unit_test.hpp>

#include "reduced_case.hpp"
#include "repose/build_info.hpp"
#include "repose/config.hpp"
#include "repose/repose.hpp"
#include "repose/simd/pair_loop.hpp"

#include <cstring>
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

/// The reduced case for `model`, with cohesion reaching across a 0.2 mm gap (pairs that pull without touching).
ReposeConfig case_for(const std::string& model) {
    ReposeConfig c = test::reduced_case();
    c.model = parse_combination(model);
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

}  // namespace

BOOST_AUTO_TEST_CASE(every_vector_ready_model_matches_the_scalar_loop_bit_for_bit) {
    const std::vector<PairLoop> loops = vector_loops();
    for (const char* model : {"LSD-coulomb-none", "LSD-coulomb-constant", "LSD-coulomb-linear", "HSD-coulomb-none",
                              "HSD-coulomb-constant", "HSD-coulomb-linear"}) {
        const ReposeConfig c = case_for(model);
        const ReposeResult scalar = run_with(PairLoop::scalar, c);
        for (PairLoop loop : loops) {
            const ReposeResult vector = run_with(loop, c);
            BOOST_TEST(vector.pair_loop == pair_loop_name(loop));
            check_identical(scalar, vector, std::string(model) + " on " + pair_loop_name(loop));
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
    ReposeConfig c = case_for("HSD-coulomb-linear");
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
