// The DEM engine, compiled once per contact model (no virtual calls, no branches on the model inside
// the loops). Velocity Verlet for translation and rotation, gravity, a linked-cell Verlet list with a
// skin, per-contact histories carried across list rebuilds, and the same laws for particle-particle and
// particle-wall contacts.
//
// Determinism: pair forces are computed (in parallel) into per-pair slots and then summed onto particles
// in pair order, so a run is bit-identical for any thread count.
//
// The energy ledger (energy_ledger.hpp) is a second instantiation of the force loop (the Ledger template
// argument of step_with, compute_forces, pair_contact, wall_contact): off, the loop is the one it always was.
#pragma once

#include "energy_ledger.hpp"
#include "history_store.hpp"
#include "neighbour_list.hpp"
#include "pair_math.hpp"
#include "simd/pair_kernel.hpp"
#include "simd/pair_loop.hpp"
#include "particles.hpp"

#include "contact_laws/cohesion/added_cohesion.hpp"
#include "contact_laws/cohesion/parallel_bond.hpp"
#include "contact_laws/energy.hpp"
#include "contact_laws/material.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace soildem {

template <class Model>
class Engine {
public:
    using Params = typename Model::Params;
    using History = typename Model::History;
    using LawHistories = typename Model::LawHistories;

    /// `pp[a * species + b]`: particle-particle parameters of species a and b; `cyl[a]`, `base[a]`: walls.
    Engine(Particles particles, std::vector<Params> pp, std::vector<Params> cyl, std::vector<Params> base,
           int species, double dt, double skin, double max_overlap_fraction, Vec3 gravity)
        : p_(std::move(particles)), pp_(std::move(pp)), cyl_params_(std::move(cyl)), base_params_(std::move(base)),
          species_(species), dt_(dt), skin_(skin), max_overlap_fraction_(max_overlap_fraction), gravity_(gravity) {
        range_ = 0;
        for (const Params& q : pp_) range_ = std::max(range_, Model::range(q));
        for (const Params& q : pp_) added_on_ = added_on_ || q.added.on;
        wall_range_ = 0;
        for (const Params& q : cyl_params_) wall_range_ = std::max(wall_range_, Model::range(q));
        for (const Params& q : base_params_) wall_range_ = std::max(wall_range_, Model::range(q));
        cyl_walls_ = WallHistories<History>(p_.size());
        base_walls_ = WallHistories<History>(p_.size());
        r_max_ = 0;
        for (double r : p_.radius) r_max_ = std::max(r_max_, r);
        alive_ = p_.count_alive();
    }

    /// Builds the neighbour list and the first forces; call once the walls are placed, before step().
    void prime() {
        pair_loop_ = PairLoop::scalar;
        if constexpr (Model::vector_ready)  // one species: the kernel broadcasts pp_[0]
            if (species_ == 1 && !added_on_ && !ledger_) pair_loop_ = current_pair_loop();
        x_at_build_ = p_.x;
        rebuild();
        if (!ledger_) {
            compute_forces<false>();
            return;
        }
        compute_forces<true>();
        ledger_->start(kinetic_energy());
        ledger_pass(0.5 * dt_);  // the trapezoid's first half step, F(0) . v(0) dt/2
    }

    /// Turns the energy ledger on; call before prime(). Every `check_every` steps it stops the run (Unstable, the
    /// message ending with `why`) once the energy created exceeds `tolerance` times the energy put in.
    void enable_energy_ledger(double tolerance, std::string why, long check_every) {
        ledger_.emplace(tolerance, std::move(why));
        ledger_check_every_ = std::max(1L, check_every);
    }
    bool energy_ledger_on() const { return ledger_.has_value(); }
    /// The ledger's totals now (the ledger must be on).
    EnergyTerms energy_terms() const { return ledger_->terms(kinetic_energy()); }

    static int threads() {
#ifdef _OPENMP
        return omp_get_max_threads();
#else
        return 1;
#endif
    }
    /// The pair loop this run uses (simd/pair_loop.hpp), decided by prime().
    const char* pair_loop_used() const { return pair_loop_name(pair_loop_); }
    /// Sum over steps of the live particles: the work done, for particle-steps per second.
    double particle_steps() const { return particle_steps_; }

