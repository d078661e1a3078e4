// Kill anywhere, lose nothing: `soildem sweep`, `soildem calibrate` and `soildem diagnose` (through the binary, its path after `--`)
// on a quarter-size cylinder (~20 spheres, a fraction of a second a run) are killed with SIGKILL again and again,
// at delays that step through the run (while runs simulate, while their files are written, between runs,
// while the summary is written), each time resumed, until one resumed process finishes. The final outputs must
// equal an uninterrupted run's once the timing fields are removed: the same run files, each run's JSON equal
// but for the timing fields (repose/timing_fields.hpp: wall times, rates, threads), no temporary file left; calibrate's CSV identical and its
// Markdown identical but for the wall-time sentence; diagnose's CSV and figure identical, its JSON and Markdown but for
// the runs made / reused and the wall time, and its journal holding every run exactly once. A run file cut short
// is detected and redone; a journal line cut short is repaired. Two sweeps started at once on one folder make
// every run once between them (a lock per run).
#define BOOST_TEST_MODULE kill_resume
#include <boost/test/unit_test.hpp>

#include "repose/timing_fields.hpp"
#include "repose/tests/spawn.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;
using soildem::test::spawn;

namespace {

std::string binary() {
    const auto& suite = boost::unit_test::framework::master_test_suite();
    BOOST_TEST_REQUIRE(suite.argc >= 2, "usage: test_kill_resume -- PATH/TO/soildem");
    return suite.argv[suite.argc - 1];
}

const fs::path kDir = fs::temp_directory_path() / ("soildem_kill_" + std::to_string(getpid()));

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Setup {
    Setup() {
        fs::remove_all(kDir);
        fs::create_directories(kDir);
        // test_sweep's tiny case: a quarter-size cylinder
        std::ofstream(kDir / "tiny.json") << R"({"geometry": {"cylinder_diameter": 0.02, "cylinder_height": 0.015,
            "base_diameter": 0.05}, "protocol": {"fill_height": 0.015, "settle_max_time": 0.3, "lift_max_height": 0.04}})";
    }
    ~Setup() { fs::remove_all(kDir); }
};
BOOST_GLOBAL_FIXTURE(Setup);

/// Runs `args` to completion once (the reference), then into `out` again and again, killed after 0.1, 0.23,
/// 0.36, ... s and resumed, until a process finishes; returns how many were killed.
int kill_and_resume(std::vector<std::string> args, const std::string& out_flag_value_ref, const std::string& out) {
    std::vector<std::string> ref = args;
    ref.insert(ref.end(), {"--out", out_flag_value_ref});
    const auto whole = spawn(binary(), ref, kDir / "err.txt", 120);
    BOOST_TEST_REQUIRE(whole.code == 0, "uninterrupted run failed: " << whole.err);
    args.insert(args.end(), {"--out", out});
    int kills = 0;
    for (double delay = 0.1;; delay += 0.13) {
        const auto a = spawn(binary(), args, kDir / "err.txt", delay, false);
        if (a.code == 0) break;
        BOOST_TEST_REQUIRE(a.code == 128 + 9, "a resumed run failed: exit " << a.code << ": " << a.err);
        ++kills;
        BOOST_TEST_REQUIRE(delay < 4 * whole.seconds + 5, "never finished");
    }
    BOOST_TEST_MESSAGE(args[0] << ": uninterrupted " << whole.seconds << " s; killed " << kills << " times before a resume finished");
    return kills;
}

nlohmann::json without_timing(nlohmann::json j) {
    if (!j.contains("results")) return j;
    nlohmann::json kept = nlohmann::json::object();
    for (const auto& [key, value] : j["results"].items())
        if (!soildem::is_timing_field(key)) kept[key] = value;
    j["results"] = kept;
    return j;
}

