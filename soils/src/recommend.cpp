#include "recommend.hpp"

#include "reach.hpp"
#include "repose/output.hpp"   // write_file_atomically

#include <gsl/gsl_cdf.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace soildem {

double match_probability(const SeedStatistics& s, double lo, double hi) {
    if (s.n < 2) return std::nan("");
    if (s.stddev == 0) return s.mean >= lo && s.mean <= hi ? 1.0 : 0.0;
    const double q = s.stddev * std::sqrt(1 + 1.0 / static_cast<double>(s.n));
    const double nu = static_cast<double>(s.n - 1);
    return gsl_cdf_tdist_P((hi - s.mean) / q, nu) - gsl_cdf_tdist_P((lo - s.mean) / q, nu);
}

namespace {
/// The combinations that made heaps with 2 seeds or more of `angle`, by their probability in the cell, best first
/// (ties keep the given order).
std::vector<RankedCombination> ranked_by(const std::vector<CombinationAngles>& all, const MeasuredCell& cell,
                                         SeedStatistics CombinationAngles::*angle) {
    std::vector<RankedCombination> ranked;
    for (const CombinationAngles& c : all) {
        const SeedStatistics& s = c.*angle;
        if (!c.all_heaps() || s.n < 2) continue;
        ranked.push_back({c.id, c.combination, match_probability(s, cell.angle_min_deg, cell.angle_max_deg), s.mean, s.stddev,
                          s.n, c.unsettled});
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const RankedCombination& a, const RankedCombination& b) { return a.probability > b.probability; });
    return ranked;
}
RankedCombination first(const std::vector<RankedCombination>& v) { return v.empty() ? RankedCombination{} : v.front(); }
}  // namespace

std::vector<CellRecommendation> recommend(const std::vector<CombinationAngles>& all, const std::vector<MeasuredCell>& cells) {
    std::vector<CellRecommendation> out;
    for (const MeasuredCell& cell : cells) {
        CellRecommendation r{cell, ranked_by(all, cell, &CombinationAngles::height), {}, {}, {}};
        for (const CombinationAngles& c : all) {
            if (!c.all_heaps())
                r.excluded.push_back(c.id + " (not a heap in " + std::to_string(c.collapsed_not + c.unknown) + " of " +
                                     std::to_string(c.height.n) + " seeds)");
            else if (c.height.n < 2)
                r.excluded.push_back(c.id + " (fewer than 2 seeds)");
        }
        // the first place by another reading of the angle: the sensitivity to how the angle is read
        r.best_by_apex = first(ranked_by(all, cell, &CombinationAngles::apex));
        r.best_by_flank = first(ranked_by(all, cell, &CombinationAngles::fit));
        out.push_back(r);
    }
    return out;
}

namespace {
std::string fixed(double x, int digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, x);
    return buf;
}
constexpr double kTie = 0.05;  // probabilities within this of the best are reported as tied with it
}  // namespace

