#include "compare.hpp"
#include "text_format.hpp"

#include "report.hpp"
#include "repose/output.hpp"
#include "repose/timing_fields.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace soildem {

namespace {

/// Whether two runs' results agree in every field both have, leaving out the fields that measure the machine
/// rather than the physics, `build` (which build made it: comparing two builds is what compare is for), and
/// `collapsed`, whose meaning changed when heap_state came (a run file written before a new result field existed
/// is still compared on the rest).
bool same_physics(const nlohmann::json& a, const nlohmann::json& b) {
    const nlohmann::json ra = a.value("results", nlohmann::json::object()), rb = b.value("results", nlohmann::json::object());
    for (const auto& [key, value] : ra.items()) {
        if (is_timing_field(key) || is_provenance_field(key) || key == "collapsed") continue;
        if (rb.contains(key) && rb[key] != value) return false;
    }
    return true;
}

}  // namespace

Comparison compare_sweeps(const std::vector<nlohmann::json>& before, const std::vector<nlohmann::json>& after) {
    std::map<std::string, const nlohmann::json*> runs_after;
    for (const auto& r : after) runs_after[r.value("stem", std::string())] = &r;
    const auto old_angles = collect(before), new_angles = collect(after);
    Comparison out;
    std::set<std::string> matched;
    for (const auto& o : old_angles) {
        const CombinationAngles* n = nullptr;
        for (const auto& c : new_angles)
            if (c.combination == o.combination) n = &c;
        if (!n) {
            out.only_before.push_back(o.combination);
            continue;
        }
        matched.insert(o.combination);
        AngleChange a;
        a.id = o.id;
        a.combination = o.combination;
        a.before = o.height;
        a.after = n->height;
        a.change_deg = n->height.mean - o.height.mean;
        a.change_stderr_deg = std::sqrt(o.height.stddev * o.height.stddev / std::max<std::size_t>(o.height.n, 1) +
                                        n->height.stddev * n->height.stddev / std::max<std::size_t>(n->height.n, 1));
        // a change below the reports' printed precision (0.05 deg) is not a move, even when both spreads are
        // smaller still (monolayers: H = d less a contact overlap, sd ~ 0.001 deg)
        a.within_spread = std::abs(a.change_deg) <= std::max(2 * a.change_stderr_deg, kNegligibleChangeDeg);
        a.columns_before = o.collapsed_not;
        a.columns_after = n->collapsed_not;
        for (const auto& r : before) {
            if (r.value("combination", std::string()) != o.combination) continue;
            const auto it = runs_after.find(r.value("stem", std::string()));
            if (it == runs_after.end()) continue;
            ++a.runs_paired;
            if (same_physics(r, *it->second)) ++a.runs_identical;
            const double d = (*it->second)["results"]["angle_height_deg"].get<double>() -
                             r["results"]["angle_height_deg"].get<double>();
            a.largest_run_change_deg = std::max(a.largest_run_change_deg, std::abs(d));
        }
        out.runs_paired += a.runs_paired;
        out.runs_identical += a.runs_identical;
        out.rows.push_back(a);
    }
    for (const auto& c : new_angles)
        if (!matched.count(c.combination)) out.only_after.push_back(c.combination);
    return out;
}

nlohmann::json to_json(const Comparison& c) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& a : c.rows)
        rows.push_back({{"id", a.id}, {"combination", a.combination}, {"before_mean_deg", a.before.mean},
                        {"before_sd_deg", a.before.stddev}, {"before_seeds", a.before.n}, {"after_mean_deg", a.after.mean},
                        {"after_sd_deg", a.after.stddev}, {"after_seeds", a.after.n}, {"change_deg", a.change_deg},
                        {"change_stderr_deg", a.change_stderr_deg}, {"within_spread", a.within_spread},
                        {"columns_before", a.columns_before}, {"columns_after", a.columns_after},
                        {"runs_paired", a.runs_paired}, {"runs_identical", a.runs_identical},
                        {"largest_run_change_deg", a.largest_run_change_deg}});
    return {{"combinations", rows}, {"only_before", c.only_before}, {"only_after", c.only_after},
            {"runs_paired", c.runs_paired}, {"runs_identical", c.runs_identical}};
}

