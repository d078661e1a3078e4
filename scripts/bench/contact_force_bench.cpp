// Nanoseconds per contact-force evaluation (Combination::force) for each of the paper's 17 combinations.
//
// The contact is a realistic loaded one: two Table 3 spheres (E 1.4 MPa, nu 0.35, d 5 mm, 2650 kg/m^3,
// mu_s 0.75, mu_d 0.25, eps 0.5; cohesion parameters of the order the study uses). The kinematics come from
// a seeded pseudo-random but smooth trajectory: the overlap oscillates between about 20 and 100 um (always in
// contact, so every law does its work), with s_dot its true rate, a tangential slip velocity that turns in
// the tangent plane and changes size, a slowly wobbling normal and a rolling velocity. The history is carried
// from call to call, so the stateful laws (HLS, linear spring Coulomb, Mindlin, JKR) follow a real path.
#include "contact_laws/registry.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace soildem;

constexpr std::size_t kSamples = 4096;  // a power of two: the index wraps with a mask

std::vector<Kinematics> trajectory(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const double dt = 5e-7;       // [s], about contact time / 2000 for this material
    const double s_mid = 6e-5, s_amp = 4e-5;
    const double omega = 2 * M_PI / (600 * dt);  // one load-unload cycle per 600 steps
    const double phase_noise = 0.3;
    std::vector<Kinematics> out(kSamples);
    double phase = 0, slip_angle = 0, slip_size = 0.05;
    Vec3 n = Vec3::UnitZ();
    for (std::size_t i = 0; i < kSamples; ++i) {
        phase += omega * dt * (1 + phase_noise * u(rng));
        Kinematics& k = out[i];
        k.dt = dt;
        k.s = s_mid + s_amp * std::sin(phase);
        k.s_dot = s_amp * omega * std::cos(phase);
        // the normal wobbles a little (so the stored tangential vectors are rotated onto the plane)
        n = (n + 0.002 * Vec3(u(rng), u(rng), u(rng))).normalized();
        k.n = n;
        slip_angle += 0.05 * u(rng);
        slip_size = std::clamp(slip_size * (1 + 0.1 * u(rng)), 1e-3, 0.2);
        const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
        k.v_t = slip_size * (std::cos(slip_angle) * e1 + std::sin(slip_angle) * e2);
        const Vec3 w(u(rng), u(rng), u(rng));
        k.w_roll = 20 * (w - w.dot(n) * n);
    }
    return out;
}

template <class Model>
void bench_force(benchmark::State& state) {
    Material soil;  // Table 3
    const double r = 2.5e-3;
    const double m = soil.density * 4.0 / 3.0 * M_PI * r * r * r;
    InteractionSpec spec;  // Table 3: eps 0.5, mu_s 0.75, mu_d 0.25
    spec.force_fraction = 0.5;
    spec.stiffness_fraction = 0.1;
    spec.adhesive_distance = 2e-5;
    spec.work_of_adhesion = 9.5;
    const PairMaterial mat = mix(soil, soil);
    const PairGeometry geo = sphere_sphere(r, m, r, m);
    const typename Model::Params params = Model::make(mat, geo, spec);
    typename Model::History history{};
    const std::vector<Kinematics> path = trajectory(20240611);
    std::size_t i = 0;
    double sink = 0;
    for (auto _ : state) {
        const ContactForce f = Model::force(params, history, path[i]);
        i = (i + 1) & (kSamples - 1);
        benchmark::DoNotOptimize(f);
        sink += f.normal;
    }
    benchmark::DoNotOptimize(sink);
    state.SetItemsProcessed(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
    for (const auto& row : paper_combinations()) {
        dispatch(row.choice, [&]<class Model>() {
            benchmark::RegisterBenchmark((row.id + " " + row.name).c_str(), bench_force<Model>);
        });
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
