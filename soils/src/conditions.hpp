// Measured data with conditions: one row per measured condition, the format `soildem diagnose` reads and
// `soildem synthesize` writes.
//
//   soil,moisture_pct,angle_deg,angle_min_deg,angle_max_deg[,covariate...]
//
// soil is a name (rows of one soil are held out together in the leave-one-soil-out check); moisture_pct the
// gravimetric water content [%]; angle_deg the measured angle of repose [deg] and angle_min/max_deg its range.
// Every further column is a numeric covariate. Two covariates are settings of the experiment and change every
// simulation of the row: particle_diameter_m [m] and lift_speed_m_s [m/s]. The others (clay_pct, physical clay
// < 0.01 mm [%]; wall_roughness, the walls' friction relative to the reference steel [-]; ...) are read only by
// the candidate effects that depend on them (soils/src/candidates.hpp).
#pragma once

#include "repose/config.hpp"

#include <string>
#include <utility>
#include <vector>

namespace soildem {

struct Condition {
    std::string soil;
    double moisture_pct = 0;
    double angle_deg = 0, angle_min_deg = 0, angle_max_deg = 0;  ///< NaN when the file has none (synthesize input)
    std::vector<std::pair<std::string, double>> covariates;       ///< in the file's column order

    /// The covariate's value, or `fallback` when the data set does not have it.
    double covariate(const std::string& name, double fallback) const;
    /// moisture_pct or a covariate by name (for the residual analysis).
    double value(const std::string& name) const;
};

/// Reads the CSV. `need_angles`: the angle columns must be present and numeric (diagnose); otherwise they may
/// be absent or empty (synthesize's --conditions). Throws std::runtime_error naming file, line and column.
std::vector<Condition> read_conditions(const std::string& path, bool need_angles = true);

/// Writes the CSV atomically (temporary file, then rename); covariate columns from the first row.
void write_conditions(const std::string& path, const std::vector<Condition>& rows);

/// Names of the numeric columns one can regress residuals on: moisture_pct, then the covariates.
std::vector<std::string> covariate_names(const std::vector<Condition>&);

/// The row's experiment settings applied to a simulation (particle_diameter_m, lift_speed_m_s).
ReposeConfig apply_conditions(ReposeConfig, const Condition&);

}  // namespace soildem
