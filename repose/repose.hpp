// The lifted-cylinder angle-of-repose test (Mudarisov et al. 2025, section 2.3):
// fill the cylinder on its base -> settle -> lift at constant speed until its bottom clears the heap ->
// settle -> measure the heap. One call runs one test for one contact model and seed.
#pragma once

#include "config.hpp"
#include "energy_ledger.hpp"
#include "measure.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace soildem {

struct ReposeResult {
    HeapMeasurement heap;
    std::size_t particles_generated = 0;  ///< before trimming the fill to its height
    std::size_t particles_inserted = 0;   ///< in the cylinder once filled and trimmed
    std::size_t particles_on_base = 0;
    std::size_t particles_spilled = 0;    ///< fell off the base's edge
    std::size_t particles_carried = 0;    ///< still inside the cylinder when the lift ended (held by the walls)
    long steps = 0;
    double dt = 0;                        ///< [s]
    double critical_dt = 0;               ///< shortest contact time / 10 [s]: a larger user dt is refused
    double simulated_time = 0;            ///< [s]
    double wall_time = 0;                 ///< [s]
    double fill_wall_time = 0;            ///< [s] of wall_time: the fill and its settles (stage times for benchmarks)
    double lift_wall_time = 0;            ///< [s] the lift
    double final_settle_wall_time = 0;    ///< [s] the final settle and the measurement
    double particle_steps_per_s = 0;
    double fill_time = 0;                 ///< [s] simulated: the pour (or the layers) until the last particle landed
    double fill_settle_time = 0, lift_time = 0, final_settle_time = 0;  ///< [s] simulated, per stage
    double fill_peak_overlap_fraction = 0;  ///< largest overlap / radius during the fill's first stage (impacts)
    double design_impact_speed = 0;         ///< [m/s] the impact speed a Hertz time step was chosen for (the run's limit)
    double fill_peak_impact_speed = 0;      ///< [m/s] fastest approach at a contact's onset, fill and its settles
    double heap_peak_impact_speed = 0;      ///< [m/s] the same from the lift to the end (the collapse)
    PackingMeasurement packing;           ///< the settled, trimmed fill before the lift
    long bonds_formed = -1, bonds_intact = -1;  ///< parallel bonds formed after the fill and holding at the end
                                                ///< (-1: the model has none)
    std::vector<double> settle_time, settle_height;  ///< H [m] every 10 ms of the final settle, from its start [s]
    bool fill_settled = false, final_settled = false;  ///< kinetic-energy threshold reached in time
    int threads = 1;
    std::string pair_loop = "scalar";     ///< the pair loop the run used (simd/pair_loop.hpp)
    long neighbour_rebuilds = 0;          ///< Verlet-list rebuilds over the run
    std::size_t neighbour_pairs = 0;      ///< pairs in the list at the end
    std::size_t contacts = 0;             ///< pairs exerting a force at the end
    std::optional<EnergyTerms> energy;    ///< the energy ledger at the end (numerics.energy_ledger only)
    // the benchmark case (numerics.benchmark_steps > 0): the settled fill, timed for a fixed number of steps
    double benchmark_wall_time = 0;       ///< [s]
    double benchmark_particle_steps_per_s = 0;
    std::vector<Vec3> fill_position;      ///< the packing after the fill (for a peer code's identical case)
    std::vector<double> fill_radius;
    // final state of the particles on the base (carried ones excluded); the benchmark case: every live particle
    std::vector<Vec3> position, velocity, angular_velocity;
    std::vector<double> radius;
};

/// Progress: stage name, simulated time [s], stage's kinetic energy per particle [J].
using ProgressFn = std::function<void(const std::string& stage, double t, double energy_per_particle)>;

/// The impact speed a Hertz time step is chosen for [m/s]: numerics.design_speed when set, else the fastest a
/// sphere can fall in this protocol, sqrt(v0^2 + 2 g h) from the highest point it starts at - the poured fill's
/// inlet top when the packing reaches the fill height (h = fill_height + pour_drop_height + 2 d_max, v0 =
/// pour_speed; 1.27 m/s for the paper's case), the lattice's top layer (h = fill_height, v0 = 0) - to the base.
/// A sphere's own fall, not two spheres closing head-on: the run checks every impact against it
/// (Engine::set_impact_speed_limit) and stops naming numerics.design_speed if one is faster.
double design_impact_speed(const ReposeConfig&);
/// Automatic time step for a configuration: shortest contact duration over the pair types at
/// design_impact_speed, divided by numerics.steps_per_contact, and never above 0.2 Rayleigh times for HSD.
double automatic_time_step(const ReposeConfig&);
/// Shortest contact duration over the pair types / 10 (the largest dt soildem accepts).
double time_step_bound(const ReposeConfig&);

