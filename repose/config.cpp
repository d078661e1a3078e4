#include "config.hpp"

#include <fstream>
#include <sstream>

namespace soildem {

ReposeConfig::ReposeConfig() {
    // Open choices, documented in soils/README.md. Cohesion acts between particles only (the paper gives
    // no soil-steel adhesion); its strength is set to a Bond number (max cohesive force / weight) near 1
    // for the constant and linear models: f_c = 0.5, k_a K delta_a = 0.002 * 3500 N/m * 0.25 mm = 1.75 mN.
    for (InteractionSpec* s : {&particle_particle, &particle_cylinder, &particle_base}) s->restitution = 0.5;
    particle_particle.force_fraction = 0.5;
    particle_particle.stiffness_fraction = 0.002;
    particle_particle.adhesive_distance = 0.25e-3;
    particle_particle.work_of_adhesion = 9.5;  // Table 3 "surface energy", read as Rocky's w (pull-off 1.5 pi w R*)
    particle_particle.friction_static = 0.75;  // Table 3 soil-soil
    particle_particle.friction_dynamic = 0.25;
    for (InteractionSpec* s : {&particle_cylinder, &particle_base}) {
        s->friction_static = 0.6;  // Table 3 soil-funnel
        s->friction_dynamic = 0.6 * 0.25 / 0.75;
    }
}

namespace {

// The material and contact fields are parameters.cpp's table; the run's own fields are listed here.
const std::vector<Field<Geometry>> kGeometryFields{{"particle_diameter", &Geometry::particle_diameter},
                                                   {"size_spread", &Geometry::size_spread},
                                                   {"cylinder_diameter", &Geometry::cylinder_diameter},
                                                   {"cylinder_height", &Geometry::cylinder_height},
                                                   {"base_diameter", &Geometry::base_diameter}};
const std::vector<Field<Protocol>> kProtocolFields{{"fill_height", &Protocol::fill_height},
                                                   {"fill_overfill", &Protocol::fill_overfill},
                                                   {"settle_energy", &Protocol::settle_energy},
                                                   {"settle_min_time", &Protocol::settle_min_time},
                                                   {"settle_max_time", &Protocol::settle_max_time},
                                                   {"lift_speed", &Protocol::lift_speed},
                                                   {"lift_clearance", &Protocol::lift_clearance},
                                                   {"lift_max_height", &Protocol::lift_max_height}};
const std::vector<Field<Numerics>> kNumericsFields{{"dt", &Numerics::dt},
                                                   {"steps_per_contact", &Numerics::steps_per_contact},
                                                   {"design_speed", &Numerics::design_speed},
                                                   {"skin", &Numerics::skin},
                                                   {"max_overlap_fraction", &Numerics::max_overlap_fraction}};

template <class T>
void read_fields(const nlohmann::json& j, T& target, const std::vector<Field<T>>& fields, const std::string& where) {
    if (!j.is_object()) throw InvalidParameter(where + " must be a JSON object");
    for (const auto& [key, value] : j.items()) {
        bool known = false;
        for (const auto& f : fields) {
            if (key != f.name) continue;
            known = true;
            if (f.flag) {
                if (!value.is_boolean()) throw InvalidParameter(where + "." + key + " must be true or false");
                target.*(f.flag) = value.template get<bool>();
            } else {
                if (!value.is_number()) throw InvalidParameter(where + "." + key + " must be a number");
                target.*(f.number) = value.template get<double>();
            }
        }
        if (!known) {
            std::string allowed;
            for (const auto& f : fields) allowed += (allowed.empty() ? "" : ", ") + std::string(f.name);
            throw InvalidParameter("unknown field " + where + "." + key + " (allowed: " + allowed + ")");
        }
    }
}

template <class T>
nlohmann::json write_fields(const T& source, const std::vector<Field<T>>& fields) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& f : fields) {
        if (f.flag) {
            if (!(f.omit_when_off && !(source.*(f.flag)))) j[f.name] = source.*(f.flag);
        } else if (!(f.omit_when_off && source.*(f.number) == 0)) {
            j[f.name] = source.*(f.number);
        }
    }
    return j;
}

}  // namespace

