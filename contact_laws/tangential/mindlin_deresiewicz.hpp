// Mindlin-Deresiewicz tangential law with Masing unloading (Mindlin & Deresiewicz 1953; Masing's rule as
// used in DEM by Thornton 1991 and Di Renzo & Di Maio 2005; Rocky's slip limit as reconstructed in
// ../shared/reference/contact-laws.md; falling load by Mindlin & Deresiewicz's annulus rule).
//
// Slip limit      delta_max = 3 mu N / (2 k_t0),  k_t0 = 8 G* a = (4 G*/E*) k_n
//                 (= mu s E*/(4 G*) = mu s / sum_i (1-nu_i)/(2-nu_i) for a Hertz contact)
// With g(u) = 1 - (1 - u)^(3/2):
// Virgin loading  F = -mu N g(|delta|/delta_max) delta/|delta|                    while |delta| < delta_max
// A branch        starts at displacement delta* with force F* and a force scale S (a multiple s of mu N):
//                 F = F* - S g(|D|/delta_S) D/|D|,  D = delta - delta*,  delta_S = s delta_max,  while |D| < delta_S,
//                 so it starts at the full stiffness k_t0 whatever S and meets the slip limit after S.
//   Masing        a reversal (a step whose displacement points back against the current branch, d delta . D < 0)
//                 starts a branch with S = 2 mu N (the virgin curve, doubled): a cycle +A -> -A -> +A closes on
//                 itself and dissipates the loop's area (micro-slip).
// Sliding         once the branch reaches its limit (or |F| reaches mu N): F = -mu_d N along the slip;
//                 the state restarts as a virgin curve at its limit in that direction.
// Normal load changing (N_old -> N at one step; Mindlin & Deresiewicz 1953, Johnson 1985 sec. 7.2):
//   growing       the annulus that joins the contact carries no traction, so the stored force stays:
//                 the state is re-expressed at the new delta_max with the same F (s g(u') = (N_old/N) s g(u), F*
//                 scaled by N_old/N). If |k_t0 d delta| <= mu (N - N_old) nothing slips and the increment is
//                 elastic, dT = k_t0(a) d delta: a branch restarts here with S = mu N + F*.d/|d| (the margin to
//                 the slip limit along the step d; S = mu N from rest: the virgin curve). Hence T = c N with
//                 delta = c E* s/(4 G*) when N and T grow together (c < mu). Otherwise, if the step goes on in
//                 the branch's direction, its slipping annulus keeps its traction at mu p and the force also
//                 gains mu dN (1 - theta), theta = sqrt(1 - u) = k_t/k_t0 (Thornton 1991):
//                 s g(u') = (N_old/N) s g(u) + (1 - N_old/N)(1 - theta); a contact in full slip stays at mu N.
//   falling       (Mindlin & Deresiewicz 1953: the stick zone keeps its displacement, only the slipping annulus
//                 follows the load; Popov & Hess 2015 ch. 5 for the same in the method of dimensionality reduction)
//                 If the step unloads the force by no more than the load falls (F.d delta > 0 and |k_t0 d delta|
//                 <= mu (N_old - N)) nothing slips: the force stays and a branch restarts here with S = 1 + F*.d/|d|
//                 (as for a growing load), so T = c N also holds on the way down. Otherwise:
//                   virgin curve: delta is kept, F = mu N g(|delta|/delta_max(N)) (exact: its stick zone keeps
//                   delta, the annulus |delta| > c (s - x^2/R) follows the load: dF = -mu dN (1 - theta) at fixed
//                   delta, theta = sqrt(1 - u)); a contact at the limit whose reverse step is smaller than the
//                   limit's fall keeps sliding forward;
//                   branch: F* is kept (the zone between the branch's stick radius and its turn keeps its
//                   displacement) and the branch's slipping annulus gives up mu dN (1 - theta): with the scale S
//                   kept as a fraction of mu N, s g(u') = (N_old/N) s g(u) - (N_old/N - 1)(1 - theta), as for a
//                   growing load with the sign reversed. If the branch so reaches its end below mu N its scale is
//                   widened to 1 + f*.D/|D| (it ends at mu N); if |F*| passes mu N the turning point is cut back to
//                   mu N and the increment gives up the difference (Masing from full slip at the current load,
//                   exact for a turn at full slip: delta - delta* shrinks by the fall of delta_max); an increment
//                   used up means full slip along F*.
//                 These are first order in dN; the one-turning-point state cannot hold a whole slip profile
//                 (Thornton et al. 2011 discuss the alternatives; LAMMPS mindlin_rescale scales F with N instead).
// Damping         -2 sqrt(5/6) zeta(eps) sqrt(m* k_t) v_t while sticking, k_t = (3/2)(mu N/delta_max) sqrt(1-u)
//                 the current branch's stiffness; total capped at mu N. zeta = -ln eps / sqrt(pi^2 + ln^2 eps).
// History         the displacement delta, the turning point delta* and the force there as a fraction of mu N,
//                 all rotated onto the tangent plane each step; the branch's scale; the last slip limit and
//                 mu N; branch and sliding flags.
// Checked in verification/tests/test_mindlin.cpp (virgin curve, Masing work, rotation, the fixed-direction force
// up and down, Chung & Ooi 2011 test 4 against an exact Cattaneo-Mindlin spring-row integration, the method of
// dimensionality reduction of Popov & Hess 2015).
// mu is mu_s while the contact sticks, mu_d once it slides. Pairs only with HSD (compatibility rule).
// Energy (the ledger; no closed form on a Masing branch under a varying load): stored |F_el|^2/(2 k_t0), F_el the
//   elastic force, k_t0 = 8 G* a the initial stiffness - exact for small displacements, a lower bound otherwise
//   (the virgin curve to the slip limit stores (3/5) mu N delta_max against this 1/3 mu N delta_max).
// Parameters: G*, E* [Pa] (mixed), m* [kg], mu_s, mu_d, eps.
#pragma once

