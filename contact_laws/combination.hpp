// A contact model: one normal, one tangential, one cohesion and one rolling law, composed in a fixed order.
//
//   1. normal    F_n from the overlap (and its rate)
//   2. cohesion  F_a added along the normal: F = F_n + F_a  (F_a < 0 attracts); or, for a cohesion law that
//                replaces the normal force (JKR, EEPA: LawInfo::replaces_normal), F from that law alone, which
//                reads the normal law's parameters and history (so JKR on HSD and on HLS are one law)
//   3. tangential capped by mu N with N = max(0, F + 2 F_adh): cohesion raises the cap as it raises the load
//   4. rolling   limited by mu_r N R_r with the same N
// Each law keeps its own history; the combination's history is just the four side by side.
// A tangential or rolling history lives only while the bodies touch (overlap, or a JKR neck).
// A parallel bond in the cohesion slot (LawInfo::parallel) adds nothing here: the contact is normal +
// tangential + rolling, and the engine applies the bond beside it (`bond`, `form_bond`), at any gap, from its
// formation to its break, with the bond's own kinematics (ParallelBond::pair_motion).
// Added cohesion (cohesion/added_cohesion.hpp: a liquid bridge, an extra JKR), the same plain type in every
// combination, goes on top of step 2: F = F_n + F_a + F_added, and the cap's 2 F_adh becomes
// 2 (F_adh + F_adh,added); an added JKR neck counts as touching, a bridge across a gap only keeps the pair
// active. Off by default, then it costs one branch and changes no result.
// The energy ledger (energy.hpp) calls force<true>, which also fills a ContactEnergy from the laws' own energy
// functions; force<false>, the only one a run without --energy compiles, is the force alone.
#pragma once

#include "cohesion/added_cohesion.hpp"
#include "cohesion/parallel_bond.hpp"
#include "energy.hpp"
#include "kinematics.hpp"

#include <algorithm>
#include <string>
#include <tuple>
#include <type_traits>

namespace soildem {

template <class NormalLaw, class TangentialLaw, class CohesionLaw, class RollingLaw>
struct Combination {
    struct NoCopy {};  // what force<false> keeps of the cohesion's history before the step: nothing
    using Normal = NormalLaw;
    using Tangential = TangentialLaw;
    using Cohesion = CohesionLaw;
    using Rolling = RollingLaw;
    static constexpr bool has_bond = Cohesion::info.parallel;
    /// Every law's force is written in lanes.hpp's vocabulary (`vector_ready`; a history, if it keeps one, as a
    /// HistoryT<T>), so the vector pair loop (repose/simd/) can evaluate several contacts of this model at once.
    template <class L>
    static constexpr bool ready = requires { requires L::vector_ready; };
    static constexpr bool vector_ready = ready<Normal> && ready<Tangential> && ready<Cohesion> && ready<Rolling> &&
                                         !has_bond && !Cohesion::info.replaces_normal;

    struct Params {
        typename Normal::Params normal;
        typename Tangential::Params tangential;
        typename Cohesion::Params cohesion;
        typename Rolling::Params rolling;
        AddedCohesion::Params added;
    };
    /// A law's history for lane type T: its HistoryT<T> if it has one (History = HistoryT<double>), else History.
    template <class L, class T>
    struct HistoryOf {
        using type = typename L::History;
    };
    template <class L, class T>
        requires requires { typename L::template HistoryT<T>; }
    struct HistoryOf<L, T> {
        using type = typename L::template HistoryT<T>;
    };
    /// What every contact keeps: the four laws' histories (an empty one, HSD's, Coulomb's, ..., takes no space);
    /// T = a pack: one contact's per lane (the vector loop).
    template <class T>
    struct LawHistoriesT {
        [[no_unique_address]] typename HistoryOf<Normal, T>::type normal;
        [[no_unique_address]] typename HistoryOf<Tangential, T>::type tangential;
        [[no_unique_address]] typename HistoryOf<Cohesion, T>::type cohesion;
        [[no_unique_address]] typename HistoryOf<Rolling, T>::type rolling;
        auto laws() { return std::tie(normal, tangential, cohesion, rolling); }
    };
    using LawHistories = LawHistoriesT<double>;
    /// The whole history, the added cohesion's beside the laws' (a wall contact, a two-body run). The engine keeps
    /// the added part of its pairs in a store of its own that exists only when a run adds cohesion: 24 bytes of
    /// every pair's 152 (HSD-mindlin + rolling C) were otherwise spent on nothing.
    struct History : LawHistories {
        AddedCohesion::History added;
    };

