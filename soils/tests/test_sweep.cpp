// Sweep bookkeeping: shards partition the plan; resume runs nothing twice and loses nothing; a run whose
// summary is gone is redone; sharded folders merge to the same set as an unsharded sweep. And the run pool
// under sweeps, calibration and diagnosis: every job once; after a failure nothing new starts, then it is rethrown.
// A calibration given a journal resumes from it. Nothing resumes across builds.
#define BOOST_TEST_MODULE sweep
#include <boost/test/unit_test.hpp>

#include "soils/src/calibrate.hpp"
#include "soils/src/run_pool.hpp"
#include "soils/src/run_cache.hpp"
#include "soils/src/sweep.hpp"
#include "repose/build_info.hpp"
#include "repose/simd/pair_loop.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

using namespace soildem;
namespace fs = std::filesystem;

namespace {
ReposeConfig tiny() {  // a quarter-size cylinder: ~20 spheres, a fraction of a second per run
    ReposeConfig c;
    c.geometry.cylinder_diameter = 20e-3;
    c.geometry.cylinder_height = 15e-3;
    c.geometry.base_diameter = 50e-3;
    c.protocol.fill_height = 15e-3;
    c.protocol.settle_max_time = 0.3;
    c.protocol.lift_max_height = 0.04;
    return c;
}
std::vector<ModelChoice> two() { return {parse_combination("1.2.2"), parse_combination("3.2.3")}; }
}  // namespace

BOOST_AUTO_TEST_CASE(shards_partition_the_plan) {
    const auto all = plan_sweep(two(), 3);
    BOOST_TEST(all.size() == 6u);
    std::multiset<std::string> union_of;
    for (int i = 0; i < 4; ++i)
        for (const auto& r : plan_sweep(two(), 3, {i, 4})) union_of.insert(r.stem);
    std::multiset<std::string> expected;
    for (const auto& r : all) expected.insert(r.stem);
    BOOST_TEST((union_of == expected));  // every run exactly once
    BOOST_CHECK_THROW(parse_shard("4/4"), InvalidParameter);
    BOOST_CHECK_THROW(parse_shard("x"), InvalidParameter);
}

BOOST_AUTO_TEST_CASE(resume_and_merge) {
    const fs::path root = fs::temp_directory_path() / "soildem_test_sweep";
    fs::remove_all(root);
    const ReposeConfig c = tiny();
    const auto plan = plan_sweep(two(), 2);
    const SweepOutcome first = run_sweep(c, plan, (root / "whole").string(), true, 2);
    BOOST_TEST(first.ran == 4u);
    BOOST_TEST(first.summaries[0]["results"]["build"] == build_label());  // every run file names its build
    const SweepOutcome again = run_sweep(c, plan, (root / "whole").string(), true, 2);
    BOOST_TEST(again.ran == 0u);
    BOOST_TEST(again.skipped == 4u);
    // a run whose summary was lost (the sweep was killed before it finished) is redone, the others are not
    fs::remove(root / "whole" / "runs" / (plan[1].stem + ".json"));
    const SweepOutcome partial = run_sweep(c, plan, (root / "whole").string(), true, 1);
    BOOST_TEST(partial.ran == 1u);
    for (const char* key : {"angle_height_deg", "angle_fit_deg", "steps", "particles_on_base"})  // deterministic
        BOOST_TEST(partial.summaries[1]["results"][key] == first.summaries[1]["results"][key]);
    // different parameters are not taken for finished ones
    ReposeConfig other = c;
    other.particle_particle.friction_static = 0.5;
    other.particle_particle.friction_dynamic = 0.2;
    BOOST_TEST(run_sweep(other, {plan[0]}, (root / "whole").string(), true, 1).ran == 1u);
    // two shards into two folders, merged by copying, give the same results as the whole sweep
    for (int i = 0; i < 2; ++i)
        run_sweep(c, plan_sweep(two(), 2, {i, 2}), (root / ("shard" + std::to_string(i))).string(), true, 1);
    fs::create_directories(root / "merged" / "runs");
    for (int i = 0; i < 2; ++i)
        for (const auto& e : fs::directory_iterator(root / ("shard" + std::to_string(i)) / "runs"))
            fs::copy_file(e.path(), root / "merged" / "runs" / e.path().filename());
    const auto merged = read_sweep((root / "merged").string());
    BOOST_TEST(merged.size() == 4u);
    const SweepOutcome check = run_sweep(c, plan, (root / "merged").string(), true, 1);
    BOOST_TEST(check.ran == 0u);
    for (std::size_t k = 0; k < plan.size(); ++k)
        if (k != 0) BOOST_TEST(check.summaries[k]["results"]["angle_height_deg"] == first.summaries[k]["results"]["angle_height_deg"]);
    fs::remove_all(root);
}

