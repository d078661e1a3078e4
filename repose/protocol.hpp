// The test protocol, compiled once per contact model. Included only by repose/instantiate_*.cpp (which
// compile the models in parallel) and declared for repose.cpp's dispatch.
#pragma once

#include "engine.hpp"
#include "repose.hpp"
#include "settle.hpp"

#include <chrono>
#include <random>

namespace soildem {

template <class Model>
ReposeResult run_protocol(const ReposeConfig& cfg, const ProgressFn& progress, double dt);

namespace detail {

/// Diameters of the size classes: one for a monodisperse fill, otherwise 5 classes spread uniformly over
/// d (1 +- size_spread).
inline std::vector<double> size_classes(const Geometry& g) {
    if (g.size_spread == 0) return {g.particle_diameter};
    std::vector<double> d;
    for (int k = 0; k < 5; ++k) d.push_back(g.particle_diameter * (1 + g.size_spread * (k - 2) / 2.0));
    return d;
}

/// Positions of one insertion layer: a square lattice inside the cylinder, spacing 1.08 d_max.
inline std::vector<std::pair<double, double>> insertion_layer(const Geometry& g, double d_max) {
    const double a = 1.08 * d_max;
    const double r_inner = 0.5 * g.cylinder_diameter - 0.5 * d_max - 0.04 * d_max;
    std::vector<std::pair<double, double>> layer;
    const int half = static_cast<int>(r_inner / a) + 1;
    for (int ix = -half; ix <= half; ++ix)
        for (int iy = -half; iy <= half; ++iy)
            if (std::hypot(ix * a, iy * a) <= r_inner) layer.emplace_back(ix * a, iy * a);
    return layer;
}

template <class Model>
std::vector<typename Model::Params> pair_table(const ReposeConfig& cfg, const std::vector<double>& sizes,
                                               const Material* wall, const InteractionSpec& spec) {
    std::vector<typename Model::Params> t;
    const double rho = cfg.particle.density;
    auto mass = [rho](double r) { return rho * 4.0 / 3.0 * M_PI * r * r * r; };
    for (double da : sizes) {
        const double ra = 0.5 * da;
        if (wall) {
            t.push_back(Model::make(mix(cfg.particle, *wall), sphere_wall(ra, mass(ra)), spec));
            continue;
        }
        for (double db : sizes) {
            const double rb = 0.5 * db;
            t.push_back(Model::make(mix(cfg.particle, cfg.particle), sphere_sphere(ra, mass(ra), rb, mass(rb)), spec));
        }
    }
    return t;
}

}  // namespace detail

template <class Model>
ReposeResult run_protocol(const ReposeConfig& cfg, const ProgressFn& progress, double dt) {
    using clock = std::chrono::steady_clock;
    const auto started = clock::now();
    const Geometry& g = cfg.geometry;
    const Protocol& pr = cfg.protocol;
    const std::vector<double> sizes = detail::size_classes(g);
    const double d_mean = g.particle_diameter;

    ReposeResult res;
    res.dt = dt;
    res.design_impact_speed = design_impact_speed(cfg);
    const long check = std::max(1L, static_cast<long>(1e-3 / dt));  // steps per simulated millisecond: the stages'
                                                                     // tests run this often
    res.critical_dt = time_step_bound(cfg);
    const double r_cyl = 0.5 * g.cylinder_diameter;
    const double estimate = estimated_fill_particles(cfg);
    // Particle pool: created dead, brought in layer by layer (the sizes are drawn here, from the seed).
    const double d_max = *std::max_element(sizes.begin(), sizes.end());
    const auto layer = detail::insertion_layer(g, d_max);
    std::mt19937_64 rng(cfg.seed);
    std::uniform_real_distribution<double> jitter(-0.03 * d_max, 0.03 * d_max);
    std::uniform_int_distribution<int> pick(0, static_cast<int>(sizes.size()) - 1);
    Particles particles;
    // the pour also has up to ~0.1 s of feed in the air when the surface reaches the fill height
    const double m_mean = cfg.particle.density * M_PI * d_mean * d_mean * d_mean / 6;
    const std::size_t in_flight = pr.fill == FillMethod::pour ? static_cast<std::size_t>(pr.pour_rate * 0.1 / m_mean) : 0;
    const LatticeFill lattice = pr.fill == FillMethod::lattice ? lattice_fill(g, pr.fill_height) : LatticeFill{};
    const std::size_t pool = pr.fill == FillMethod::lattice
                                 ? lattice.sites()
                                 : static_cast<std::size_t>(pr.fill_overfill * estimate) + 2 * layer.size() + in_flight;
    for (std::size_t i = 0; i < pool; ++i) {
        const int sp = pick(rng);
        particles.add(Vec3(0, 0, -1), 0.5 * sizes[sp], cfg.particle.density, sp);
        particles.alive.back() = 0;
    }
    res.particles_generated = 0;

    Engine<Model> engine(std::move(particles), detail::pair_table<Model>(cfg, sizes, nullptr, cfg.particle_particle),
                         detail::pair_table<Model>(cfg, sizes, &cfg.cylinder_wall, cfg.particle_cylinder),
                         detail::pair_table<Model>(cfg, sizes, &cfg.base_wall, cfg.particle_base),
                         static_cast<int>(sizes.size()), dt, cfg.numerics.skin, cfg.numerics.max_overlap_fraction,
                         Vec3(0, 0, -kGravity));
    engine.cylinder().radius = r_cyl;
    engine.cylinder().bottom = 0;
    engine.cylinder().height = g.cylinder_height + 4 * d_max;  // a short funnel above the rim while filling
    engine.base().radius = 0.5 * g.base_diameter;
    engine.set_floor(-3 * d_mean);
    if (cfg.numerics.energy_ledger)
        engine.enable_energy_ledger(cfg.numerics.energy_tolerance,
                                    std::string("the time step is too large for the stiffness: lower numerics.dt or raise "
                                                "numerics.steps_per_contact") +
                                        (is_hertzian(Model::Normal::info)
                                             ? " (a Hertz contact: or set numerics.design_speed above the " +
                                                   format_value(design_impact_speed(cfg)) + " m/s its step was chosen for)"
                                             : std::string()) +
                                        ", or raise numerics.energy_tolerance",
                                    check);
    engine.prime();

    auto report = [&](const std::string& stage, double e) {
        if (progress) progress(stage, engine.time(), e);
    };
    auto mean_energy = [&] {
        const std::size_t n = engine.particles().count_alive();
        return n ? engine.kinetic_energy() / n : 0.0;
    };
    auto finish = [&] {  // the run's counters, whichever way it ends
        res.steps = engine.steps();
        res.neighbour_rebuilds = engine.rebuilds();
        res.neighbour_pairs = engine.pairs();
        res.contacts = engine.contacts();
        res.pair_loop = engine.pair_loop_used();
        if (engine.energy_ledger_on()) res.energy = engine.energy_terms();
        res.simulated_time = engine.time();
        res.wall_time = std::chrono::duration<double>(clock::now() - started).count();
        res.particle_steps_per_s = res.wall_time > 0 ? engine.particle_steps() / res.wall_time : 0;
#ifdef _OPENMP
        res.threads = omp_get_max_threads();
#endif
    };
    // The fill's settles: until the mean kinetic energy falls below the threshold (after the minimum time),
    // at most protocol.fill_settle_max_time; true if it did.
    auto settle_fill = [&](double& stage_time) {
        const double t0 = engine.time();
        for (long k = 1;; ++k) {
            engine.step();
            if (k % check) continue;
            const double e = mean_energy();
            if (k % (50 * check) == 0) report("fill", e);
            const double t = engine.time() - t0;
            const bool rest = t >= pr.settle_min_time && e < pr.settle_energy;
            if (rest || t >= pr.fill_settle_max_time) {
                stage_time += t;
                return rest;
            }
        }
    };
    // The final settle: until the heap stops changing (settle.hpp), at most protocol.settle_max_time; every
    // 10 ms H is recorded. True if it settled.
    auto settle_heap = [&](double& stage_time) {
        const double t0 = engine.time();
        SettleMonitor monitor(pr.settle_window, pr.settle_height_tolerance, pr.settle_energy, 1.5 * d_mean);
        std::vector<Vec3> x;
        std::vector<double> r;
        for (long k = 1;; ++k) {
            engine.step();
            if (k % check) continue;
            const double t = engine.time() - t0;
            if (k % (50 * check) == 0) report("settle", mean_energy());
            if ((k / check) % 10) {
                if (t >= pr.settle_max_time) break;
                continue;
            }
            const Particles& q = engine.particles();
            x.clear();
            r.clear();
            double energy = 0;
            std::size_t above = 0;
            const double base_r = 0.5 * g.base_diameter;
            for (std::size_t i = 0; i < q.size(); ++i) {
                if (!q.alive[i] || (engine.cylinder().present && q.x[i].z() >= engine.cylinder().bottom)) continue;
                x.push_back(q.x[i]);
                r.push_back(q.radius[i]);
                // every particle but those of the base layer on the base (a sphere falling off the edge counts)
                const bool base_layer = q.x[i].z() <= d_mean && q.x[i].z() > 0.5 * q.radius[i] &&
                                        std::hypot(q.x[i].x(), q.x[i].y()) <= base_r;
                if (!base_layer) {
                    energy += q.kinetic_energy(i);
                    ++above;
                }
            }
            const HeapMeasurement h = measure_heap(x, r, {g.base_diameter, d_mean, pr.fill_height, g.cylinder_diameter}, 0);
            res.settle_time.push_back(t);
            res.settle_height.push_back(h.height);
            const bool steady = monitor.add({t, h.height, above ? energy / above : 0.0, h.profile_z});
            if (t >= pr.settle_min_time && steady) {
                stage_time += t;
                return true;
            }
            if (t >= pr.settle_max_time) break;
        }
        stage_time += engine.time() - t0;
        return false;
    };

    // 1. fill (to above the fill height), settle, trim everything whose top is above the fill height, settle
    //    again. The first stage of either method ends when the packing tops the fill height and the last
    //    particles have landed.
    // A Hertz contact's duration shortens with the impact speed (t_c ~ v^-1/5): its time step was chosen for
    // impacts up to numerics.design_speed, so a faster one stops the run (the linear laws' t_c does not depend on it)
    if (is_hertzian(Model::Normal::info))
        engine.set_impact_speed_limit(design_impact_speed(cfg),
                                      std::string("impact the Hertz time step was chosen for (") +
                                          (cfg.numerics.design_speed > 0 ? "numerics.design_speed = " + format_value(cfg.numerics.design_speed)
                                                                         : std::string("numerics.design_speed = 0: the protocol's fastest fall")) +
                                          "); set numerics.design_speed above that impact's speed");
    engine.reset_peak_overlap();
    engine.reset_peak_impact_speed();
    const double fill_t0 = engine.time();
    if (pr.fill == FillMethod::pour) {
        // An inlet: a disk of radius r_inlet whose sphere centres span 2 d_max in height, its bottom
        // pour_drop_height above the surface. The surface is the third-highest top of the particles below the
        // inlet slower than 5 cm/s (so one sphere at the apex of a bounce does not lift it); it only rises.
        // Every millisecond the mass fed since the last one is inserted at uniformly random positions in the
        // inlet, each tried up to 20 times against every live particle; what finds no room waits for the next
        // millisecond (at most 10 particles' worth waits: the inlet does not release a backlog in a burst).
        const double r_inlet = 0.5 * g.cylinder_diameter - 0.54 * d_max;
        std::uniform_real_distribution<double> unit(-1.0, 1.0), height(0.0, 2 * d_max);
        engine.cylinder().height = g.cylinder_height + pr.pour_drop_height + 4 * d_max;
        Particles& p = engine.particles();
        std::vector<double> tops;
        std::size_t next = 0;
        double surface = 0, credit = 0, last_insert = -1;
        bool feeding = true;
        for (long k = 0;; ++k) {
            if (k % check == 0) {
                double fastest = 0;
                const double inlet_bottom = surface + pr.pour_drop_height;
                tops.clear();
                for (std::size_t i = 0; i < p.size(); ++i) {
                    if (!p.alive[i]) continue;
                    const double speed = p.v[i].norm();
                    fastest = std::max(fastest, speed);
                    const double top = p.x[i].z() + p.radius[i];
                    if (speed < 0.05 && top < inlet_bottom) tops.push_back(top);
                }
                if (tops.size() >= 3) {
                    std::nth_element(tops.begin(), tops.begin() + 2, tops.end(), std::greater<>());
                    surface = std::max(surface, tops[2]);
                }
                if (surface >= pr.fill_height + 0.5 * d_max) feeding = false;
                const bool landed = fastest < 0.1 || engine.time() - last_insert > 0.05;
                if (!feeding && landed) break;
                if (engine.time() - fill_t0 > pr.fill_max_time)
                    throw Unstable("fill: the pour has not reached protocol.fill_height = " + std::to_string(pr.fill_height) +
                                   " m after protocol.fill_max_time = " + std::to_string(pr.fill_max_time) +
                                   " s (surface at " + std::to_string(surface) + " m); raise pour_rate or fill_max_time");
                if (feeding) {
                    credit = std::min(credit + pr.pour_rate * (k == 0 ? 0.0 : check * dt), 10 / p.inv_mass[next < p.size() ? next : 0]);
                    const double z0 = surface + pr.pour_drop_height;
                    while (next < p.size() && credit >= 1 / p.inv_mass[next]) {
                        bool placed = false;
                        for (int attempt = 0; attempt < 20 && !placed; ++attempt) {
                            double x, y;
                            do {
                                x = r_inlet * unit(rng);
                                y = r_inlet * unit(rng);
                            } while (x * x + y * y > r_inlet * r_inlet);
                            const Vec3 at(x, y, z0 + p.radius[next] + height(rng));
                            bool free = true;
                            for (std::size_t i = 0; i < p.size() && free; ++i)
                                free = !p.alive[i] || (p.x[i] - at).norm() >= p.radius[i] + p.radius[next];
                            if (!free) continue;
                            credit -= 1 / p.inv_mass[next];
                            engine.place(next++, at, Vec3(0, 0, -pr.pour_speed));
                            placed = true;
                        }
                        if (!placed) break;
                        last_insert = engine.time();
                    }
                    if (next == p.size())
                        throw Unstable("fill: the particle pool ran out before reaching the fill height; raise protocol.fill_overfill");
                    if (k % (100 * check) == 0) report("fill", mean_energy());
                }
            }
            engine.step();
        }
        res.particles_generated = next;
    } else if (pr.fill == FillMethod::lattice) {
        // lattice: every site at once, at rest, each centre jittered horizontally by up to 1 % of d_max
        std::uniform_real_distribution<double> nudge(-0.01 * d_max, 0.01 * d_max);
        std::size_t next = 0;
        for (int l = 0; l < lattice.layers; ++l)
            for (const auto& [x, y] : lattice.layer) {
                const double jx = nudge(rng), jy = nudge(rng);
                engine.place(next++, Vec3(x + jx, y + jy, lattice.first_z + l * lattice.spacing), Vec3::Zero());
            }
        res.particles_generated = next;
    } else
    // layers: insert two lattice layers at a time just above the packing once the previous ones have
    // landed (slow enough). Dropping a whole column at once would hit the soft (1.4 MPa) bottom layers at
    // ~1.5 m/s with overlaps beyond 20 % of a radius.
    {
        std::size_t next = 0;
        const double a = 1.08 * d_max;
        double last_insert = -1;
        for (long k = 0;; ++k) {
            if (k % check == 0) {
                const Particles& p = engine.particles();
                double top = 0, fastest = 0;
                for (std::size_t i = 0; i < p.size(); ++i) {
                    if (!p.alive[i]) continue;
                    top = std::max(top, p.x[i].z() + p.radius[i]);
                    fastest = std::max(fastest, p.v[i].norm());
                }
                const bool landed = fastest < 0.1 || engine.time() - last_insert > 0.05;
                if (top >= pr.fill_height + 0.5 * d_max && landed) break;
                if (engine.time() - fill_t0 > pr.fill_max_time)
                    throw Unstable("fill: the layers have not reached protocol.fill_height after protocol.fill_max_time = " +
                                   std::to_string(pr.fill_max_time) + " s");
                if (last_insert < 0 || landed) {
                    if (next + 2 * layer.size() > p.size())
                        throw Unstable("fill: the particle pool ran out before reaching the fill height; raise protocol.fill_overfill");
                    for (int l = 0; l < 2; ++l)
                        for (const auto& [x, y] : layer) {
                            const double z = top + 0.55 * d_max + 0.1 * d_max + l * a;
                            engine.place(next++, Vec3(x + jitter(rng), y + jitter(rng), z + jitter(rng)), Vec3(0, 0, -0.1));
                        }
                    last_insert = engine.time();
                    report("fill", mean_energy());
                }
            }
            engine.step();
        }
        res.particles_generated = next;
    }
    res.fill_time = engine.time() - fill_t0;
    res.fill_peak_overlap_fraction = engine.peak_overlap_fraction();
    settle_fill(res.fill_settle_time);
    {
        const Particles& q = engine.particles();
        double top = 0;
        for (std::size_t i = 0; i < q.size(); ++i)
            if (q.alive[i]) top = std::max(top, q.x[i].z() + q.radius[i]);
        // the pour's check; the layered fill is kept as it was (in a narrow cylinder its layers can settle
        // a diameter or more below the fill height, which the studies made with it include)
        if (pr.fill == FillMethod::pour && top < pr.fill_height - d_max)
            throw Unstable("fill: the settled packing's top is at " + std::to_string(top) + " m, below protocol.fill_height - d = " +
                           std::to_string(pr.fill_height - d_max) + " m: the fill stopped short");
    }
    {
        Particles& p = engine.particles();
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.alive[i] && p.x[i].z() + p.radius[i] > pr.fill_height) engine.remove(i);
    }
    engine.compact();  // drop the unused pool and the trimmed particles from every loop
    engine.cylinder().height = g.cylinder_height;
    res.particles_inserted = engine.particles().count_alive();
    const std::size_t spilled_while_filling = engine.spilled();
    res.fill_settled = settle_fill(res.fill_settle_time);

