#include "common.hpp"

#include "contact_laws/contact_time.hpp"
#include "contact_laws/json_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace soildem::cli {

namespace {

std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

int fail(const std::string& what, int code) {
    std::cerr << "soildem: error: " << one_line(what) << '\n';
    return code;
}

}  // namespace

int run_guarded(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
        return 0;
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ConversionError& e) {  // "Could not convert: --young = text": lead with the flag's name
        std::string what = e.what();
        const std::string tag = "Could not convert: --";
        if (what.rfind(tag, 0) == 0) what = what.substr(tag.size()) + " is not a value of that flag's type";
        return fail(what + " (see `soildem --help`)", 2);
    } catch (const CLI::ParseError& e) {
        return fail(std::string(e.what()) + " (see `soildem --help`)", e.get_exit_code() != 0 ? 2 : 2);
    } catch (const InvalidParameter& e) {
        return fail(e.what(), 2);
    } catch (const IncompatibleModel& e) {
        return fail(e.what(), 2);
    } catch (const json::exception& e) {
        return fail(std::string("JSON: ") + e.what(), 2);
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
}

void print_json(const json& j) { std::cout << j.dump(2) << '\n'; }

void commit_tmp_file(const std::string& path) {
    std::error_code ec;
    std::filesystem::rename(path + ".tmp", path, ec);
    if (ec) {
        std::filesystem::remove(path + ".tmp", ec);
        throw std::runtime_error("cannot write " + path + ": rename from " + path + ".tmp failed");
    }
}


void set_combination(ReposeConfig& cfg, const std::string& combo) {
    if (combo.empty()) return;
    const RollingId keep = cfg.model.rolling;
    cfg.model = parse_combination(combo);
    if (combo.find("+rolling-") == std::string::npos) cfg.model.rolling = keep;
}

