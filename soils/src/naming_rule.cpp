#include "naming_rule.hpp"
#include "text_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace soildem {

namespace {

constexpr double kClose = 2;  // BIC units: "not worth more than a bare mention"

}  // namespace

double expected_separation(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& sigma) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]) / (sigma[i] * sigma[i]);
    const double n = static_cast<double>(a.size());
    return n * std::log1p(d / n);
}

std::vector<double> diagnose_noise_sd(const std::vector<double>& sim_sd, int seeds, const std::vector<double>& measured_min,
                                      const std::vector<double>& measured_max) {
    std::vector<double> s(sim_sd.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double range = measured_range_sd(measured_min[i], measured_max[i]);
        s[i] = std::max(0.01, std::sqrt(sim_sd[i] * sim_sd[i] / seeds + range * range));
    }
    return s;
}

NamingDecision decide(const std::vector<RuleCandidate>& tried, double bic_threshold, double gap_before_deg,
                      const std::vector<double>& sigma) {
    NamingDecision d;
    if (tried.empty()) {
        d.reason = "no candidate could be tried";
        return d;
    }
    std::vector<const RuleCandidate*> order;
    for (const auto& c : tried) order.push_back(&c);
    std::stable_sort(order.begin(), order.end(), [](auto* x, auto* y) { return x->bic < y->bic; });
    const RuleCandidate& b = *order.front();
    if (b.delta_bic > bic_threshold) {
        const std::string evidence = fmt("%.0f", -bic_threshold) + " that strong evidence needs; stop";
        d.reason = "none: the best candidate, " + b.name +
                   (b.delta_bic <= 0 ? ", lowers BIC by " + fmt("%.1f", -b.delta_bic) + ", less than the " + evidence
                                     : ", raises BIC by " + fmt("%.1f", b.delta_bic) + ", against a fall of the " + evidence);
        return d;
    }
    std::vector<const RuleCandidate*> close;
    for (std::size_t k = 1; k < order.size(); ++k)
        if (order[k]->bic - b.bic < kClose) close.push_back(order[k]);
    // 4. twins: the data cannot tell them from b even in principle
    std::string twins_text;
    for (const RuleCandidate* c : close) {
        const double e = expected_separation(b.prediction_deg, c->prediction_deg, sigma);
        if (e >= kClose) continue;
        if (d.indistinguishable.empty()) d.indistinguishable.push_back(b.name);
        d.indistinguishable.push_back(c->name);
        twins_text += ", " + c->name + " (BIC " + fmt("%+.1f", c->bic - b.bic) + ", expected separation " + fmt("%.2f", e) + ")";
    }
    if (!d.indistinguishable.empty()) {
        d.named = "ambiguous";
        d.reason = "ambiguous: " + b.name + " (delta BIC " + fmt("%.1f", b.delta_bic) + ") and" + twins_text.substr(1) +
                   " fit within 2 BIC units and predict these conditions alike within their noise (an expected BIC "
                   "difference below 2 between them): these data cannot tell them apart; stop";
        return d;
    }
    // 5. the held-out error breaks a tie, among candidates that pass the threshold themselves
    const RuleCandidate* named = &b;
    for (const RuleCandidate* c : close)
        if (c->delta_bic <= bic_threshold && std::isfinite(c->loso_rmse_deg) && c->loso_rmse_deg < named->loso_rmse_deg) named = c;
    const RuleCandidate* rival = named != &b ? &b : close.empty() ? nullptr : close.front();
    // 6. it must predict soils it was not fitted to
    if (std::isfinite(named->loso_rmse_deg) && named->loso_rmse_deg >= gap_before_deg) {
        d.reason = "none: " + named->name + " fits (delta BIC " + fmt("%.1f", named->delta_bic) +
                   ") but does not predict held-out soils (LOSO RMSE " + fmt("%.2f", named->loso_rmse_deg) + " deg >= " +
                   fmt("%.2f", gap_before_deg) + " deg now); stop";
        return d;
    }
    d.named = named->name;
    if (rival) {
        d.rival = rival->name;
        d.rival_separation = expected_separation(named->prediction_deg, rival->prediction_deg, sigma);
    }
    return d;
}

NamingDecision confirm_in_runs(NamingDecision d, double delta_bic_interpolated, double delta_bic_runs, double bic_threshold) {
    if (d.named == "none" || d.named == "ambiguous" || delta_bic_runs <= bic_threshold) return d;
    d.unconfirmed = d.named;
    d.named = "none";
    d.reason = "none: " + d.unconfirmed + " passed on the interpolant between grid points (delta BIC " +
               fmt("%.1f", delta_bic_interpolated) + ") but not in new runs at its strength (" +
               (std::isnan(delta_bic_runs) ? std::string("they went unstable") : "delta BIC " + fmt("%.1f", delta_bic_runs)) +
               ", the threshold " + fmt("%g", bic_threshold) + "): not confirmed; stop";
    return d;
}

}  // namespace soildem
