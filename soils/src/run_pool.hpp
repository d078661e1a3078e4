// One way to run many independent simulations at once (sweep, calibration, diagnosis), with one failure rule.
#pragma once

#include <cstddef>
#include <functional>
#include <mutex>

namespace soildem {

/// Calls job(0), ..., job(n - 1), at most `jobs` at a time (at least one), each on a thread of its own, and
/// returns when all have finished. Failure rule: once a job throws, no further job starts; the jobs already
/// running finish; then the first exception is rethrown (any later ones are dropped).
void run_jobs(std::size_t n, int jobs, const std::function<void(std::size_t)>& job);

/// Runs what it is given one call at a time: for what jobs share and is not thread-safe (Debian's HDF5 is
/// built without thread safety; progress lines; counters).
class Serial {
public:
    template <class F>
    decltype(auto) operator()(F&& f) {
        std::lock_guard<std::mutex> g(lock_);
        return f();
    }

private:
    std::mutex lock_;
};

}  // namespace soildem