/// The longest simulated time the protocol's caps allow [s]: fill_max_time + 2 fill_settle_max_time +
/// lift_max_height / lift_speed + settle_max_time (the lattice fill takes no fill time; a benchmark run,
/// numerics.benchmark_steps > 0, ends after the fill's settles: plan_run adds its timed steps). run_repose refuses a run whose steps (this / dt) exceed
/// numerics.max_steps before it starts.
double protocol_time_bound(const ReposeConfig&);

/// The lattice fill (FillMethod::lattice): a simple cubic lattice of spacing 1.02 d_max inside the cylinder
/// (centres at most r_cyl - 0.52 d_max from the axis), layers from z = 0.51 d_max up to a top at most
/// fill_height. The fill jitters each centre by up to 1 % of d_max horizontally, so the columns give way.
struct LatticeFill {
    double spacing = 0, first_z = 0;
    int layers = 0;
    std::vector<std::pair<double, double>> layer;  ///< one layer's (x, y)
    std::size_t sites() const { return layer.size() * static_cast<std::size_t>(layers); }
};
inline LatticeFill lattice_fill(const Geometry& g, double fill_height) {
    LatticeFill f;
    const double d_max = g.particle_diameter * (1 + g.size_spread);
    f.spacing = 1.02 * d_max;
    f.first_z = 0.51 * d_max;
    f.layers = std::max(0, static_cast<int>(std::floor((fill_height - 0.5 * d_max - f.first_z) / f.spacing)) + 1);
    const double r_inner = 0.5 * g.cylinder_diameter - 0.52 * d_max;
    // at most 2000 sites from the axis: a layer of 1.26e7 sites, beyond kMaxParticles, which is then refused
    const int half = static_cast<int>(std::min(r_inner / f.spacing, 2000.0));
    for (int ix = -half; ix <= half; ++ix)
        for (int iy = -half; iy <= half; ++iy)
            if (std::hypot(ix * f.spacing, iy * f.spacing) <= r_inner) f.layer.emplace_back(ix * f.spacing, iy * f.spacing);
    return f;
}

/// The particles the fill needs: 0.60 of the cylinder's volume up to fill_height in spheres of particle_diameter
/// (the fill's pool is this times fill_overfill; the run plan's particle count); the lattice fill's sites.
inline double estimated_fill_particles(const ReposeConfig& c) {
    if (c.protocol.fill == FillMethod::lattice) return static_cast<double>(lattice_fill(c.geometry, c.protocol.fill_height).sites());
    const double d = c.geometry.particle_diameter, r_cyl = 0.5 * c.geometry.cylinder_diameter;
    const double fill_volume = M_PI * r_cyl * r_cyl * c.protocol.fill_height;
    return 0.60 * fill_volume / (M_PI * d * d * d / 6);
}

/// What a run will cost at most, known before it starts: its time step, the protocol's simulated-time bound,
/// the steps that allows, the particles the fill needs (0.60 of the fill volume in spheres of the mean size)
/// and the wall time those particle-steps take at kPlannedParticleStepsPerSecond.
struct RunPlan {
    double dt = 0;                 ///< [s]
    double simulated_time = 0;     ///< protocol_time_bound [s]
    double steps = 0;              ///< simulated_time / dt
    double particles = 0;          ///< estimated
    double wall_time = 0;          ///< particles x steps / kPlannedParticleStepsPerSecond [s], an upper estimate
    double step_limit = 0;         ///< numerics.max_steps (or its default)
};
/// Hertz-Mindlin with rolling resistance on one core of the AMD EPYC machine: 4.4 M particle-steps/s (README,
/// Performance); the plan's wall time is an estimate at this rate, not a measurement.
constexpr double kPlannedParticleStepsPerSecond = 4.4e6;
/// The most particles a repose fill may need: 1e7, ~20 GB at the ~2 kB a particle measured (README, Performance).
constexpr double kMaxParticles = 1e7;

/// The plan of a validated configuration; throws InvalidParameter for a user dt above the stable bound.
RunPlan plan_run(const ReposeConfig&);

/// Throws InvalidParameter if the plan's steps exceed its step limit (the estimate in the message) or its fill
/// needs more than kMaxParticles.
/// The message names the field that made the run long (a protocol cap or what set the time step).
void check_run_length(const ReposeConfig&, const RunPlan&);

ReposeResult run_repose(const ReposeConfig&, const ProgressFn& progress = {});

}  // namespace soildem
