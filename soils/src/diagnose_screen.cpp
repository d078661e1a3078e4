#include "diagnose_screen.hpp"

#include "text_format.hpp"

#include "repose/measure.hpp"

#include <cmath>

namespace soildem {

std::vector<ExcludedCondition> out_of_reach(const std::vector<Condition>& rows, double reach) {
    std::vector<ExcludedCondition> out;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Condition& r = rows[i];
        const double low = std::isfinite(r.angle_min_deg) ? std::min(r.angle_min_deg, r.angle_deg) : r.angle_deg;
        if (!(low > reach)) continue;
        const std::string measured = std::isfinite(r.angle_min_deg) && std::isfinite(r.angle_max_deg)
                                         ? fmt("%.1f", r.angle_min_deg) + "–" + fmt("%.1f", r.angle_max_deg)
                                         : fmt("%.1f", r.angle_deg);
        out.push_back({i, r, "measured " + measured + "° lies above " + fmt("%.1f", reach) +
                              "°, the most this test can show (a column standing at the fill's height: atan(2 H_fill / D_base))"});
    }
    return out;
}

bool is_column(const std::string& s) {
    return s == to_string(HeapState::sagged_column) || s == to_string(HeapState::standing_column);
}

double scored_angle(double angle, const std::string& state, double measured) {
    return is_column(state) && measured > angle ? measured : angle;
}

std::vector<std::string> baseline_warnings(const std::vector<RunHealth>& runs, const std::vector<std::string>& states) {
    std::size_t known_spill = 0, spilled = 0, known_settle = 0, unsettled = 0, columns = 0;
    double spill_sum = 0;
    for (const RunHealth& h : runs) {
        if (std::isfinite(h.spilled_fraction)) {
            ++known_spill;
            spill_sum += h.spilled_fraction;
            spilled += h.spilled_fraction > kSpilledMost;
        }
        if (h.settled >= 0) ++known_settle, unsettled += h.settled == 0;
    }
    for (const auto& s : states) columns += is_column(s);
    std::vector<std::string> w;
    const auto count = [](std::size_t k, std::size_t n) { return std::to_string(k) + " of " + std::to_string(n); };
    if (known_spill > 0 && spilled > kMostRuns * known_spill)
        w.push_back("the baseline spilled most of its fill (more than " + fmt("%.0f", kSpilledMost * 100) + " % of the particles off the base) in " +
                    count(spilled, known_spill) + " runs (mean " + fmt("%.0f", 100 * spill_sum / known_spill) +
                    " %): its heaps are remnants, so part of any gap is the test's, not missing physics");
    if (known_settle > 0 && unsettled > kMostRuns * known_settle)
        w.push_back("the baseline's final settle ended at its cap, not at rest, in " + count(unsettled, known_settle) +
                    " runs: its angles were still moving when measured");
    if (!states.empty() && columns > kMostRuns * states.size())
        w.push_back("the baseline left columns in " + count(columns, states.size()) +
                    " runs: they enter the scores censored (no lower than they stand), not as repose angles");
    return w;
}

}  // namespace soildem
