// Damping coefficients that make the normal laws return the requested restitution exactly.
#include "hertz_spring_dashpot.hpp"
#include "linear_spring_dashpot.hpp"

#include <map>
#include <mutex>
#include <utility>

namespace soildem {

namespace {

/// Bisection for a decreasing function g on [lo, hi]: returns x with g(x) = target.
template <class G>
double bisect_decreasing(G&& g, double target, double lo, double hi, int iterations = 200) {
    for (int i = 0; i < iterations && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (g(mid) > target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Restitution of the clipped linear spring-dashpot for damping ratio zeta (Schwager & Poeschel 2007).
double lsd_clipped_restitution(double zeta) {
    const double w = std::sqrt(1 - zeta * zeta);  // in units of w0
    const double tc = (M_PI - std::atan2(2 * zeta * w, w * w - zeta * zeta)) / w;
    return std::exp(-zeta * tc);
}

}  // namespace

double LinearSpringDashpot::damping_ratio(double eps, bool clip) {
    require(eps > 0 && eps <= 1, "restitution", eps, "(0, 1]");
    if (eps == 1) return 0;
    const double l = std::log(eps);
    if (!clip) return -l / std::sqrt(M_PI * M_PI + l * l);
    require(eps > std::exp(-2.0) * (1 + 1e-9), "restitution (LSD with lsd_clip_tension)", eps,
            "(exp(-2) = 0.1353, 1]: a clipped linear dashpot cannot dissipate more");
    return bisect_decreasing(lsd_clipped_restitution, eps, 0.0, 1.0 - 1e-12);
}

double HertzSpringDashpot::restitution_for(double alpha, bool clip) {
    // x'' = -max(0, x^1.5 + alpha x^0.25 x'), x(0) = 0, x'(0) = 1; the collision ends when the force
    // vanishes on the way out (or the overlap does); the rebound speed is then -x'. Unclipped: without the
    // max, ending when the overlap does.
    auto accel = [alpha, clip](double x, double v) {
        if (x <= 0) return 0.0;
        const double f = x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v;
        return f > 0 || !clip ? -f : 0.0;
    };
    const double h = 2e-4;
    double x = 0, v = 1;
    for (int step = 0; step < 10000000; ++step) {
        const double k1x = v, k1v = accel(x, v);
        const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
        x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (v < 0 && (x <= 0 || (clip && accel(x, v) == 0.0))) return -v;
    }
    return 0;
}

double HertzSpringDashpot::damping_coefficient(double eps, bool clip) {
    require(eps > 0 && eps <= 1, "restitution", eps, "(0, 1]");
    if (eps == 1) return 0;
    static std::mutex mutex;
    static std::map<std::pair<double, bool>, double> cache;  // built once per run and per eps
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find({eps, clip}); it != cache.end()) return it->second;
    const double l = std::log(eps);
    const double unclipped = std::sqrt(5.0) * -l / std::sqrt(M_PI * M_PI + l * l);
    // the clip raises eps at a given alpha, so the clipped alpha lies above the unclipped estimate
    double lo = clip ? unclipped : 0, hi = std::max(2 * unclipped, 1.0);
    while (restitution_for(hi, clip) > eps) {
        hi *= 2;
        require(hi < 1e6, "restitution", eps, "(0, 1] reachable by the Hertz dashpot (HSD)");
    }
    const double alpha = bisect_decreasing([clip](double a) { return restitution_for(a, clip); }, eps, lo, hi, 60);
    cache.emplace(std::pair{eps, clip}, alpha);
    return alpha;
}

}  // namespace soildem
