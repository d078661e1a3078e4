#include "run_cache.hpp"

#include "repose/build_info.hpp"
#include "repose/engine.hpp"
#include "repose/repose.hpp"
#include "run_lock.hpp"
#include "run_pool.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace soildem {

Shard parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    Shard s;
    try {
        if (slash == std::string::npos) throw std::invalid_argument(text);
        s.index = std::stoi(text.substr(0, slash));
        s.count = std::stoi(text.substr(slash + 1));
    } catch (const std::exception&) {
        throw InvalidParameter("--shard '" + text + "' must be I/N with integers 0 <= I < N");
    }
    if (s.count < 1 || s.index < 0 || s.index >= s.count)
        throw InvalidParameter("--shard '" + text + "' must be I/N with 0 <= I < N");
    return s;
}

namespace {

/// The journal's descriptor, appending, under an exclusive flock: processes sharing a journal (two diagnoses
/// of one folder) neither interleave their lines nor repair a line another is writing.
struct LockedJournal {
    int fd;
    explicit LockedJournal(const std::string& path) : fd(::open(path.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0644)) {
        if (fd < 0) throw std::runtime_error("cannot open the run journal " + path + ": " + std::strerror(errno));
        while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {}
    }
    ~LockedJournal() { ::close(fd); }
    void append(const std::string& text) const {
        for (std::size_t put = 0; put < text.size();) {
            const ssize_t n = ::write(fd, text.data() + put, text.size() - put);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) throw std::runtime_error(std::string("cannot append to the run journal: ") + std::strerror(errno));
            put += static_cast<std::size_t>(n);
        }
    }
};

/// A journal line: a key and an angle, or null for a run that went unstable (JSON has no NaN), which is as much
/// a result as an angle and must not be made again on resume.
bool is_record(const nlohmann::json& j) {
    return j.is_object() && j.contains("key") && j.contains("angle_deg") && (j["angle_deg"].is_number() || j["angle_deg"].is_null());
}

}  // namespace

RunCache::RunCache(std::string file) : file_(std::move(file)) {
    std::lock_guard<std::mutex> g(lock_);
    read_new_lines();
}

void RunCache::read_new_lines() {
    if (file_.empty() || !std::filesystem::exists(file_)) return;
    const LockedJournal journal(file_);
    std::string text;  // what others (and this process) appended since the last read
    {
        std::ifstream in(file_, std::ios::binary);
        in.seekg(static_cast<std::streamoff>(read_to_));
        std::ostringstream s;
        s << in.rdbuf();
        text = s.str();
    }
    // A kill while a line was being written leaves it without its newline; the next line would be glued to it
    // and lost too. A complete record that only lacks the newline gets it; anything else is cut off (that run
    // is simply made again). Lines are written whole under the journal's lock, so under it a line without its
    // newline is always a killed writer's.
    if (!text.empty() && text.back() != '\n') {
        const std::size_t start = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
        if (is_record(nlohmann::json::parse(text.substr(start), nullptr, false))) {
            journal.append("\n");
            text += '\n';
        } else {
            if (::ftruncate(journal.fd, static_cast<off_t>(read_to_ + start)) != 0)
                throw std::runtime_error("cannot repair the run journal " + file_ + ": " + std::strerror(errno));
            text.resize(start);
        }
    }
    read_to_ += text.size();
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        ++lines_read_;
        if (!is_record(j)) continue;
        require_same_build(j, "run journal " + file_ + ", line " + std::to_string(lines_read_));
        const auto number = [&](const char* name) { return j.contains(name) && j[name].is_number() ? j[name].get<double>() : NAN; };
        const std::string key = j["key"];
        Entry e{j["angle_deg"].is_null() ? NAN : j["angle_deg"].get<double>(), j.value("heap_state", std::string()),
                {number("particle_steps"), number("wall_s")},
                {number("spilled_fraction"), j.contains("final_settled") && j["final_settled"].is_boolean()
                                                 ? static_cast<int>(j["final_settled"].get<bool>()) : -1}};
        const auto [it, fresh] = angle_.try_emplace(key, e);
        if (!fresh) {
            // this process's own line read back (store() keeps it already) is not a second making of the run
            if (own_lines_.erase(key) == 0) ++duplicates_;
            e.asked = it->second.asked;
            it->second = e;
        }
    }
}

void RunCache::share(Shard shard) {
    if (file_.empty()) throw InvalidParameter("--shard needs a run journal: the shards share it");
    shared_ = true;
    shard_ = shard;
    std::filesystem::create_directories(std::filesystem::path(lock_path("")).parent_path());
}

void RunCache::refresh() {
    std::lock_guard<std::mutex> g(lock_);
    read_new_lines();
}

