#include "sweep.hpp"

#include "repose/build_info.hpp"
#include "repose/output.hpp"
#include "repose/repose.hpp"
#include "run_lock.hpp"
#include "run_pool.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace soildem {

namespace fs = std::filesystem;

std::vector<ModelChoice> parse_combination_list(const std::string& text) {
    std::vector<ModelChoice> models;
    auto add = [&](const ModelChoice& m) {
        if (std::find(models.begin(), models.end(), m) == models.end()) models.push_back(m);
    };
    auto add_table = [&](const std::vector<PaperCombination>& rows) {
        for (const auto& row : rows) add(row.choice);
    };
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        while (!item.empty() && item.front() == ' ') item.erase(item.begin());
        while (!item.empty() && item.back() == ' ') item.pop_back();
        if (item.empty()) continue;
        if (item == "all") add_table(paper_combinations());
        else if (item == "table1") add_table(table1_combinations());
        else if (item == "all+table1") {
            add_table(paper_combinations());
            add_table(table1_combinations());
        } else add(parse_combination(item, true));
    }
    if (models.empty())
        throw InvalidParameter("--combos '" + text + "' names no combination (give all, table1, all+table1 or a comma-separated list)");
    return models;
}

std::vector<SweepRun> plan_sweep(const std::vector<ModelChoice>& models, int seeds, Shard shard) {
    require(seeds >= 1 && seeds <= 1000, "seeds", seeds, "[1, 1000]");
    std::vector<SweepRun> all;
    for (const ModelChoice& m : models)
        for (int k = 1; k <= seeds; ++k) {
            std::string id = combination_id(m);  // the 17's ids as before (paper_id), the nine's in the same scheme
            std::string stem = (id.empty() ? "" : id + "_") + to_string(m) + "_seed" + std::to_string(k);
            for (char& c : stem)
                if (c == '+') c = '_';
            all.push_back({m, static_cast<unsigned long>(k), stem});
        }
    std::vector<SweepRun> mine;
    for (std::size_t k = 0; k < all.size(); ++k)
        if (static_cast<int>(k % shard.count) == shard.index) mine.push_back(all[k]);
    return mine;
}

namespace {

ReposeConfig config_for(const ReposeConfig& base, const SweepRun& run) {
    ReposeConfig c = base;
    c.model = run.model;
    if (info(run.model.rolling).is_none) c.model.rolling = base.model.rolling;  // the scenario's rolling law
    c = resolve_law_values(c);  // the scenario's values for this run's cohesion law (none for the 17's laws)
    c.seed = run.seed;
    c.numerics.threads = 1;
    c.numerics.progress = false;
    return c;
}

nlohmann::json summary_of(const ReposeConfig& c, const ReposeResult& r, const SweepRun& run) {
    nlohmann::json j;
    j["stem"] = run.stem;
    j["combination"] = to_string(c.model);
    j["id"] = combination_id(c.model);
    j["seed"] = c.seed;
    j["results"] = result_json(r);
    j["parameters"] = to_json(c);
    return j;
}

/// The stored summary, if it exists and was made with the same parameters.
bool finished(const fs::path& json_path, const ReposeConfig& c, nlohmann::json& out) {
    std::ifstream in(json_path);
    if (!in) return false;
    try {
        in >> out;
    } catch (const std::exception&) {
        return false;  // unreadable: run again (writes are atomic, so this is not a half-written result)
    }
    require_same_build(out, json_path.string());  // whatever its parameters: a sweep is not resumed across builds
    nlohmann::json want = to_json(c), have = out.value("parameters", nlohmann::json());
    want["numerics"].erase("progress");
    have["numerics"].erase("progress");
    return want == have;
}

}  // namespace