#include "../law_info.hpp"
#include "tangent_plane.hpp"
#include "../material.hpp"

#include <cmath>

namespace soildem {

struct MindlinDeresiewicz {
    static constexpr LawInfo info{.slot = Slot::Tangential, .name = "mindlin", .description = "Mindlin-Deresiewicz",
        .source = "Mindlin & Deresiewicz 1953; Thornton 1991; Thornton et al. 2011",
        .parameters = "friction_static friction_dynamic restitution", .table1 = "2.3", .table2 = true,
        .needs = kHertzianFamily, .why = "its slip limit and stiffness follow the Hertz contact radius"};
    struct Params {
        double shear_to_young = 0;  ///< 4 G*/E*  (k_t0 = this * k_n)
        double mu_static = 0, mu_dynamic = 0;
        double damping = 0;         ///< 2 sqrt(5/6) zeta sqrt(m*) [kg^0.5]
    };
    struct History {
        Vec3 delta = Vec3::Zero();
        Vec3 turn = Vec3::Zero();           ///< delta* [m]
        Vec3 turn_fraction = Vec3::Zero();  ///< F*/(mu N)
        double scale = 2;                   ///< the branch's force scale S/(mu N) (2: Masing)
        double limit = 0;                   ///< delta_max at the previous step [m]
        double cap = 0;                     ///< mu N at the previous step [N]
        bool branch = false;                ///< on a branch (else the virgin curve)
        bool sliding = false;
    };
    static Params make(const PairMaterial& mat, const PairGeometry& g, const InteractionSpec& spec) {
        Params p;
        p.shear_to_young = 4 * mat.shear_eff / mat.young_eff;
        p.mu_static = spec.friction_static;
        p.mu_dynamic = spec.friction_dynamic;
        const double l = std::log(spec.restitution);
        const double zeta = spec.restitution >= 1 ? 0.0 : -l / std::sqrt(M_PI * M_PI + l * l);
        p.damping = 2 * std::sqrt(5.0 / 6.0) * zeta * std::sqrt(g.mass_eff);
        return p;
    }