std::string RunCache::lock_path(const std::string& key) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a: the same name in every process, whatever its build
    for (const unsigned char c : key) h = (h ^ c) * 1099511628211ull;
    char name[32];
    std::snprintf(name, sizeof name, ".%016llx.lock", static_cast<unsigned long long>(h));
    const std::filesystem::path journal(file_);
    return (journal.parent_path() / ".locks" / (journal.filename().string() + name)).string();
}

std::size_t RunCache::duplicate_lines() {
    refresh();
    std::lock_guard<std::mutex> g(lock_);
    return duplicates_;
}

std::size_t RunCache::unused_keys() {
    refresh();
    std::lock_guard<std::mutex> g(lock_);
    std::size_t n = 0;
    for (const auto& [key, e] : angle_) n += !e.asked;
    return n;
}

bool RunCache::find(const std::string& key, double& angle, std::string& state) {
    std::lock_guard<std::mutex> g(lock_);
    const auto it = angle_.find(key);
    if (it == angle_.end()) return false;
    it->second.asked = true;
    angle = it->second.angle;
    state = it->second.state;
    return true;
}

RunCost RunCache::cost(const std::string& key) {
    std::lock_guard<std::mutex> g(lock_);
    const auto it = angle_.find(key);
    return it == angle_.end() ? RunCost{} : it->second.cost;
}

RunHealth RunCache::health(const std::string& key) {
    std::lock_guard<std::mutex> g(lock_);
    const auto it = angle_.find(key);
    return it == angle_.end() ? RunHealth{} : it->second.health;
}

void RunCache::store(const std::string& key, double angle, const std::string& state, RunCost cost, RunHealth health) {
    std::lock_guard<std::mutex> g(lock_);
    angle_[key] = {angle, state, cost, health, true};
    ++made_;
    if (file_.empty()) return;
    if (shared_) own_lines_.insert(key);  // read back by refresh(), which only a shared journal does
    nlohmann::json line{{"key", key}, {"angle_deg", angle}, {"heap_state", state}, {"build", build_label()}};
    if (std::isfinite(cost.particle_steps)) line["particle_steps"] = cost.particle_steps;
    if (std::isfinite(cost.wall_s)) line["wall_s"] = cost.wall_s;
    if (std::isfinite(health.spilled_fraction)) line["spilled_fraction"] = health.spilled_fraction;
    if (health.settled >= 0) line["final_settled"] = health.settled == 1;
    LockedJournal(file_).append(line.dump() + "\n");  // one complete line per run, in one write: it survives a kill
}

