// Sweep bookkeeping: shards partition the plan; resume runs nothing twice and loses nothing; a run whose
// summary is gone is redone; sharded folders merge to the same set as an unsharded sweep.
#define BOOST_TEST_MODULE sweep
#include <boost/test/unit_test.hpp>

#include "soils/src/sweep.hpp"

#include <filesystem>
#include <set>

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