    Particles& particles() { return p_; }
    const Particles& particles() const { return p_; }
    CylinderWall& cylinder() { return cylinder_; }
    BaseDisk& base() { return base_; }
    double time() const { return time_; }
    double dt() const { return dt_; }
    long steps() const { return steps_; }
    long rebuilds() const { return rebuilds_; }
    std::size_t pairs() const { return pair_i_.size(); }
    /// Pairs exerting a force at the last force evaluation.
    std::size_t contacts() const { return contacts_; }
    /// Particles below this height are removed and counted as spilled.
    void set_floor(double z) { floor_ = z; }
    std::size_t spilled() const { return spilled_; }
    /// Largest overlap / smaller radius of any contact since the last reset (the impacts a stage produced).
    double peak_overlap_fraction() const { return peak_overlap_; }
    void reset_peak_overlap() { peak_overlap_ = 0; }
    /// Fastest approach (relative normal speed, m/s) of a pair or a particle and a wall at the step it came
    /// within reach (touching, or a cohesion's range) since the last reset: the impacts the time step must
    /// resolve.
    double peak_impact_speed() const { return peak_impact_; }
    void reset_peak_impact_speed() { peak_impact_ = 0; }
    /// A faster impact than `v` stops the run (Unstable, with `why` in the message): the time step was chosen
    /// for impacts up to v. 0: no limit.
    void set_impact_speed_limit(double v, std::string why) {
        impact_limit_ = v;
        impact_why_ = std::move(why);
    }

    /// Removes particle i (e.g. trimming the fill); its contacts end.
    void remove(std::size_t i) {
        if (!p_.alive[i]) return;
        if (ledger_) remove_from_ledger(i);
        p_.alive[i] = 0;
        --alive_;
        p_.v[i].setZero();
        restart(i);
    }

    /// Brings a removed (or not yet inserted) particle i into the run at x with velocity v.
    void place(std::size_t i, const Vec3& x, const Vec3& v) {
        if (ledger_ && p_.alive[i]) remove_from_ledger(i);
        if (!p_.alive[i]) ++alive_;
        p_.alive[i] = 1;
        p_.x[i] = x;
        p_.v[i] = v;
        restart(i);
        if (ledger_) {  // its kinetic energy, and gravity's work over the half step before its first force
            ledger_->add_inserted(kinetic_energy(i));
            ledger_->add_gravity_work(0.5 * dt_ * gravity_.dot(v) / p_.inv_mass[i]);
        }
    }

    /// Forms a parallel bond (a model whose cohesion is one) between every pair of live particles closer than
    /// `gap` [m], with zero force; returns how many formed. No bond forms with a wall.
    std::size_t form_bonds(double gap) {
        std::size_t formed = 0;
        if constexpr (Model::has_bond) {
            for (std::size_t k = 0; k < pair_i_.size(); ++k) {
                const int i = pair_i_[k], j = pair_j_[k];
                if (!p_.alive[i] || !p_.alive[j]) continue;
                const Vec3 d = p_.x[j] - p_.x[i];
                const double dist = d.norm();
                if (p_.radius[i] + p_.radius[j] - dist < -gap) continue;
                Kinematics kin;
                kin.n = d * (1 / dist);  // one division, not three
                const bool before = Model::bonded(hist_[k]);
                Model::form_bond(hist_[k], kin);
                formed += !before && Model::bonded(hist_[k]);
            }
        }
        return formed;
    }
    /// Parallel bonds that hold now.
    std::size_t bonds_intact() const {
        std::size_t n = 0;
        for (std::size_t k = 0; k < hist_.size(); ++k) n += Model::bonded(hist_[k]);
        return n;
    }

    /// Kinetic energy of the live particles [J].
    double kinetic_energy() const {
        double e = 0;
        for (std::size_t i = 0; i < p_.size(); ++i)
            if (p_.alive[i]) e += p_.kinetic_energy(i);
        return e;
    }
    /// Kinetic energy of particle i [J].
    double kinetic_energy(std::size_t i) const { return p_.kinetic_energy(i); }

    void step() {
        if (ledger_) step_with<true>();
        else step_with<false>();
    }