SweepOutcome run_sweep(const ReposeConfig& base, const std::vector<SweepRun>& plan, const std::string& out_dir,
                       bool resume, int jobs, const std::function<void(const SweepProgress&)>& progress) {
    require(jobs >= 1 && jobs <= 64, "jobs", jobs, "[1, 64]");
    validate(base);
    const fs::path runs = fs::path(out_dir) / "runs";
    fs::create_directories(runs);
    SweepOutcome outcome;
    outcome.summaries.resize(plan.size());
    std::vector<std::size_t> todo;
    for (std::size_t k = 0; k < plan.size(); ++k) {
        nlohmann::json found;
        if (resume && finished(runs / (plan[k].stem + ".json"), config_for(base, plan[k]), found)) {
            outcome.summaries[k] = found;
            ++outcome.skipped;
        } else {
            todo.push_back(k);
        }
    }
    const auto started = std::chrono::steady_clock::now();
    SweepProgress state;
    state.total = plan.size();
    state.skipped = outcome.skipped;
    state.done = outcome.skipped;
    Serial serial;
    auto count_done = [&](const std::string& stem) {  // under serial
        ++state.done;
        state.last = stem;
        state.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const double per_run = outcome.ran ? state.elapsed_s / static_cast<double>(outcome.ran) : 0.0;
        state.eta_s = per_run * static_cast<double>(state.total - state.done);
        if (progress) progress(state);
    };
    auto make = [&](std::size_t k) {
        const SweepRun& run = plan[k];
        const ReposeConfig c = config_for(base, run);
        const ReposeResult r = run_repose(c);
        const nlohmann::json s = summary_of(c, r, run);
        serial([&] {  // Debian's HDF5 is not thread-safe: one writer at a time
            write_repose_hdf5((runs / (run.stem + ".h5")).string(), c, r);
            write_file_atomically((runs / (run.stem + ".json")).string(), s.dump(1));  // last: marks it done
            outcome.summaries[k] = s;
            ++outcome.ran;
            count_done(run.stem);
        });
    };
    // Run k under its lock (run_lock.hpp); false when another process holds it and `wait` is not set. With
    // resume, a run another process finished after our first look is taken, not made again.
    const fs::path locks = fs::path(out_dir) / ".locks";  // beside runs/, which shards merge by copying
    fs::create_directories(locks);
    auto attempt = [&](std::size_t k, bool wait) {
        const RunLock lock((locks / (plan[k].stem + ".lock")).string(), wait);
        if (!lock.held()) return false;
        nlohmann::json found;
        if (resume && finished(runs / (plan[k].stem + ".json"), config_for(base, plan[k]), found))
            serial([&] {
                outcome.summaries[k] = found;
                ++outcome.skipped;
                ++state.skipped;
                count_done(plan[k].stem);
            });
        else make(k);
        return true;
    };
    std::vector<std::size_t> busy;  // runs another process was making: waited for once ours are done
    run_jobs(todo.size(), jobs, [&](std::size_t t) {
        if (!attempt(todo[t], false)) serial([&] { busy.push_back(todo[t]); });
    });
    std::sort(busy.begin(), busy.end());
    run_jobs(busy.size(), jobs, [&](std::size_t t) { attempt(busy[t], true); });
    return outcome;
}

SweepCheck check_sweep(const ReposeConfig& base, const std::vector<SweepRun>& plan, const std::string& out_dir) {
    SweepCheck c;
    c.planned = plan.size();
    const fs::path runs = fs::path(out_dir) / "runs";
    std::set<std::string> stems;
    for (const SweepRun& run : plan) {
        stems.insert(run.stem);
        nlohmann::json found;
        const fs::path file = runs / (run.stem + ".json");
        if (finished(file, config_for(base, run), found)) ++c.present;
        else if (fs::exists(file)) c.other_parameters.push_back(run.stem);
        else c.missing.push_back(run.stem);
    }
    if (fs::exists(runs))
        for (const auto& e : fs::directory_iterator(runs))
            if (e.path().extension() == ".json" && !stems.count(e.path().stem().string())) c.not_planned.push_back(e.path().stem().string());
    std::sort(c.not_planned.begin(), c.not_planned.end());
    return c;
}

std::string SweepCheck::line() const {
    const auto part = [](const std::vector<std::string>& v, const char* what) {
        return std::to_string(v.size()) + " " + what + (v.empty() ? "" : " (" + v.front() + (v.size() > 1 ? ", ..." : "") + ")");
    };
    return std::to_string(present) + " of " + std::to_string(planned) + " planned runs present; " + part(missing, "missing") + ", " +
           part(other_parameters, "with other parameters") + ", " + part(not_planned, "not of this plan");
}

std::vector<nlohmann::json> read_sweep(const std::string& out_dir) {
    std::vector<nlohmann::json> all;
    const fs::path runs = fs::path(out_dir) / "runs";
    if (!fs::exists(runs)) return all;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(runs))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        std::ifstream in(f);
        nlohmann::json j;
        in >> j;
        all.push_back(j);
    }
    return all;
}

}  // namespace soildem
