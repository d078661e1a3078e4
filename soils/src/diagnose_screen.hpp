// What a diagnosis may score, decided before any fit (issue 13 item 6): measured conditions that no model can
// reach in the test's geometry, simulated columns, and a baseline whose runs are not valid heaps.
//
// Out of reach   the height method gives phi = atan(2 H / D) with D the base's diameter and H at most the
//                fill's height (a column that stands where it was filled), so no run of this geometry can show
//                more than reach = atan(2 H_fill / D) (42.7 deg for the paper's 60 mm fill on its 130 mm base).
//                A condition whose whole measured range lies above it is reported with that reason and left out
//                of every score (SSE, BIC, LOSO, trends, noise); a range that straddles it stays in.
// Censored       a run that left a column (heap_state sagged_column or standing_column) did not flow, so its
//                angle is no repose angle: the model's angle is at least the one it shows (right-censored there).
//                Against a measured angle m it scores as max(shown, m), the least error consistent with it: a
//                column showing less than m costs nothing, one showing more costs (shown - m)^2 as a heap would.
//                Synthetic data made by the same model then score as raw angles do. Each condition counts its
//                columns; where nothing was measured (a proposed condition) the shown angle is used.
// Baseline       a baseline whose runs mostly spilled (more than half the filled particles fell off the base on
//                most seeds) or whose final settles mostly ended at their cap gets a warning beside its verdicts:
//                what is diagnosed is then partly the test's failure, not the model's missing physics.
#pragma once

#include "reach.hpp"
#include "conditions.hpp"
#include "run_cache.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace soildem {

/// A measured condition left out of the scores, with why.
struct ExcludedCondition {
    std::size_t index = 0;  ///< in the rows the diagnosis was given
    Condition row;
    std::string reason;
};


/// The rows whose measured range lies wholly above `reach` [deg].
std::vector<ExcludedCondition> out_of_reach(const std::vector<Condition>& rows, double reach);

/// heap_state sagged_column or standing_column.
bool is_column(const std::string& heap_state);

/// A run's angle as the scores read it against the measured angle (NaN: none): a column's max(angle, measured)
/// (right-censored), a heap's its own.
double scored_angle(double angle_deg, const std::string& heap_state, double measured_deg);

constexpr double kSpilledMost = 0.5;  ///< a run spilled "most" of its fill above this fraction
constexpr double kMostRuns = 0.5;     ///< a warning when more than this fraction of the runs is affected

/// Warnings about the baseline's runs (empty: valid heaps, or nothing known from old journal lines).
std::vector<std::string> baseline_warnings(const std::vector<RunHealth>& runs, const std::vector<std::string>& heap_states);

}  // namespace soildem
