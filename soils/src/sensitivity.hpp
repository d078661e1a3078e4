// `soildem sensitivity` (issue 10 item 2): how much each choice the paper leaves open moves the angle of repose,
// by Morris elementary effects (soils/src/morris.hpp) over each choice's plausible range
// (soils/data/OPEN_CHOICE_RANGES.md derives the ranges; they live once, in open_choices()).
//
// Per combination: r trajectories of k + 1 full-scale runs (one seed per trajectory, the same for its points),
// the scenario's values at S seeds (the noise floor: the seeds' sd, which the elementary effects must beat)
// and the same S seeds at half the time step (steps_per_contact x 2: the time step is not an open choice,
// its convergence is checked instead). A point whose heap stood or sagged as a column (or went unstable) has no
// angle of repose to difference: its steps are left out of the indices, counted, and the probability of a
// column over the plausible box is reported apart.
//
// Runs go through a RunCache journal (OUT/sensitivity_runs.jsonl): a killed study resumes, and shards of a job
// array share it (RunCache::share: each makes its part first, then whatever no other is making).
#pragma once

#include "measured.hpp"
#include "morris.hpp"
#include "report.hpp"
#include "run_cache.hpp"
#include "sweep.hpp"

#include "repose/config.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace soildem {

/// One open choice: its plausible range at the model's scale, and how it is written into a configuration.
struct OpenChoice {
    const char* name;    ///< key in the outputs
    const char* what;    ///< what it is, and which contacts it sets
    const char* unit;    ///< SI, "" if dimensionless
    double lo, hi;       ///< plausible range
    bool log_scale;      ///< sampled evenly in log(value)
    const char* source;  ///< the section of soils/data/OPEN_CHOICE_RANGES.md that derives the range
    void (*apply)(ReposeConfig&, double value);
    double value_at(double u) const;  ///< u in [0, 1] -> value
};

/// The open choices of a combination in the scenario: rolling friction only with a rolling law, the cohesion
/// strength only for a law that has one (in its own field). The order is the outputs' order.
std::vector<OpenChoice> open_choices(const ModelChoice&);

/// The default set: one combination per normal law and per cohesion kind, each one the paper makes a claim
/// about: 1.2.2 (sandy loam), 2.1.2 (medium loam), 3.1.2 (light loam), 3.2.1 (constant cohesion "incompatible
/// with all"), 3.3.3 (heavy loam).
std::vector<ModelChoice> representative_combinations();

struct SensitivityOptions {
    int trajectories = 10, levels = 4, seeds = 5;
    std::uint64_t design_seed = 1;  ///< the Morris design's random numbers (the runs' seeds are 1..)
    int jobs = 2;
};

/// Throws InvalidParameter naming the first option outside its range.
void validate(const SensitivityOptions&);

struct CombinationSensitivity {
    std::string id, combination;
    std::vector<OpenChoice> factors;
    MorrisDesign design;
    std::vector<ReposeConfig> points;      ///< the design's runs
    std::vector<double> angles;            ///< height-method angle at each point [deg] (NaN: unstable)
    std::vector<std::string> states;       ///< heap_state at each point
    std::vector<double> base, fine;        ///< the scenario's values at seeds 1..S, and at half the time step
    std::vector<std::string> base_states, fine_states;
    std::vector<MorrisIndex> indices;      ///< per factor, heap points only
    double seed_sd = 0;                    ///< sd of `base` (heaps); pooled over the other combinations when
                                           ///< fewer than two of its seeds made heaps
    bool seed_sd_pooled = false;
    NoiseFloor noise;                      ///< at the median number of valid steps per factor (the summary's)
    std::vector<NoiseFloor> factor_noise;  ///< per factor, at its own number of valid steps (its verdict's)
    double column_fraction = 0;            ///< of the design's points, not heaps
    RunCost cost;                          ///< summed over every run of this combination
    bool is_heap(std::size_t k) const { return states[k] == "heap"; }
};

struct SensitivityStudy {
    std::string scenario;
    SensitivityOptions options;
    std::vector<CombinationSensitivity> combinations;
    std::size_t runs = 0;               ///< runs in the plan
    std::size_t made = 0;               ///< made by this call
    double wall_s = 0;                  ///< this call's wall time
    double floor_deg = 0;               ///< atan(2 d / D): one layer of spheres, the height method's lowest heap
    MadeBy made_by;                     ///< the calls that made the journal's runs (JOURNAL's folder/made_by.json)
};

/// Plans the study, makes the runs the journal (`cache`) lacks (a shared one: with the other shards) and computes
/// the indices. The calls that made the journal's runs are recorded in made_by.json beside it.
SensitivityStudy run_sensitivity(const ReposeConfig& scenario, const std::string& scenario_name,
                                 const std::vector<ModelChoice>&, const SensitivityOptions&, RunCache& cache);

nlohmann::json to_json(const SensitivityStudy&);

/// sensitivity.md, sensitivity.csv, sensitivity.json and figures/sensitivity.png into `dir` (complete studies only).
void write_sensitivity(const std::string& dir, const SensitivityStudy&, const std::vector<MeasuredCell>&,
                       const std::vector<PaperRecommendation>&);

}  // namespace soildem