ReposeConfig config_from_json(const nlohmann::json& j, ReposeConfig c) {
    if (!j.is_object()) throw InvalidParameter("configuration must be a JSON object");
    for (const auto& [key, value] : j.items()) {
        if (key == "combo") c.model = parse_combination(value.get<std::string>());
        else if (key == "rolling") c.model.rolling = parse_law<Slot::Rolling>(value.get<std::string>());
        else if (key == "seed") {
            if (!value.is_number_integer() || value.get<long long>() < 0)
                throw InvalidParameter("seed must be a non-negative integer");
            c.seed = value.get<unsigned long>();
        } else if (key == "particle") read_fields(value, c.particle, material_fields(), key);
        else if (key == "cylinder_wall") read_fields(value, c.cylinder_wall, material_fields(), key);
        else if (key == "base_wall") read_fields(value, c.base_wall, material_fields(), key);
        else if (key == "particle_particle") read_fields(value, c.particle_particle, interaction_fields(), key);
        else if (key == "particle_cylinder") read_fields(value, c.particle_cylinder, interaction_fields(), key);
        else if (key == "particle_base") read_fields(value, c.particle_base, interaction_fields(), key);
        else if (key == "all_contacts") {  // convenience: the same values for the three interactions
            read_fields(value, c.particle_particle, interaction_fields(), key);
            read_fields(value, c.particle_cylinder, interaction_fields(), key);
            read_fields(value, c.particle_base, interaction_fields(), key);
        } else if (key == "geometry") read_fields(value, c.geometry, kGeometryFields, key);
        else if (key == "protocol") read_fields(value, c.protocol, kProtocolFields, key);
        else if (key == "numerics") {
            nlohmann::json rest = value;
            if (rest.contains("threads")) {
                c.numerics.threads = rest["threads"].get<int>();
                rest.erase("threads");
            }
            if (rest.contains("benchmark_steps")) {
                c.numerics.benchmark_steps = rest["benchmark_steps"].get<long>();
                rest.erase("benchmark_steps");
            }
            if (rest.contains("progress")) {
                c.numerics.progress = rest["progress"].get<bool>();
                rest.erase("progress");
            }
            read_fields(rest, c.numerics, kNumericsFields, key);
        } else if (key == "comment" || key == "description" || key == "source") {
            // free text, kept in the stored parameters
        } else {
            throw InvalidParameter("unknown configuration key '" + key +
                                   "' (allowed: combo, rolling, seed, particle, cylinder_wall, base_wall, "
                                   "particle_particle, particle_cylinder, particle_base, all_contacts, geometry, "
                                   "protocol, numerics, comment)");
        }
    }
    validate(c);
    return c;
}

nlohmann::json to_json(const ReposeConfig& c) {
    nlohmann::json j;
    j["combo"] = to_string(ModelChoice{c.model.normal, c.model.tangential, c.model.cohesion, law_id<NoRolling>});
    j["rolling"] = std::string(to_string(c.model.rolling));
    j["seed"] = c.seed;
    j["particle"] = write_fields(c.particle, material_fields());
    j["cylinder_wall"] = write_fields(c.cylinder_wall, material_fields());
    j["base_wall"] = write_fields(c.base_wall, material_fields());
    j["particle_particle"] = write_fields(c.particle_particle, interaction_fields());
    j["particle_cylinder"] = write_fields(c.particle_cylinder, interaction_fields());
    j["particle_base"] = write_fields(c.particle_base, interaction_fields());
    j["geometry"] = write_fields(c.geometry, kGeometryFields);
    j["protocol"] = write_fields(c.protocol, kProtocolFields);
    nlohmann::json n = write_fields(c.numerics, kNumericsFields);
    n["threads"] = c.numerics.threads;
    n["progress"] = c.numerics.progress;
    n["benchmark_steps"] = c.numerics.benchmark_steps;
    j["numerics"] = n;
    return j;
}

