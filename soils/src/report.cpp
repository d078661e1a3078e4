#include "report.hpp"
#include "median.hpp"

#include "reach.hpp"
#include "recommend.hpp"

#include "contact_laws/registry.hpp"
#include "repose/config.hpp"
#include "repose/output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace soildem {

namespace fs = std::filesystem;

std::vector<PaperAngle> read_paper_table5(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open '" + path + "'");
    std::string line;
    std::getline(in, line);  // header: id,combination,angle_min_deg,angle_max_deg,paper_match
    std::vector<PaperAngle> rows;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::stringstream s(line);
        PaperAngle p;
        std::string a, b;
        std::getline(s, p.id, ',');
        std::getline(s, p.combination, ',');
        std::getline(s, a, ',');
        std::getline(s, b, ',');
        std::getline(s, p.match);
        p.min_deg = std::stod(a);
        p.max_deg = std::stod(b);
        rows.push_back(p);
    }
    return rows;
}

std::vector<PaperRecommendation> read_paper_table6(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open '" + path + "'");
    std::string line;
    std::getline(in, line);  // header: soil,moisture_band,combination
    std::vector<PaperRecommendation> rows;
    for (int n = 2; std::getline(in, line); ++n) {
        if (line.empty()) continue;
        std::stringstream s(line);
        PaperRecommendation r;
        std::string band;
        std::getline(s, r.soil, ',');
        std::getline(s, band, ',');
        std::getline(s, r.combination);
        const auto dash = band.find('-');
        if (dash == std::string::npos || r.combination.empty())
            throw std::runtime_error("'" + path + "' line " + std::to_string(n) + ": expected soil,min-max,combination");
        r.moisture_min_pct = std::stod(band.substr(0, dash));
        r.moisture_max_pct = std::stod(band.substr(dash + 1));
        rows.push_back(r);
    }
    return rows;
}

std::vector<CombinationAngles> collect(const std::vector<nlohmann::json>& runs) {
    std::map<std::string, std::vector<const nlohmann::json*>> by;
    for (const auto& r : runs) by[r.value("combination", std::string("?"))].push_back(&r);
    std::vector<CombinationAngles> out;
    std::vector<std::pair<const PaperCombination*, bool>> rows;  // the 17, then the nine
    for (const auto& row : paper_combinations()) rows.emplace_back(&row, false);
    for (const auto& row : table1_combinations()) rows.emplace_back(&row, true);
    for (const auto& [row, table1] : rows) {
        for (const auto& [name, list] : by) {
            // "HSD-linear-JKR" or "HSD-linear-JKR+rolling-C"
            if (name != row->name && name.rfind(row->name + "+", 0) != 0) continue;
            CombinationAngles c;
            c.id = row->id;
            c.combination = name;
            c.table1 = table1;
            std::vector<double> h, f, apex, phi, q6, n, formed, intact, walls, steps;
            unsigned long first_seed = ~0ul;
            std::vector<std::pair<unsigned long, std::string>> seeds;
            for (const nlohmann::json* r : list) {
                seeds.emplace_back(r->value("seed", 0ul), r->value("stem", std::string()));
                if (r->value("seed", 0ul) < first_seed) {
                    first_seed = r->value("seed", 0ul);
                    c.first_stem = r->value("stem", std::string());
                    c.law_parameters.clear();
                    if (r->contains("parameters")) try {  // the fields the cohesion law read in this run
                            const ReposeConfig cfg = config_from_json((*r)["parameters"]);
                            c.law_parameters = parameter_summary(info(row->choice.cohesion), cfg.particle_particle);
                        } catch (const std::exception&) {
                        }
                }
                const auto& res = (*r)["results"];
                h.push_back(res["angle_height_deg"].get<double>());
                const char* flank = res.contains("angle_flank_deg") ? "angle_flank_deg" : "angle_fit_deg";
                if (res[flank].is_number()) f.push_back(res[flank].get<double>());
                if (res.contains("angle_apex_deg") && res["angle_apex_deg"].is_number()) apex.push_back(res["angle_apex_deg"].get<double>());
                // runs made before heap_state existed: one that did not collapse stood; one that did may still have
                // been a sagged column (collapsed then meant H < 90 % of the fill), so its state is unknown
                const std::string state = res.value("heap_state", res["collapsed"].get<bool>() ? "unknown" : "standing_column");
                c.sagged += state == "sagged_column";
                c.standing += state == "standing_column";
                c.unknown += state == "unknown";
                c.collapsed_not += state == "sagged_column" || state == "standing_column";
                c.unsettled += !res.value("final_settled", true);
                if (res.contains("fill_solid_fraction")) {
                    phi.push_back(res["fill_solid_fraction"].get<double>());
                    q6.push_back(res["fill_order_q6"].get<double>());
                    c.fill_peak_overlap = std::max(c.fill_peak_overlap, res["fill_peak_overlap_fraction"].get<double>());
                }
                if (res.contains("particles_inserted")) n.push_back(res["particles_inserted"].get<double>());
                if (res.contains("bonds_formed")) {
                    formed.push_back(res["bonds_formed"].get<double>());
                    intact.push_back(res["bonds_intact"].get<double>());
                }
                c.wall_time_s += res["wall_time_s"].get<double>();
                walls.push_back(res["wall_time_s"].get<double>());
                if (res.contains("steps")) steps.push_back(res["steps"].get<double>());
            }
            c.median_wall_time_s = median(walls);
            c.median_steps = median(steps);
            std::sort(seeds.begin(), seeds.end());
            for (const auto& seed : seeds) c.stems.push_back(seed.second);
            c.height = seed_statistics(h);
            c.fit = seed_statistics(f);
            c.apex = seed_statistics(apex);
            c.fill_solid_fraction = seed_statistics(phi);
            c.fill_order_q6 = seed_statistics(q6);
            c.fill_particles = seed_statistics(n);
            c.bonds_formed = seed_statistics(formed);
            c.bonds_intact = seed_statistics(intact);
            out.push_back(c);
        }
    }
    return out;
}

