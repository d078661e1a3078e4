// The experiment that would decide an ambiguous verdict (issue 13 item 2). When the data cannot tell the tied
// candidates apart (naming_rule.hpp), each is simulated at its calibrated strength at conditions the data do
// not hold: one reference condition (the scored row whose measured angle is the median) with one covariate
// changed to a value one could measure at,
//
// | covariate           | proposed values                  | the experiment                                          |
// |---------------------|----------------------------------|---------------------------------------------------------|
// | particle_diameter_m | 0.8 x and 1.25 x the reference's | a finer or a coarser aggregate fraction (sieved)        |
// | wall_roughness      | 0.4 and 1.6                      | a polished or a roughened cylinder and base (friction   |
// |                     |                                  | relative to the reference steel)                        |
// | moisture_pct        | 5 and 30 %                       | the soil dried or wetted                                |
// | clay_pct            | 5 and 60 % (data with clay only) | another soil of that clay content                       |
//
// and the proposal chosen is the one where two tied candidates' predictions differ most against what a
// measurement resolves:
//   z = |p_a - p_b| / sqrt(sd_a^2 / k + sd_b^2 / k + sigma_m^2),
// sd the seeds' sd of each prediction over k seeds, sigma_m the data's typical measurement sd (the median over
// the scored rows of (max - min)/4: the measured range read as +-2 sd). z >= 2 is a measurement that would
// separate them; below, the report says that no proposed condition would.
#pragma once

#include "conditions.hpp"

#include <string>
#include <vector>

namespace soildem {

struct Proposal {
    std::string covariate;    ///< the column changed
    double value = 0;         ///< its new value
    std::string experiment;   ///< what one would do
    Condition row;            ///< the reference condition with that change
};

/// The proposals around `reference` (its diameter from the row, else `baseline_diameter` [m]); clay only when
/// `with_clay`; a value equal to the reference's own is skipped.
std::vector<Proposal> proposals(const Condition& reference, double baseline_diameter, bool with_clay);

/// The index of the scored row whose measured angle is the median (the lower of the two middle ones).
std::size_t median_row(const std::vector<Condition>& rows);

/// sigma_m: the median over rows of measured_range_sd (naming_rule.hpp), floored at 0.01 deg.
double measurement_sd(const std::vector<Condition>& rows);

struct NextMeasurement {
    bool found = false;
    Proposal proposal;
    std::string candidate_a, candidate_b;   ///< the pair that differs most there
    double predicted_a_deg = 0, predicted_b_deg = 0;
    double difference_deg = 0, z = 0;
    bool decisive = false;                  ///< z >= 2
    std::vector<std::string> candidates;    ///< every tied candidate ...
    std::vector<double> predicted_deg;      ///< ... and its prediction at the chosen proposal
};

/// The proposal and pair of largest z. mean[p][c], sd[p][c]: candidate c's prediction at proposal p over
/// `seeds` seeds. No proposals or fewer than two candidates: found = false.
NextMeasurement choose_next_measurement(const std::vector<Proposal>& props, const std::vector<std::string>& names,
                                        const std::vector<std::vector<double>>& mean,
                                        const std::vector<std::vector<double>>& sd, int seeds, double sigma_m);

}  // namespace soildem