BOOST_AUTO_TEST_CASE(run_pool_runs_every_job_once) {
    std::vector<std::atomic<int>> count(50);
    run_jobs(count.size(), 3, [&](std::size_t k) { ++count[k]; });
    for (const auto& c : count) BOOST_TEST(c == 1);
    run_jobs(0, 2, [](std::size_t) { throw std::logic_error("no job to run"); });  // nothing to do: no thread
}

BOOST_AUTO_TEST_CASE(run_pool_failure_rule) {
    // one at a time: the jobs before the failing one ran, none after it started
    std::vector<int> started(10, 0);
    BOOST_CHECK_THROW(run_jobs(started.size(), 1,
                               [&](std::size_t k) {
                                   started[k] = 1;
                                   if (k == 2) throw std::runtime_error("job 2");
                               }),
                      std::runtime_error);
    BOOST_TEST((started == std::vector<int>{1, 1, 1, 0, 0, 0, 0, 0, 0, 0}));
    // two at a time: job 0 fails; job 1, if it started, is running then and finishes; nothing else starts
    std::atomic<int> begun{0}, ended{0};
    std::atomic<bool> zero_failed{false};
    BOOST_CHECK_THROW(run_jobs(10, 2,
                               [&](std::size_t k) {
                                   ++begun;
                                   if (k == 0) {
                                       zero_failed = true;
                                       throw std::runtime_error("job 0");
                                   }
                                   while (!zero_failed) std::this_thread::yield();  // job 0 runs beside it
                                   std::this_thread::sleep_for(std::chrono::milliseconds(50));
                                   ++ended;
                               }),
                      std::runtime_error);
    BOOST_TEST(begun <= 2);
    BOOST_TEST(ended == begun - 1);
}

BOOST_AUTO_TEST_CASE(calibration_resumes_from_its_journal) {
    const fs::path journal = fs::temp_directory_path() / "soildem_test_calibration_runs.jsonl";
    fs::remove(journal);
    auto lines = [&] {
        std::ifstream in(journal);
        std::size_t n = 0;
        for (std::string l; std::getline(in, l);) ++n;
        return n;
    };
    const std::vector<ModelChoice> one = {parse_combination("3.2.1")};
    RunCache cache(journal.string());
    const auto first = calibration_curves(tiny(), one, 1, 1, 2, cache);
    BOOST_TEST(lines() == first.front().values.size());  // one journal line per run made
    RunCache reread(journal.string());
    const auto again = calibration_curves(tiny(), one, 1, 1, 2, reread);
    BOOST_TEST(reread.made() == 0u);
    BOOST_TEST(lines() == first.front().values.size());  // nothing made again
    BOOST_TEST(again.front().angles == first.front().angles);
    fs::remove(journal);
}