void write_comparison(const std::string& dir, const Comparison& c, const std::string& before_label,
                      const std::string& after_label) {
    std::filesystem::create_directories(dir);
    std::ostringstream md, csv, dat;
    const std::size_t outside = c.outside_spread();
    md << "# Angles before and after\n\nbefore: `" << before_label << "`  \nafter: `" << after_label << "`\n\n"
       << "Height-method angle arctan(2H/D), mean ± sd over seeds. Δ = after − before; s_Δ = √(sd_b²/n_b + sd_a²/n_a); "
          "a change is within the seeds' spread when |Δ| ≤ 2 s_Δ (or |Δ| < 0.05°, below the printed precision). A run is identical when every result but the "
          "timings is bit for bit the same (same combination and seed).\n\n"
       << c.rows.size() << " combinations compared, " << outside << " outside the seeds' spread; " << c.runs_identical
       << " of " << c.runs_paired << " paired runs bit-identical.\n\n"
       << "| id | combination | before [°] | after [°] | Δ [°] | s_Δ [°] | within spread | columns before → after | "
          "identical runs | largest run Δ [°] |\n|---|---|---|---|---|---|---|---|---|---|\n";
    csv << "id,combination,before_mean_deg,before_sd_deg,after_mean_deg,after_sd_deg,change_deg,change_stderr_deg,"
           "within_spread,columns_before,columns_after,runs_paired,runs_identical,largest_run_change_deg\n";
    int k = 0;
    for (const auto& a : c.rows) {
        md << "| " << a.id << " | " << a.combination << " | " << fmt("%.2f", a.before.mean) << " ± "
           << fmt("%.2f", a.before.stddev) << " | " << fmt("%.2f", a.after.mean) << " ± " << fmt("%.2f", a.after.stddev)
           << " | " << fmt("%+.2f", a.change_deg) << " | " << fmt("%.2f", a.change_stderr_deg) << " | "
           << (a.within_spread ? "yes" : "**no**") << " | " << a.columns_before << " → " << a.columns_after << " | "
           << a.runs_identical << "/" << a.runs_paired << " | " << fmt("%.3g", a.largest_run_change_deg) << " |\n";
        csv << a.id << ',' << a.combination << ',' << a.before.mean << ',' << a.before.stddev << ',' << a.after.mean
            << ',' << a.after.stddev << ',' << a.change_deg << ',' << a.change_stderr_deg << ',' << a.within_spread
            << ',' << a.columns_before << ',' << a.columns_after << ',' << a.runs_paired << ',' << a.runs_identical
            << ',' << a.largest_run_change_deg << '\n';
        dat << k++ << ' ' << a.before.mean << ' ' << a.before.stddev << ' ' << a.after.mean << ' ' << a.after.stddev
            << " \"" << a.id << "\"\n";
    }
    for (const auto& name : c.only_before) md << "\nOnly before: " << name;
    for (const auto& name : c.only_after) md << "\nOnly after: " << name;
    md << "\n\n![before and after](compare.png)\n";
    write_file_atomically(dir + "/compare.md", md.str());
    write_file_atomically(dir + "/compare.csv", csv.str());
    const std::string data = dir + "/compare.dat";
    write_file_atomically(data, dat.str());
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,520 font 'DejaVu Sans,11'\nset output '" << dir << "/compare.png.tmp'\n"
       << "set ylabel 'angle arctan(2H/D) [deg]'\nset xtics rotate by -45 noenhanced\nset grid ytics\n"
       << "set key top left\nset xrange [-0.7:" << c.rows.size() - 0.3 << "]\n"
       << "plot '" << data << "' using ($1-0.12):2:3:xtic(6) with yerrorbars pt 7 title 'before (mean ± sd)', "
       << "'' using ($1+0.12):4:5 with yerrorbars pt 5 title 'after (mean ± sd)'\n";
    draw_with_gnuplot(dir + "/compare.png", gp.str(), {data});
}

}  // namespace soildem