Match judge(const CombinationAngles& c, const MeasuredCell& cell) {
    Match m = match(c.height, cell);
    if (!c.all_heaps()) m.fits_paper = m.fits_strict = false;
    return m;
}

namespace {
std::string fixed(double x, int digits = 1) {
    if (!std::isfinite(x)) return "–";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, x);
    return b;
}
std::string cell_name(const MeasuredCell& c) { return c.soil + " " + c.moisture_band + " %"; }

/// A section linking every `soildem compare` output kept beside the report (folders compare_*), each named by the
/// before/after lines of its compare.md; empty when there is none.
std::string comparisons(const std::string& dir) {
    std::vector<fs::path> found;
    if (fs::exists(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_directory() && e.path().filename().string().rfind("compare_", 0) == 0 && fs::exists(e.path() / "compare.md"))
                found.push_back(e.path().filename());
    if (found.empty()) return "";
    std::sort(found.begin(), found.end());
    std::ostringstream md;
    md << "## What earlier changes did to these angles (`soildem compare`)\n\n";
    for (const auto& f : found) {
        std::ifstream in(fs::path(dir) / f / "compare.md");
        std::string line, before, after, verdict;
        while (std::getline(in, line)) {
            if (line.rfind("before: ", 0) == 0) before = line.substr(8);
            else if (line.rfind("after: ", 0) == 0) after = line.substr(7);
            else if (line.find("combinations compared") != std::string::npos) verdict = line;
        }
        auto trim = [](std::string t) {
            while (!t.empty() && (t.back() == ' ')) t.pop_back();
            return t;
        };
        md << "- [" << f.string() << "](" << f.string() << "/compare.md): " << trim(before) << " → " << trim(after) << ". " << verdict
           << "\n\n  ![" << f.string() << "](" << f.string() << "/compare.png)\n";
    }
    return md.str() + "\n";
}

/// A figure STEM.png drawn from its data STEM.dat.tmp (removed afterwards).
void plot(const fs::path& stem, const std::string& script) {
    draw_with_gnuplot(stem.string() + ".png", script, {stem.string() + ".dat.tmp"});
}
/// The side view's data of one run, beside the figure (FIG/heaps_xz/STEM.csv: x, z, r in mm): written from the
/// run's HDF5 file when it is there, read back when it is not, so a committed report's heap pictures can be
/// redrawn without the HDF5 files (which are not committed).
std::optional<ParticleSnapshot> side_view(const fs::path& fig, const std::string& runs_dir, const std::string& stem) {
    const fs::path csv = fig / "heaps_xz" / (stem + ".csv");
    const fs::path h5 = fs::path(runs_dir) / (stem + ".h5");
    if (!runs_dir.empty() && fs::exists(h5)) {
        ParticleSnapshot snap = read_particles_hdf5(h5.string());
        fs::create_directories(csv.parent_path());
        std::ostringstream out;
        out << "x_mm,z_mm,r_mm\n";
        char line[96];
        for (std::size_t i = 0; i < snap.position.size(); ++i) {
            std::snprintf(line, sizeof line, "%.3f,%.3f,%.3f\n", snap.position[i].x() * 1e3, snap.position[i].z() * 1e3, snap.radius[i] * 1e3);
            out << line;
        }
        write_file_atomically(csv.string(), out.str());
        return snap;
    }
    std::ifstream in(csv);
    if (!in) return std::nullopt;
    ParticleSnapshot snap;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        double x = 0, z = 0, r = 0;
        if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &x, &z, &r) != 3) continue;
        snap.position.emplace_back(x * 1e-3, 0, z * 1e-3);
        snap.radius.push_back(r * 1e-3);
    }
    return snap;
}

