// `soildem compare` on two hand-made sweep folders: the statistics against their closed forms (mean, sample sd,
// s_d = sqrt(sd_b^2/n_b + sd_a^2/n_a), the 2 s_d rule), per-run bit-identity ignoring only the timings, and
// the combinations found on one side only.
#define BOOST_TEST_MODULE compare
#include <boost/test/unit_test.hpp>

#include "repose/output.hpp"
#include "soils/src/compare.hpp"
#include "soils/src/sweep.hpp"

#include <cmath>
#include <filesystem>

using namespace soildem;
namespace fs = std::filesystem;

namespace {
void write_run(const fs::path& dir, const std::string& id, const std::string& name, int seed, double angle,
               double wall_time, const std::string& build = "GNU 12.2.0, Release (-O3), generic x86-64, pair loop scalar") {
    fs::create_directories(dir / "runs");
    const std::string stem = id + "_" + name + "_seed" + std::to_string(seed);
    const nlohmann::json j{{"combination", name}, {"id", id}, {"seed", seed}, {"stem", stem},
                           {"results", {{"angle_height_deg", angle}, {"angle_fit_deg", angle - 1}, {"collapsed", true},
                                        {"steps", 1000}, {"wall_time_s", wall_time}, {"build", build}}}};
    write_file_atomically((dir / "runs" / (stem + ".json")).string(), j.dump());
}
}  // namespace

BOOST_AUTO_TEST_CASE(compare_two_hand_made_folders) {
    const fs::path root = fs::temp_directory_path() / "soildem_test_compare";
    fs::remove_all(root);
    // 1.2.2 moves from {10, 12} to {13, 15}: d = 3, s_d = sqrt(2/2 + 2/2) = sqrt 2, 2 s_d = 2.83 < 3: outside.
    write_run(root / "old", "1.2.2", "LSD-coulomb-linear", 1, 10, 5);
    write_run(root / "old", "1.2.2", "LSD-coulomb-linear", 2, 12, 5);
    write_run(root / "new", "1.2.2", "LSD-coulomb-linear", 1, 13, 5);
    write_run(root / "new", "1.2.2", "LSD-coulomb-linear", 2, 15, 5);
    // 3.2.3 is the same but for the wall time and the build that made it: within, and its runs identical.
    for (int s = 1; s <= 3; ++s) {
        write_run(root / "old", "3.2.3", "HSD-coulomb-JKR", s, 30 + s, 7);
        write_run(root / "new", "3.2.3", "HSD-coulomb-JKR", s, 30 + s, 9, "GNU 12.2.0, Release (-O3), -march=native, pair loop avx2");
    }
    // 2.2.1 as monolayers: 4.3962 / 4.3964 against 4.3980 / 4.3982: d = 0.0018 deg is more than 2 s_d, but below
    // the printed precision (kNegligibleChangeDeg = 0.05): not a move
    write_run(root / "old", "2.2.1", "HLS-coulomb-constant", 1, 4.3962, 5);
    write_run(root / "old", "2.2.1", "HLS-coulomb-constant", 2, 4.3964, 5);
    write_run(root / "new", "2.2.1", "HLS-coulomb-constant", 1, 4.3980, 5);
    write_run(root / "new", "2.2.1", "HLS-coulomb-constant", 2, 4.3982, 5);
    write_run(root / "old", "3.3.3", "HSD-mindlin-JKR", 1, 42, 1);  // only before
    const Comparison c = compare_sweeps(read_sweep((root / "old").string()), read_sweep((root / "new").string()));
    BOOST_TEST_REQUIRE(c.rows.size() == 3u);
    const AngleChange& tiny = c.rows[1];
    BOOST_TEST(tiny.id == "2.2.1");
    BOOST_TEST(std::abs(tiny.change_deg) > 2 * tiny.change_stderr_deg);
    BOOST_TEST(tiny.within_spread);
    const AngleChange& moved = c.rows[0];
    BOOST_TEST(moved.id == "1.2.2");
    BOOST_TEST(moved.before.mean == 11.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(moved.before.stddev == std::sqrt(2.0), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(moved.change_deg == 3.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(moved.change_stderr_deg == std::sqrt(2.0), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!moved.within_spread);
    BOOST_TEST(moved.runs_identical == 0u);
    BOOST_TEST(moved.largest_run_change_deg == 3.0, boost::test_tools::tolerance(1e-12));
    const AngleChange& same = c.rows[2];
    BOOST_TEST(same.within_spread);
    BOOST_TEST(same.change_deg == 0.0);
    BOOST_TEST(same.runs_identical == 3u);  // neither the wall time nor the build is physics
    BOOST_TEST(c.runs_paired == 7u);
    BOOST_TEST(c.runs_identical == 3u);
    BOOST_TEST_REQUIRE(c.only_before.size() == 1u);
    BOOST_TEST(c.only_before[0] == "HSD-mindlin-JKR");
    write_comparison((root / "cmp").string(), c, "old", "new");
    BOOST_TEST(fs::exists(root / "cmp" / "compare.md"));
    BOOST_TEST(fs::exists(root / "cmp" / "compare.csv"));
    BOOST_TEST(!fs::exists(root / "cmp" / "compare.dat"));  // scratch removed
    fs::remove_all(root);
}
