#include "next_measurement.hpp"

#include "median.hpp"
#include "naming_rule.hpp"

#include <algorithm>
#include <cmath>

namespace soildem {

std::vector<Proposal> proposals(const Condition& ref, double baseline_diameter, bool with_clay) {
    struct Setting {
        const char* covariate;
        double values[2];
        bool relative;  // values are factors of the reference's
        const char* experiment[2];
    };
    const Setting settings[] = {
        {"particle_diameter_m", {0.8, 1.25}, true, {"a finer aggregate fraction (sieved)", "a coarser aggregate fraction (sieved)"}},
        {"wall_roughness", {0.4, 1.6}, false, {"a polished cylinder and base", "a roughened cylinder and base"}},
        {"moisture_pct", {5, 30}, false, {"the soil dried", "the soil wetted"}},
        {"clay_pct", {5, 60}, false, {"another soil of 5 % clay", "another soil of 60 % clay"}},
    };
    std::vector<Proposal> out;
    for (const Setting& s : settings) {
        const std::string name = s.covariate;
        if (name == "clay_pct" && !with_clay) continue;
        const double fallback = name == "particle_diameter_m" ? baseline_diameter : name == "wall_roughness" ? 1.0 : NAN;
        const double now = name == "moisture_pct" ? ref.moisture_pct : ref.covariate(name, fallback);
        for (int k = 0; k < 2; ++k) {
            const double v = s.relative ? s.values[k] * now : s.values[k];
            if (!std::isfinite(v) || v == now) continue;
            Proposal p{name, v, s.experiment[k], ref};
            if (name == "moisture_pct") {
                p.row.moisture_pct = v;
            } else {
                auto it = std::find_if(p.row.covariates.begin(), p.row.covariates.end(), [&](const auto& c) { return c.first == name; });
                if (it != p.row.covariates.end()) it->second = v;
                else p.row.covariates.emplace_back(name, v);
            }
            p.row.angle_deg = p.row.angle_min_deg = p.row.angle_max_deg = NAN;  // not measured
            out.push_back(std::move(p));
        }
    }
    return out;
}

std::size_t median_row(const std::vector<Condition>& rows) {
    std::vector<std::size_t> order(rows.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rows[a].angle_deg < rows[b].angle_deg; });
    return order.empty() ? 0 : order[(order.size() - 1) / 2];
}

double measurement_sd(const std::vector<Condition>& rows) {
    std::vector<double> sd;
    for (const auto& r : rows)
        if (const double x = measured_range_sd(r.angle_min_deg, r.angle_max_deg); std::isfinite(x)) sd.push_back(x);
    return sd.empty() ? 0.01 : std::max(median(sd), 0.01);
}

NextMeasurement choose_next_measurement(const std::vector<Proposal>& props, const std::vector<std::string>& names,
                                        const std::vector<std::vector<double>>& mean,
                                        const std::vector<std::vector<double>>& sd, int seeds, double sigma_m) {
    NextMeasurement best;
    if (names.size() < 2) return best;
    for (std::size_t p = 0; p < props.size(); ++p)
        for (std::size_t a = 0; a < names.size(); ++a)
            for (std::size_t b = a + 1; b < names.size(); ++b) {
                const double diff = mean[p][b] - mean[p][a];
                const double noise = std::sqrt((sd[p][a] * sd[p][a] + sd[p][b] * sd[p][b]) / seeds + sigma_m * sigma_m);
                const double z = std::abs(diff) / noise;
                if (!std::isfinite(z) || (best.found && !(z > best.z))) continue;
                best.found = true;
                best.proposal = props[p];
                best.candidate_a = names[a];
                best.candidate_b = names[b];
                best.predicted_a_deg = mean[p][a];
                best.predicted_b_deg = mean[p][b];
                best.difference_deg = diff;
                best.z = z;
                best.candidates = names;
                best.predicted_deg = mean[p];
            }
    best.decisive = best.found && best.z >= 2;
    return best;
}

}  // namespace soildem
