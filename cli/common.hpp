// Shared pieces of the command line: error handling, JSON output, atomic file writes, and the contact
// parameter flags (law choice, materials, contact knobs, kinematics) that `collide`, `force-curve` and
// other commands share, with their JSON config file (`--config FILE.json`, keys = flag names without the
// leading dashes; flags given on the command line win).
#pragma once

#include "contact_laws/parameters.hpp"
#include "contact_laws/registry.hpp"
#include "repose/output.hpp"
#include "verification/two_body.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace soildem::cli {

using json = nlohmann::json;

/// Parses and runs; every error (CLI11, InvalidParameter, IncompatibleModel, runtime_error, ...) becomes one
/// line "soildem: error: ..." on stderr and a non-zero return value (2 for usage/parameter errors, 1 else).
int run_guarded(CLI::App& app, int argc, char** argv);

/// Prints `j` to stdout (pretty, one trailing newline) and nothing else.
void print_json(const json& j);

/// Atomic text writes: soildem::write_file_atomically (repose/output.hpp), one implementation for the project.

/// Renames `path.tmp` over `path` (for files another program wrote to `path.tmp`).
void commit_tmp_file(const std::string& path);

/// Sets a repose configuration's laws from --combo (a paper name or id); a name without "+rolling-" keeps the
/// configuration's rolling law (a scenario file's rolling C survives `--combo 3.2.3`).
void set_combination(ReposeConfig& cfg, const std::string& combo);

/// A number as text that reads back to the same double ("%.17g" trimmed to the shortest exact form).
std::string format_number(double);

/// Everything a two-body contact needs, resolved from the flags: the model, the bodies and the kinematics.
struct ContactSetup {
    ModelChoice model;
    InteractionSpec spec;
    Body first;
    std::optional<Body> second;  ///< empty: a flat wall
    Material wall{kInfinity, 0.25, 1.0};
    double v_normal = 0, v_tangential = 0, spin = 0, dt = 0;

    PairMaterial pair_material() const;
    PairGeometry pair_geometry() const;
};

/// The shared flags. Register them on a subcommand, then (in its callback) call resolve().
class ContactOptions {
public:
    enum class Kinematics { Collision, PathRate };

    /// Adds the law, material, contact and kinematics flags and --config to `app`.
    /// `Collision`: --speed, --tangential-speed | --angle, --spin, --dt;  `PathRate`: --speed only (the rate
    /// at which a prescribed path is driven).
    void add_to(CLI::App* app, Kinematics kinematics);

    /// Registers a command's own option so that --config can set it too.
    template <class T>
    CLI::Option* add(CLI::App* app, const std::string& name, T& value, const std::string& help) {
        CLI::Option* opt = app->add_option("--" + name, value, help)->capture_default_str();
        entries_[name] = {opt, setter(value), name};
        return opt;
    }
    /// Sets `value` from a config file's JSON value of exactly its type (no 1.5 -> 1, no "3" -> 3); a value of
    /// another type is refused naming the key (InvalidParameter, "KEY = VALUE must be a number").
    template <class T>
    static std::function<void(const json&, const std::string&)> setter(T& value) {
        return [&value](const json& j, const std::string& key) {
            const char* wanted = nullptr;
            if constexpr (std::is_same_v<T, bool>) wanted = j.is_boolean() ? nullptr : "true or false";
            else if constexpr (std::is_integral_v<T>) {
                bool fits = false;  // nlohmann stores a non-negative integer as unsigned, a negative one as signed
                if (j.is_number_unsigned())
                    fits = j.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<T>::max());
                else if (j.is_number_integer())
                    fits = std::is_signed_v<T> && j.get<long long>() >= static_cast<long long>(std::numeric_limits<T>::min());
                wanted = fits ? nullptr : std::is_signed_v<T> ? "an integer of its type's range" : "a non-negative integer";
            }
            else if constexpr (std::is_floating_point_v<T>) wanted = j.is_number() ? nullptr : "a number";
            else wanted = j.is_string() ? nullptr : "a string";
            if (wanted) {
                std::string shown = j.dump();
                if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
                throw InvalidParameter(key + " = " + shown + " must be " + wanted);
            }
            value = j.get<T>();
        };
    }
    CLI::Option* add_flag(CLI::App* app, const std::string& name, bool& value, const std::string& help);

    /// Whether the flag was given on the command line or in the config file.
    bool given(const std::string& name) const;

    /// Loads --config (if any), applies the defaults that depend on other flags, validates everything and
    /// returns the setup. Throws InvalidParameter / IncompatibleModel / std::runtime_error.
    ContactSetup resolve();

private:
    void load_config();

    struct Entry {
        CLI::Option* option = nullptr;
        std::function<void(const json&, const std::string& key)> set;
        std::string name;  ///< the canonical name (an alias's entry points to its field's)
    };
    /// Adds one flag per row of the parameter table (contact_laws/parameters.hpp), bound to spec_.
    void add_parameter_flags(CLI::App* app, const std::string& group, const std::string& added_group);
    std::map<std::string, Entry> entries_;
    std::set<std::string> from_config_;
    Kinematics kinematics_ = Kinematics::Collision;

    std::string config_;
    std::string combo_, normal_ = "HSD", tangential_ = "coulomb", cohesion_ = "none", rolling_ = "none";
    double radius_ = 2.5e-3, radius2_ = 0;
    double young_ = 1.4e6, poisson_ = 0.35, density_ = 2650;
    double young2_ = 0, poisson2_ = 0, density2_ = 0;
    bool wall_ = false;
    InteractionSpec spec_;  ///< the contact parameters, one flag per field
    double speed_ = 0.5, tangential_speed_ = 0, angle_ = 0, spin_ = 0, dt_ = 0;
};

}  // namespace soildem::cli
