#include "report.hpp"

#include "contact_laws/registry.hpp"
#include "repose/output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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

std::vector<CombinationAngles> collect(const std::vector<nlohmann::json>& runs) {
    std::map<std::string, std::vector<const nlohmann::json*>> by;
    for (const auto& r : runs) by[r.value("combination", std::string("?"))].push_back(&r);
    std::vector<CombinationAngles> out;
    for (const auto& row : paper_combinations()) {
        for (const auto& [name, list] : by) {
            if (name.rfind(row.name, 0) != 0) continue;  // "HSD-linear-JKR" or "HSD-linear-JKR+rolling-C"
            CombinationAngles c;
            c.id = row.id;
            c.combination = name;
            std::vector<double> h, f;
            for (const nlohmann::json* r : list) {
                const auto& res = (*r)["results"];
                h.push_back(res["angle_height_deg"].get<double>());
                if (res["angle_fit_deg"].is_number()) f.push_back(res["angle_fit_deg"].get<double>());
                c.collapsed_not += res["collapsed"].get<bool>() ? 0 : 1;
                c.wall_time_s += res["wall_time_s"].get<double>();
            }
            c.height = seed_statistics(h);
            c.fit = seed_statistics(f);
            out.push_back(c);
        }
    }
    return out;
}

namespace {
std::string fixed(double x, int digits = 1) {
    if (!std::isfinite(x)) return "–";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, x);
    return b;
}
std::string cell_name(const MeasuredCell& c) { return c.soil + " " + c.moisture_band + " %"; }

/// Runs a gnuplot script that draws STEM.png.tmp from STEM.dat.tmp; renames the picture into place and removes
/// the scratch files (no half-drawn PNG is ever left under the final name).
void plot(const fs::path& stem, const std::string& script) {
    const std::string gp = stem.string() + ".gp.tmp", png = stem.string() + ".png";
    {
        std::ofstream s(gp);
        s << script;
    }
    if (std::system(("gnuplot '" + gp + "' 2>/dev/null").c_str()) == 0 && fs::exists(png + ".tmp")) fs::rename(png + ".tmp", png);
    fs::remove(stem.string() + ".dat.tmp");
    fs::remove(gp);
}
}  // namespace