// RunCost sums what is known: a journal line written before costs were (NaN) adds nothing, and a sum of
// unknowns stays unknown.
BOOST_AUTO_TEST_CASE(run_costs_sum_what_is_known) {
    RunCost total;
    BOOST_TEST(std::isnan(total.particle_steps));
    total += RunCost{};
    BOOST_TEST(std::isnan(total.wall_s));
    total += RunCost{1e6, 2.5};
    total += RunCost{NAN, 0.5};
    total += RunCost{3e6, NAN};
    BOOST_TEST(total.particle_steps == 4e6);
    BOOST_TEST(total.wall_s == 3.0);
}

// Every run file records the build that made it (repose/build_info.hpp), and nothing resumes across builds: a sweep
// whose run summary, or a journal whose line, another build made is refused with both builds named; a file from
// before builds were recorded is taken as it always was. The label is checked against this test's own compiler.
BOOST_AUTO_TEST_CASE(runs_are_not_resumed_across_builds) {
#if defined(__GNUC__) && !defined(__clang__)
    BOOST_TEST(build_info().compiler ==
               "GNU " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." + std::to_string(__GNUC_PATCHLEVEL__));
#endif
    BOOST_TEST(build_info().pair_loop == pair_loop_name(current_pair_loop()));  // the process's choice
    BOOST_TEST(build_info().flags.find("-fno-math-errno") != std::string::npos, build_info().flags);  // the project's options
    BOOST_TEST(build_info().flags.find("-ffp-contract=off") != std::string::npos, build_info().flags);
    const auto refusal = [](const std::function<void()>& f) {
        try {
            f();
        } catch (const InvalidParameter& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    // a journal: this build's lines and older lines without a build are taken; another build's line is refused
    const fs::path journal = fs::temp_directory_path() / "soildem_test_build_runs.jsonl";
    fs::remove(journal);
    std::ofstream(journal) << R"({"key":"old","angle_deg":21.5,"heap_state":"heap"})" << "\n";
    {
        RunCache cache(journal.string());
        double angle = 0;
        std::string state;
        BOOST_TEST(cache.find("old", angle, state));
        BOOST_TEST(angle == 21.5);
        cache.store("new", 30.25, "heap");
    }
    std::vector<std::string> lines;
    std::ifstream in(journal);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    BOOST_TEST_REQUIRE(lines.size() == 2u);
    BOOST_TEST(nlohmann::json::parse(lines[1])["build"] == build_label());
    BOOST_TEST(refusal([&] { RunCache again(journal.string()); }).empty());
    std::ofstream(journal, std::ios::app) << R"({"key":"foreign","angle_deg":25.0,"heap_state":"heap","build":"GNU 99.0.0, Release (-O3), generic x86-64, pair loop avx512"})" << "\n";
    const std::string journal_refusal = refusal([&] { RunCache again(journal.string()); });
    BOOST_TEST(journal_refusal.find("line 3") != std::string::npos, journal_refusal);
    BOOST_TEST(journal_refusal.find("'GNU 99.0.0") != std::string::npos, journal_refusal);
    BOOST_TEST(journal_refusal.find(build_label()) != std::string::npos, journal_refusal);
    fs::remove(journal);
    // a sweep: a run summary of another build, whatever its parameters, stops the resume before any run is made
    const fs::path root = fs::temp_directory_path() / "soildem_test_sweep_build";
    fs::remove_all(root);
    const auto plan = plan_sweep(two(), 1);
    fs::create_directories(root / "runs");
    std::ofstream(root / "runs" / (plan[1].stem + ".json")) << R"({"results":{"build":"GNU 99.0.0, Release (-O3), generic x86-64, pair loop avx512"},"parameters":{}})";
    const std::string sweep_refusal = refusal([&] { run_sweep(tiny(), plan, root.string(), true, 1); });
    BOOST_TEST(sweep_refusal.find(plan[1].stem + ".json: build 'GNU 99.0.0") != std::string::npos, sweep_refusal);
    BOOST_TEST(!fs::exists(root / "runs" / (plan[0].stem + ".json")));  // nothing was run
    fs::remove_all(root);
}
