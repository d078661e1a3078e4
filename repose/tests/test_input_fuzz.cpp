// Fuzzing soildem's inputs through the real binary (its path is the first argument after `--`): every field of
// a repose configuration (the keys of the written configuration, so a new field is fuzzed the day it exists)
// and every contact-parameter flag of `collide` (the parameter table's rows), each given wrong types, NaN and
// infinities as strings and as numbers, zero, negatives, extremes, denormals and non-UTF-8 bytes; and whole
// files: empty, huge, deeply nested, duplicated keys (top level and nested), a top level that is not an object,
// binary garbage. Each answer must come within 5 s, with exit 0 (the value is valid) or exit 2 and exactly one
// line on stderr, "soildem: error: " then the dotted path (or flag name) the user wrote and " = " its value —
// or, for a file that is not JSON, the file named first; never another exit code, a signal, a hang, or a file
// left behind; for `collide`, a valid value whose collision goes unstable may end with exit 1 and a one-line
// diagnosis. Configurations are checked with `repose --check` (the plan, nothing simulated); the file-level
// cases also run without --check and must leave no result file.
// Default: a deterministic sample (every field, every third value, rotating); SOILDEM_FUZZ_LONG=1: every value.
#define BOOST_TEST_MODULE input_fuzz
#include <boost/test/unit_test.hpp>

#include "contact_laws/parameters.hpp"
#include "repose/config.hpp"
#include "spawn.hpp"


#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace soildem;
namespace fs = std::filesystem;

namespace {

std::string binary() {
    const auto& argv = boost::unit_test::framework::master_test_suite().argv;
    const int argc = boost::unit_test::framework::master_test_suite().argc;
    BOOST_TEST_REQUIRE(argc >= 2, "usage: test_input_fuzz -- PATH/TO/soildem");
    return argv[argc - 1];
}

const fs::path kDir = fs::temp_directory_path() / ("soildem_fuzz_" + std::to_string(getpid()));
const bool kLong = std::getenv("SOILDEM_FUZZ_LONG") != nullptr;
/// The CI sample takes every kStride-th (field, value) pair, rotating so that each field meets other values.
const std::size_t kStride = kLong ? 1 : 3;

using test::Answer;

/// soildem with `args`, killed after 5 s (code 124).
Answer run(const std::vector<std::string>& args) { return test::spawn(binary(), args, kDir / "stderr.txt"); }

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

/// The answer is a clean acceptance or a one-line refusal that begins with `first` (the field the user wrote).
void expect_clean(const Answer& a, const std::string& first, const std::string& what) {
    const std::string prefix = "soildem: error: ";
    const bool refused_well = a.code == 2 && lines(a.err) == 1 && a.err.rfind(prefix + first, 0) == 0;
    BOOST_CHECK_MESSAGE(a.code == 0 || refused_well, what << ": exit " << a.code << ", stderr: " << a.err);
}

void expect_nothing_written(const std::string& what) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(kDir / "out")) n += e.path().filename() != "" ? 1 : 0;
    BOOST_CHECK_MESSAGE(n == 0, what << ": " << n << " files left in the output folder");
    for (const auto& e : fs::directory_iterator(kDir / "out")) fs::remove_all(e.path());
}

/// JSON texts of the mutations: wrong types, NaN and infinities as strings and as (invalid) literals, zero,
/// negatives, extremes, a denormal, integers beyond int and long, nesting, non-UTF-8 bytes.
const std::vector<std::string> kValues{
    "\"text\"", "\"NaN\"", "\"inf\"", "\"-inf\"", "NaN", "Infinity", "1e999", "-1e999", "0", "-1", "1e308",
    "-1e308", "5e-324", "true", "null", "[]", "{}", "[[[[1]]]]", "\"\xff\xfe\"", "1.5", "2147483648",
    "-9223372036854775809", "{\"x\": 1}"};

void write(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

struct Setup {
    Setup() {
        fs::remove_all(kDir);
        fs::create_directories(kDir / "out");
    }
    ~Setup() { fs::remove_all(kDir); }
};
BOOST_GLOBAL_FIXTURE(Setup);

}  // namespace

