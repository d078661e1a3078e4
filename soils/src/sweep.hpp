// A sweep: the repose test for a set of combinations x seeds, one HDF5 result and one JSON summary per run,
// written atomically into OUT/runs/. A run whose summary exists (with the same parameters) is not run again
// (resume); --shard I/N takes every N-th run starting at I, so a job array can split the work and the
// folders merge by copying (file names are unique per combination and seed). Each run is made under its own lock
// (run_lock.hpp), so several processes may share one folder: with resume, each run is made once among them.
#pragma once

#include "repose/config.hpp"
#include "run_cache.hpp"  // Shard

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace soildem {

struct SweepRun {
    ModelChoice model;
    unsigned long seed = 1;
    std::string stem;  ///< file name without extension, e.g. "3.3.3_HSD-mindlin-JKR_seed2"
};

/// The combinations of `--combos`: "all" (the 17 of Table 2), "table1" (the nine of Table 1 not in Table 2,
/// table1_combinations()), "all+table1" (both, the 17 first), or a comma-separated list whose items are any of
/// these or a combination's name or id; each combination once, in the order first named. Throws on an
/// empty list or an unknown item.
std::vector<ModelChoice> parse_combination_list(const std::string& text);

/// All runs of the sweep, in a fixed order (combination, then seed), then this shard's part. The run's stem is
/// ID_NAME_seedK (ID from combination_id, the same scheme for the 17 and the nine).
std::vector<SweepRun> plan_sweep(const std::vector<ModelChoice>& models, int seeds, Shard shard = {});

struct SweepProgress {
    std::size_t done = 0, total = 0, skipped = 0;
    double elapsed_s = 0, eta_s = 0;
    std::string last;  ///< stem of the last finished run
};

struct SweepOutcome {
    std::size_t ran = 0, skipped = 0;
    std::vector<nlohmann::json> summaries;  ///< one per planned run (ran or found)
};

/// Runs (or, with resume, finds) every planned run; `jobs` runs at a time, one thread each.
SweepOutcome run_sweep(const ReposeConfig& base, const std::vector<SweepRun>& plan, const std::string& out_dir,
                       bool resume, int jobs, const std::function<void(const SweepProgress&)>& progress = {});

/// The merge's check of a sweep folder that shards filled: every planned run present with the plan's
/// parameters, and nothing else in OUT/runs.
struct SweepCheck {
    std::size_t planned = 0, present = 0;
    std::vector<std::string> missing, other_parameters, not_planned;  ///< stems
    bool clean() const { return missing.empty() && other_parameters.empty() && not_planned.empty(); }
    std::string line() const;  ///< one line naming the counts and the first stem of each kind
};
SweepCheck check_sweep(const ReposeConfig& base, const std::vector<SweepRun>& plan, const std::string& out_dir);

/// Every run summary found in OUT/runs (for the report; merges shards).
std::vector<nlohmann::json> read_sweep(const std::string& out_dir);

}  // namespace soildem
