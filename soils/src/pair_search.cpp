// The additive screen over pairs of candidates (PairSearch, diagnose.hpp): every pair from the single fits'
// grids, no new runs. diagnose.cpp confirms the best pair by simulation.
#include "diagnose.hpp"

namespace soildem {

PairSearch screen_pairs(const std::vector<CandidateScore>& scores, const std::vector<double>& now_deg,
                        const std::vector<Condition>& rows, int p_now) {
    PairSearch best;
    const std::size_t n = rows.size();
    std::vector<const CandidateScore*> tried;
    for (const auto& s : scores)
        if (s.refusal.empty() && s.grid.size() >= 2) tried.push_back(&s);
    for (std::size_t i = 0; i < tried.size(); ++i)
        for (std::size_t j = i + 1; j < tried.size(); ++j) {
            const CandidateScore& A = *tried[i];
            const CandidateScore& B = *tried[j];
            if (effect_of(find_candidate(A.name)) == effect_of(find_candidate(B.name))) continue;  // one effect, two mappings
            const auto additive = [&](const std::vector<double>& s) {  // p_a + p_b - p_now: each one's change, summed
                const std::vector<double> pa = predict_at(A, s[0]), pb = predict_at(B, s[1]);
                std::vector<double> p(n);
                for (std::size_t r = 0; r < n; ++r) p[r] = pa[r] + pb[r] - now_deg[r];
                return p;
            };
            // the screen costs no runs, so it may take many passes: converged to 1e-4 of each grid's range
            const JointRefit J = joint_refit({A.grid, B.grid}, {A.strength, B.strength}, additive, rows, 50, 1e-4);
            if (at_grid_zero(J.strengths[0], A.grid) || at_grid_zero(J.strengths[1], B.grid)) continue;  // the other member alone
            double sse = 0;
            for (std::size_t r = 0; r < n; ++r) sse += (rows[r].angle_deg - J.prediction_deg[r]) * (rows[r].angle_deg - J.prediction_deg[r]);
            const double bic = bic_unknown_noise(sse, n, p_now + 2);
            if (!best.a.empty() && !(bic < best.screen_bic)) continue;
            best.a = A.name;
            best.b = B.name;
            best.screen_strength_a = J.strengths[0];
            best.screen_strength_b = J.strengths[1];
            best.screen_rmse_deg = J.rmse_deg;
            best.screen_bic = bic;
        }
    return best;
}

}  // namespace soildem