BOOST_AUTO_TEST_CASE(every_configuration_field) {
    const nlohmann::json written = to_json(ReposeConfig());
    std::size_t cases = 0, accepted = 0, n_fields = 0;
    double slowest = 0;
    const fs::path file = kDir / "config.json";
    for (const auto& [section, body] : written.items()) {
        struct Key {
            std::string json, dotted;
            nlohmann::json written;  // the value the configuration writes there: its type is the field's
        };
        std::vector<Key> keys;
        if (body.is_object())
            for (const auto& [key, v] : body.items()) keys.push_back({section + "\": {\"" + key, section + "." + key, v});
        else keys.push_back({section, section, body});
        for (const auto& [json_key, dotted, written_value] : keys) {
            ++n_fields;
            for (std::size_t i = 0; i < kValues.size(); ++i) {
                if ((i + n_fields) % kStride) continue;
                const bool nested = json_key.find('"') != std::string::npos;
                write(file, "{\"" + json_key + "\": " + kValues[i] + (nested ? "}}" : "}"));
                const Answer a = run({"repose", "--check", "--config", file.string(), "--out", (kDir / "out" / "r.h5").string()});
                // a value that is not JSON at all names the file; anything else names the field and its value
                const bool syntax = kValues[i] == "NaN" || kValues[i] == "Infinity" || kValues[i].find("e999") != std::string::npos ||
                                    kValues[i].find('\xff') != std::string::npos;
                expect_clean(a, syntax ? "configuration file '" : dotted + " = ", dotted + " = " + kValues[i]);
                // a value of another JSON type than the field's can never be valid: it must be refused, not taken
                const nlohmann::json given = nlohmann::json::parse(kValues[i], nullptr, false);
                const bool same_type = !given.is_discarded() && (given.is_number() == written_value.is_number()) &&
                                       given.is_boolean() == written_value.is_boolean() &&
                                       given.is_string() == written_value.is_string();
                if (!same_type) BOOST_CHECK_MESSAGE(a.code == 2, dotted + " = " + kValues[i] + " (a wrong type) was accepted");
                expect_nothing_written(dotted);
                ++cases;
                accepted += a.code == 0;
                slowest = std::max(slowest, a.seconds);
            }
        }
    }
    BOOST_TEST_MESSAGE(cases << " configuration mutations, " << accepted << " accepted, slowest answer " << slowest << " s");
    BOOST_TEST(cases > 200u);
}

BOOST_AUTO_TEST_CASE(every_contact_flag_of_collide) {
    const std::vector<std::string> values{"text", "nan", "inf", "-inf", "0", "-1", "1e308", "-1e308", "1e-320", "", "0x10", "1,2"};
    std::size_t cases = 0, accepted = 0;
    std::vector<std::string> flags{"radius", "young", "poisson", "density", "speed", "angle", "spin", "dt"};
    for (const auto& f : interaction_fields())
        if (!f.flag) {
            std::string flag = f.name;
            for (char& c : flag) c = c == '_' ? '-' : c;
            flags.push_back(flag);
        }
    std::size_t n_flags = 0;
    for (const auto& flag : flags)
        for (std::size_t i = 0, k = n_flags++; i < values.size(); ++i) {
            if ((i + k) % kStride) continue;
            const Answer a = run({"collide", "--" + flag, values[i], "--json"});
            // CLI11's own refusal of a value it cannot convert names the flag as --flag
            const bool cli11 = a.err.rfind("soildem: error: --" + flag, 0) == 0;
            // a valid value whose collision goes unstable (16 Pa spheres at 0.5 m/s) ends with a one-line diagnosis
            const bool diagnosed = a.code == 1 && lines(a.err) == 1 && a.err.find("went unstable") != std::string::npos;
            if (!diagnosed) expect_clean(a, cli11 ? "--" + flag : flag + " = ", "--" + flag + " " + values[i]);
            if (values[i] == "text") BOOST_CHECK_MESSAGE(a.code == 2, "--" + flag + " text was accepted");
            ++cases;
            accepted += a.code == 0;
        }
    // found by the long mode (the sample above skips it): a start gap widened past any step budget by the
    // cohesion's reach names that flag, not the speed
    const Answer far = run({"collide", "--adhesive-distance", "1e308", "--json"});
    BOOST_TEST(far.code == 2);
    expect_clean(far, "adhesive-distance = ", "--adhesive-distance 1e308");
    BOOST_TEST_MESSAGE(cases << " flag mutations, " << accepted << " accepted");
}