    /// The elastic force as a fraction of mu N, its branch's direction of travel and u = progress to slip.
    struct Elastic {
        Vec3 fraction = Vec3::Zero();
        Vec3 travel = Vec3::Zero();  ///< delta (virgin) or D (branch)
        double u = 0;
    };
    static double g(double u) { return 1 - (1 - u) * std::sqrt(1 - u); }
    static double g_inverse(double f) {  // u with g(u) = f, f in [0, 1]
        const double c = std::cbrt(1 - f);
        return 1 - c * c;
    }
    /// g_inverse(f) from a nearby u0 whose root r0 = sqrt(1 - u0) is known (a resting contact's load changes a
    /// little each step, so its state moves a little): two Newton steps, g'(u) = (3/2) sqrt(1 - u), in place of
    /// the cube root. Newton's error squares each step, e_{k+1} = e_k^2 / (4 (1 - u)); from |e0| <= 1e-3 (1 - u0)
    /// it ends below 1e-13 (1 - u0), at the cube root's own rounding. Further away, the cube root.
    static double g_inverse_near(double f, double u0, double r0) {
        const double slope = 1.5 * r0, e0 = (f - (1 - (1 - u0) * r0)) / slope;
        if (!(std::abs(e0) <= 1e-3 * (1 - u0))) return g_inverse(f);
        const double u1 = u0 + e0, r1 = std::sqrt(1 - u1);
        return u1 + (f - (1 - (1 - u1) * r1)) / (1.5 * r1);
    }
    static Elastic elastic(const History& h, double limit) {
        Elastic e;
        if (!h.branch) {
            e.travel = h.delta;
            const double d = h.delta.norm();
            e.u = d / limit;
            if (d > 0) e.fraction = (-g(std::min(e.u, 1.0)) / d) * h.delta;
        } else {
            e.travel = h.delta - h.turn;
            const double d = e.travel.norm();
            e.u = d / (h.scale * limit);
            e.fraction = h.turn_fraction;
            if (d > 0) e.fraction -= (h.scale * g(std::min(e.u, 1.0)) / d) * e.travel;
        }
        return e;
    }
    /// A branch from here; `fraction` is the force now (elastic(h, limit).fraction, when the caller has it).
    static void start_branch(History& h, const Vec3& fraction, double scale) {
        h.turn_fraction = fraction;
        h.turn = h.delta;
        h.scale = scale;
        h.branch = true;
    }
    static void start_branch(History& h, double limit, double scale) { start_branch(h, elastic(h, limit).fraction, scale); }
    /// A branch where the load changed and nothing slipped: S = 1 + f*.d/|d|, the margin to the slip limit along
    /// the step d (S = 1 from rest: the virgin curve), kept above 0.
    static void start_stick_branch(History& h, double limit, const Vec3& step, double size) {
        const Vec3 f = elastic(h, limit).fraction;
        start_branch(h, f, std::max(1 + f.dot(step) / size, 1e-9));
    }
    /// Re-expresses the state at the slip limit of a grown load (ratio = mu N_old / mu N < 1) with the same
    /// force; where the step slides on (`slip_zone`), the slipping annulus keeps its traction at mu p and so
    /// gains mu dN (1 - theta), theta = sqrt(1 - u) (Thornton 1991): s g(u') = ratio s g(u) + (1 - ratio)(1 - theta).
    /// `e` is elastic(h, old_limit), which the caller may already hold.
    static void keep_force(History& h, const Elastic& e, double old_limit, double limit, double ratio, bool slip_zone) {
        const double d = e.travel.norm();
        if (h.branch) h.turn_fraction *= ratio;
        if (d == 0) {
            if (h.branch) h.turn *= limit / old_limit;
            return;
        }
        const double u = std::min(e.u, 1.0), s = h.branch ? h.scale : 1.0, root = std::sqrt(1 - u);
        const double target = std::max(ratio * (1 - (1 - u) * root) + (slip_zone ? (1 - ratio) * (1 - root) / s : 0.0), 0.0);
        const double stretch = g_inverse_near(std::min(target, 1.0), u, root) / u * limit / old_limit;
        if (!h.branch) {
            h.delta *= stretch;
            return;
        }
        h.turn *= limit / old_limit;
        h.delta = h.turn + stretch * e.travel;
    }
    /// Falling load, after the annulus has given up its share: F* is kept while the branch's scale is a
    /// fraction of mu N, so the branch could end (u = 1) with |F| still below mu N. A branch ends on the slip
    /// limit, so at that point its scale is widened to S = 1 + f*.D/|D| (the margin from the turning force to
    /// mu N along the travel), keeping the force: the contact slides only once |F| reaches mu N.
    static void widen_to_limit(History& h, double limit) {
        const Vec3 travel = h.delta - h.turn;
        const double d = travel.norm();
        if (d == 0 || d < h.scale * limit) return;  // not at the branch's end (u < 1)
        const double need = 1 + h.turn_fraction.dot(travel) / d;
        if (need <= h.scale) return;
        const double inc = h.scale;  // g(1): the branch's whole increment
        h.scale = need;
        h.delta = h.turn + (g_inverse(std::min(inc / need, 1.0)) * need * limit / d) * travel;
    }
    /// Falling load below the turning point's force (|F*| > mu N): the part of the contact that kept its
    /// displacement since the turn meets its limit, so F* is cut back to mu N and the branch's increment gives
    /// up the difference (the force stays); an increment used up returns the contact to full slip along F*.
    static void clip_turn(History& h, double limit) {
        const double over = h.turn_fraction.norm();
        if (over <= 1) return;
        const Elastic e = elastic(h, limit);
        const Vec3 unit = h.turn_fraction / over;
        const double d = e.travel.norm();
        const double left = d > 0 ? -(e.fraction - unit).dot(e.travel / d) : 0.0;
        if (left <= 0) {  // the turning point is passed: full slip along F*
            h.branch = false;
            h.delta = -limit * unit;
            return;
        }
        h.turn_fraction = unit;
        h.delta = h.turn + (g_inverse(std::min(left / h.scale, 1.0)) * h.scale * limit / d) * e.travel;
    }
    /// Adds the step's displacement; a reversal starts a Masing branch first.
    static void advance(History& h, const Vec3& step, double limit) {
        const Vec3 travel = h.branch ? Vec3(h.delta - h.turn) : h.delta;
        if (travel.dot(step) < 0 && (h.branch || (h.delta + step).norm() < limit)) start_branch(h, limit, 2);
        h.delta += step;
    }

