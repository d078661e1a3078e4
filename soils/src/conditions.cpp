#include "conditions.hpp"

#include "measured.hpp"
#include "repose/output.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace soildem {

double Condition::covariate(const std::string& name, double fallback) const {
    for (const auto& [k, v] : covariates)
        if (k == name) return v;
    return fallback;
}

double Condition::value(const std::string& name) const {
    return name == "moisture_pct" ? moisture_pct : covariate(name, NAN);
}


std::vector<Condition> read_conditions(const std::string& path, bool need_angles) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open measured data '" + path + "'");
    std::string line;
    while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
    }
    const std::vector<std::string> header = split_csv(line);
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
    const char* angle_cols[] = {"angle_deg", "angle_min_deg", "angle_max_deg"};
    for (const char* need : {"soil", "moisture_pct"})
        if (!col.count(need)) throw std::runtime_error(path + ": missing column '" + std::string(need) + "'");
    if (need_angles)
        for (const char* need : angle_cols)
            if (!col.count(need)) throw std::runtime_error(path + ": missing column '" + std::string(need) + "'");
    std::vector<Condition> rows;
    for (int number = 2; std::getline(in, line); ++number) {
        if (line.empty() || line[0] == '#') continue;
        const auto f = split_csv(line);
        auto field = [&](const std::string& name) -> std::string {
            const auto it = col.find(name);
            return it == col.end() || it->second >= f.size() ? std::string() : f[it->second];
        };
        auto number_of = [&](const std::string& name, bool required) {
            const std::string t = field(name);
            if (t.empty()) {
                if (required) throw std::runtime_error(path + ":" + std::to_string(number) + ": no value for " + name);
                return std::numeric_limits<double>::quiet_NaN();
            }
            try {
                std::size_t used = 0;
                const double v = std::stod(t, &used);
                if (used != t.size() || !std::isfinite(v)) throw std::invalid_argument(t);
                return v;
            } catch (const std::exception&) {
                throw std::runtime_error(path + ":" + std::to_string(number) + ": " + name + " = '" + t + "' is not a number");
            }
        };
        Condition c;
        c.soil = field("soil");
        if (c.soil.empty()) throw std::runtime_error(path + ":" + std::to_string(number) + ": no value for soil");
        c.moisture_pct = number_of("moisture_pct", true);
        if (c.moisture_pct < 0 || c.moisture_pct > 100)
            throw std::runtime_error(path + ":" + std::to_string(number) + ": moisture_pct = " + field("moisture_pct") +
                                     " is outside [0, 100] %");
        c.angle_deg = number_of("angle_deg", need_angles);
        c.angle_min_deg = number_of("angle_min_deg", need_angles);
        c.angle_max_deg = number_of("angle_max_deg", need_angles);
        if (need_angles && !(c.angle_min_deg <= c.angle_deg && c.angle_deg <= c.angle_max_deg && c.angle_deg < 90))
            throw std::runtime_error(path + ":" + std::to_string(number) +
                                     ": need angle_min_deg <= angle_deg <= angle_max_deg < 90 deg");
        for (std::size_t i = 0; i < header.size(); ++i) {
            const std::string& h = header[i];
            if (h == "soil" || h == "moisture_pct" || h == angle_cols[0] || h == angle_cols[1] || h == angle_cols[2]) continue;
            c.covariates.emplace_back(h, number_of(h, true));
        }
        rows.push_back(std::move(c));
    }
    if (rows.empty()) throw std::runtime_error(path + ": no rows");
    return rows;
}

void write_conditions(const std::string& path, const std::vector<Condition>& rows) {
    std::ostringstream o;
    o.precision(10);
    o << "soil,moisture_pct,angle_deg,angle_min_deg,angle_max_deg";
    if (!rows.empty())
        for (const auto& [k, v] : rows.front().covariates) o << "," << k;
    o << "\n";
    for (const auto& r : rows) {
        o << r.soil << "," << r.moisture_pct << "," << r.angle_deg << "," << r.angle_min_deg << "," << r.angle_max_deg;
        for (const auto& [k, v] : rows.front().covariates) o << "," << r.covariate(k, NAN);
        o << "\n";
    }
    write_file_atomically(path, o.str());
}

std::vector<std::string> covariate_names(const std::vector<Condition>& rows) {
    std::vector<std::string> names{"moisture_pct"};
    if (!rows.empty())
        for (const auto& [k, v] : rows.front().covariates) names.push_back(k);
    return names;
}

ReposeConfig apply_conditions(ReposeConfig c, const Condition& row) {
    c.geometry.particle_diameter = row.covariate("particle_diameter_m", c.geometry.particle_diameter);
    c.protocol.lift_speed = row.covariate("lift_speed_m_s", c.protocol.lift_speed);
    return c;
}

}  // namespace soildem