void write_report(const std::string& dir, const std::vector<CombinationAngles>& ours,
                  const std::vector<MeasuredCell>& cells, const std::vector<PaperAngle>& paper,
                  const ReportInputs& info) {
    fs::create_directories(fs::path(dir) / "figures");
    std::map<std::string, PaperAngle> paper_by_id;
    for (const auto& p : paper) paper_by_id[p.id] = p;

    std::ostringstream md, t5, acc, t6;
    md << "# soildem study: the 17 combinations against the measured soils\n\n"
       << "Scenario: `" << info.scenario << "`. Produced by `" << info.command << "` (soildem 0.1.0); sweep wall time "
       << fixed(info.sweep_wall_time_s, 0) << " s" << (info.provenance.empty() ? "" : " (" + info.provenance + ")") << ".\n\n"
       << "Accuracy of a combination in a measured cell: **A = 1 − |φ_sim − φ_meas| / φ_meas**, with φ_sim the mean over seeds "
       << "of the height-method angle arctan(2H/D) (the paper's) and φ_meas the cell's mean (Table 4). A combination *fits* a cell "
       << "under the **paper criterion** when A ≥ 0.85 (the paper's \"about 85 %\") and under the **strict criterion** when φ_sim lies "
       << "inside the measured range.\n\n";

    md << "## Our Table 5\n\n| id | combination | φ height (mean ± sd) | φ fit (mean ± sd) | seeds | column stood | paper φ | difference |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    t5 << "id,combination,seeds,angle_height_mean_deg,angle_height_sd_deg,angle_fit_mean_deg,angle_fit_sd_deg,paper_min_deg,paper_max_deg,difference_deg\n";
    for (const auto& c : ours) {
        const auto it = paper_by_id.find(c.id);
        const double pmin = it != paper_by_id.end() ? it->second.min_deg : NAN;
        const double pmax = it != paper_by_id.end() ? it->second.max_deg : NAN;
        const double diff = c.height.mean < pmin ? c.height.mean - pmin : (c.height.mean > pmax ? c.height.mean - pmax : 0.0);
        auto stat = [](const SeedStatistics& s) {
            if (s.n == 0) return std::string("–");
            return fixed(s.mean) + (s.n > 1 ? " ± " + fixed(s.stddev) : std::string());
        };
        md << "| " << c.id << " | " << c.combination << " | " << stat(c.height) << " | " << stat(c.fit) << " | " << c.height.n << " | "
           << c.collapsed_not << " | "
           << (pmin == pmax ? fixed(pmin) : fixed(pmin) + "–" + fixed(pmax)) << " | " << fixed(diff) << " |\n";
        t5 << c.id << "," << c.combination << "," << c.height.n << "," << c.height.mean << "," << c.height.stddev << ","
           << c.fit.mean << "," << c.fit.stddev << "," << pmin << "," << pmax << "," << diff << "\n";
    }
    md << "\nThe difference is measured from the paper's value (or from the nearer end of its range).\n\n";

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
            const Match m = match(c.height, cell);
            md << " " << fixed(m.accuracy, 2) << (m.fits_strict ? "**" : (m.fits_paper ? "*" : "")) << " |";
            acc << c.id << "," << c.combination << "," << cell.soil << "," << cell.moisture_band << "," << m.accuracy << ","
                << m.inside_range << "," << m.z_seeds << "," << m.fits_paper << "," << m.fits_strict << "\n";
            if (m.fits_paper) fits_paper[cell_name(cell)].push_back(c.id);
            if (m.fits_strict) fits_strict[cell_name(cell)].push_back(c.id);
        }
        md << "\n";
    }
    md << "\n`*` fits under the paper criterion (A ≥ 0.85), `**` also inside the measured range.\n\n";

    md << "## Our Table 6: which combinations fit which cell\n\n| soil, moisture | paper criterion (A ≥ 0.85) | strict (inside the range) |\n|---|---|---|\n";
    t6 << "soil,moisture_band,fits_paper,fits_strict\n";
    for (const auto& cell : cells) {
        auto join = [](const std::vector<std::string>& v) {
            std::string s;
            for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
            return s.empty() ? std::string("none") : s;
        };
        const std::string n = cell_name(cell);
        md << "| " << n << " | " << join(fits_paper[n]) << " | " << join(fits_strict[n]) << " |\n";
        t6 << cell.soil << "," << cell.moisture_band << "," << join(fits_paper[n]) << "," << join(fits_strict[n]) << "\n";
    }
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
       << "![angles](figures/angles.png)\n\n![accuracy](figures/accuracy.png)\n";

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
            d << k << " \"" << ours[k].id << "\" " << ours[k].height.mean << " " << ours[k].height.stddev << " "
              << (it != paper_by_id.end() ? 0.5 * (it->second.min_deg + it->second.max_deg) : NAN) << "\n";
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
    gp << "plot '" << dat << "' using 1:3:4:xtic(2) with yerrorbars pt 7 lc rgb '#1f4e9a' title 'soildem (mean ± sd)', '" << dat
       << "' using 1:5 with points pt 4 ps 1.3 lc rgb '#c0392b' title 'paper (Table 5)'\n";
    plot(fig / "angles", gp.str());

    // heat map of the accuracy: combinations down, measured cells across, A clipped to [0, 1]
    {
        std::ofstream d(fig / "accuracy.dat.tmp");
        for (std::size_t r = 0; r < ours.size(); ++r) {
            for (std::size_t k = 0; k < cells.size(); ++k)
                d << r << " " << k << " " << std::clamp(match(ours[r].height, cells[k]).accuracy, 0.0, 1.0) << "\n";
            d << "\n";
        }
    }
    std::ostringstream hm;
    hm << "set terminal pngcairo size 1100,620 font 'sans,9'\nset output '" << (fig / "accuracy.png.tmp").string() << "'\n"
       << "set title 'accuracy A = 1 - |phi_sim - phi_meas| / phi_meas (bold: A >= 0.85)' noenhanced\nset cbrange [0:1]\n"
       << "set palette defined (0 '#b2182b', 0.7 '#f7f7f7', 0.85 '#92c5de', 1 '#2166ac')\nset xtics rotate by -40 ()\nset ytics ()\n"
       << "set xrange [-0.5:" << cells.size() - 0.5 << "]\nset yrange [" << ours.size() - 0.5 << ":-0.5]\n";
    for (std::size_t k = 0; k < cells.size(); ++k)
        hm << "set xtics add ('" << cells[k].soil << " " << cells[k].moisture_band << "' " << k << ")\n";
    for (std::size_t r = 0; r < ours.size(); ++r) hm << "set ytics add ('" << ours[r].id << "' " << r << ")\n";
    for (std::size_t r = 0; r < ours.size(); ++r)
        for (std::size_t k = 0; k < cells.size(); ++k) {
            const double a = match(ours[r].height, cells[k]).accuracy;
            hm << "set label '" << fixed(a, 2) << "' at " << k << "," << r << " center font '," << (a >= 0.85 ? "9:Bold" : "8")
               << "' front\n";
        }
    hm << "plot '" << (fig / "accuracy.dat.tmp").string() << "' using 2:1:3 with image notitle\n";
    plot(fig / "accuracy", hm.str());
}

}  // namespace soildem
