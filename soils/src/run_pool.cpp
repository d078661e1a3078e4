#include "run_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace soildem {

void run_jobs(std::size_t n, int jobs, const std::function<void(std::size_t)>& job) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr first;
    Serial serial;  // guards `first`
    auto worker = [&] {
        for (std::size_t k; !failed && (k = next++) < n;) {
            try {
                job(k);
            } catch (...) {
                serial([&] {
                    if (!first) first = std::current_exception();
                });
                failed = true;
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < std::min<std::size_t>(std::max(jobs, 1), n); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (first) std::rethrow_exception(first);
}

}  // namespace soildem