/// A grid of side views (x-z projection) of one run per combination, drawn from the runs' HDF5 files or, without
/// them, from the side-view files a report made with them left beside the figure. Returns false when neither is there.
bool heap_grid(const fs::path& fig, const std::vector<CombinationAngles>& ours, const std::string& runs_dir,
               const std::string& name = "heaps", const std::string& what = "") {
    std::vector<std::pair<const CombinationAngles*, ParticleSnapshot>> shown;
    for (const auto& c : ours) {
        if (c.first_stem.empty()) return false;
        auto snap = side_view(fig, runs_dir, c.first_stem);
        if (!snap) return false;
        shown.emplace_back(&c, std::move(*snap));
    }
    if (shown.empty()) return false;
    const int cols = 6, rows = static_cast<int>((shown.size() + cols - 1) / cols);
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1500," << 220 * rows + 40 << " font 'sans,8'\nset output '" << (fig / (name + ".png.tmp")).string()
       << "'\nset multiplot layout " << rows << "," << cols << " title 'heaps after the lift: lowest seed per combination" << what
       << " (x-z side view, mm)'\n"
       << "set size ratio -1\nset xrange [-70:70]\nset yrange [-2:70]\nunset key\nset xtics 35 font ',7'\nset ytics 20 font ',7'\n"
       << "set object 1 rect from -65,-1 to 65,0 fc rgb '#777777' fs solid noborder\n";
    const fs::path dat = fig / (name + ".dat.tmp");
    std::ofstream d(dat);
    for (std::size_t k = 0; k < shown.size(); ++k) {
        const auto& [c, snap] = shown[k];
        for (std::size_t i = 0; i < snap.position.size(); ++i)
            d << snap.position[i].x() * 1e3 << ' ' << snap.position[i].z() * 1e3 << ' ' << snap.radius[i] * 1e3 << '\n';
        d << "\n\n";
        gp << "set title \"" << c->id << " " << c->combination.substr(0, c->combination.find('+')) << "\\nmean over seeds "
           << fixed(c->height.mean) << " deg" << (c->all_heaps() ? "" : ", COLUMN in " + std::to_string(c->collapsed_not) + "/" + std::to_string(c->height.n))
           << "\" noenhanced\n"
           << "plot '" << dat.string() << "' index " << k
           << " using 1:2:3 with circles fc rgb '#a0522d' fs transparent solid 0.55 noborder\n";
    }
    d.close();
    gp << "unset multiplot\n";
    plot(fig / name, gp.str());
    return fs::exists(fig / (name + ".png"));
}