std::string format_number(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[40];
    for (int precision = 6; precision <= 17; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    return buf;
}

PairMaterial ContactSetup::pair_material() const {
    return second ? mix(first.material, second->material) : mix(first.material, wall);
}

PairGeometry ContactSetup::pair_geometry() const {
    return second ? sphere_sphere(first.radius, first.mass(), second->radius, second->mass())
                  : sphere_wall(first.radius, first.mass());
}

CLI::Option* ContactOptions::add_flag(CLI::App* app, const std::string& name, bool& value, const std::string& help) {
    CLI::Option* opt = app->add_flag("--" + name, value, help);
    entries_[name] = {opt, setter(value), name};
    return opt;
}

void ContactOptions::add_to(CLI::App* app, Kinematics kinematics) {
    kinematics_ = kinematics;
    const std::string law = "Contact law";
    const std::string mat = "Materials and geometry";
    const std::string knob = "Contact parameters";
    const std::string kin = kinematics == Kinematics::Collision ? "Collision kinematics" : "Path";

    add(app, "config", config_, "JSON file with any of these flags (keys = flag names without dashes, e.g. "
                                "{\"combo\": \"3.3.3\", \"young\": 1.4e6}); command-line flags override it")
        ->check(CLI::ExistingFile);

    auto* combo = add(app, "combo", combo_, "paper combination by name or id, e.g. HSD-mindlin-JKR or 3.3.3 "
                                            "(see `soildem laws`)")->group(law);
    const auto names = [](const auto& laws) {
        std::string s;
        for (const LawInfo& l : laws) s += (s.empty() ? "" : " | ") + std::string(l.name);
        return s;
    };
    add(app, "normal", normal_, "normal law: " + names(slot_laws<Slot::Normal>))->group(law)->excludes(combo);
    add(app, "tangential", tangential_, "tangential law: " + names(slot_laws<Slot::Tangential>))->group(law)->excludes(combo);
    add(app, "cohesion", cohesion_, "cohesion law: " + names(slot_laws<Slot::Cohesion>))->group(law)->excludes(combo);
    add(app, "rolling", rolling_, "rolling resistance: " + names(slot_laws<Slot::Rolling>))->group(law);

    add(app, "radius", radius_, "radius of body 1 [m] (Table 3: diameter 5 mm)")->group(mat);
    auto* r2 = add(app, "radius2", radius2_, "radius of body 2 [m] (default: --radius)")->group(mat)->default_str("");
    add_flag(app, "wall", wall_, "body 2 is a flat wall (rigid unless --young2 is given)")->group(mat)->excludes(r2);
    add(app, "young", young_, "Young's modulus of body 1 [Pa]")->group(mat);
    add(app, "poisson", poisson_, "Poisson's ratio of body 1, in (-1, 0.5]")->group(mat);
    add(app, "density", density_, "density of body 1 [kg/m^3]")->group(mat);
    add(app, "young2", young2_, "Young's modulus of body 2 or the wall [Pa] (default: --young; wall: rigid)")->group(mat)->default_str("");
    add(app, "poisson2", poisson2_, "Poisson's ratio of body 2 or the wall (default: --poisson; wall: 0.25)")->group(mat)->default_str("");
    add(app, "density2", density2_, "density of body 2 [kg/m^3] (default: --density)")->group(mat)->default_str("");

    add_parameter_flags(app, knob, "Added cohesion (on top of the combination's own)");

    if (kinematics == Kinematics::Collision) {
        add(app, "speed", speed_, "normal approach speed [m/s]; with --angle: the speed |V|")->group(kin);
        auto* vt = add(app, "tangential-speed", tangential_speed_, "tangential speed [m/s]")->group(kin);
        add(app, "angle", angle_, "impact angle from the normal [deg], in [0, 90); --speed is then |V|")
            ->group(kin)->excludes(vt);
        add(app, "spin", spin_, "spin of body 1 about z [rad/s]")->group(kin);
        add(app, "dt", dt_, "time step [s] (0: automatic, contact time / 2000)")->group(kin);
    } else {
        speed_ = 1e-3;  // quasi-static by default
        add(app, "speed", speed_, "rate at which the path is driven [m/s] (|ds/dt| or |v_t|; sets the damping)")->group(kin);
    }
}

void ContactOptions::add_parameter_flags(CLI::App* app, const std::string& group, const std::string& added_group) {
    for (const auto& f : interaction_fields()) {
        std::string flag = f.name;
        std::replace(flag.begin(), flag.end(), '_', '-');
        const bool added = reads(AddedCohesion::info, f.name);
        std::string help = std::string(f.help) + "; allowed " + allowed_text(f);
        if (flag == "friction-dynamic") help += "; default: --friction-static if given, else 0.25";  // resolve()
        const std::string names = "--" + flag + (f.alias ? std::string(",--") + f.alias : "");
        CLI::Option* opt;
        Entry e;
        if (f.flag) {
            bool& value = spec_.*(f.flag);
            opt = app->add_flag(names, value, help);
            e = {opt, setter(value), flag};
        } else {
            double& value = spec_.*(f.number);
            opt = app->add_option(names, value, help)->capture_default_str();
            e = {opt, setter(value), flag};
        }
        opt->group(added ? added_group : group);
        entries_[flag] = e;
        if (f.alias) entries_[f.alias] = e;
    }
}

bool ContactOptions::given(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) return false;
    return it->second.option->count() > 0 || from_config_.count(name) > 0;
}

void ContactOptions::load_config() {
    if (config_.empty()) return;
    const json j = read_json_file(config_);
    if (!j.is_object()) throw InvalidParameter("config " + config_ + " must hold one JSON object");
    for (const auto& [raw_key, value] : j.items()) {
        std::string key = raw_key;
        while (!key.empty() && key.front() == '-') key.erase(key.begin());
        for (char& c : key)
            if (c == '_') c = '-';
        auto it = entries_.find(key);
        if (it == entries_.end() || key == "config")
            throw InvalidParameter(raw_key + ": unknown key in config " + config_ +
                                   " (keys are the flag names without dashes, see --help)");
        if (it->second.option->count() > 0) continue;  // the command line wins
        it->second.set(value, raw_key);
        from_config_.insert(it->second.name);
    }
    // keys that exclude each other on the command line must do so in the file too
    if (given("combo") && (given("normal") || given("tangential") || given("cohesion")))
        throw InvalidParameter("combo: give either combo or normal/tangential/cohesion, not both");
    if (given("wall") && wall_ && given("radius2")) throw InvalidParameter("wall: give either radius2 or wall, not both");
    if (given("angle") && given("tangential-speed"))
        throw InvalidParameter("angle: give either angle or tangential-speed, not both");
}