void write_recommendations(const std::string& dir, const std::vector<CellRecommendation>& recs, const std::string& scenario) {
    const double reach = reach_deg(ReposeConfig{});  // the paper's geometry
    std::ostringstream md, csv;
    nlohmann::json j = nlohmann::json::array();
    md << "# Which combination for which soil: match probabilities\n\n"
       << "Scenario " << scenario << ". For each measured cell of Table 4 and each combination, P is the probability "
          "that one more run (a new seed) gives a height-method angle inside the cell's measured range, from the seeds' "
          "Student-t predictive distribution (n seeds, mean m, sd s: t with n − 1 degrees of freedom, location m, scale "
          "s √(1 + 1/n)), the measured range taken as exact. Combinations with a column among their seeds are excluded "
          "(listed). The best three per cell are shown; a P within " << fixed(kTie, 2) << " of the best is marked "
          "= (tied with it); a cell where every P is below that says so, and a cell above the test's largest angle "
          "arctan(2 · 60 mm / 130 mm) = " << fixed(reach, 1) << "° is out of reach. Ranges 0.6–2.6° wide against seed sds of 1–2° make most probabilities small: read them "
          "as a ranking with its uncertainty, not as a verdict.\n\n"
       << "| soil | moisture % | measured range (deg) | best | second | third | combinations with P ≥ 0.2, of those that made heaps | excluded (columns) | best by the apex angle | best by the flank angle |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    csv << "soil,moisture_band,angle_min_deg,angle_max_deg,id,combination,seeds,unsettled_seeds,mean_deg,sd_deg,probability,rank\n";
    for (const auto& r : recs) {
        md << "| " << r.cell.soil << " | " << r.cell.moisture_band << " | " << fixed(r.cell.angle_min_deg, 1) << "–"
           << fixed(r.cell.angle_max_deg, 1) << " |";
        const double best = r.ranked.empty() ? 0 : r.ranked.front().probability;
        const bool out_of_reach = r.cell.angle_min_deg > reach;
        for (std::size_t k = 0; k < 3; ++k) {
            if (out_of_reach || best < kTie) {
                md << (k == 0 ? (out_of_reach ? " out of reach (above " + fixed(reach, 1) + "°) |" : " none: every P < " + fixed(kTie, 2) + " |") : " – |");
            } else if (k < r.ranked.size()) {
                const auto& c = r.ranked[k];
                md << " " << c.id << " " << fixed(c.probability, 2) << (k > 0 && best - c.probability <= kTie ? " =" : "")
                   << (c.unsettled ? " †" + std::to_string(c.unsettled) + "/" + std::to_string(c.seeds) : "") << " |";
            } else {
                md << " – |";
            }
        }
        int plausible = 0;
        for (const auto& c : r.ranked) plausible += c.probability >= 0.2;
        const auto other = [&](const RankedCombination& b) {
            if (b.id.empty()) return std::string("–");
            if (out_of_reach || b.probability < kTie) return "none (" + fixed(b.probability, 2) + ")";
            return b.id + " " + fixed(b.probability, 2) + (!r.ranked.empty() && b.id == r.ranked.front().id ? " (same)" : "");
        };
        md << " " << plausible << " of " << r.ranked.size() << " | " << r.excluded.size() << " | " << other(r.best_by_apex) << " | "
           << other(r.best_by_flank) << " |\n";
        nlohmann::json cell = {{"soil", r.cell.soil}, {"moisture_band", r.cell.moisture_band},
                               {"angle_min_deg", r.cell.angle_min_deg}, {"angle_max_deg", r.cell.angle_max_deg},
                               {"excluded", r.excluded}, {"ranked", nlohmann::json::array()},
                               {"best_by_apex", {{"id", r.best_by_apex.id}, {"probability", r.best_by_apex.probability}}},
                               {"best_by_flank", {{"id", r.best_by_flank.id}, {"probability", r.best_by_flank.probability}}}};
        for (std::size_t k = 0; k < r.ranked.size(); ++k) {
            const auto& c = r.ranked[k];
            csv << r.cell.soil << "," << r.cell.moisture_band << "," << r.cell.angle_min_deg << "," << r.cell.angle_max_deg
                << "," << c.id << "," << c.combination << "," << c.seeds << "," << c.unsettled << "," << c.mean << "," << c.sd << ","
                << c.probability << "," << k + 1 << "\n";
            cell["ranked"].push_back({{"id", c.id}, {"combination", c.combination}, {"probability", c.probability},
                                      {"mean_deg", c.mean}, {"sd_deg", c.sd}, {"seeds", c.seeds},
                                      {"unsettled_seeds", c.unsettled}});
        }
        j.push_back(cell);
    }
    int decided = 0, same = 0;  // cells with a first place, and of them those all three readings agree on
    for (const auto& r : recs) {
        if (r.ranked.empty() || r.ranked.front().probability < kTie || r.cell.angle_min_deg > reach) continue;
        ++decided;
        same += r.best_by_apex.id == r.ranked.front().id && r.best_by_flank.id == r.ranked.front().id;
    }
    md << "\nThe first place is the same by the height, apex and flank angles in " << same << " of the " << decided
       << " cells that have one.\n";
    if (!recs.empty() && !recs.front().excluded.empty()) {
        md << "\nExcluded in every cell (columns are censored values, not angles):";
        for (const auto& e : recs.front().excluded) md << " " << e << ";";
        md << "\n";
    }
    int unsettled = 0, seeds = 0;
    if (!recs.empty())
        for (const auto& c : recs.front().ranked) {
            unsettled += c.unsettled;
            seeds += static_cast<int>(c.seeds);
        }
    md << "\n† k/n: k of the n seeds ended their final settle at its cap, the heap still moving (" << unsettled << " of the "
       << seeds << " heap-making seeds here); they are counted, with their angle at the cap, and marked. The last two "
          "columns rank by the apex angle arctan(2 H_apex / D) and by the flank angle (the per-azimuth fit) instead, the "
          "sensitivity to how the angle is read (the paper reads the height method's; \"(same)\": the same first place). These "
          "probabilities hold at the scenario's values of the choices the paper leaves open; how far those choices move the "
          "angle over their plausible ranges, and which of the paper's picks survive them, is `soildem sensitivity`'s study "
          "(paper/sensitivity/sensitivity.md).\n";
    write_file_atomically(dir + "/RECOMMENDATIONS.md", md.str());
    write_file_atomically(dir + "/recommendations.csv", csv.str());
    write_file_atomically(dir + "/recommendations.json", j.dump(1) + "\n");
}

}  // namespace soildem