    static std::string name() {
        return std::string(Normal::info.name) + "-" + Tangential::info.name + "-" + Cohesion::info.name +
               (Rolling::info.is_none ? "" : std::string("+rolling-") + Rolling::info.name);
    }

    static Params make(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& s) {
        return {Normal::make(m, g, s), Tangential::make(m, g, s), Cohesion::make(m, g, s), Rolling::make(m, g, s),
                AddedCohesion::make(m, g, s, Normal::info, Cohesion::info)};
    }

    /// How far beyond touching (a gap, in m) this model still exerts a force: the cohesions' reach.
    static double range(const Params& p) { return std::max(Cohesion::range(p.cohesion), AddedCohesion::range(p.added)); }

    /// The contact's force; with Ledger, also its energy terms in `*e` (the arithmetic of the force is the same).
    template <bool Ledger = false>
    static ContactForce force(const Params& p, History& h, const Kinematics& k, ContactEnergy* e = nullptr) {
        return force<Ledger>(p, h, h.added, k, e);
    }
    /// The same, the added cohesion's history kept apart (`added` is read and written only if p.added.on).
    /// T = double is one contact; T = a pack (vector_ready models only, without added cohesion or the ledger) is
    /// one contact per lane, each lane's arithmetic the scalar one (lanes.hpp).
    template <bool Ledger = false, class T = double>
    static ContactForceT<T> force(const Params& p, LawHistoriesT<T>& h, AddedCohesion::History& added,
                                  const KinematicsT<T>& k, ContactEnergy* e = nullptr) {
        constexpr bool scalar = std::is_same_v<T, double>;
        static_assert(scalar || (vector_ready && !Ledger), "a pack runs only vector-ready models, without the ledger");
        [[maybe_unused]] std::conditional_t<Ledger, typename Cohesion::History, NoCopy> cohesion_before{};  // off: nothing
        if constexpr (Ledger) cohesion_before = h.cohesion;
        // The added cohesion first (it reads only s and its own history). Off, it costs this one branch, and its
        // zeros change no sum: F_n + F_a is never -0.0, so adding +0.0 leaves every bit as it was. (The vector
        // loop never runs a pair that adds cohesion; it adds the same +0.0.)
        AddedCohesion::Sum fb;
        bool fb_contact = false;
        if constexpr (scalar) {
            if (p.added.on) [[unlikely]] {
                fb = AddedCohesion::force_at(p.added, added, k.s);
                fb_contact = added.jkr.neck;
            }
        }
        const T added_force = fb.force, added_pull_off = fb.pull_off;
        NormalForceT<T> fn;
        CohesionForceT<T> fa;
        ContactForceT<T> out;
        if constexpr (Cohesion::info.replaces_normal) {
            const NormalAdhesiveForce f =
                Cohesion::template force<Normal>(p.cohesion, h.cohesion, k, p.normal, h.normal);
            fn = {f.force, f.stiffness, f.contact};
            fa.pull_off = f.pull_off;
            out.normal = fn.force + fb.force;
        } else {
            fn = Normal::force(p.normal, h.normal, k);
            if constexpr (!has_bond) fa = Cohesion::force(p.cohesion, h.cohesion, k);
            out.normal = fn.force + fa.force + added_force;
        }
        if constexpr (Ledger) normal_energy(p, h, cohesion_before, k, fn, *e);
        out.touching = fn.contact | fa.contact | mask_t<T>(fb_contact);
        out.active = out.touching | (fa.force != 0) | (added_force != 0);
        if (none(out.touching)) {
            h.tangential = {};
            h.rolling = {};
            return out;
        }
        // (a pack: the lanes not touching compute on, and their forces and histories are reset below)
        const NormalLoadT<T> load{smax(T(0), out.normal + 2 * (fa.pull_off + added_pull_off)), fn.stiffness};
        out.tangential = select(out.touching, Tangential::force(p.tangential, h.tangential, k, load), vec_t<T>(vec_t<T>::Zero()));
        out.rolling_moment = select(out.touching, Rolling::moment(p.rolling, h.rolling, k, load), vec_t<T>(vec_t<T>::Zero()));
        if constexpr (!scalar) {
            reset_where(!out.touching, h.tangential);
            reset_where(!out.touching, h.rolling);
        }
        if constexpr (Ledger) {
            if constexpr (requires { Tangential::stored(p.tangential, h.tangential, load); })
                e->stored_tangential = Tangential::stored(p.tangential, h.tangential, load);
            if constexpr (requires { Rolling::stored(p.rolling, h.rolling, load); })
                e->stored_rolling = Rolling::stored(p.rolling, h.rolling, load);
        }
        return out;
    }

