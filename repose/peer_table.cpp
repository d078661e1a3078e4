// The law-by-law mapping to both engines (repose/peer_export.hpp): the one table `soildem export table` prints.
// What the coefficient functions do (lammps_mapping.cpp, liggghts_mapping.cpp) is the detail of each row.
#include "peer_export.hpp"

#include <iomanip>
#include <sstream>

namespace soildem {

std::string deck_number(double x) {
    std::ostringstream out;
    out << std::setprecision(17) << x;
    return out.str();
}

const std::vector<LawMapping>& peer_law_table() {
    static const std::vector<LawMapping> rows = {
        {Slot::Normal, "LSD",
         "exact", "`hooke K e_in damping tsuji` (+ `limit_damping` with lsd_clip_tension), e_in = P⁻¹(2ζ); one particle size",
         "exact", "`model hooke/stiffness absolute_damping on` (+ `limitForce on`), kn = K, gamman_abs = 2ζ√(m*K); one particle size"},
        {Slot::Normal, "HLS", "none", "refused: pair granular has no hysteretic normal model",
         "none", "refused: `hooke/hysteresis` takes k1 from characteristicVelocity and its φ_f holds for one impact speed"},
        {Slot::Normal, "HSD", "exact", "`hertz/material E e_in ν damping tsuji limit_damping`, e_in = P⁻¹(α(ε))",
         "exact", "`model hertz limitForce on`, coefficientRestitution e_in = exp(−πα/√(5 − α²))"},
        {Slot::Tangential, "none", "exact", "`tangential linear_nohistory 0 0`", "exact", "`tangential no_history`, μ = 0"},
        {Slot::Tangential, "coulomb", "approximate",
         "`linear_nohistory x μ_d`: a viscous force x·η_n|v_t| capped at μN for the one-step stop force",
         "approximate", "`tangential no_history`: the normal dashpot's γ_t |v_t| capped at μ_d N"},
        {Slot::Tangential, "linear", "exact on walls if μ_s = μ_d and F_n never pulls; approximate between spheres",
         "LSD: `linear_history r_K·K 0 μ`; HSD: `mindlin_rescale/force 2r_K·E* 0 μ`; the stored force turns with the contact "
         "plane differently; LAMMPS caps at μ|F_n|, soildem at μ max(0, F_n)",
         "approximate", "`tangential history`, `tangential_damping off`: LSD k_t = r_K·K; HSD k_t = 8G*a (soildem r_K·2E*a), "
         "a stored displacement (no unloading rescale)"},
        {Slot::Tangential, "mindlin", "approximate", "`mindlin_rescale/force 8G* x μ`: linear at 8G*a up to μN, no micro-slip or Masing branches",
         "approximate", "`tangential history`: linear at 8G*a up to μN, a stored displacement, no Masing branches"},
        {Slot::Cohesion, "none", "exact", "(no cohesion term)", "exact", "(no cohesion model)"},
        {Slot::Cohesion, "constant", "approximate (HSD)",
         "`dmt`, γ = F_a/(4πR*): no reach, dashpot unclipped; zero strength: exact; on LSD/HLS: refused",
         "none", "refused unless its strength is 0: no constant-force cohesion (sjkr is area-proportional)"},
        {Slot::Cohesion, "linear", "none", "refused unless its strength is 0 (then exact: no cohesion)",
         "none", "refused unless its strength is 0 (`sjkr2` needs no reach and another friction cap: not written)"},
        {Slot::Cohesion, "JKR", "approximate", "`jkr E e_in ν γ=w/2`: the neck breaks at F = −F_c (0.48 of soildem's stretch)",
         "none", "refused unless w = 0: LIGGGHTS-PUBLIC 3.8 has no JKR"},
        {Slot::Cohesion, "bond", "none", "refused: no bonded-particle model in LAMMPS 29Sep2021",
         "none", "refused: bonds live in forks of LIGGGHTS, not in 3.8.0"},
        {Slot::Cohesion, "EEPA", "none", "refused (`epa` models came after 2021)",
         "none", "refused (on HLS; `model edinburgh`: not written)"},
        {Slot::Cohesion, "HSCM-adhesion", "none", "refused: no hysteretic normal model", "none", "refused (on HLS)"},
        {Slot::Added, "added cohesion", "none", "refused: one cohesion term per contact", "none", "refused: one cohesion term per contact"},
        {Slot::Rolling, "none", "exact", "(no rolling term)", "exact", "(no rolling_friction)"},
        {Slot::Rolling, "A", "none", "refused: no constant-moment rolling model (sds is a spring)",
         "approximate", "`rolling_friction cdt`: μ_r R* times the elastic normal force, no bound by the spin"},
        {Slot::Rolling, "C", "approximate",
         "`rolling sds 2.25k_nμ_r² 0 μ_r`: no dashpot (sds folds it into the spring at the limit, which then pushes a stopped contact on); on HSD k_n at a reference overlap",
         "approximate", "`rolling_friction epsd`, no dashpot (epsd's is not capped at the limit); K_r from LIGGGHTS's k_n, (4/3)E*a on Hertz (2/3 of soildem's)"},
    };
    return rows;
}

std::string peer_law_table_markdown() {
    std::string t = "| slot | soildem law | LAMMPS 29Sep2021 | maps | LIGGGHTS 3.8.0 | maps |\n|---|---|---|---|---|---|\n";
    for (const LawMapping& r : peer_law_table()) {
        const char* slot = r.slot == Slot::Normal ? "normal" : r.slot == Slot::Tangential ? "tangential"
                         : r.slot == Slot::Rolling ? "rolling" : "cohesion";
        t += std::string("| ") + slot + " | " + r.law + " | " + r.lammps + " | " + r.lammps_fidelity + " | " + r.liggghts + " | " +
             r.liggghts_fidelity + " |\n";
    }
    return t;
}

}  // namespace soildem