/// The section of the nine combinations of Table 1 not in Table 2 (the paper has no values for them): their
/// angles and heap states as Our Table 5 shows the 17's, their accuracy in every measured cell by the same
/// criterion (judge), the parameters of their cohesion laws; writes table1_rows.csv and table1_accuracy.csv
/// (accuracy.csv's columns) into `dir` and their heap grid (figures/heaps_table1.png).
std::string table1_section(const fs::path& dir, const std::vector<CombinationAngles>& nine, const std::vector<MeasuredCell>& cells,
                           const std::string& runs_dir) {
    if (nine.empty()) return "";
    auto stat = [](const SeedStatistics& s) {
        if (s.n == 0) return std::string("–");
        return fixed(s.mean) + (s.n > 1 ? " ± " + fixed(s.stddev) : std::string());
    };
    auto quoted = [](const std::string& t) { return "\"" + t + "\""; };
    std::ostringstream md, rows, acc;
    md << "## Table 1, not in Table 2: " << nine.size() << " further combinations\n\n"
       << "The seed's Table 1 allows these combinations beyond the 17 of its Table 2 (JKR on HLS, EEPA, the hysteretic spring "
          "with adhesion, the parallel bond; ids in Table 2's scheme, `soildem laws`). The paper simulated none of them: they "
          "have no paper angle and take no part in Our Table 5, Our Table 6 or the paper's matches above. They ran in the same "
          "sweep (scenario, seeds, protocol) as the 17, with their laws' parameters from the scenario (last table; the reasons "
          "in soils/README.md), and are judged by the same criterion.\n\n"
       << "| id | combination | φ height (mean ± sd) | φ flank (mean ± sd) | φ apex (mean ± sd) | seeds | heaps / sagged / standing | "
          "cells fitted, paper / strict |\n|---|---|---|---|---|---|---|---|\n";
    rows << "id,combination,seeds,angle_height_mean_deg,angle_height_sd_deg,angle_fit_mean_deg,angle_fit_sd_deg,heaps,"
            "sagged_columns,standing_columns,angle_apex_mean_deg,cells_fit_paper,cells_fit_strict,bonds_formed_mean,"
            "bonds_intact_mean,law_parameters\n";
    acc << "id,combination,soil,moisture_band,accuracy,inside_range,z_seeds,fits_paper,fits_strict\n";
    std::ostringstream table;
    table << "| id |";
    for (const auto& cell : cells) table << " " << cell.soil << " " << cell.moisture_band << " |";
    table << "\n|---|";
    for (std::size_t k = 0; k < cells.size(); ++k) table << "---|";
    table << "\n";
    for (const auto& c : nine) {
        int paper_fits = 0, strict_fits = 0;
        table << "| " << c.id << " |";
        for (const auto& cell : cells) {
            const Match m = judge(c, cell);
            paper_fits += m.fits_paper;
            strict_fits += m.fits_strict;
            table << " " << fixed(m.accuracy, 2) << (m.fits_strict ? "**" : (m.fits_paper ? "*" : "")) << (c.all_heaps() ? "" : " ▮") << " |";
            acc << c.id << "," << c.combination << "," << cell.soil << "," << cell.moisture_band << "," << m.accuracy << ","
                << m.inside_range << "," << m.z_seeds << "," << m.fits_paper << "," << m.fits_strict << "\n";
        }
        table << "\n";
        md << "| " << c.id << " | " << c.combination << (c.all_heaps() ? "" : " ▮") << " | " << stat(c.height) << " | "
           << stat(c.fit) << " | " << stat(c.apex) << " | " << c.height.n << " | " << c.height.n - c.collapsed_not << " / "
           << c.sagged << " / " << c.standing << " | " << paper_fits << " / " << strict_fits << " of " << cells.size() << " |\n";
        auto mean = [](const SeedStatistics& s) { return s.n ? s.mean : NAN; };  // nan: no run has the value
        auto sd = [](const SeedStatistics& s) { return s.n ? s.stddev : NAN; };
        rows << c.id << "," << c.combination << "," << c.height.n << "," << mean(c.height) << "," << sd(c.height) << ","
             << mean(c.fit) << "," << sd(c.fit) << "," << c.height.n - c.collapsed_not << "," << c.sagged << "," << c.standing
             << "," << mean(c.apex) << "," << paper_fits << "," << strict_fits << "," << mean(c.bonds_formed) << ","
             << mean(c.bonds_intact) << "," << quoted(c.law_parameters) << "\n";
    }
    md << "\n▮: at least one seed's fill sagged or stood as a column (heap_state); such a combination fits no cell.\n\n"
       << "### Accuracy A in every measured cell\n\n" << table.str()
       << "\n`*` fits under the paper criterion (A ≥ 0.85), `**` also inside the measured range; ▮ a column, which fits no cell "
          "whatever its A. Machine-readable: table1_rows.csv, table1_accuracy.csv (the columns of accuracy.csv).\n\n"
       << "### The new laws' parameters in these runs\n\n| id | cohesion law | its fields (lowest seed's run) | parallel bonds formed → "
          "intact (mean over seeds) |\n|---|---|---|---|\n";
    for (const auto& c : nine) {
        const std::string law = c.combination.substr(0, c.combination.find('+'));
        md << "| " << c.id << " | " << law.substr(law.find('-', law.find('-') + 1) + 1) << " | "
           << (c.law_parameters.empty() ? "(not stored)" : c.law_parameters) << " | "
           << (c.bonds_formed.n ? fixed(c.bonds_formed.mean, 0) + " → " + fixed(c.bonds_intact.mean, 0) : "–") << " |\n";
    }
    const fs::path fig = dir / "figures";
    md << "\n### Their heaps (lowest seed of each, seen from the side)\n\n"
       << (heap_grid(fig, nine, runs_dir, "heaps_table1", ", Table 1 not in Table 2") || fs::exists(fig / "heaps_table1.png")
               ? "![heaps, Table 1 not in Table 2](figures/heaps_table1.png)\n"
               : "(not drawn: neither the runs' HDF5 files nor the side views in figures/heaps_xz/ are present; run the sweep)\n");
    write_file_atomically((dir / "table1_rows.csv").string(), rows.str());
    write_file_atomically((dir / "table1_accuracy.csv").string(), acc.str());
    return md.str();
}
}  // namespace

