#include "common.hpp"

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
    entries_[name] = {opt, [&value](const json& j) { value = j.get<bool>(); }};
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
    add(app, "normal", normal_, "normal law: LSD | HLS | HSD")->group(law)->excludes(combo);
    add(app, "tangential", tangential_, "tangential law: none | linear | coulomb | mindlin")->group(law)->excludes(combo);
    add(app, "cohesion", cohesion_, "cohesion law: none | constant | linear | JKR")->group(law)->excludes(combo);
    add(app, "rolling", rolling_, "rolling resistance: none | A | C")->group(law);

    add(app, "radius", radius_, "radius of body 1 [m] (Table 3: diameter 5 mm)")->group(mat);
    auto* r2 = add(app, "radius2", radius2_, "radius of body 2 [m] (default: --radius)")->group(mat)->default_str("");
    add_flag(app, "wall", wall_, "body 2 is a flat wall (rigid unless --young2 is given)")->group(mat)->excludes(r2);
    add(app, "young", young_, "Young's modulus of body 1 [Pa]")->group(mat);
    add(app, "poisson", poisson_, "Poisson's ratio of body 1, in (-1, 0.5]")->group(mat);
    add(app, "density", density_, "density of body 1 [kg/m^3]")->group(mat);
    add(app, "young2", young2_, "Young's modulus of body 2 or the wall [Pa] (default: --young; wall: rigid)")->group(mat)->default_str("");
    add(app, "poisson2", poisson2_, "Poisson's ratio of body 2 or the wall (default: --poisson; wall: 0.25)")->group(mat)->default_str("");
    add(app, "density2", density2_, "density of body 2 [kg/m^3] (default: --density)")->group(mat)->default_str("");

    add(app, "stiffness", stiffness_, "normal stiffness K of LSD/HLS [N/m] (0: from E*L)")->group(knob);
    add(app, "restitution", restitution_, "coefficient of restitution, in (0, 1]")->group(knob);
    add(app, "friction", friction_, "static friction coefficient mu_s")->group(knob);
    add(app, "friction-dynamic", friction_dynamic_, "dynamic friction coefficient mu_d (default: --friction if "
                                                    "given, else 0.25)")->group(knob);
    add(app, "work-of-adhesion", work_of_adhesion_, "JKR work of adhesion w [J/m^2] (pull-off 1.5 pi w R*)")->group(knob);
    add(app, "force-fraction", force_fraction_, "constant cohesion: F_a = f_c g min(m1, m2)")->group(knob);
    add(app, "stiffness-fraction", stiffness_fraction_, "linear cohesion: F_a = k_a K (s + delta_a), k_a in [0, 1]")->group(knob);
    add(app, "adhesive-distance", adhesive_distance_, "reach delta_a of constant/linear cohesion [m]")->group(knob);
    add(app, "rolling-friction", rolling_friction_, "rolling resistance coefficient mu_r")->group(knob);
    add(app, "tangential-stiffness-ratio", tangential_stiffness_ratio_, "K_t/K_n of the linear spring Coulomb limit")->group(knob);
    add(app, "hls-floor", hls_floor_, "HLS unloading floor lambda in [0, 1) (0: Walton-Braun)")->group(knob);
    add(app, "rolling-damping-ratio", rolling_damping_ratio_, "type C rolling damping, fraction of critical")->group(knob);
    add_flag(app, "lsd-clip-tension", lsd_clip_tension_, "LSD: clip the force at 0 (damping solved for exact eps)")->group(knob);
    const std::string added = "Added cohesion (on top of the combination's own)";
    add(app, "bridge-surface-tension", bridge_surface_tension_, "liquid bridge: surface tension gamma [N/m] (water 0.072; "
                                                                "0: no bridge)")->group(added);
    add(app, "bridge-contact-angle", bridge_contact_angle_, "liquid bridge: contact angle theta [rad], in [0, pi/2)")->group(added);
    add(app, "bridge-volume", bridge_volume_, "liquid bridge: liquid volume V [m^3] (0: no bridge; rupture at "
                                              "(1 + theta/2) V^(1/3))")->group(added);
    add(app, "added-work-of-adhesion", added_work_of_adhesion_, "added JKR adhesion w [J/m^2] on top of the "
                                                                "combination's cohesion (HSD, not with JKR cohesion)")->group(added);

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

bool ContactOptions::given(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) return false;
    return it->second.option->count() > 0 || from_config_.count(name) > 0;
}