    {
        const Particles& q = engine.particles();
        for (std::size_t i = 0; i < q.size(); ++i)
            if (q.alive[i]) {
                res.fill_position.push_back(q.x[i]);
                res.fill_radius.push_back(q.radius[i]);
            }
        res.packing = measure_packing(res.fill_position, res.fill_radius, cfg.particle.density, r_cyl, pr.fill_height, d_mean);
    }
    const auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
    res.fill_wall_time = since(started);
    const auto lift_started = clock::now();
    res.fill_peak_impact_speed = engine.peak_impact_speed();
    engine.reset_peak_impact_speed();
    // a parallel bond forms between the settled fill's touching (or near) particles, before the lift
    if constexpr (Model::has_bond) res.bonds_formed = static_cast<long>(engine.form_bonds(cfg.particle_particle.bond_formation_gap));
    if (cfg.numerics.benchmark_steps > 0) {
        const auto t0 = clock::now();
        const double work0 = engine.particle_steps();
        for (long k = 0; k < cfg.numerics.benchmark_steps; ++k) engine.step();
        res.benchmark_wall_time = std::chrono::duration<double>(clock::now() - t0).count();
        res.benchmark_particle_steps_per_s = (engine.particle_steps() - work0) / res.benchmark_wall_time;
        const Particles& p = engine.particles();  // the state the timed steps reached (a pair loop's check compares it)
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.alive[i]) {
                res.position.push_back(p.x[i]);
                res.velocity.push_back(p.v[i]);
                res.angular_velocity.push_back(p.w[i]);
                res.radius.push_back(p.radius[i]);
            }
        finish();
        return res;
    }

    // 2. lift at constant speed until the bottom clears the heap (and nothing is left inside)
    engine.cylinder().velocity = pr.lift_speed;
    {
        const double t0 = engine.time();
        for (long k = 1;; ++k) {
            engine.step();
            if (k % check) continue;
            const Particles& p = engine.particles();
            const CylinderWall& c = engine.cylinder();
            double heap_top = 0;
            bool inside = false;
            for (std::size_t i = 0; i < p.size(); ++i) {
                if (!p.alive[i]) continue;
                if (p.x[i].z() >= c.bottom) inside = true;
                else heap_top = std::max(heap_top, p.x[i].z() + p.radius[i]);
            }
            if (k % (50 * check) == 0) report("lift", mean_energy());
            if ((!inside && c.bottom >= heap_top + pr.lift_clearance) || c.bottom >= pr.lift_max_height) break;
        }
        res.lift_time = engine.time() - t0;
        res.lift_wall_time = since(lift_started);
    }
    engine.cylinder().velocity = 0;
    {  // a cylinder with nothing left inside is taken away; one still holding particles stays where it stopped
        const Particles& q = engine.particles();
        bool inside = false;
        for (std::size_t i = 0; i < q.size(); ++i) inside |= q.alive[i] && q.x[i].z() >= engine.cylinder().bottom;
        engine.cylinder().present = inside;
    }

    // 3. settle the heap and measure it
    const auto settle_started = clock::now();
    res.final_settled = settle_heap(res.final_settle_time);
    res.heap_peak_impact_speed = engine.peak_impact_speed();
    if constexpr (Model::has_bond) res.bonds_intact = static_cast<long>(engine.bonds_intact());

    const Particles& p = engine.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.alive[i]) continue;
        if (engine.cylinder().present && p.x[i].z() >= engine.cylinder().bottom) {
            ++res.particles_carried;
            continue;
        }
        res.position.push_back(p.x[i]);
        res.velocity.push_back(p.v[i]);
        res.angular_velocity.push_back(p.w[i]);
        res.radius.push_back(p.radius[i]);
    }
    res.particles_on_base = res.position.size();
    // counted independently of the survivors, so inserted = on base + spilled + carried is a check
    res.particles_spilled = engine.spilled() - spilled_while_filling;
    res.heap = measure_heap(res.position, res.radius, {g.base_diameter, d_mean, pr.fill_height, g.cylinder_diameter},
                            res.particles_spilled,
                            res.particles_inserted ? static_cast<double>(res.particles_carried) / res.particles_inserted : 0);
    res.final_settle_wall_time = since(settle_started);
    finish();
    report("done", mean_energy());
    return res;
}

}  // namespace soildem
