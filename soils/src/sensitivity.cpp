#include "sensitivity.hpp"

#include "repose/measure.hpp"  // height_method_angle_deg

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace soildem {

double OpenChoice::value_at(double u) const {
    return log_scale ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
}

namespace {
void set_rolling(ReposeConfig& c, double v) {
    for (InteractionSpec* s : {&c.particle_particle, &c.particle_cylinder, &c.particle_base}) s->rolling_friction = v;
}
void set_restitution(ReposeConfig& c, double v) {
    for (InteractionSpec* s : {&c.particle_particle, &c.particle_cylinder, &c.particle_base}) s->restitution = v;
}
void set_density(ReposeConfig& c, double v) { c.particle.density = v; }
void set_wall_friction(ReposeConfig& c, double v) {  // the scenario's dynamic-to-static ratio kept
    for (InteractionSpec* s : {&c.particle_cylinder, &c.particle_base}) {
        const double ratio = s->friction_static > 0 ? s->friction_dynamic / s->friction_static : 1;
        s->friction_static = v;
        s->friction_dynamic = ratio * v;
    }
}
void set_size_spread(ReposeConfig& c, double v) { c.geometry.size_spread = v; }
void set_strength(ReposeConfig& c, const char* name, double v) {
    c.particle_particle.*(find_interaction_field(name)->number) = v;
}

/// The strength ranges, in each law's own field (soils/data/OPEN_CHOICE_RANGES.md, "cohesion strength").
struct StrengthRange {
    const char* field;
    double lo, hi;
    bool log_scale;
    void (*apply)(ReposeConfig&, double);
};
constexpr StrengthRange kStrengths[] = {
    // Bond number 0.1-4.4 at rho = 2650 kg/m^3: Bo = f_c, 514 k_a, 3.46 w
    {"force_fraction", 0.1, 4.4, true, [](ReposeConfig& c, double v) { set_strength(c, "force_fraction", v); }},
    {"stiffness_fraction", 1.95e-4, 8.56e-3, true, [](ReposeConfig& c, double v) { set_strength(c, "stiffness_fraction", v); }},
    {"work_of_adhesion", 0.029, 1.27, true, [](ReposeConfig& c, double v) { set_strength(c, "work_of_adhesion", v); }},
};
}  // namespace

std::vector<OpenChoice> open_choices(const ModelChoice& m) {
    std::vector<OpenChoice> f;
    if (!info(m.rolling).is_none)
        f.push_back({"rolling_friction", "rolling friction mu_r, every contact", "", 0.04, 0.4, true, "rolling friction", set_rolling});
    f.push_back({"restitution", "coefficient of restitution, every contact", "", 0.2, 0.6, false, "restitution", set_restitution});
    f.push_back({"density", "particle density", "kg/m^3", 1500, 2650, false, "particle density", set_density});
    f.push_back({"wall_friction", "soil-steel friction mu_w, cylinder and base", "", 0.2, 0.8, false, "wall friction", set_wall_friction});
    for (const StrengthRange& s : kStrengths)
        if (std::string(info(m.cohesion).strength) == s.field)
            f.push_back({s.field, "cohesion strength (the law's own field)", find_interaction_field(s.field)->unit, s.lo, s.hi,
                         s.log_scale, "cohesion strength", s.apply});
    f.push_back({"size_spread", "diameter spread, relative half-width (uniform)", "", 0, 0.3, false, "size spread", set_size_spread});
    return f;
}

std::vector<ModelChoice> representative_combinations() {
    return parse_combination_list("1.2.2,2.1.2,3.1.2,3.2.1,3.3.3");
}

namespace {
ReposeConfig at(const ReposeConfig& scenario, const ModelChoice& m, unsigned long seed) {
    ReposeConfig r = scenario;
    r.model = m;
    r.model.rolling = scenario.model.rolling;
    r.seed = seed;
    return resolve_law_values(r);
}

/// The seeds' sd over those that made heaps; NaN with fewer than two (a column has no angle to scatter).
double sd_of_heaps(const std::vector<double>& a, const std::vector<std::string>& s) {
    const SeedStatistics h = heap_statistics(a, s);
    return h.n < 2 ? NAN : h.stddev;
}
}  // namespace

void validate(const SensitivityOptions& o) {
    require(o.trajectories >= 2 && o.trajectories <= 1000, "trajectories", o.trajectories, "[2, 1000]");
    require(o.levels >= 2 && o.levels <= 20 && o.levels % 2 == 0, "levels", o.levels, "an even number in [2, 20]");
    require(o.seeds >= 2 && o.seeds <= 100, "seeds", o.seeds, "[2, 100]");
    require(o.jobs >= 1 && o.jobs <= 64, "jobs", o.jobs, "[1, 64]");
}

SensitivityStudy run_sensitivity(const ReposeConfig& scenario, const std::string& name, const std::vector<ModelChoice>& models,
                                 const SensitivityOptions& o, RunCache& cache) {
    const auto t0 = std::chrono::steady_clock::now();
    validate(o);
    SensitivityStudy st;
    st.scenario = name;
    st.options = o;
    st.floor_deg = height_method_angle_deg(scenario.geometry.particle_diameter, scenario.geometry.base_diameter);
    std::vector<ReposeConfig> all;  // combination by combination: the design's points, the seeds, the seeds at dt/2
    for (const ModelChoice& m : models) {
        CombinationSensitivity c;
        c.id = combination_id(m);
        c.combination = to_string(m);
        ModelChoice with_rolling = m;  // the scenario's rolling law, as every run has it
        with_rolling.rolling = scenario.model.rolling;
        c.factors = open_choices(with_rolling);
        c.design = morris_design(static_cast<int>(c.factors.size()), o.trajectories, o.levels, o.design_seed);
        for (std::size_t k = 0; k < c.design.points.size(); ++k) {
            ReposeConfig r = at(scenario, m, static_cast<unsigned long>(c.design.trajectory_of(static_cast<int>(k)) + 1));
            for (std::size_t i = 0; i < c.factors.size(); ++i) c.factors[i].apply(r, c.factors[i].value_at(c.design.points[k][i]));
            validate(r);
            c.points.push_back(r);
        }
        all.insert(all.end(), c.points.begin(), c.points.end());
        for (int s = 1; s <= o.seeds; ++s) all.push_back(at(scenario, m, static_cast<unsigned long>(s)));
        for (int s = 1; s <= o.seeds; ++s) {
            ReposeConfig r = at(scenario, m, static_cast<unsigned long>(s));
            r.numerics.steps_per_contact *= 2;
            all.push_back(r);
        }
        st.combinations.push_back(std::move(c));
    }
    st.runs = all.size();
    std::vector<std::string> state;
    std::vector<RunCost> cost;
    const std::size_t made_before = cache.made();
    const std::vector<double> angle = simulate(all, cache, o.jobs, progress_lines("sensitivity:"), true, &state, &cost);
    st.made = cache.made() - made_before;
    st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!cache.file().empty()) {
        const std::filesystem::path dir = std::filesystem::path(cache.file()).parent_path();
        st.made_by = record_made_by((dir.empty() ? std::filesystem::path(".") : dir).string() + "/made_by.json", st.wall_s, st.made,
                                    st.runs - st.made);
    }
    std::size_t next = 0;
    double pooled_var = 0;  // for a combination whose scenario values make columns (no seeds' sd of its own)
    int pooled_n = 0;
    for (CombinationSensitivity& c : st.combinations) {
        const std::size_t n = c.points.size(), s = static_cast<std::size_t>(o.seeds);
        const auto take = [&](std::size_t count, std::vector<double>& a, std::vector<std::string>& st_) {
            a.assign(angle.begin() + next, angle.begin() + next + count);
            st_.assign(state.begin() + next, state.begin() + next + count);
            for (std::size_t k = next; k < next + count; ++k) c.cost += cost[k];
            next += count;
        };
        take(n, c.angles, c.states);
        take(s, c.base, c.base_states);
        take(s, c.fine, c.fine_states);
        std::vector<bool> valid(n);
        std::size_t columns = 0;
        for (std::size_t k = 0; k < n; ++k) {
            valid[k] = c.is_heap(k);
            columns += !valid[k];
        }
        c.column_fraction = static_cast<double>(columns) / static_cast<double>(n);
        c.indices = morris_indices(c.design, c.angles, valid);
        c.seed_sd = sd_of_heaps(c.base, c.base_states);
        if (std::isfinite(c.seed_sd)) {
            pooled_var += c.seed_sd * c.seed_sd;
            ++pooled_n;
        }
    }
    for (CombinationSensitivity& c : st.combinations) {
        if (!std::isfinite(c.seed_sd) && pooled_n > 0) {
            c.seed_sd = std::sqrt(pooled_var / pooled_n);
            c.seed_sd_pooled = true;
        }
        std::vector<int> steps;
        for (const MorrisIndex& m : c.indices) steps.push_back(m.steps);
        std::sort(steps.begin(), steps.end());
        c.noise = morris_noise_floor(c.seed_sd, c.design.delta, std::max(1, steps[steps.size() / 2]));
        for (const MorrisIndex& m : c.indices) c.factor_noise.push_back(morris_noise_floor(c.seed_sd, c.design.delta, std::max(1, m.steps)));
    }
    return st;
}

}  // namespace soildem