ContactSetup ContactOptions::resolve() {
    load_config();
    ContactSetup s;

    if (given("combo")) {
        s.model = parse_combination(combo_);
        if (given("rolling")) s.model.rolling = parse_law<Slot::Rolling>(rolling_);
    } else {
        s.model = ModelChoice{parse_law<Slot::Normal>(normal_), parse_law<Slot::Tangential>(tangential_),
                              parse_law<Slot::Cohesion>(cohesion_), parse_law<Slot::Rolling>(rolling_)};
    }
    check_compatible(s.model);

    s.spec = spec_;
    // mu_d follows --friction when only that is given (a single friction coefficient), else Table 3's 0.25
    if (!given("friction-dynamic")) s.spec.friction_dynamic = given("friction-static") ? spec_.friction_static : 0.25;
    validate(s.spec, "");  // named by their flags, as the user wrote them
    AddedCohesion::check(s.spec, info(s.model.normal), info(s.model.cohesion), "");

    require(radius_ > 0 && std::isfinite(radius_), "radius", radius_, "(0, inf) m");
    s.first.radius = radius_;
    s.first.material = Material{young_, poisson_, density_};
    validate(s.first.material, "");
    if (wall_) {
        if (given("density2")) throw InvalidParameter("density2 has no meaning for a wall (--wall)");
        s.wall = Material{given("young2") ? young2_ : kInfinity, given("poisson2") ? poisson2_ : 0.25, 1.0};
        validate(s.wall, "", "2");
    } else {
        Body b;
        b.radius = given("radius2") ? radius2_ : radius_;
        require(b.radius > 0 && std::isfinite(b.radius), "radius2", b.radius, "(0, inf) m");
        b.material = Material{given("young2") ? young2_ : young_, given("poisson2") ? poisson2_ : poisson_,
                              given("density2") ? density2_ : density_};
        validate(b.material, "", "2");
        s.second = b;
    }
    validate_bridge_volume(s.spec, s.second ? std::min(s.first.radius, s.second->radius) : s.first.radius, "");

    require(std::isfinite(speed_), "speed", speed_, "finite m/s");
    {  // materials without a finite contact time (rigid on rigid, a vanishing modulus, an infinite mass): name
       // the flag the user gave (the first of these), its value, and why
        const double t = contact_time_estimate(s.model, s.pair_material(), s.pair_geometry(), s.spec, std::max(speed_, 1e-3));
        if (!(t > 0 && std::isfinite(t))) {
            std::string flag = "young";
            for (const char* f : {"young", "young2", "density", "density2", "radius", "radius2", "wall", "speed"})
                if (given(f)) {
                    flag = f;
                    break;
                }
            const auto it = entries_.find(flag);
            const std::string value = it != entries_.end() ? it->second.option->as<std::string>() : "";
            throw InvalidParameter(flag + " = " + value + ": these bodies have no finite contact time (" + format_value(t) +
                                   " s; young " + format_value(young_) + " Pa, density " + format_value(density_) +
                                   " kg/m^3, radius " + format_value(radius_) + " m)");
        }
    }
    if (kinematics_ == Kinematics::Collision) {
        if (given("angle")) {
            require(angle_ >= 0 && angle_ < 90, "angle", angle_, "[0, 90) degrees from the normal");
            require(speed_ > 0, "speed", speed_, "(0, inf) m/s (|V| with --angle)");
            const double a = angle_ * M_PI / 180;
            s.v_normal = speed_ * std::cos(a);
            s.v_tangential = speed_ * std::sin(a);
        } else {
            require(speed_ > 0, "speed", speed_, "(0, inf) m/s (normal approach speed)");
            require(std::isfinite(tangential_speed_), "tangential-speed", tangential_speed_, "finite m/s");
            s.v_normal = speed_;
            s.v_tangential = tangential_speed_;
        }
        require(std::isfinite(spin_), "spin", spin_, "finite rad/s");
        require(dt_ >= 0 && std::isfinite(dt_), "dt", dt_, "[0, inf) s (0 = automatic)");
        s.spin = spin_;
        s.dt = dt_;
    } else {
        require(speed_ > 0 && std::isfinite(speed_), "speed", speed_, "(0, inf) m/s (path rate)");
        s.v_normal = speed_;
    }
    return s;
}

}  // namespace soildem::cli
