// Added cohesion: candidate physical effects laid on top of any combination's own cohesion slot, without a
// template dimension (the repose engine instantiates every combination; a fifth slot would multiply the
// compile time). A plain value type, the same in every Combination.
//
//   F_added = F_bridge + F_jkr + F_bond,   pull_off_added = F_bridge + F_c + F_bond   (each as its law returns it)
//   bridge: a pendular liquid bridge (liquid_bridge.hpp; Willett et al. 2000, Lian et al. 1993), on when
//           bridge_surface_tension > 0 and bridge_volume > 0;
//   jkr:    "clay cohesion", an extra JKR adhesion (jkr.hpp; Johnson, Kendall & Roberts 1971) with its own
//           work of adhesion w = added_work_of_adhesion [J/m^2] (0 = off). Like the JKR slot it returns what
//           JKR adds on top of the Hertz force, so it carries JKR's traits: it needs a Hertzian normal law, and
//           it is refused when the combination's cohesion also replaces the elastic force (raise that law's
//           strength instead: two JKR terms on one contact are not JKR with the summed w).
//   bond:   "cementation", a constant attraction F_bond = f_b g min(m1, m2) while the gap < delta_b
//           (constant_cohesion.hpp) with its own added_force_fraction f_b and added_adhesive_distance delta_b;
//           allowed with every normal law.
// Combination adds F_added to the normal force and pull_off_added to the Coulomb cap's 2 F_adh term; a JKR
// neck of the added JKR counts as touching, a bridge across a gap does not (but keeps the pair active).
// Range: max(s_c, -s_f) of the parts that are on; 0 when nothing is added.
// Cost when nothing is added (the default): Combination tests `on` once per contact; the results are those
// of the combination alone, bit for bit.
// History: the bridge's and the added JKR's, side by side.
#pragma once

#include "constant_cohesion.hpp"
#include "jkr.hpp"
#include "liquid_bridge.hpp"

#include <algorithm>
#include <string>

namespace soildem {

struct AddedCohesion {
    static constexpr LawInfo info{.slot = Slot::Added, .name = "added", .description = "added cohesion (liquid bridge, "
        "added JKR, added constant attraction) on top of the combination's own",
        .source = "Willett et al. 2000; Lian et al. 1993; Johnson, Kendall & Roberts 1971",
        .parameters = "bridge_surface_tension bridge_contact_angle bridge_volume added_work_of_adhesion "
                      "added_force_fraction added_adhesive_distance"};
    /// The added JKR's own traits: it adds JKR's excess over the Hertz force to the normal law's force
    /// (JohnsonKendallRoberts::excess), so it needs a Hertzian normal law.
    static constexpr LawInfo jkr_info{.slot = Slot::Added, .name = "added JKR", .description = "added JKR adhesion",
        .source = "Johnson, Kendall & Roberts 1971", .parameters = "added_work_of_adhesion", .needs = kHertzianFamily,
        .why = "it adds JKR's excess over the Hertz force to the normal force"};
    struct Params {
        bool on = false;       ///< anything is added
        bool jkr_on = false;   ///< the added JKR is on
        bool bond_on = false;  ///< the added constant attraction is on
        double range = 0;      ///< reach beyond touching of the added parts [m]
        LiquidBridge::Params bridge;
        JohnsonKendallRoberts::Params jkr;
        ConstantCohesion::Params bond;
    };
    struct History {
        LiquidBridge::History bridge;
        JohnsonKendallRoberts::History jkr;
    };

    /// Throws InvalidParameter naming `who`.added_work_of_adhesion and the rule when an added JKR is not allowed
    /// with the combination's normal and cohesion laws (JKR's traits decide, as for the cohesion slot).
    static void check(const InteractionSpec& spec, const LawInfo& normal, const LawInfo& cohesion,
                      const std::string& who = "") {
        const double w = spec.added_work_of_adhesion;
        if (!(w > 0)) return;
        const std::string field = (who.empty() ? "" : who + ".") + "added_work_of_adhesion = " + format_value(w);
        if (breaks_normal_rule(normal, jkr_info))
            throw InvalidParameter(field + " refused with the " + normal.name + " normal law: " + normal_rule_text(jkr_info));
        if (cohesion.replaces_normal)
            throw InvalidParameter(field + " refused: the combination's cohesion " + cohesion.name +
                                   " already replaces the elastic force; raise " + cohesion.strength + " instead");
    }

    static Params make(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, const LawInfo& normal,
                       const LawInfo& cohesion) {
        check(spec, normal, cohesion);
        Params p;
        p.bridge = LiquidBridge::make(m, g, spec);
        const double w = spec.added_work_of_adhesion;
        if (w > 0) {
            InteractionSpec added = spec;
            added.work_of_adhesion = w;
            p.jkr = JohnsonKendallRoberts::make(m, g, added);
            p.jkr_on = true;
        }
        if (spec.added_force_fraction > 0) {
            InteractionSpec bond = spec;
            bond.force_fraction = spec.added_force_fraction;
            bond.adhesive_distance = spec.added_adhesive_distance;
            p.bond = ConstantCohesion::make(m, g, bond);
            p.bond_on = true;
        }
        p.on = p.bridge.on || p.jkr_on || p.bond_on;
        p.range = std::max({LiquidBridge::range(p.bridge), p.jkr_on ? JohnsonKendallRoberts::range(p.jkr) : 0.0,
                            p.bond_on ? ConstantCohesion::range(p.bond) : 0.0});
        return p;
    }
    static double range(const Params& p) { return p.range; }

    /// What Combination adds: the force and the pull-off, returned in registers.
    struct Sum {
        double force = 0, pull_off = 0;
    };
    /// force() out of line and from the overlap alone (all that both parts read), for Combination; whether the
    /// added JKR's neck holds (touching) is h.jkr.neck afterwards. Inlined into the engine's flattened contact
    /// loop, or returning a CohesionForce, or taking the caller's Kinematics by reference, the added code
    /// slowed the common case where nothing is added: callgrind counted +5 to +10 % instructions in
    /// LSD-coulomb-constant's pair_contact, +4 % like this (+2 % for HSD-mindlin-JKR).
    [[gnu::noinline]] static Sum force_at(const Params& p, History& h, double s) {
        Kinematics k;
        k.s = s;
        const CohesionForce c = force(p, h, k);
        return {c.force, c.pull_off};
    }

    static CohesionForce force(const Params& p, History& h, const Kinematics& k) {
        CohesionForce out = LiquidBridge::force(p.bridge, h.bridge, k);
        if (p.jkr_on) {
            const CohesionForce j = JohnsonKendallRoberts::excess(p.jkr, h.jkr, k);
            out.force += j.force;
            out.pull_off += j.pull_off;
            out.contact = out.contact || j.contact;
        }
        if (p.bond_on) {
            ConstantCohesion::History none;
            const CohesionForce b = ConstantCohesion::force(p.bond, none, k);
            out.force += b.force;
            out.pull_off += b.pull_off;
        }
        return out;
    }
};

}  // namespace soildem