    /// Compacts the arrays to the live particles (indices change; histories follow their pairs).
    void compact() {
        const std::size_t n = p_.size();
        std::vector<int> new_index(n, -1);
        Particles q;
        for (std::size_t i = 0; i < n; ++i) {
            if (!p_.alive[i]) continue;
            new_index[i] = static_cast<int>(q.size());
            q.x.push_back(p_.x[i]);
            q.v.push_back(p_.v[i]);
            q.w.push_back(p_.w[i]);
            q.f.push_back(p_.f[i]);
            q.torque.push_back(p_.torque[i]);
            q.radius.push_back(p_.radius[i]);
            q.inv_mass.push_back(p_.inv_mass[i]);
            q.inv_inertia.push_back(p_.inv_inertia[i]);
            q.species.push_back(p_.species[i]);
            q.alive.push_back(1);
        }
        // the renumbering keeps order, so the pair list stays sorted by (i, j)
        std::size_t kept = 0;
        for (std::size_t k = 0; k < pair_i_.size(); ++k) {
            const int a = new_index[pair_i_[k]], b = new_index[pair_j_[k]];
            if (a < 0 || b < 0) continue;
            pair_i_[kept] = a;
            pair_j_[kept] = b;
            for_pair_stores([&](auto& store) { store[kept] = store[k]; });
            reach_[kept] = reach_[k];
            ++kept;
        }
        pair_i_.resize(kept);
        pair_j_.resize(kept);
        for_pair_stores([&](auto& store) { store.truncate(kept); });
        reach_.resize(kept);
        p_ = std::move(q);
        cyl_walls_.renumber(new_index, p_.size());
        base_walls_.renumber(new_index, p_.size());
        need_rebuild_ = true;
        x_at_build_ = p_.x;
    }

private:
    template <bool Ledger>
    void step_with() {
        kick<true>();
        cylinder_.bottom += dt_ * cylinder_.velocity;
        time_ += dt_;
        ++steps_;
        particle_steps_ += static_cast<double>(alive_);
        remove_fallen();
        if (need_rebuild_ || moved_beyond_skin()) rebuild();
        compute_forces<Ledger>();
        kick<false>();
        if constexpr (Ledger) {
            ledger_pass(dt_);
            if (steps_ % ledger_check_every_ == 0) check_energy();
        }
    }

    // ---- the energy ledger (on only) ------------------------------------------------------------------
    /// The contacts' and gravity's powers at the synchronized velocities, times `weight` [s].
    void ledger_pass(double weight) {
        EnergyLedger& ledger = *ledger_;
        for (const LedgerRecord& r : records_)
            if (r.active) ledger.add(r, p_.v[r.i], p_.w[r.i], p_.v[r.j], p_.w[r.j]);
        for (const LedgerRecord& r : wall_records_)
            if (r.active) ledger.add(r, p_.v[r.i], p_.w[r.i], r.wall_velocity, Vec3::Zero());
        double gravity = 0;
        for (std::size_t i = 0; i < p_.size(); ++i)
            if (p_.alive[i]) gravity += gravity_.dot(p_.v[i]) / p_.inv_mass[i];
        ledger.add_gravity_power(gravity);
        ledger.end_pass(weight, dt_);
    }
    /// After a force evaluation: the contacts' stored energies and the step's jumps (in record order).
    void ledger_gather() {
        double stored[4] = {0, 0, 0, 0}, jump = 0;
        for (const auto* list : {&records_, &wall_records_})
            for (const LedgerRecord& r : *list) {
                jump += r.jump;
                if (!r.active) continue;
                for (int c = 0; c < 4; ++c) stored[c] += r.stored[c];
            }
        ledger_->set_stored(stored[0], stored[1], stored[2], stored[3]);
        ledger_->add_jump(jump);
    }
    /// A particle leaves: its kinetic energy and what its contacts stored (at the last force evaluation, whose
    /// records still index the current pair list) go out with it; the records are closed so none counts twice.
    void remove_from_ledger(std::size_t i) {
        double stored[4] = {0, 0, 0, 0};
        const auto take = [&](LedgerRecord& r) {
            if (!r.active) return;
            for (int c = 0; c < 4; ++c) stored[c] += r.stored[c];
            r.active = false;
        };
        if (records_.size() == pair_i_.size())
            for (LedgerRecord& r : records_)
                if (r.i == static_cast<int>(i) || r.j == static_cast<int>(i)) take(r);
        if (wall_records_.size() == 2 * p_.size()) {
            take(wall_records_[2 * i]);
            take(wall_records_[2 * i + 1]);
        }
        ledger_->add_removed(kinetic_energy(i), stored);
    }
    void check_energy() {
        const double created = ledger_->check(kinetic_energy());
        if (created > ledger_->tolerance())
            throw Unstable("energy was created: " + std::to_string(created * 100) + " % of the energy put in by t = " +
                           std::to_string(time_) + " s (tolerance " + std::to_string(ledger_->tolerance() * 100) +
                           " %): " + ledger_->why());
    }
    /// The ledger's record of a contact with force `c` and energy terms `e` (j < 0: a wall moving at wall_v).
    static void fill_record(LedgerRecord& r, int i, int j, double ri, double rj, const Vec3& n, const Vec3& wall_v,
                            const ContactForce& c, const ContactEnergy& e) {
        r = LedgerRecord{};
        r.jump = e.jump;
        r.i = i;
        r.j = j;
        r.ri = ri;
        r.rj = rj;
        r.n = n;
        r.wall_velocity = wall_v;
        if (!c.active) return;
        r.active = true;
        r.exact = e.normal_exact;
        r.normal_force = e.normal_force;
        r.rest_force = c.normal - e.normal_force;
        r.damping_force = e.damping_force;
        r.hysteresis_force = e.hysteresis_force;
        r.tangential = c.tangential;
        r.rolling = c.rolling_moment;
        r.stored[0] = e.stored_normal;
        r.stored[1] = e.stored_cohesion;
        r.stored[2] = e.stored_tangential;
        r.stored[3] = e.stored_rolling;
    }