void write_report(const std::string& dir, const std::vector<CombinationAngles>& all,
                  const std::vector<MeasuredCell>& cells, const std::vector<PaperAngle>& paper,
                  const ReportInputs& info) {
    std::vector<CombinationAngles> ours, nine;  // the 17 (every table and figure of the paper's), the nine
    for (const auto& c : all) (c.table1 ? nine : ours).push_back(c);
    fs::create_directories(fs::path(dir) / "figures");
    const fs::path fig_dir = fs::path(dir) / "figures";
    std::map<std::string, PaperAngle> paper_by_id;
    for (const auto& p : paper) paper_by_id[p.id] = p;

    std::ostringstream md, t5, acc, t6;
    md << "# soildem study: the 17 combinations" << (nine.empty() ? "" : " (and " + std::to_string(nine.size()) + " of Table 1 not in Table 2)")
       << " against the measured soils\n\n"
       << "Scenario: `" << info.scenario << "`. Produced by `" << info.command << "` (soildem 0.1.0); sweep wall time "
       << fixed(info.sweep_wall_time_s, 0) << " s" << (info.provenance.empty() ? "" : " (" + info.provenance + ")") << ".\n\n"
       << "Accuracy of a combination in a measured cell: **A = 1 − |φ_sim − φ_meas| / φ_meas**, with φ_sim the mean over seeds "
       << "of the height-method angle arctan(2H/D) (the paper's) and φ_meas the cell's mean (Table 4). A combination *fits* a cell "
       << "under the **paper criterion** when A ≥ 0.85 (the paper's \"about 85 %\") and under the **strict criterion** when φ_sim lies "
       << "inside the measured range.\n\n";

    md << "## Our Table 5\n\n| id | combination | φ height (mean ± sd) | φ flank (mean ± sd) | φ apex (mean ± sd) | seeds | heaps / sagged / standing | paper φ | difference |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    t5 << "id,combination,seeds,angle_height_mean_deg,angle_height_sd_deg,angle_fit_mean_deg,angle_fit_sd_deg,paper_min_deg,paper_max_deg,difference_deg,"
          "heaps,sagged_columns,standing_columns,angle_apex_mean_deg\n";
    for (const auto& c : ours) {
        const auto it = paper_by_id.find(c.id);
        const double pmin = it != paper_by_id.end() ? it->second.min_deg : NAN;
        const double pmax = it != paper_by_id.end() ? it->second.max_deg : NAN;
        const double diff = it != paper_by_id.end() ? it->second.difference(c.height.mean) : NAN;
        auto stat = [](const SeedStatistics& s) {
            if (s.n == 0) return std::string("–");
            return fixed(s.mean) + (s.n > 1 ? " ± " + fixed(s.stddev) : std::string());
        };
        md << "| " << c.id << " | " << c.combination << (c.all_heaps() ? "" : " ▮") << " | " << stat(c.height) << " | "
           << stat(c.fit) << " | " << stat(c.apex) << " | " << c.height.n << " | " << c.height.n - c.collapsed_not << " / "
           << c.sagged << " / " << c.standing << " | "
           << (pmin == pmax ? fixed(pmin) : fixed(pmin) + "–" + fixed(pmax)) << " | " << fixed(diff) << " |\n";
        t5 << c.id << "," << c.combination << "," << c.height.n << "," << c.height.mean << "," << c.height.stddev << ","
           << c.fit.mean << "," << c.fit.stddev << "," << pmin << "," << pmax << "," << diff << "," << c.height.n - c.collapsed_not << ","
           << c.sagged << "," << c.standing << "," << c.apex.mean << "\n";
    }
    md << "\nThe difference is measured from the paper's value (or from the nearer end of its range). φ flank: the mean of "
          "the flank angles fitted per azimuth (8 sectors); φ apex: arctan(2 H_apex / D) with H_apex the apex of the cone those "
          "flank lines define (README, \"The repose test\"). ▮: at least one seed's fill sagged or stood as a column instead "
          "of forming a heap (heap_state); such a combination fits no measured cell below.\n\n";
    bool any_fill = false;
    for (const auto& c : ours) any_fill |= c.fill_solid_fraction.n > 0;
    if (any_fill) {
        md << "## The fill (after settling and trimming, before the lift)\n\n| id | particles | interior solid fraction | "
              "interior Q6 | largest impact overlap / R |\n|---|---|---|---|---|\n";
        for (const auto& c : ours)
            md << "| " << c.id << " | " << fixed(c.fill_particles.mean, 0) << " ± " << fixed(c.fill_particles.stddev, 0) << " | "
               << fixed(c.fill_solid_fraction.mean, 3) << " ± " << fixed(c.fill_solid_fraction.stddev, 3) << " | "
               << fixed(c.fill_order_q6.mean, 3) << " | " << fixed(c.fill_peak_overlap, 3) << " |\n";
        md << "\nInterior: r < 17.5 mm, 7.5 mm < z < 52.5 mm. Q6 is near 0 for a random packing (1/√bonds, about 0.03 here) "
              "and 0.35 for a simple cubic lattice.\n\n";
    }

    md << "## What a run of each combination cost\n\nMedian over the seeds of one run's wall time (one thread, as the sweep ran "
          "it; machine and load as the sweep's) and of its time steps: the time step and the settles' lengths differ by law.\n\n"
          "| id | combination | median wall time per run [s] | median steps per run |\n|---|---|---|---|\n";
    for (const auto& c : ours)
        md << "| " << c.id << " | " << c.combination << " | " << fixed(c.median_wall_time_s, 1) << " | " << fixed(c.median_steps, 0) << " |\n";
    md << "\n";

    md << "## Accuracy A of every combination in every measured cell\n\n| id |";
    for (const auto& cell : cells) md << " " << cell.soil << " " << cell.moisture_band << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < cells.size(); ++k) md << "---|";
    md << "\n";
    acc << "id,combination,soil,moisture_band,accuracy,inside_range,z_seeds,fits_paper,fits_strict\n";
    std::map<std::string, std::vector<std::string>> fits_paper, fits_strict;  // cell -> combinations
    for (const auto& c : ours) {
        md << "| " << c.id << " |";
        for (const auto& cell : cells) {
            const Match m = judge(c, cell);
            md << " " << fixed(m.accuracy, 2) << (m.fits_strict ? "**" : (m.fits_paper ? "*" : "")) << (c.all_heaps() ? "" : " ▮") << " |";
            acc << c.id << "," << c.combination << "," << cell.soil << "," << cell.moisture_band << "," << m.accuracy << ","
                << m.inside_range << "," << m.z_seeds << "," << m.fits_paper << "," << m.fits_strict << "\n";
            if (m.fits_paper) fits_paper[cell_name(cell)].push_back(c.id);
            if (m.fits_strict) fits_strict[cell_name(cell)].push_back(c.id);
        }
        md << "\n";
    }
    md << "\n`*` fits under the paper criterion (A ≥ 0.85), `**` also inside the measured range; ▮ a column, which fits no cell "
          "whatever its A.\n\n";

    // Our Table 6 beside the paper's, and every disagreement explained by the numbers.
    std::map<std::string, std::string> id_of;
    for (const auto& row : paper_combinations()) id_of[row.name] = row.id;
    std::map<std::string, const CombinationAngles*> ours_by_id;
    for (const auto& c : ours) ours_by_id[c.id] = &c;
    auto join = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
        return s.empty() ? std::string("none") : s;
    };
    md << "## Our Table 6 beside the paper's\n\n| soil, moisture | paper (Table 6) | ours, paper criterion (A ≥ 0.85) | ours, strict (inside the range) | "
          "paper's picks that we confirm |\n|---|---|---|---|---|\n";
    t6 << "soil,moisture_band,paper,fits_paper,fits_strict\n";
    std::ostringstream missed, extra;  // paper picks we do not confirm; our fits the paper does not list
    int n_missed = 0, n_extra = 0;
    auto paper_phi = [&](const std::string& id) {
        const auto p = paper_by_id.find(id);
        return p != paper_by_id.end() ? 0.5 * (p->second.min_deg + p->second.max_deg) : NAN;
    };
    for (const auto& cell : cells) {
        const std::string n = cell_name(cell);
        std::vector<std::string> paper_ids;
        for (const auto& r : info.paper_table6)
            if (r.covers(cell) && id_of.count(r.combination)) paper_ids.push_back(id_of[r.combination]);
        std::vector<std::string> confirmed;
        for (const auto& id : paper_ids)
            if (std::find(fits_paper[n].begin(), fits_paper[n].end(), id) != fits_paper[n].end()) confirmed.push_back(id);
        md << "| " << n << " | " << join(paper_ids) << " | " << join(fits_paper[n]) << " | " << join(fits_strict[n]) << " | "
           << (paper_ids.empty() ? "–" : std::to_string(confirmed.size()) + " of " + std::to_string(paper_ids.size())) << " |\n";
        t6 << cell.soil << "," << cell.moisture_band << "," << join(paper_ids) << "," << join(fits_paper[n]) << ","
           << join(fits_strict[n]) << "\n";
        for (const auto& id : paper_ids) {
            if (std::find(confirmed.begin(), confirmed.end(), id) != confirmed.end() || !ours_by_id.count(id)) continue;
            const CombinationAngles& c = *ours_by_id[id];
            const Match m = judge(c, cell);
            const double phi_p = paper_phi(id), a_p = accuracy(phi_p, cell);
            const double gap = c.height.mean - cell.angle_mean_deg;
            std::string reason;
            if (!c.all_heaps()) reason = "a column, not a heap, in " + std::to_string(c.collapsed_not) + " of " + std::to_string(c.height.n) + " seeds";
            else if (a_p < 0.85) reason = "the paper's own angle fails its criterion too";
            else if (const double reach = reach_deg(ReposeConfig{}); cell.angle_mean_deg > reach)
                reason = "measured above " + fixed(reach) + "°, the most a standing column gives with D = " +
                         fixed(ReposeConfig{}.geometry.base_diameter * 1e3, 0) + " mm";
            else reason = "our angle is " + fixed(std::abs(c.height.mean - phi_p)) + "° " + (c.height.mean < phi_p ? "below" : "above") +
                          " the paper's (the paper's unreported settings differ from ours)";
            missed << "| " << n << " | " << id << " | " << fixed(c.height.mean) << " ± " << fixed(c.height.stddev) << " | "
                   << fixed(cell.angle_mean_deg) << " (" << fixed(cell.angle_min_deg) << "–" << fixed(cell.angle_max_deg) << ") | "
                   << (gap > 0 ? "+" : "") << fixed(gap) << " | " << (!std::isfinite(m.z_seeds) ? "–" : std::abs(m.z_seeds) > 99 ? (m.z_seeds > 0 ? "> 99" : "< −99") : fixed(m.z_seeds)) << " | "
                   << fixed(m.accuracy, 2) << " | " << fixed(phi_p) << " → " << fixed(a_p, 2) << " | " << reason << " |\n";
            ++n_missed;
        }
        std::string more;
        int k = 0;
        for (const auto& id : fits_paper[n]) {
            if (std::find(paper_ids.begin(), paper_ids.end(), id) != paper_ids.end() || !ours_by_id.count(id)) continue;
            const double phi_p = paper_phi(id), a_p = accuracy(phi_p, cell);
            more += (more.empty() ? "" : ", ") + id + " " + fixed(ours_by_id[id]->height.mean) + "° (A " +
                    fixed(judge(*ours_by_id[id], cell).accuracy, 2) + "; paper's " + fixed(phi_p) + "° → " + fixed(a_p, 2) + ")";
            ++k;
        }
        if (k) {
            extra << "| " << n << " | " << fixed(cell.angle_mean_deg) << " | " << k << " | " << more << " |\n";
            n_extra += k;
        }
    }
    md << "\n### Each disagreement, by the numbers\n\n"
       << "**Paper picks we do not confirm (" << n_missed << ").** Δ = our angle − measured mean; z = Δ in seed standard "
          "deviations; the paper's own angle and the A it implies show whether the paper's pick survives its own criterion.\n\n";
    if (n_missed)
        md << "| cell | id | our φ [°] | measured [°] | Δ [°] | z | our A | paper φ → A | why |\n|---|---|---|---|---|---|---|---|---|\n"
           << missed.str();
    else
        md << "None.\n";
    md << "\n**Fits we find that the paper does not list (" << n_extra << ").** Our angle and A, then the paper's angle and the A it "
          "implies: where the paper's A is below 0.85 its different angle, not a different criterion, explains the omission.\n\n";
    if (n_extra) md << "| cell | measured [°] | count | combination: our φ (A; paper's φ → A) |\n|---|---|---|---|\n" << extra.str();
    else md << "None.\n";
    md << "\n## The paper's matches, checked against its own numbers\n\n| id | paper φ | paper's match | A of that match (paper's φ vs the cell mean) |\n|---|---|---|---|\n";
    for (const auto& p : paper) {
        if (p.match.find("loam") == std::string::npos) continue;
        const double phi = 0.5 * (p.min_deg + p.max_deg);
        std::string as;
        for (const auto& cell : cells) {
            // a cell is named by the paper when its soil is and its band lies inside the paper's moisture span
            if (p.match.find(cell.soil) == std::string::npos) continue;
            const auto pos = p.match.find(cell.soil) + cell.soil.size() + 1;
            const std::string span = p.match.substr(pos, p.match.find(';', pos) - pos);
            const double lo = std::stod(span.substr(0, span.find('-'))), hi = std::stod(span.substr(span.find('-') + 1));
            if (cell.moisture_min_pct < lo - 1e-9 || cell.moisture_max_pct > hi + 1e-9) continue;
            const Match m = match(seed_statistics({phi}), cell);
            as += (as.empty() ? "" : "; ") + cell.moisture_band + ": " + fixed(m.accuracy, 2) + (m.fits_paper ? "" : " ✗");
        }
        md << "| " << p.id << " | " << fixed(p.min_deg) << (p.min_deg == p.max_deg ? "" : "–" + fixed(p.max_deg)) << " | "
           << p.match << " | " << as << " |\n";
    }
    md << "\n✗: the paper calls it a match, but its own simulated angle is more than 15 % from the measured mean.\n\n"
       << "![angles](figures/angles.png)\n\n![accuracy](figures/accuracy.png)\n\n"
       << comparisons(dir)
       << "## The heaps (lowest seed of each combination, seen from the side)\n\n"
       << (heap_grid(fig_dir, ours, info.runs_dir) ? "![heaps](figures/heaps.png)\n"
           // a checkout keeps the picture but not the HDF5 files (.gitignore); the runs it shows are these
           : fs::exists(fig_dir / "heaps.png") ? "![heaps](figures/heaps.png)\n"
                                               : "(not drawn: neither the runs' HDF5 files nor the side views in figures/heaps_xz/ are present; run the sweep)\n");
    if (!nine.empty()) md << "\n" << table1_section(fs::path(dir), nine, cells, info.runs_dir);

    write_file_atomically((fs::path(dir) / "REPORT.md").string(), md.str());
    write_file_atomically((fs::path(dir) / "table5.csv").string(), t5.str());
    write_file_atomically((fs::path(dir) / "accuracy.csv").string(), acc.str());
    write_file_atomically((fs::path(dir) / "table6.csv").string(), t6.str());

    // figure: our angle per combination (with the seeds' spread) and the paper's, over the measured bands
    const fs::path fig = fs::path(dir) / "figures";
    {
        std::ofstream d(fig / "angles.dat.tmp");
        for (std::size_t k = 0; k < ours.size(); ++k) {
            const auto it = paper_by_id.find(ours[k].id);
            const bool has = it != paper_by_id.end();
            d << k << " \"" << ours[k].id << "\" " << ours[k].height.mean << " " << ours[k].height.stddev << " "
              << (has ? 0.5 * (it->second.min_deg + it->second.max_deg) : NAN) << " "
              << (ours[k].all_heaps() ? NAN : ours[k].height.mean) << " " << (has ? it->second.min_deg : NAN) << " "
              << (has ? it->second.max_deg : NAN) << "\n";
        }
    }
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,520 font 'sans,10'\nset output '" << (fig / "angles.png.tmp").string() << "'\n"
       << "set ylabel 'angle of repose [deg]'\nset xrange [-0.7:" << ours.size() - 0.3 << "]\nset yrange [0:65]\nset key outside right\n"
       << "set xtics rotate by -45\nset title 'height-method angle per combination, measured soils behind (Table 4 ranges)'\n";
    const char* colours[] = {"#f4e3c1", "#e9c98f", "#d9a35b", "#b5722f"};
    int obj = 1;
    std::map<std::string, int> soil_colour;
    for (const auto& cell : cells) {
        const int ci = soil_colour.emplace(cell.soil, static_cast<int>(soil_colour.size())).first->second;
        gp << "set object " << obj++ << " rect from graph 0, first " << cell.angle_min_deg << " to graph 1, first "
           << cell.angle_max_deg << " fc rgb '" << colours[ci % 4] << "' fs solid 0.6 noborder behind\n";
    }
    int lab = 1;
    for (const auto& [soil, ci] : soil_colour) {
        double hi = 0;
        for (const auto& c : cells)
            if (c.soil == soil) hi = std::max(hi, c.angle_max_deg);
        gp << "set label " << lab++ << " '" << soil << "' at graph 1.01, first " << hi << " left font ',8'\n";
    }
    const std::string dat = (fig / "angles.dat.tmp").string();
    const double cap = reach_deg(ReposeConfig{});  // the test's largest angle, on the paper's geometry
    gp << "set arrow from graph 0, first " << cap << " to graph 1, first " << cap << " nohead dt 2 lw 1.5 lc rgb '#444444' front\n"
       << "set label " << lab++ << " 'largest angle the test can give, " << fixed(cap, 1) << " deg' at graph 0.01, first " << cap + 1.2
       << " left font ',8' front\n";
    gp << "plot '" << dat << "' using 1:3:4:xtic(2) with yerrorbars pt 7 lc rgb '#1f4e9a' title 'soildem (mean ± sd)', '" << dat
       << "' using ($1+0.25):5:7:8 with yerrorbars pt 4 ps 1.0 lw 1.5 lc rgb '#c0392b' title 'paper (Table 5: value or range)', '" << dat
       << "' using 1:6 with points pt 8 ps 2.2 lw 2 lc rgb '#000000' title 'column (not a heap) in a seed'\n";
    plot(fig / "angles", gp.str());

    // heat map of the accuracy: combinations down, measured cells across, A clipped to [0, 1]
    {
        std::ofstream d(fig / "accuracy.dat.tmp");
        for (std::size_t r = 0; r < ours.size(); ++r) {
            for (std::size_t k = 0; k < cells.size(); ++k)
                d << r << " " << k << " " << match(ours[r].height, cells[k]).accuracy << "\n";
            d << "\n";
        }
    }
    double lowest = 0;  // the colour scale starts at the lowest A (it can be far below 0)
    for (const auto& c : ours)
        for (const auto& cell : cells) lowest = std::min(lowest, std::floor(match(c.height, cell).accuracy * 10) / 10);
    std::ostringstream hm;
    hm << "set terminal pngcairo size 1100,620 font 'sans,9'\nset output '" << (fig / "accuracy.png.tmp").string() << "'\n"
       << "set title 'accuracy A = 1 - |phi_sim - phi_meas| / phi_meas (bold: fits, A >= 0.85 and a heap; col: a column, fits nothing)' noenhanced\n"
       // a diverging scale from the real minimum: white at the 0.85 reading, red below, blue above
       << "set cbrange [" << lowest << ":1]\nset palette defined (" << lowest << " '#b2182b', " << std::min(0.7, 0.5 * (lowest + 0.85))
       << " '#f4a582', 0.85 '#f7f7f7', 1 '#2166ac')\nset cbtics add (0.85)\nset xtics rotate by -40 ()\nset ytics ()\n"
       << "set xrange [-0.5:" << cells.size() - 0.5 << "]\nset yrange [" << ours.size() - 0.5 << ":-0.5]\n";
    for (std::size_t k = 0; k < cells.size(); ++k)
        hm << "set xtics add ('" << cells[k].soil << " " << cells[k].moisture_band << "' " << k << ")\n";
    for (std::size_t r = 0; r < ours.size(); ++r) hm << "set ytics add ('" << ours[r].id << "' " << r << ")\n";
    for (std::size_t r = 0; r < ours.size(); ++r)
        for (std::size_t k = 0; k < cells.size(); ++k) {
            const double a = match(ours[r].height, cells[k]).accuracy;
            const bool fits = judge(ours[r], cells[k]).fits_paper;
            hm << "set label '" << fixed(a, 2) << (ours[r].all_heaps() ? "" : " col") << "' at " << k << "," << r << " center font ',"
               << (fits ? "9:Bold" : "8") << "' front\n";
        }
    hm << "plot '" << (fig / "accuracy.dat.tmp").string() << "' using 2:1:3 with image notitle\n";
    plot(fig / "accuracy", hm.str());
    write_recommendations(dir, recommend(all, cells), info.scenario);  // RECOMMENDATIONS.md, .csv, .json
}

}  // namespace soildem
