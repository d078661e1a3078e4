// Beyond the paper: a calibration map. For each combination, the angle as a function of its cohesion
// parameter (force fraction, stiffness fraction or work of adhesion) on a grid of physical values, each point
// run on several seeds (their mean is the curve, their sd its uncertainty), made monotone (cumulative maximum: more cohesion cannot lower the angle beyond noise), and for each measured cell
// the parameter value that reaches the cell's mean, found by a bracketed root search (GSL Brent) on the
// interpolated curve, or "unreachable" with the range the combination can reach. Grid points whose fill
// sagged or stood as a column (heap_state) are shown but left out of the curve: a column is not an angle of
// repose, so a cell reached only by columns is unreachable.
#pragma once

#include "measured.hpp"
#include "repose/config.hpp"
#include "run_cache.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace soildem {

struct CalibrationCurve {
    std::string id, combination, parameter;  ///< parameter: the config field that is varied
    std::vector<double> values, angles;      ///< grid and the seeds' mean height-method angle there [deg] (of
                                             ///< the heaps; of every seed where not all made one)
    std::vector<std::string> states;         ///< at each grid point: "heap" when every seed made one, "unstable"
                                             ///< when one was, "mixed" when some seeds made heaps and others
                                             ///< columns, else the seeds' heap_state. None given: all heaps (a
                                             ///< curve made by hand). "" (a journal line older than heap_state) is
                                             ///< not known to be a heap and is left out, as the report does
    bool is_heap(std::size_t k) const { return k >= states.size() || states[k] == "heap"; }
    std::vector<double> sds{};               ///< the seeds' sd at each grid point [deg]; NaN below two heaps;
                                             ///< empty: not known (one seed, or made by hand)
    std::vector<int> heaps{};                ///< how many of the point's seeds made a heap (empty: all)
    unsigned long first_seed = 1;            ///< the points' seeds are first_seed, ..., first_seed + seeds - 1
    int seeds = 1;
    bool table1 = false;       ///< one of the nine combinations of Table 1 not in Table 2
    std::string follower{};    ///< a field varied with the parameter (strength_follower), "" if none
    double follower_ratio = 0; ///< follower = this x the parameter (the scenario's ratio)
    ModelChoice model{};       ///< the combination (calibration_curves sets it; the confirmation runs need it)
    int refined = 0;           ///< grid points added where the curve jumped from a heap to a column
};

/// The field that follows a strength field in the calibration, keeping the scenario's ratio to it, or nullptr:
/// the bond's shear strength tau_c follows its tensile strength sigma_c (a bond varied in sigma_c alone would
/// still break at the scenario's tau_c, so its curve would show the shear strength, not the bond's strength).
const char* strength_follower(const std::string& strength);

struct CalibrationEntry {
    bool reachable = false;
    double value = 0;  ///< the parameter value matching the cell's mean (when reachable)
    double slope = 0;  ///< the monotone curve's slope there [deg per unit of the parameter] (0: flat)
    double se_deg = NAN;  ///< the standard error of the curve there: the bracketing points' pooled seeds' sd / sqrt(seeds)
                          ///< [deg], NaN when the curve has no sds (one seed per point)
};

/// The cohesion parameter of a combination and its grid (physical range).
std::pair<std::string, std::vector<double>> calibration_grid(CohesionId);

/// Runs the grid for every combination on `seeds` seeds from `first_seed` (`jobs` runs at a time), then, where a
/// curve jumps from a heap to a column (or to a point where some seeds made columns) between two grid points,
/// once more at their midpoint (geometric when the two differ by more than 4x), so the jump is located to half
/// its interval.
/// Through `cache` (soils/src/run_cache.hpp): with a journal, runs already in it are not made again; a shared
/// one splits the runs between processes.
std::vector<CalibrationCurve> calibration_curves(const ReposeConfig& base, const std::vector<ModelChoice>& models,
                                                 unsigned long first_seed, int seeds, int jobs, RunCache& cache);

/// The value whose (monotone, interpolated) angle equals target_deg.
CalibrationEntry calibrate(const CalibrationCurve&, double target_deg);

/// A calibrated value run again on fresh seeds: does the angle land where the map says?
struct Confirmation {
    std::string id;
    std::size_t cell = 0;            ///< index into the measured cells
    double value = 0, target_deg = 0;
    std::vector<double> angles;      ///< one per seed
    std::vector<std::string> states;
};
/// For each curve that reaches a cell: its calibrated value for the middle one of the cells it reaches, run at
/// `seeds` fresh seeds (the ones after the curve's own), through the journal.
std::vector<Confirmation> confirm_calibration(const ReposeConfig& base, const std::vector<CalibrationCurve>&,
                                              const std::vector<MeasuredCell>&, int seeds, int jobs, RunCache& cache);


/// Table 3's "surface energy" [J/m^2], read as JKR's work of adhesion: the value the headline compares with.
constexpr double kTable3SurfaceEnergy = 9.5;

/// calibration.md, calibration.csv, calibration_points.csv and figures/calibration.png into `dir`. A calibrated value is given as v ± se / slope (se the curve's
/// standard error there, CalibrationEntry::se_deg; the slope the curve's there; with one seed per point, two
/// significant figures), to the digits that spread supports; a heap below an earlier heap of its curve is marked ↓ (not
/// monotone) and counted as beyond the seeds' scatter when the drop exceeds twice its standard error; the headline messages are computed from the map; the confirmation runs, if
/// given, in a section of their own. The wall time printed is that of the calls that made the runs
/// (record_made_by, DIR/calibration.json).
void write_calibration(const std::string& dir, const std::vector<CalibrationCurve>&, const std::vector<MeasuredCell>&,
                       const std::string& scenario, double wall_time_s, std::size_t runs_made = 1, std::size_t runs_reused = 0,
                       const std::vector<Confirmation>& confirmed = {});

/// The map as JSON (`soildem calibrate --json`): per curve its points (values, seeds' mean and sd, states, heaps)
/// and per measured cell the calibrated value, the slope there and the curve's standard error.
nlohmann::json calibration_json(const std::vector<CalibrationCurve>&, const std::vector<MeasuredCell>&);

}  // namespace soildem