void ContactOptions::load_config() {
    if (config_.empty()) return;
    std::ifstream in(config_);
    if (!in) throw std::runtime_error("cannot read config " + config_);
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        throw std::runtime_error("config " + config_ + " is not valid JSON: " + e.what());
    }
    if (!j.is_object()) throw std::runtime_error("config " + config_ + " must hold one JSON object");
    for (const auto& [raw_key, value] : j.items()) {
        std::string key = raw_key;
        while (!key.empty() && key.front() == '-') key.erase(key.begin());
        for (char& c : key)
            if (c == '_') c = '-';
        auto it = entries_.find(key);
        if (it == entries_.end() || key == "config")
            throw std::runtime_error("config " + config_ + ": unknown key '" + raw_key + "' (keys are the flag names)");
        if (it->second.option->count() > 0) continue;  // the command line wins
        try {
            it->second.set(value);
        } catch (const json::exception&) {
            throw std::runtime_error("config " + config_ + ": key '" + raw_key + "' has the wrong type (" +
                                     value.dump() + ")");
        }
        from_config_.insert(key);
    }
    // keys that exclude each other on the command line must do so in the file too
    if (given("combo") && (given("normal") || given("tangential") || given("cohesion")))
        throw std::runtime_error("give either combo or normal/tangential/cohesion, not both");
    if (given("wall") && wall_ && given("radius2")) throw std::runtime_error("give either radius2 or wall, not both");
    if (given("angle") && given("tangential-speed"))
        throw std::runtime_error("give either angle or tangential-speed, not both");
}

ContactSetup ContactOptions::resolve() {
    load_config();
    ContactSetup s;

    if (given("combo")) {
        s.model = parse_combination(combo_);
        if (given("rolling")) s.model.rolling = parse_rolling(rolling_);
    } else {
        s.model = ModelChoice{parse_normal(normal_), parse_tangential(tangential_), parse_cohesion(cohesion_),
                              parse_rolling(rolling_)};
    }
    check_compatible(s.model);

    s.spec.restitution = restitution_;
    s.spec.friction_static = friction_;
    s.spec.friction_dynamic = given("friction-dynamic") ? friction_dynamic_ : given("friction") ? friction_ : 0.25;
    s.spec.stiffness = stiffness_;
    s.spec.tangential_stiffness_ratio = tangential_stiffness_ratio_;
    s.spec.hls_floor = hls_floor_;
    s.spec.lsd_clip_tension = lsd_clip_tension_;
    s.spec.force_fraction = force_fraction_;
    s.spec.stiffness_fraction = stiffness_fraction_;
    s.spec.adhesive_distance = adhesive_distance_;
    s.spec.work_of_adhesion = work_of_adhesion_;
    s.spec.rolling_friction = rolling_friction_;
    s.spec.rolling_damping_ratio = rolling_damping_ratio_;
    s.spec.bridge_surface_tension = bridge_surface_tension_;
    s.spec.bridge_contact_angle = bridge_contact_angle_;
    s.spec.bridge_volume = bridge_volume_;
    s.spec.added_work_of_adhesion = added_work_of_adhesion_;
    validate(s.spec, "contact");
    AddedCohesion::check(s.spec, s.model.normal == NormalKind::HSD, s.model.cohesion == CohesionKind::JKR, "contact");

    require(radius_ > 0 && std::isfinite(radius_), "radius", radius_, "(0, inf) m");
    s.first.radius = radius_;
    s.first.material = Material{young_, poisson_, density_};
    validate(s.first.material, "body1");
    if (wall_) {
        if (given("density2")) throw InvalidParameter("density2 has no meaning for a wall (--wall)");
        s.wall = Material{given("young2") ? young2_ : kInfinity, given("poisson2") ? poisson2_ : 0.25, 1.0};
        validate(s.wall, "wall");
    } else {
        Body b;
        b.radius = given("radius2") ? radius2_ : radius_;
        require(b.radius > 0 && std::isfinite(b.radius), "radius2", b.radius, "(0, inf) m");
        b.material = Material{given("young2") ? young2_ : young_, given("poisson2") ? poisson2_ : poisson_,
                              given("density2") ? density2_ : density_};
        validate(b.material, "body2");
        s.second = b;
    }
    validate_bridge_volume(s.spec, s.second ? std::min(s.first.radius, s.second->radius) : s.first.radius, "contact");

    if (kinematics_ == Kinematics::Collision) {
        require(std::isfinite(speed_), "speed", speed_, "finite m/s");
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
