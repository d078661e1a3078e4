// One lock per run, so that several processes can work on one output folder (a sweep restarted while the old
// process still runs, two job-array tasks given the same shard): a run is made by whoever holds its lock, and
// nobody else. An advisory flock(2) on OUT/.locks/STEM.lock: the kernel drops it when its holder exits or
// is killed, so a SIGKILL never leaves a run locked. The lock files stay (empty; deleting a lock file that others
// may be waiting on would let two holders in).
#pragma once

#include <string>

namespace soildem {

class RunLock {
public:
    RunLock() = default;
    /// Takes the lock on `path` (created if absent): `wait` blocks until it is free; otherwise returns at once,
    /// and held() says whether it was taken.
    RunLock(const std::string& path, bool wait);
    RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    RunLock& operator=(RunLock&& other) noexcept;
    RunLock(const RunLock&) = delete;
    RunLock& operator=(const RunLock&) = delete;
    ~RunLock();
    bool held() const { return fd_ >= 0; }

private:
    int fd_ = -1;
};

}  // namespace soildem