    /// Particle i starts afresh: no spin, no force, no wall contacts; its pairs are rebuilt.
    void restart(std::size_t i) {
        p_.w[i].setZero();
        p_.f[i].setZero();
        p_.torque[i].setZero();
        // its wall histories start afresh (an entry's within-reach flag stays as it was, as it always did)
        if (auto* e = cyl_walls_.find(i)) e->history = History{};
        if (auto* e = base_walls_.find(i)) e->history = History{};
        need_rebuild_ = true;
    }

    // ---- integration (velocity Verlet: half kick + drift, forces, half kick) -------------------------------
    /// Half kick of velocities and spins; with Drift, then the positions' full step.
    template <bool Drift>
    [[gnu::flatten]] void kick() {
        const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
        const double h = 0.5 * dt_;
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (!p_.alive[i]) continue;
            p_.v[i] += h * (p_.f[i] * p_.inv_mass[i] + gravity_);
            p_.w[i] += h * p_.inv_inertia[i] * p_.torque[i];
            if constexpr (Drift) p_.x[i] += dt_ * p_.v[i];
        }
    }

    // ---- neighbour list -------------------------------------------------------------------------------
    bool moved_beyond_skin() const {
        const double limit2 = 0.25 * skin_ * skin_;
        const std::size_t n = p_.size();
        for (std::size_t i = 0; i < n; ++i)
            if (p_.alive[i] && (p_.x[i] - x_at_build_[i]).squaredNorm() > limit2) return true;
        return false;
    }

    void remove_fallen() {
        for (std::size_t i = 0; i < p_.size(); ++i) {
            if (p_.alive[i] && p_.x[i].z() < floor_) {
                remove(i);
                ++spilled_;
            }
        }
    }

    /// Linked cells -> pairs (i < j) sorted by (i, j) within cutoff + skin; histories carried over by merging
    /// the old and new sorted lists.
    void rebuild() {
        ++rebuilds_;
        need_rebuild_ = false;
        x_at_build_ = p_.x;
        std::vector<int> new_i, new_j;
        find_pairs(p_, 2 * r_max_ + range_ + skin_, range_, skin_, time_, new_i, new_j);
        // carry histories: both lists are sorted by (i, j); the histories move in place (history_store.hpp)
        std::vector<int> from(new_i.size(), -1);
        std::vector<char> new_reach(new_i.size(), 0);
        std::size_t o = 0;
        for (std::size_t k = 0; k < new_i.size(); ++k) {
            while (o < pair_i_.size() && (pair_i_[o] < new_i[k] || (pair_i_[o] == new_i[k] && pair_j_[o] < new_j[k]))) ++o;
            if (o < pair_i_.size() && pair_i_[o] == new_i[k] && pair_j_[o] == new_j[k]) {
                from[k] = static_cast<int>(o);
                new_reach[k] = reach_[o];
            }
        }
        pair_i_ = std::move(new_i);
        pair_j_ = std::move(new_j);
        for_pair_stores([&](auto& store) { store.carry_over(from); });
        reach_ = std::move(new_reach);
    }

    /// Every move of the pair histories (carry over, compact, reset) is made on both stores through this.
    template <class F>
    void for_pair_stores(F&& move) {
        move(hist_);
        if (added_on_) move(added_hist_);
    }
    AddedCohesion::History& added_history(std::size_t k) { return added_on_ ? added_hist_[k] : no_added_; }

    // ---- forces ---------------------------------------------------------------------------------------
    struct Slot {
        Vec3 force, torque_i, torque_j;  // force on i; torques on i and j
        double overlap_ratio;
        double impact_speed = 0;         // s_dot at the step the pair came within reach, else 0
        char active;
    };

    /// Pair k is beyond reach: its histories are reset if it was within reach at the last step, and it exerts nothing.
    void leave_reach(std::size_t k, Slot& out) {
        if (reach_[k]) {
            for_pair_stores([&](auto& store) { store[k] = {}; });
            reach_[k] = 0;
        }
        out.active = 0;
        out.impact_speed = 0;
    }
    /// Pair k is within reach; true at the step it came within (its impact speed is recorded then).
    bool enter_reach(std::size_t k) {
        const bool onset = !reach_[k];
        reach_[k] = 1;
        return onset;
    }

    // `flatten`: inline the whole law and Eigen's small-vector algebra into the loop body; GCC otherwise
    // stops inlining in the files that compile many models at once, which halves the speed.
    /// One pair's contact, written to its slot (pure with respect to everything but the pair's history); with
    /// Ledger also to its ledger record.
    template <bool Ledger>
    [[gnu::flatten]] void pair_contact(std::size_t k, Slot& out) {
        const int i = pair_i_[k], j = pair_j_[k];
        const Vec3 d = p_.x[j] - p_.x[i];
        const double ri = p_.radius[i], rj = p_.radius[j];
        const Params& prm = pp_[p_.species[i] * species_ + p_.species[j]];
        const double reach = ri + rj + Model::range(prm);
        const double dist2 = d.squaredNorm();
        bool bonded = false;  // a bonded pair is kept at any gap (it breaks in tension within the range)
        if constexpr (Model::has_bond) bonded = Model::bonded(hist_[k]);
        if (dist2 >= reach * reach && !bonded) {
            if constexpr (Ledger) {
                records_[k].active = false;
                records_[k].jump = reach_[k] ? -Model::held_energy(prm, hist_[k]) : 0.0;
            }
            leave_reach(k, out);
            return;
        }
        const bool onset = enter_reach(k);
        const Kinematics kin = pair_kinematics<double>(d, dist2, ri, rj, p_.v[i] - p_.v[j], p_.w[i], p_.w[j], dt_);
        out.impact_speed = onset ? kin.s_dot : 0.0;
        const ContactForce c = [&] {  // off: the force alone, as it always was
            if constexpr (Ledger) {
                ContactEnergy energy;
                const ContactForce f = Model::template force<true>(prm, hist_[k], added_history(k), kin, &energy);
                fill_record(records_[k], i, j, ri, rj, kin.n, Vec3::Zero(), f, energy);
                return f;
            } else {
                return Model::force(prm, hist_[k], added_history(k), kin);
            }
        }();
        if constexpr (Model::has_bond) {
            if (bonded) {
                bond_contact<Ledger>(out, k, i, j, prm, kin, c);
                return;
            }
        }
        if (!c.active) {
            out.active = 0;
            return;
        }
        out.active = 1;
        pair_load<double>(kin, c, ri, rj, out.force, out.torque_i, out.torque_j, out.overlap_ratio);
    }

    /// The W pairs from k0 on, through the vector kernel, written to out[0..W): the scalar loop's pair_contact<false>
    /// in every bit. The kernel does the arithmetic (the laws' histories staged into the block and back); the reach,
    /// the onset and the reset of a history are kept here, per pair, as pair_contact keeps them.
    template <int W>
    void vector_block(std::size_t k0, double range, PairBlockFor<Model, W>& b, Slot* out) {
        for (int l = 0; l < W; ++l) {
            const int i = pair_i_[k0 + l], j = pair_j_[k0 + l];
            const Vec3 d = p_.x[j] - p_.x[i], dv = p_.v[i] - p_.v[j];
            for (int c = 0; c < 3; ++c) {
                b.d[c][l] = d[c];
                b.dv[c][l] = dv[c];
                b.wi[c][l] = p_.w[i][c];
                b.wj[c][l] = p_.w[j][c];
            }
            b.ri[l] = p_.radius[i];
            b.rj[l] = p_.radius[j];
            put_histories(hist_[k0 + l], b, l);
        }
        pair_kernel<Model, W>(pp_[0], range, dt_, no_added_, b);
        for (int l = 0; l < W; ++l) {
            const std::size_t k = k0 + l;
            Slot& s = out[l];
            if (!(b.reach >> l & 1u)) {
                leave_reach(k, s);
                continue;
            }
            const bool onset = enter_reach(k);
            take_histories(hist_[k], b, l);
            s.impact_speed = onset ? b.s_dot[l] : 0.0;
            s.active = b.active >> l & 1u;
            if (!s.active) continue;
            s.force = Vec3(b.force[0][l], b.force[1][l], b.force[2][l]);
            s.torque_i = Vec3(b.torque_i[0][l], b.torque_i[1][l], b.torque_i[2][l]);
            s.torque_j = Vec3(b.torque_j[0][l], b.torque_j[1][l], b.torque_j[2][l]);
            s.overlap_ratio = b.overlap_ratio[l];
        }
    }

    /// Every pair's slot through the vector kernel, W pairs a block (the last partial block through pair_contact),
    /// gathered in pair order as the scalar loop gathers them.
    template <int W, class Gather>
    void vector_pairs(Gather& gather) {
        const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pair_i_.size()), full = m - m % W;
        const double range = Model::range(pp_[0]);
        if (threads() == 1) {
            PairBlockFor<Model, W> b;
            Slot s[W];
            for (std::ptrdiff_t k0 = 0; k0 < full; k0 += W) {
                vector_block<W>(static_cast<std::size_t>(k0), range, b, s);
                for (int l = 0; l < W; ++l) gather(k0 + l, s[l]);
            }
            for (std::ptrdiff_t k = full; k < m; ++k) {
                Slot one;
                pair_contact<false>(static_cast<std::size_t>(k), one);
                gather(k, one);
            }
            return;
        }
        slot_.resize(pair_i_.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t k0 = 0; k0 < full; k0 += W) {
            PairBlockFor<Model, W> b;
            vector_block<W>(static_cast<std::size_t>(k0), range, b, &slot_[k0]);
        }
        for (std::ptrdiff_t k = full; k < m; ++k) pair_contact<false>(static_cast<std::size_t>(k), slot_[k]);
        for (std::ptrdiff_t k = 0; k < m; ++k) gather(k, slot_[k]);
    }

    /// The vector loop when prime() chose one (a vector-ready model; never with the ledger): true if it ran.
    template <bool Ledger, class Gather>
    bool vector_pairs_if_ready([[maybe_unused]] Gather& gather) {
#ifdef SOILDEM_VECTOR_KERNELS
        if constexpr (!Ledger && Model::vector_ready) {
            if (pair_loop_ == PairLoop::avx512) {
                vector_pairs<8>(gather);
                return true;
            }
            if (pair_loop_ == PairLoop::avx2) {
                vector_pairs<4>(gather);
                return true;
            }
        }
#endif
        return false;
    }

    /// A bonded pair: the contact's force `c` plus the bond's (contact point mid-gap, lever arms R_i - s/2).
    template <bool Ledger>
    void bond_contact(Slot& out, std::size_t k, int i, int j, const Params& prm, const Kinematics& kin, const ContactForce& c) {
        const double ri = p_.radius[i], rj = p_.radius[j];
        Vec3 force = Vec3::Zero(), torque_i = Vec3::Zero(), torque_j = Vec3::Zero();
        if (c.active) {
            force = -c.normal * kin.n + c.tangential;
            const Vec3 lever_t = kin.n.cross(c.tangential);
            torque_i = ri * lever_t + c.rolling_moment;
            torque_j = rj * lever_t - c.rolling_moment;
        }
        const ParallelBond::Motion m = ParallelBond::pair_motion(p_.x[i], p_.v[i], p_.w[i], ri, p_.x[j], p_.v[j], p_.w[j], rj, dt_);
        const BondForce b = Model::bond(prm, hist_[k], m);
        if (b.bonded) {
            force += -b.normal * m.k.n + b.tangential;
            const Vec3 lever_b = m.k.n.cross(b.tangential);
            torque_i += m.lever_1 * lever_b + b.moment;
            torque_j += m.lever_2 * lever_b - b.moment;
            if constexpr (Ledger) {
                LedgerRecord& r = records_[k];
                r.active = r.bond = true;
                r.bond_force = -b.normal * m.k.n + b.tangential;
                r.bond_torque_i = m.lever_1 * lever_b + b.moment;
                r.bond_torque_j = m.lever_2 * lever_b - b.moment;
                r.stored[1] += Model::bond_stored(prm, hist_[k]);
            }
        }
        out.active = c.active || b.bonded;
        out.force = force;
        out.torque_i = torque_i;
        out.torque_j = torque_j;
        out.overlap_ratio = kin.s / std::min(ri, rj);
    }

    /// A particle against a wall (closest point q, wall velocity), written to f and torque of i; with Ledger
    /// also to `record`.
    template <bool Ledger>
    [[gnu::flatten]] void wall_contact(std::size_t i, const Vec3& q, const Vec3& wall_v, const Params& prm, History& h, char& reached,
                      double& worst, double& impact, [[maybe_unused]] LedgerRecord* record) {
        const Vec3 d = q - p_.x[i];
        const double ri = p_.radius[i];
        const double reach = ri + Model::range(prm);
        const double dist2 = d.squaredNorm();
        if (dist2 >= reach * reach || dist2 == 0) {
            if (reached) {
                if constexpr (Ledger) record->jump = -Model::held_energy(prm, h);
                h = History{};
                reached = 0;
            }
            return;
        }
        const bool onset = !reached;
        reached = 1;
        const double dist = std::sqrt(dist2);
        Kinematics kin;
        kin.n = d * (1 / dist);  // one division, not three
        kin.s = ri - dist;
        const Vec3 v_rel = p_.v[i] - wall_v + ri * p_.w[i].cross(kin.n);
        kin.s_dot = v_rel.dot(kin.n);
        if (onset) impact = std::max(impact, kin.s_dot);
        kin.v_t = v_rel - kin.s_dot * kin.n;
        kin.w_roll = p_.w[i] - p_.w[i].dot(kin.n) * kin.n;
        kin.dt = dt_;
        const ContactForce c = [&] {  // off: the force alone, as it always was
            if constexpr (Ledger) {
                ContactEnergy energy;
                const ContactForce f = Model::template force<true>(prm, h, kin, &energy);
                fill_record(*record, static_cast<int>(i), -1, ri, 0, kin.n, wall_v, f, energy);
                return f;
            } else {
                return Model::force(prm, h, kin);
            }
        }();
        if (!c.active) return;
        p_.f[i] += -c.normal * kin.n + c.tangential;
        p_.torque[i] += ri * kin.n.cross(c.tangential) + c.rolling_moment;
        worst = std::max(worst, kin.s / ri);
    }

    template <bool Ledger>
    void compute_forces() {
        const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
        const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pair_i_.size());
        if constexpr (Ledger) {
            records_.resize(pair_i_.size());
            wall_records_.resize(2 * p_.size());
        }
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            p_.f[i].setZero();
            p_.torque[i].setZero();
        }
        double worst = 0, impact = 0;
        contacts_ = 0;
        // fixed pair order: the sums are deterministic (always inlined: GCC otherwise calls it once it has two callers)
        auto gather = [&](std::ptrdiff_t k, const Slot& s) __attribute__((always_inline)) {
            impact = std::max(impact, s.impact_speed);
            if (!s.active) return;
            ++contacts_;
            const int i = pair_i_[k], j = pair_j_[k];
            p_.f[i] += s.force;
            p_.f[j] -= s.force;
            p_.torque[i] += s.torque_i;
            p_.torque[j] += s.torque_j;
            worst = std::max(worst, s.overlap_ratio);
        };
        if (!vector_pairs_if_ready<Ledger>(gather)) {
            if (threads() == 1) {
                for (std::ptrdiff_t k = 0; k < m; ++k) {  // same arithmetic, same order, one pass, no stored slot
                    Slot s;
                    pair_contact<Ledger>(static_cast<std::size_t>(k), s);
                    gather(k, s);
                }
            } else {  // the slots (96 bytes a pair) exist only for a run on several threads
                slot_.resize(pair_i_.size());
#pragma omp parallel for schedule(static)
                for (std::ptrdiff_t k = 0; k < m; ++k) pair_contact<Ledger>(static_cast<std::size_t>(k), slot_[k]);
                for (std::ptrdiff_t k = 0; k < m; ++k) gather(k, slot_[k]);
            }
        }
        const Vec3 cyl_v(0, 0, cylinder_.velocity);
        // cheap bounds first: most particles are nowhere near a wall
        const double wall_reach = r_max_ + wall_range_;
        const double inner2 = cylinder_.radius > wall_reach ? (cylinder_.radius - wall_reach) * (cylinder_.radius - wall_reach) : -1;
        const double outer2 = (cylinder_.radius + wall_reach) * (cylinder_.radius + wall_reach);
        const double cyl_lo = cylinder_.bottom - wall_reach, cyl_hi = cylinder_.bottom + cylinder_.height + wall_reach;
        // serially: a history for each live particle in a wall's band, given back when it leaves the band (a
        // contact within reach ends there)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if constexpr (Ledger)
                for (int w = 0; w < 2; ++w) {
                    wall_records_[2 * i + w].active = false;
                    wall_records_[2 * i + w].jump = 0;
                }
            if (!p_.alive[i]) continue;  // a removed particle's entries stay as they were
            const int sp = p_.species[i];
            const Vec3& x = p_.x[i];
            const double r2 = x.x() * x.x() + x.y() * x.y();
            const bool near[2] = {cylinder_.present && x.z() > cyl_lo && x.z() < cyl_hi && r2 > inner2 && r2 < outer2,
                                  x.z() < wall_reach};
            WallHistories<History>* walls[2] = {&cyl_walls_, &base_walls_};
            const Params* params[2] = {&cyl_params_[sp], &base_params_[sp]};
            for (int w = 0; w < 2; ++w) {
                if (near[w]) {
                    walls[w]->take(i);
                } else if (auto* e = walls[w]->find(i)) {
                    if constexpr (Ledger)
                        if (e->reached) wall_records_[2 * i + w].jump = -Model::held_energy(*params[w], e->history);
                    walls[w]->give_back(i);
                }
            }
        }