std::vector<double> simulate(const std::vector<ReposeConfig>& configs, RunCache& cache, int jobs,
                             const std::function<void(std::size_t, std::size_t)>& progress, bool unstable_is_nan,
                             std::vector<std::string>* states, std::vector<RunCost>* costs, std::vector<RunHealth>* health) {
    std::vector<double> angle(configs.size(), NAN);
    std::vector<std::string> state(configs.size());
    std::vector<std::string> key(configs.size());
    std::vector<RunCost> cost(configs.size());
    std::vector<RunHealth> fine(configs.size());
    std::vector<std::size_t> todo;
    // run i's result from the cache, if it has one; a run journalled as unstable is not a result for a caller that
    // wants the failure raised: made again
    const auto reuse = [&](std::size_t i) {
        if (!cache.find(key[i], angle[i], state[i]) || !(unstable_is_nan || std::isfinite(angle[i]))) return false;
        cost[i] = cache.cost(key[i]);
        fine[i] = cache.health(key[i]);
        cache.count_reuse();
        return true;
    };
    std::map<std::string, std::size_t> first;  // identical configurations in one batch run once
    std::vector<std::pair<std::size_t, std::size_t>> copies;
    for (std::size_t i = 0; i < configs.size(); ++i) {
        key[i] = to_json(configs[i]).dump();
        if (reuse(i)) continue;
        const auto [it, fresh] = first.emplace(key[i], i);
        if (fresh) todo.push_back(i);
        else copies.emplace_back(i, it->second);
    }
    std::size_t done = 0;
    Serial serial;
    const auto make = [&](std::size_t i) {
        ReposeConfig c = configs[i];
        c.numerics.progress = false;
        c.numerics.threads = 1;
        double a = NAN;
        std::string s = "unstable";
        RunCost rc;
        RunHealth h;
        try {
            const ReposeResult r = run_repose(c);
            a = r.heap.angle_height_deg;
            s = to_string(r.heap.state);
            rc = {r.particle_steps_per_s * r.wall_time, r.wall_time};
            if (r.particles_inserted > 0)
                h.spilled_fraction = static_cast<double>(r.particles_spilled) / static_cast<double>(r.particles_inserted);
            h.settled = r.final_settled ? 1 : 0;
        } catch (const Unstable&) {
            if (!unstable_is_nan) throw;
        }
        angle[i] = a;
        state[i] = s;
        cost[i] = rc;
        fine[i] = h;
        cache.store(key[i], a, s, rc, h);
    };
    const auto count = [&] {
        serial([&] {
            ++done;
            if (progress) progress(done, todo.size());
        });
    };
    if (cache.complete_only() && !todo.empty())
        throw IncompleteJournal(std::to_string(todo.size()) + " of the " + std::to_string(configs.size()) +
                                " runs of this stage are not in the journal: a shard has not finished (or was run with "
                                "another configuration); run the shards, then the merge");
    if (!cache.shared()) {
        run_jobs(todo.size(), jobs, [&](std::size_t t) {
            make(todo[t]);
            count();
        });
    } else {
        // this shard's runs first, then the others' from a place of its own (shards spread over what is left);
        // each under its lock, made only if the journal still lacks it once the lock is held
        const Shard sh = cache.shard();
        const auto others = std::stable_partition(todo.begin(), todo.end(), [&](std::size_t i) {
            return static_cast<int>(i % sh.count) == sh.index; });
        std::rotate(others, others + (todo.end() - others) * sh.index / sh.count, todo.end());
        const auto attempt = [&](std::size_t i, bool wait) {
            const RunLock held(cache.lock_path(key[i]), wait);
            if (!held.held()) return false;
            cache.refresh();
            if (!reuse(i)) make(i);
            return true;
        };
        std::vector<std::size_t> held_elsewhere;
        run_jobs(todo.size(), jobs, [&](std::size_t t) {
            if (attempt(todo[t], false)) return count();
            serial([&] { held_elsewhere.push_back(todo[t]); });
        });
        std::sort(held_elsewhere.begin(), held_elsewhere.end());  // the pool's order is not fixed
        run_jobs(held_elsewhere.size(), jobs, [&](std::size_t t) {
            attempt(held_elsewhere[t], true);  // waits for its maker; made here if the maker died without it
            count();
        });
    }
    for (const auto& [i, j] : copies) {
        angle[i] = angle[j];
        state[i] = state[j];
        cost[i] = cost[j];
        fine[i] = fine[j];
    }
    if (health) *health = std::move(fine);
    if (states) *states = std::move(state);
    if (costs) *costs = std::move(cost);
    return angle;
}

RunLock output_lock(const std::string& dir, const std::string& name) {
    const std::filesystem::path locks = std::filesystem::path(dir.empty() ? "." : dir) / ".locks";
    std::filesystem::create_directories(locks);
    return RunLock((locks / (name + ".lock")).string(), true);
}

JournalCheck check_journal(RunCache& cache) {
    JournalCheck c;
    c.duplicate_lines = cache.duplicate_lines();
    c.foreign_runs = cache.unused_keys();
    c.made_here = cache.made();
    c.runs = cache.made() + cache.reused();
    return c;
}

std::string JournalCheck::line(const std::string& file) const {
    return "journal " + file + ": this plan's " + std::to_string(runs) + " runs all present (" + std::to_string(made_here) +
           " made by this process), " + std::to_string(duplicate_lines) + " lines repeating a run, " +
           std::to_string(foreign_runs) + " runs of another plan or configuration";
}

MadeBy record_made_by(const std::string& file, double wall, std::size_t made, std::size_t reused) {
    const RunLock writing = output_lock(std::filesystem::path(file).parent_path().string(), std::filesystem::path(file).filename().string());
    MadeBy before;
    if (std::ifstream in(file); in) {
        const auto j = nlohmann::json::parse(in, nullptr, false);
        if (j.is_object() && j["wall_time_s"].is_number() && j["runs_made"].is_number())
            before = {j["wall_time_s"].get<double>(), j["runs_made"].get<std::size_t>()};
    }
    if (made == 0 && before.runs > 0) return before;
    const MadeBy now = reused == 0 || before.runs == 0 ? MadeBy{wall, made} : MadeBy{before.wall_s + wall, before.runs + made};
    const std::string tmp = file + ".tmp";
    {
        std::ofstream out(tmp);
        out << nlohmann::json{{"wall_time_s", now.wall_s}, {"runs_made", now.runs}}.dump(1) << "\n";
    }
    std::filesystem::rename(tmp, file);
    return now;
}

std::function<void(std::size_t, std::size_t)> progress_lines(const std::string& label) {
    const auto t0 = std::chrono::steady_clock::now();
    return [label, t0](std::size_t d, std::size_t n) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "%s %zu/%zu new runs, %.0f s, ~%.0f s left\n", label.c_str(), d, n, el, el / d * (n - d));
    };
}

}  // namespace soildem