std::set<std::string> names(const fs::path& dir) {
    std::set<std::string> n;
    for (const auto& e : fs::directory_iterator(dir)) n.insert(e.path().filename().string());
    return n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(sweep_killed_anywhere_resumes_to_the_same_runs) {
    const std::vector<std::string> args{"sweep", "--config", (kDir / "tiny.json").string(), "--combos", "1.2.2,3.2.3",
                                        "--seeds", "3", "--jobs", "2", "--resume", "--quiet"};
    const fs::path a = kDir / "sweep_whole", b = kDir / "sweep_killed";
    const int kills = kill_and_resume(args, a.string(), b.string());
    BOOST_TEST(kills >= 3);  // the delays cut into the work several times
    BOOST_TEST((names(a / "runs") == names(b / "runs")));
    for (const auto& n : names(b / "runs")) BOOST_TEST(n.find(".tmp") == std::string::npos, n);
    int compared = 0;
    for (const auto& n : names(a / "runs")) {
        if (fs::path(n).extension() != ".json") continue;
        const auto ja = nlohmann::json::parse(slurp(a / "runs" / n)), jb = nlohmann::json::parse(slurp(b / "runs" / n));
        BOOST_CHECK_MESSAGE(without_timing(ja) == without_timing(jb), n << " differs beyond its timing fields");
        ++compared;
    }
    BOOST_TEST(compared == 6);
    // a run file cut short (a disk that filled up, a copy interrupted) is detected and redone, the others kept
    fs::path victim;
    for (const auto& n : names(b / "runs"))
        if (victim.empty() && n.find("seed2.json") != std::string::npos) victim = b / "runs" / n;
    BOOST_TEST_REQUIRE(!victim.empty());
    const std::string text = slurp(victim);
    std::ofstream(victim, std::ios::trunc) << text.substr(0, text.size() / 2);
    std::map<std::string, fs::file_time_type> before;  // the other runs' files must be kept, not redone
    for (const auto& n : names(b / "runs"))
        if (fs::path(n).stem() != victim.stem()) before[n] = fs::last_write_time(b / "runs" / n);
    std::vector<std::string> again = args;
    again.insert(again.end(), {"--out", b.string()});
    const auto r = spawn(binary(), again, kDir / "err.txt", 60);
    BOOST_TEST(r.code == 0);
    for (const auto& [n, t] : before) BOOST_CHECK_MESSAGE(fs::last_write_time(b / "runs" / n) == t, n << " was redone");
    BOOST_TEST(without_timing(nlohmann::json::parse(slurp(victim))) ==
               without_timing(nlohmann::json::parse(slurp(a / "runs" / victim.filename()))));
}

BOOST_AUTO_TEST_CASE(calibration_killed_anywhere_resumes_to_the_same_map) {
    const std::vector<std::string> args{"calibrate", "--config", (kDir / "tiny.json").string(), "--combos", "1.2.2",
                                        "--seeds", "2", "--jobs", "2"};
    const fs::path a = kDir / "calib_whole", b = kDir / "calib_killed";
    const int kills = kill_and_resume(args, a.string(), b.string());
    BOOST_TEST(kills >= 2);
    BOOST_TEST(slurp(a / "calibration.csv") == slurp(b / "calibration.csv"));
    const std::regex wall("wall time [0-9.]+ s");
    BOOST_TEST(std::regex_replace(slurp(a / "calibration.md"), wall, "") == std::regex_replace(slurp(b / "calibration.md"), wall, ""));
    for (const auto& n : names(b)) BOOST_TEST(n.find(".tmp") == std::string::npos, n);
}

namespace {

/// The journal's records by key (each must appear once), and whether every line is a complete record.
std::map<std::string, int> journal_keys(const fs::path& p, bool& all_valid) {
    std::map<std::string, int> keys;
    all_valid = true;
    std::istringstream in(slurp(p));
    for (std::string line; std::getline(in, line);) {
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (!j.is_object() || !j.contains("key")) all_valid = false;
        else ++keys[j["key"].get<std::string>()];
    }
    return keys;
}

nlohmann::json without_run_counts(nlohmann::json j) {
    for (const char* k : {"runs_made", "runs_reused", "wall_time_s"}) j.erase(k);
    return j;
}

}  // namespace

BOOST_AUTO_TEST_CASE(diagnosis_killed_anywhere_resumes_to_the_same_verdict) {
    std::ofstream(kDir / "conditions.csv") << "soil,moisture_pct,angle_deg,angle_min_deg,angle_max_deg,clay_pct\n"
                                              "sandy loam,12,15.1,14.8,15.4,15\nsandy loam,22,16.39,15,17.58,15\n"
                                              "heavy loam,22,32.9,30,35.8,52.5\n";
    const std::vector<std::string> args{"diagnose", "--measured", (kDir / "conditions.csv").string(), "--baseline", "1.2.2",
                                        "--config", (kDir / "tiny.json").string(), "--candidates", "clay_cohesion,cementation",
                                        "--seeds", "1", "--rounds", "1", "--jobs", "2", "--quiet"};
    const fs::path a = kDir / "diag_whole", b = kDir / "diag_killed";
    const int kills = kill_and_resume(args, a.string(), b.string());
    BOOST_TEST(kills >= 3);
    BOOST_TEST(slurp(a / "diagnosis.csv") == slurp(b / "diagnosis.csv"));
    BOOST_TEST((slurp(a / "diagnosis.png") == slurp(b / "diagnosis.png")), "the figures differ");
    BOOST_TEST(without_run_counts(nlohmann::json::parse(slurp(a / "diagnosis.json"))) ==
               without_run_counts(nlohmann::json::parse(slurp(b / "diagnosis.json"))));
    const std::regex counts("[0-9]+ runs made, [0-9]+ reused, wall time [0-9.]+ s");
    BOOST_TEST(std::regex_replace(slurp(a / "diagnosis.md"), counts, "") == std::regex_replace(slurp(b / "diagnosis.md"), counts, ""));
    bool valid_a = false, valid_b = false;
    const auto ka = journal_keys(a / "runs.jsonl", valid_a), kb = journal_keys(b / "runs.jsonl", valid_b);
    BOOST_TEST(valid_b, "a journal line is not a complete record");
    BOOST_TEST(ka.size() == kb.size());
    for (const auto& [key, n] : kb) {
        BOOST_CHECK_MESSAGE(n == 1, "a run journalled " << n << " times");
        BOOST_CHECK_MESSAGE(ka.count(key), "a run the uninterrupted diagnosis did not make");
    }
    for (const auto& n : names(b)) BOOST_TEST(n.find(".tmp") == std::string::npos, n);

    // the journal's last line cut in half (a kill mid-write): repaired, that run made again, nothing else
    const std::string text = slurp(b / "runs.jsonl");
    const std::size_t last = text.rfind('\n', text.size() - 2) + 1;
    std::ofstream(b / "runs.jsonl", std::ios::trunc) << text.substr(0, last + (text.size() - last) / 2);
    std::vector<std::string> again = args;
    again.insert(again.end(), {"--out", b.string()});
    const auto r = spawn(binary(), again, kDir / "err.txt", 60, true, kDir / "out.txt");
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    BOOST_TEST(slurp(kDir / "out.txt").find("(1 runs made") != std::string::npos, slurp(kDir / "out.txt"));
    const auto kc = journal_keys(b / "runs.jsonl", valid_b);
    BOOST_TEST(valid_b, "the cut line was not repaired");
    BOOST_TEST((kc == kb));
}

BOOST_AUTO_TEST_CASE(two_sweeps_on_one_folder_make_each_run_once) {
    const std::vector<std::string> sweep{"sweep", "--config", (kDir / "tiny.json").string(), "--combos", "1.2.2,3.2.3",
                                         "--seeds", "3", "--jobs", "1", "--resume", "--json", "--out"};
    const fs::path a = kDir / "sweep_whole", both = kDir / "sweep_shared";  // a: one process alone (the first case's)
    if (!fs::exists(a / "runs")) {
        auto alone = sweep;
        alone.push_back(a.string());
        BOOST_TEST_REQUIRE(spawn(binary(), alone, kDir / "err.txt", 60).code == 0);
    }
    auto shared = sweep;
    shared.push_back(both.string());
    soildem::test::Answer r[2];
    std::thread first([&] { r[0] = spawn(binary(), shared, kDir / "err0.txt", 60, true, kDir / "out0.json"); });
    r[1] = spawn(binary(), shared, kDir / "err1.txt", 60, true, kDir / "out1.json");
    first.join();
    std::size_t ran = 0, skipped = 0;
    for (int k = 0; k < 2; ++k) {
        BOOST_TEST_REQUIRE(r[k].code == 0, r[k].err);
        const auto j = nlohmann::json::parse(slurp(kDir / ("out" + std::to_string(k) + ".json")));
        BOOST_TEST(j["runs"].size() == 6u);  // each process reports all six
        ran += j["ran"].get<std::size_t>();
        skipped += j["skipped"].get<std::size_t>();
    }
    BOOST_TEST(ran == 6u);  // made once between them
    BOOST_TEST(skipped == 6u);
    int compared = 0;
    for (const auto& n : names(a / "runs")) {
        if (fs::path(n).extension() != ".json") continue;
        BOOST_CHECK_MESSAGE(without_timing(nlohmann::json::parse(slurp(a / "runs" / n))) ==
                                without_timing(nlohmann::json::parse(slurp(both / "runs" / n))),
                            n << " differs beyond its timing fields");
        ++compared;
    }
    BOOST_TEST(compared == 6);
}