#pragma omp parallel for schedule(static) reduction(max : worst, impact)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (!p_.alive[i]) continue;
            const int sp = p_.species[i];
            const Vec3& x = p_.x[i];
            if (auto* e = cyl_walls_.find(i))
                wall_contact<Ledger>(i, cylinder_.closest(x), cyl_v, cyl_params_[sp], e->history, e->reached, worst, impact,
                                     Ledger ? &wall_records_[2 * i] : nullptr);
            if (auto* e = base_walls_.find(i))
                wall_contact<Ledger>(i, base_.closest(x), Vec3::Zero(), base_params_[sp], e->history, e->reached, worst, impact,
                                     Ledger ? &wall_records_[2 * i + 1] : nullptr);
        }
        if constexpr (Ledger) ledger_gather();
        peak_overlap_ = std::max(peak_overlap_, worst);
        peak_impact_ = std::max(peak_impact_, impact);
        if (impact_limit_ > 0 && impact > impact_limit_)
            throw Unstable("an impact at " + std::to_string(impact) + " m/s at t = " + std::to_string(time_) +
                           " s is faster than the " + std::to_string(impact_limit_) + " m/s " + impact_why_);
        if (!(worst <= max_overlap_fraction_))
            throw Unstable("an overlap reached " + std::to_string(worst * 100) + " % of a radius at t = " +
                           std::to_string(time_) + " s (bound " + std::to_string(max_overlap_fraction_ * 100) +
                           " %): the time step is too large for the stiffness, or the walls squeeze the packing");
    }

    Particles p_;
    std::vector<Params> pp_, cyl_params_, base_params_;
    int species_;
    double dt_, skin_, max_overlap_fraction_;
    Vec3 gravity_;
    double range_ = 0, wall_range_ = 0, r_max_ = 0;
    CylinderWall cylinder_;
    BaseDisk base_;
    double floor_ = -1e300;
    double peak_overlap_ = 0, peak_impact_ = 0, impact_limit_ = 0;
    std::string impact_why_;
    double time_ = 0;
    long steps_ = 0, rebuilds_ = 0;
    double particle_steps_ = 0;
    std::size_t alive_ = 0;
    std::size_t spilled_ = 0;
    bool need_rebuild_ = false;

    std::vector<int> pair_i_, pair_j_;
    PairLoop pair_loop_ = PairLoop::scalar;  // prime() chooses
    PairHistories<LawHistories> hist_;
    // the added cohesion's pair histories, only in a run that adds cohesion to some pair (added_on_); without,
    // every pair reads the untouched no_added_ (a law reads or writes it only where its pair adds cohesion)
    bool added_on_ = false;
    PairHistories<AddedCohesion::History> added_hist_;
    AddedCohesion::History no_added_{};
    std::vector<char> reach_;   // per pair: within reach at the last step
    std::vector<Slot> slot_;    // several threads only: each pair's force, gathered in pair order
    std::size_t contacts_ = 0;
    std::vector<Vec3> x_at_build_;
    WallHistories<History> cyl_walls_, base_walls_;  // particles near the cylinder, the base
    // the energy ledger, when on: its sums, and each contact's record at the last force evaluation
    std::optional<EnergyLedger> ledger_;
    long ledger_check_every_ = 1;
    std::vector<LedgerRecord> records_;       // per pair
    std::vector<LedgerRecord> wall_records_;  // per particle: cylinder, base
};

}  // namespace soildem
