// Matching arithmetic against hand-computed values, and the Table 4 file as transcribed.
#define BOOST_TEST_MODULE matching
#include <boost/test/unit_test.hpp>

#include "soils/src/measured.hpp"

#include <cmath>

using namespace soildem;

BOOST_AUTO_TEST_CASE(accuracy_range_and_seed_spread_by_hand) {
    // seeds 20, 22, 24 deg: mean 22, sample sd 2. Medium loam 11-13 %: 22-23.8, mean 22.9.
    const SeedStatistics s = seed_statistics({20, 22, 24});
    BOOST_TEST(s.mean == 22.0, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(s.stddev == 2.0, boost::test_tools::tolerance(1e-15));
    const MeasuredCell cell{"medium loam", "11-13", 11, 13, 22.0, 23.8, 22.9};
    const Match m = match(s, cell);
    BOOST_TEST(m.accuracy == 1 - 0.9 / 22.9, boost::test_tools::tolerance(1e-15));  // 0.960699
    BOOST_TEST(m.inside_range);
    BOOST_TEST(m.z_seeds == -0.45, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(m.fits_paper);
    BOOST_TEST(m.fits_strict);
    // The paper's 2.1.2 (13.2 deg) against medium loam 11-13 %: A = 1 - 9.7/22.9 = 0.5764, no fit either way.
    const Match p = match(seed_statistics({13.2}), cell);
    BOOST_TEST(p.accuracy == 1 - 9.7 / 22.9, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!p.fits_paper);
    BOOST_TEST(!p.fits_strict);
    BOOST_TEST(std::isinf(p.z_seeds));  // one seed: no spread
    // A = 0.85 exactly is a fit under the paper's criterion: 22.9 * 1.15 = 26.335
    BOOST_TEST(match(seed_statistics({26.335}), cell).accuracy == 0.85, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(table4_as_transcribed) {
    const auto cells = read_measured(SOILDEM_SOILS_DIR "/data/table4_measured.csv");
    BOOST_TEST(cells.size() == 15u);  // 4 soils x 4 bands, heavy loam 11-13 % not measured
    BOOST_TEST(cells.front().soil == "sandy loam");
    BOOST_TEST(cells.front().angle_mean_deg == 15.1);
    BOOST_TEST(cells.back().soil == "heavy loam");
    BOOST_TEST(cells.back().angle_mean_deg == 58.8);
    for (const auto& c : cells) {
        BOOST_TEST(c.angle_min_deg <= c.angle_mean_deg);
        BOOST_TEST(c.angle_mean_deg <= c.angle_max_deg);
    }
}

#include "soils/src/calibrate.hpp"

#include <filesystem>
#include <fstream>
#include <unistd.h>

BOOST_AUTO_TEST_CASE(calibration_by_hand) {
    // grid 0, 1, 2, 4 with angles 10, 14, 13 (noise), 22: monotone envelope 10, 14, 14, 22
    CalibrationCurve c{"x", "x", "force_fraction", {0, 1, 2, 4}, {10, 14, 13, 22}, {}};
    BOOST_TEST(calibrate(c, 18).reachable);
    BOOST_TEST(calibrate(c, 18).value == 3.0, boost::test_tools::tolerance(1e-8));  // 14 + (v - 2)/2 * 8 = 18
    BOOST_TEST(calibrate(c, 12).value == 0.5, boost::test_tools::tolerance(1e-8));  // 10 + v * 4 = 12
    BOOST_TEST(!calibrate(c, 25).reachable);  // above what the grid's range reaches
    BOOST_TEST(!calibrate(c, 9).reachable);   // below the cohesionless angle
    BOOST_TEST(calibrate(c, 18).slope == 4.0, boost::test_tools::tolerance(1e-12));  // (22 - 14) / (4 - 2)
    BOOST_TEST(calibrate(c, 12).slope == 4.0, boost::test_tools::tolerance(1e-12));  // (14 - 10) / (1 - 0)
}

// The map's files: a value as v ± se / slope to the spread's first digit (four seeds of sd 2 deg: se = 1 deg, slope
// 4 deg per unit: 0.25 -> "3.0 ± 0.3" at 18 deg), the non-monotone point marked, and the wall time of the call that
// made the runs kept when a later call made none.
BOOST_AUTO_TEST_CASE(calibration_map_precision_monotony_and_provenance) {
    CalibrationCurve c{"x", "x", "force_fraction", {0, 1, 2, 4}, {10, 14, 13, 22}, {}};
    MeasuredCell cell;
    cell.soil = "s", cell.moisture_band = "1-2", cell.angle_min_deg = 17, cell.angle_max_deg = 19, cell.angle_mean_deg = 18;
    const auto dir = std::filesystem::temp_directory_path() / ("soildem_calmap_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const auto read = [&] {
        std::ifstream in(dir / "calibration.md");
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    CalibrationCurve seeded = c;
    seeded.sds = {2, 2, 2, 2};
    seeded.seeds = 4;
    write_calibration(dir.string(), {seeded}, {cell}, "hand", 100, 16, 0);
    std::string md = read();
    BOOST_TEST(md.find("| 3.0 ± 0.3 |") != std::string::npos);
    BOOST_TEST(md.find("2 → 13.0 ± 2.0 ↓") != std::string::npos);
    BOOST_TEST(md.find("4 → 22.0 ↓") == std::string::npos);
    BOOST_TEST(md.find("wall time 100 s") != std::string::npos);
    write_calibration(dir.string(), {c}, {cell}, "hand", 1, 0, 4);  // a call that found every run in the journal
    md = read();
    BOOST_TEST(md.find("wall time 100 s") != std::string::npos);
    BOOST_TEST(md.find("| 3.0 |") != std::string::npos);  // one seed per point: two significant figures
    std::filesystem::remove_all(dir);
}

// Several seeds per point: the curve's standard error at a value is the pooled sd of the two grid points around
// it over sqrt(seeds) (points 2 and 4 of the envelope 10, 14, 14, 22 bracket 18 deg: sds 3 and 1, four seeds:
// sqrt((9 + 1) / 2 / 4) = sqrt(5) / 2 deg), the value's ± that over the slope (1.118 / 4 = 0.28 -> "3.0 ± 0.3"),
// the drop 14 -> 13 within twice its standard error sqrt((1 + 9) / 4) = 1.58 (not beyond the scatter), and a point
// where some seeds made columns left out of the curve and marked with its count.
BOOST_AUTO_TEST_CASE(calibration_with_seeds_per_point) {
    CalibrationCurve c{"x", "x", "force_fraction", {0, 1, 2, 4, 8}, {10, 14, 13, 22, 30}, {"heap", "heap", "heap", "heap", "mixed"}};
    c.sds = {1, 1, 3, 1, NAN};
    c.heaps = {4, 4, 4, 4, 2};
    c.seeds = 4;
    const CalibrationEntry e = calibrate(c, 18);
    BOOST_TEST(e.value == 3.0, boost::test_tools::tolerance(1e-8));
    BOOST_TEST(e.se_deg == std::sqrt(5.0) / 2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(!calibrate(c, 26).reachable);  // only the mixed point (30 deg) lies above 22
    MeasuredCell cell;
    cell.soil = "s", cell.moisture_band = "1-2", cell.angle_min_deg = 17, cell.angle_max_deg = 19, cell.angle_mean_deg = 18;
    const auto dir = std::filesystem::temp_directory_path() / ("soildem_calseeds_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    write_calibration(dir.string(), {c}, {cell}, "hand", 100, 20, 0);
    std::ifstream in(dir / "calibration.md");
    const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    BOOST_TEST(md.find("| 3.0 ± 0.3 |") != std::string::npos);
    BOOST_TEST(md.find("2 → 13.0 ± 3.0 ↓") != std::string::npos);
    BOOST_TEST(md.find("8 → 30.0 (2 of 4 heaps)") != std::string::npos);
    BOOST_TEST(md.find("(1 points; 0 of them by more") != std::string::npos);
    BOOST_TEST(md.find("seeds 1–4 at every grid point") != std::string::npos);
    std::ifstream points(dir / "calibration_points.csv");
    const std::string csv((std::istreambuf_iterator<char>(points)), std::istreambuf_iterator<char>());
    BOOST_TEST(csv.find("x,x,force_fraction,8,4,2,mixed,30,") != std::string::npos);
    std::filesystem::remove_all(dir);
}
