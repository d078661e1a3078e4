// Height-method angles of many configurations, each simulated once: a cache by full configuration, optionally
// journalled to a file so that a killed diagnosis or calibration resumes where it stopped.
#pragma once

#include "repose/config.hpp"
#include "run_lock.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace soildem {

/// A part of a plan of runs, for job arrays: this job starts with the runs k with k % count == index.
struct Shard {
    int index = 0, count = 1;
};
Shard parse_shard(const std::string& text);  ///< "I/N", 0 <= I < N

/// What a run cost: the work (machine-independent) and the wall time on the machine that made it.
struct RunCost {
    double particle_steps = NAN;  ///< live particles summed over steps
    double wall_s = NAN;          ///< [s]
    /// Sums what is known: an unknown (NaN) term adds nothing; the sum stays NaN only if every term is.
    RunCost& operator+=(const RunCost& o) {
        const auto add = [](double& a, double b) {
            if (std::isfinite(b)) a = (std::isfinite(a) ? a : 0) + b;
        };
        add(particle_steps, o.particle_steps);
        add(wall_s, o.wall_s);
        return *this;
    }
};

/// Whether a run made a valid heap, as far as its journal line says (NaN / -1: a line written before these were).
struct RunHealth {
    double spilled_fraction = NAN;  ///< particles that fell off the base / particles in the filled cylinder
    int settled = -1;               ///< 1: the final settle met its criterion; 0: it ended at its cap
};

/// Simulated angles by their full configuration (parameters and seed). Optionally backed by a JSON-lines
/// file: runs already in it are not repeated, so an interrupted diagnosis resumes where it stopped.
///
/// Shared (share()): several processes with the same plan work on one journal, each with its own shard (a job
/// array). simulate() then makes the shard's own runs first and afterwards every other run nobody is making,
/// each under a lock of its own (.locks/ beside the journal, run_lock.hpp), re-reading the journal before it starts one, and
/// waits for the runs that others hold; so a run is made once between them, a killed shard's runs are taken
/// over, and every shard ends with every run (a command built of phases, each planned from the previous one's
/// results, needs no barrier between its shards).
class RunCache {
public:
    explicit RunCache(std::string file = "");
    /// Throws InvalidParameter without a journal file (nothing to share).
    void share(Shard shard);
    bool shared() const { return shared_; }
    const std::string& file() const { return file_; }
    const Shard& shard() const { return shard_; }
    /// Reads the lines other processes appended since the last read.
    void refresh();
    /// The lock file of the run with this key (shared journals): .locks/JOURNAL'S NAME.HASH.lock beside it.
    std::string lock_path(const std::string& key) const;
    /// Journal lines that repeat a key already in the journal: runs made twice (0 when every maker held its lock).
    std::size_t duplicate_lines();
    /// Keys in the journal that no find() of this process asked for: runs of another plan or configuration.
    std::size_t unused_keys();
    /// The merge step: simulate() makes no run and throws IncompleteJournal when the journal lacks one.
    void require_complete() { complete_only_ = true; }
    bool complete_only() const { return complete_only_; }
    /// `state`: the run's heap_state ("" for a journal line written before it was recorded).
    bool find(const std::string& key, double& angle_deg, std::string& state);
    /// The run's cost as journalled (NaN for a line written before costs were).
    RunCost cost(const std::string& key);
    void store(const std::string& key, double angle_deg, const std::string& state, RunCost cost = {}, RunHealth health = {});
    /// The run's health as journalled (unknown for a line written before it was).
    RunHealth health(const std::string& key);
    std::size_t made() const { return made_; }
    std::size_t reused() const { return reused_; }
    void count_reuse() { ++reused_; }

private:
    void read_new_lines();  // with lock_ held
    std::string file_;
    bool shared_ = false, complete_only_ = false;
    Shard shard_{};
    std::size_t read_to_ = 0, duplicates_ = 0;  // bytes of the journal read; lines repeating a key
    std::size_t lines_read_ = 0;                // lines of the journal read (for a refusal's message)
    std::set<std::string> own_lines_;            // written by store(), not yet read back
    struct Entry {
        double angle;
        std::string state;
        RunCost cost;
        RunHealth health;
        bool asked = false;  // by find() or store() in this process
    };
    std::map<std::string, Entry> angle_;
    std::size_t made_ = 0, reused_ = 0;
    std::mutex lock_;
};

/// Height-method angles of the configurations, `jobs` runs at a time (soils/src/run_pool.hpp), each run once
/// (cache; a shared cache: once between the processes sharing it, this shard's runs first). `progress(done, total)` is called after every run made here, one call at a time. A run that goes
/// unstable (soildem::Unstable) gives NaN when `unstable_is_nan` (a candidate's strength beyond what the time
/// step resolves), else throws. `states`, if given, receives each run's heap_state ("" when unknown); `costs`
/// each run's cost (NaN when a journal line predates costs); `health` whether each made a valid heap.
std::vector<double> simulate(const std::vector<ReposeConfig>&, RunCache&, int jobs,
                             const std::function<void(std::size_t, std::size_t)>& progress = {},
                             bool unstable_is_nan = false, std::vector<std::string>* states = nullptr,
                             std::vector<RunCost>* costs = nullptr, std::vector<RunHealth>* health = nullptr);

/// A merge (RunCache::require_complete) found runs of its plan missing from the journal.
struct IncompleteJournal : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// What a shared or merged journal holds after a command: its runs, the lines that repeat a run (made twice:
/// processes that did not share the journal's locks) and the runs that are not of this command's plan (another
/// configuration, seeds or grid). A merge requires the last two to be 0.
struct JournalCheck {
    std::size_t runs = 0, made_here = 0, duplicate_lines = 0, foreign_runs = 0;
    bool clean() const { return duplicate_lines == 0 && foreign_runs == 0; }
    std::string line(const std::string& file) const;  ///< one line for stderr
};
JournalCheck check_journal(RunCache&);

/// Held while one process writes outputs that others sharing its folder write too (the shards of a command
/// all write its outputs, through the same temporary names): DIR/.locks/NAME.lock, waited for.
RunLock output_lock(const std::string& dir, const std::string& name);

/// The wall time and runs of the calls that made a journal's runs, kept in FILE (JSON) beside the outputs: a call
/// that made every run it needed starts the record afresh, one that reused some and made others adds to it (a
/// resumed study), one that made none leaves it as it was. Returns the record after this call.
struct MadeBy {
    double wall_s = 0;
    std::size_t runs = 0;
};
MadeBy record_made_by(const std::string& file, double wall_s, std::size_t made, std::size_t reused);

/// A `progress` for simulate: "LABEL done/total new runs, elapsed s, ~left s" on stderr, timed from this call.
std::function<void(std::size_t, std::size_t)> progress_lines(const std::string& label);

}  // namespace soildem