BOOST_AUTO_TEST_CASE(whole_files) {
    struct Case {
        const char* name;
        std::string text;
        std::string first;  // what the one line must begin with
        bool syntax = false;
    };
    std::string huge = "{\"comment\": \"" + std::string(2 << 20, 'x') + "\"}";
    std::string deep = std::string(100000, '[') + std::string(100000, ']');
    const std::vector<Case> cases{
        {"empty", "", "configuration file '", true},
        {"huge", huge, "configuration file '"},
        {"deep", deep, "configuration file '"},
        {"top-level duplicate", "{\"seed\": 1, \"seed\": 2}", "seed is written twice"},
        {"nested duplicate", "{\"particle\": {\"young\": 1e6, \"young\": 2e6}}", "particle.young is written twice"},
        {"not an object", "[1, 2]", "configuration must be a JSON object"},
        {"garbage", std::string("\x00\x01\x02\xff\xfe", 5), "configuration file '", true},
        {"unknown key", "{\"yung\": 1}", "unknown configuration key 'yung'"},
        {"unknown nested key", "{\"particle\": {\"yung\": 1}}", "unknown field particle.yung"},
        {"truncated", "{\"particle\": {\"young\": 1e6", "configuration file '", true},
    };
    const fs::path file = kDir / "config.json";
    for (const Case& c : cases) {
        write(file, c.text);
        for (const bool check : {true, false}) {
            std::vector<std::string> args{"repose", "--config", file.string(), "--out", (kDir / "out" / "r.h5").string(), "--quiet"};
            if (check) args.push_back("--check");
            const Answer a = run(args);
            BOOST_CHECK_MESSAGE(a.code == 2 && lines(a.err) == 1 && a.err.rfind("soildem: error: " + c.first, 0) == 0,
                                c.name << ": exit " << a.code << ", stderr: " << a.err.substr(0, 300));
            if (c.syntax)  // a syntax error gives its byte offset
                BOOST_CHECK_MESSAGE(a.err.find("at byte ") != std::string::npos, c.name << ": no byte offset in " << a.err);
            expect_nothing_written(c.name);
        }
    }
}

BOOST_AUTO_TEST_CASE(a_configuration_files_seed_is_the_runs_seed) {
    // A run file's parameters, given back with --config, must redo that run: the file's seed is used unless
    // --seed is given (it was once always overwritten by --seed's default 1). The fill's dumped packing of the
    // reduced case after `"seed": 2` equals that of --seed 2 byte for byte and differs from seed 1's.
    const fs::path file = kDir / "seeded.json";
    std::ofstream(file) << R"({"seed": 2, "geometry": {"cylinder_diameter": 0.025, "cylinder_height": 0.03,)"
                        << R"( "base_diameter": 0.065}, "protocol": {"fill_height": 0.03, "lift_max_height": 0.06}})";
    auto fill = [&](const std::vector<std::string>& extra, const std::string& name) {
        std::vector<std::string> args{"repose", "--config", file.string(), "--combo", "HSD-coulomb-linear", "--benchmark-steps",
                                      "1", "--quiet", "--no-png", "--out", (kDir / (name + ".h5")).string(), "--dump-fill",
                                      (kDir / (name + ".txt")).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        const Answer a = run(args);
        BOOST_TEST_REQUIRE(a.code == 0, a.err);
        std::ifstream in(kDir / (name + ".txt"));
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string from_file = fill({}, "file"), given = fill({"--seed", "2"}, "two"), one = fill({"--seed", "1"}, "one");
    BOOST_TEST(!from_file.empty());
    BOOST_TEST((from_file == given));
    BOOST_TEST((from_file != one));
}