    static Vec3 force(const Params& p, History& h, const Kinematics& k, const NormalLoad& load) {
        const double mu = h.sliding ? p.mu_dynamic : p.mu_static;
        const double cap = mu * load.cap;
        const double kt0 = p.shear_to_young * load.stiffness;
        if (cap <= 0 || kt0 <= 0) {  // no load (or an adhesive neck with no Hertz stiffness): nothing to hold
            h = {};
            return Vec3::Zero();
        }
        const double limit = 1.5 * cap / kt0;
        rotate_onto_plane(h.delta, k.n);
        if (h.branch) {  // the turning point only matters on a branch
            rotate_onto_plane(h.turn, k.n);
            rotate_onto_plane(h.turn_fraction, k.n);
        }
        const Vec3 step = k.v_t * k.dt;
        const double old_limit = h.limit, old_cap = h.cap;
        h.limit = limit;
        h.cap = cap;
        if (cap > old_cap) {  // growing load: the force stays; no slip if |k_t0 d delta| <= mu dN
            const double size = step.norm();
            const bool stick = kt0 * size <= cap - old_cap;
            const Vec3 travel = h.branch ? Vec3(h.delta - h.turn) : h.delta;
            if (old_limit > 0) keep_force(h, elastic(h, old_limit), old_limit, limit, old_cap / cap, !stick && travel.dot(step) > 0);
            if (stick && size > 0) start_stick_branch(h, limit, step, size);
            advance(h, step, limit);
        } else if (cap < old_cap) {  // falling load: only the slipping annulus follows it
            const double size = step.norm();
            const bool small = size > 0 && kt0 * size <= old_cap - cap;
            const Elastic before = small ? elastic(h, old_limit) : Elastic{};  // computed once, used twice
            const bool stick = small && before.fraction.dot(step) > 0;
            if (stick) {  // the step unloads the force at most as fast as the load falls: nothing slips
                if (old_limit > 0) keep_force(h, before, old_limit, limit, old_cap / cap, false);
                clip_turn(h, limit);
                start_stick_branch(h, limit, step, size);
            } else if (h.branch && old_limit > 0) {
                keep_force(h, small ? before : elastic(h, old_limit), old_limit, limit, old_cap / cap, true);
                widen_to_limit(h, limit);
                clip_turn(h, limit);
            }
            advance(h, step, limit);
        } else {
            if (old_limit > 0 && limit != old_limit) {  // same load, other stiffness: the same force
                h.delta *= limit / old_limit;
                h.turn *= limit / old_limit;
            }
            advance(h, step, limit);
        }
        const Elastic now = elastic(h, limit);
        const double size = now.fraction.norm();
        if (now.u >= 1 || size >= 1) {  // gross sliding along the branch's travel
            const double t = now.travel.norm();
            const Vec3 dir = t > 0 ? Vec3(now.travel / t) : Vec3(-now.fraction / std::max(size, 1e-300));
            h.sliding = true;
            h.branch = false;
            h.delta = limit * dir;  // a virgin curve at its limit in the slip direction
            return (-p.mu_dynamic * load.cap) * dir;
        }
        h.sliding = false;
        const double kt = 1.5 * cap / limit * std::sqrt(1 - now.u);
        Vec3 f = cap * now.fraction - p.damping * std::sqrt(kt) * k.v_t;
        const double size2 = f.squaredNorm();
        if (size2 > cap * cap) f *= cap / std::sqrt(size2);
        return f;
    }
    /// The approximate stored energy |F_el|^2/(2 k_t0) at the state `h` this law left [J].
    static double stored(const Params&, const History& h, const NormalLoad&) {
        if (h.cap <= 0 || h.limit <= 0) return 0;
        const double kt0 = 1.5 * h.cap / h.limit;
        const double f = h.cap * elastic(h, h.limit).fraction.norm();
        return 0.5 * f * f / kt0;
    }
};

}  // namespace soildem