ReposeConfig load_config(const std::string& path, ReposeConfig base) {
    std::ifstream in(path);
    if (!in) throw InvalidParameter("cannot open configuration file '" + path + "'");
    nlohmann::json j;
    try {
        in >> j;
    } catch (const nlohmann::json::exception& e) {
        throw InvalidParameter("configuration file '" + path + "' is not valid JSON: " + e.what());
    }
    return config_from_json(j, base);
}

void validate(const ReposeConfig& c) {
    check_compatible(c.model);
    validate(c.particle, "particle");
    validate(c.cylinder_wall, "cylinder_wall");
    validate(c.base_wall, "base_wall");
    validate(c.particle_particle, "particle_particle");
    validate(c.particle_cylinder, "particle_cylinder");
    validate(c.particle_base, "particle_base");
    const Geometry& g = c.geometry;
    require(g.particle_diameter > 0 && g.particle_diameter < 1, "geometry.particle_diameter", g.particle_diameter, "(0, 1) m");
    require(g.size_spread >= 0 && g.size_spread < 0.5, "geometry.size_spread", g.size_spread, "[0, 0.5)");
    require(g.cylinder_diameter > 2 * g.particle_diameter, "geometry.cylinder_diameter", g.cylinder_diameter,
            "(2 particle diameters, inf) m");
    require(g.cylinder_height > g.particle_diameter, "geometry.cylinder_height", g.cylinder_height,
            "(1 particle diameter, inf) m");
    require(g.base_diameter > g.cylinder_diameter, "geometry.base_diameter", g.base_diameter, "(cylinder_diameter, inf) m");
    const double r_min = 0.5 * g.particle_diameter * (1 - g.size_spread);  // the smallest size class
    for (const auto& [spec, who] : {std::pair{&c.particle_particle, "particle_particle"},
                                    std::pair{&c.particle_cylinder, "particle_cylinder"},
                                    std::pair{&c.particle_base, "particle_base"}}) {
        validate_bridge_volume(*spec, r_min, who);
        AddedCohesion::check(*spec, info(c.model.normal), info(c.model.cohesion), who);
    }
    const Protocol& p = c.protocol;
    require(p.fill_height > g.particle_diameter && p.fill_height <= g.cylinder_height, "protocol.fill_height",
            p.fill_height, "(1 particle diameter, cylinder_height] m");
    require(p.fill_overfill >= 1 && p.fill_overfill <= 3, "protocol.fill_overfill", p.fill_overfill, "[1, 3]");
    require(p.settle_energy > 0, "protocol.settle_energy", p.settle_energy, "(0, inf) J");
    require(p.settle_min_time >= 0, "protocol.settle_min_time", p.settle_min_time, "[0, inf) s");
    require(p.settle_max_time > p.settle_min_time, "protocol.settle_max_time", p.settle_max_time, "(settle_min_time, inf) s");
    require(p.lift_speed > 0 && p.lift_speed <= 10, "protocol.lift_speed", p.lift_speed, "(0, 10] m/s");
    require(p.lift_clearance >= 0, "protocol.lift_clearance", p.lift_clearance, "[0, inf) m");
    require(c.numerics.benchmark_steps >= 0, "numerics.benchmark_steps", static_cast<double>(c.numerics.benchmark_steps), "[0, inf)");
    require(p.lift_max_height > 0, "protocol.lift_max_height", p.lift_max_height, "(0, inf) m");
    const Numerics& n = c.numerics;
    require(n.dt >= 0, "numerics.dt", n.dt, "[0, inf) s (0 = automatic)");
    require(n.steps_per_contact >= 10, "numerics.steps_per_contact", n.steps_per_contact, "[10, inf)");
    require(n.design_speed > 0, "numerics.design_speed", n.design_speed, "(0, inf) m/s");
    require(n.skin > 0 && n.skin < g.particle_diameter, "numerics.skin", n.skin, "(0, particle_diameter) m");
    require(n.threads >= 0 && n.threads <= 256, "numerics.threads", n.threads, "[0, 256]");
    require(n.max_overlap_fraction > 0 && n.max_overlap_fraction <= 1, "numerics.max_overlap_fraction",
            n.max_overlap_fraction, "(0, 1]");
}

}  // namespace soildem