    /// The stored energy a history holds by itself, whatever the overlap (a JKR neck's; 0 for the others, whose
    /// stored energy needs an overlap): what vanishes when the engine resets a history the law did not end.
    static double held_energy(const Params& p, const LawHistories& h) {
        if constexpr (requires { Cohesion::held(p.cohesion, h.cohesion); }) return Cohesion::held(p.cohesion, h.cohesion);
        else return 0;
    }

    /// The normal and cohesion slots' energy terms (the ledger only); a law without an energy function leaves
    /// its terms at 0 and, in the normal slot, normal_exact false.
    static void normal_energy(const Params& p, const LawHistories& h, const typename Cohesion::History& cohesion_before,
                              const Kinematics& k, const NormalForce& fn, ContactEnergy& e) {
        NormalEnergy n;
        if constexpr (Cohesion::info.replaces_normal) {
            if constexpr (requires { Cohesion::template energy<Normal>(p.cohesion, cohesion_before, h.cohesion, k, p.normal,
                                                                        h.normal, fn.force); }) {
                n = Cohesion::template energy<Normal>(p.cohesion, cohesion_before, h.cohesion, k, p.normal, h.normal, fn.force);
                e.normal_exact = true;
            }
        } else {
            if (fn.contact) n = Normal::energy(p.normal, h.normal, k, fn.force);
            e.normal_exact = true;
            if constexpr (requires { Cohesion::potential(p.cohesion, k.s); }) e.stored_cohesion = Cohesion::potential(p.cohesion, k.s);
        }
        e.normal_force = e.normal_exact ? fn.force : 0.0;
        e.damping_force = n.damping_force;
        e.hysteresis_force = n.hysteresis_force;
        e.stored_normal = n.stored;
        e.jump = n.jump;
    }

    // ---- a parallel bond (has_bond only) -------------------------------------------------------------
    static bool bonded(const LawHistories& h) {
        if constexpr (has_bond) return h.cohesion.bonded;
        else return false;
    }
    static void form_bond(LawHistories& h, const Kinematics& k) {
        if constexpr (has_bond) Cohesion::form(h.cohesion, k);
    }
    /// A bond's stored energy (the ledger; 0 without a bond).
    static double bond_stored(const Params& p, const LawHistories& h) {
        if constexpr (has_bond) return Cohesion::stored(p.cohesion, h.cohesion);
        else return 0;
    }
    static BondForce bond(const Params& p, LawHistories& h, const ParallelBond::Motion& m) {
        if constexpr (has_bond) return Cohesion::force(p.cohesion, h.cohesion, m.k, m.twist_rate, m.spin_n);
        else return {};
    }
};

}  // namespace soildem
