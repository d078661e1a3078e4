#include "measure.hpp"

#include <gsl/gsl_fit.h>
#include <gsl/gsl_sf_legendre.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace soildem {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Line {
    double intercept = kNaN, slope = kNaN, slope_stderr = kNaN, r_min = 0, r_max = 0;
    int points = 0;
};

/// The flank line of one profile: bins outside its peak whose height lies within [20 %, 80 %] of the peak.
Line flank_line(const std::vector<double>& r, const std::vector<double>& z) {
    double top = 0, r_peak = 0;
    for (std::size_t b = 0; b < r.size(); ++b)
        if (z[b] > top) {
            top = z[b];
            r_peak = r[b];
        }
    std::vector<double> rs, zs;
    for (std::size_t b = 0; b < r.size(); ++b)
        if (r[b] > r_peak && z[b] >= 0.2 * top && z[b] <= 0.8 * top) {
            rs.push_back(r[b]);
            zs.push_back(z[b]);
        }
    Line l;
    l.points = static_cast<int>(rs.size());
    if (rs.size() < 3) return l;
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(rs.data(), 1, zs.data(), 1, rs.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    l.intercept = c0;
    l.slope = c1;
    l.slope_stderr = rs.size() > 2 ? std::sqrt(cov11) : 0;  // gsl estimates it from the scatter about the line
    l.r_min = rs.front();
    l.r_max = rs.back();
    return l;
}

double deg(double rad) { return rad * 180 / M_PI; }

/// Horizontal distance from the point (rho, alpha) to the polar cell [r0, r1] x [t0, t0 + width].
double distance_to_cell(double rho, double alpha, double r0, double r1, double t0, double width) {
    double rel = std::fmod(alpha - t0, 2 * M_PI);
    if (rel < 0) rel += 2 * M_PI;
    if (rel <= width) return std::max({0.0, r0 - rho, rho - r1});
    double best = std::numeric_limits<double>::infinity();
    for (double edge : {t0, t0 + width}) {  // the nearest point of a radial edge segment
        const double c = std::cos(alpha - edge);
        const double t = std::clamp(rho * c, r0, r1);
        best = std::min(best, std::sqrt(std::max(0.0, rho * rho + t * t - 2 * rho * t * c)));
    }
    return best;
}

}  // namespace

const char* to_string(HeapState s) {
    switch (s) {
        case HeapState::heap: return "heap";
        case HeapState::sagged_column: return "sagged_column";
        case HeapState::standing_column: return "standing_column";
    }
    return "?";
}

double heap_height(const std::vector<Vec3>& position, const std::vector<double>& radius, double particle_diameter) {
    double h = 0;
    for (std::size_t i = 0; i < position.size(); ++i)
        if (std::hypot(position[i].x(), position[i].y()) <= particle_diameter) h = std::max(h, position[i].z() + radius[i]);
    return h;
}

HeapMeasurement measure_heap(const std::vector<Vec3>& position, const std::vector<double>& radius,
                             const HeapGeometry& g, std::size_t spilled, double carried_fraction) {
    HeapMeasurement m;
    const double d = g.particle_diameter, base_r = 0.5 * g.base_diameter, cyl_r = 0.5 * g.cylinder_diameter;
    const double bin = 0.5 * d, sector = 2 * M_PI / kSectors;
    const int bins = static_cast<int>(std::ceil(base_r / bin));
    m.profile_r.resize(bins);
    m.profile_z.assign(bins, kNaN);
    for (int b = 0; b < bins; ++b) m.profile_r[b] = (b + 0.5) * bin;
    std::vector<std::array<double, kSectors>> cell(bins);
    for (auto& c : cell) c.fill(kNaN);
    double outermost = 0;
    std::size_t outside = 0;
    m.height = heap_height(position, radius, d);
    for (std::size_t i = 0; i < position.size(); ++i) {
        const Vec3& x = position[i];
        const double R = radius[i];
        const double r = std::hypot(x.x(), x.y()), alpha = std::atan2(x.y(), x.x());
        outermost = std::max(outermost, r + R);
        outside += r > cyl_r;
        // the sphere's upper surface over every bin (and sector cell) it spans: a bin near the axis is a small
        // annulus that few centres fall in; without this its "highest particle" could be a low one
        const int b0 = std::max(0, static_cast<int>((r - R) / bin)), b1 = std::min(bins - 1, static_cast<int>((r + R) / bin));
        for (int b = b0; b <= b1; ++b) {
            const double off = m.profile_r[b] - r;
            if (std::abs(off) <= R) {
                const double z = x.z() + std::sqrt(R * R - off * off);
                if (!(z <= m.profile_z[b])) m.profile_z[b] = z;
            }
            for (int s = 0; s < kSectors; ++s) {
                // on the bin-centre arc, like the envelope profile: over the whole bin, the maximum of a flank
                // would be its inner edge, half a bin higher than the surface at the centre
                const double dist = distance_to_cell(r, alpha, m.profile_r[b], m.profile_r[b], s * sector - M_PI, sector);
                if (dist > R) continue;
                const double z = x.z() + std::sqrt(R * R - dist * dist);
                if (!(z <= cell[b][s])) cell[b][s] = z;
            }
        }
    }
    m.angle_height_deg = height_method_angle_deg(m.height, g.base_diameter);
    m.reached_base_edge = spilled > 0 || outermost > base_r - d;
    m.outside_footprint_fraction = position.empty() ? 0 : static_cast<double>(outside) / position.size();

    const Line env = flank_line(m.profile_r, m.profile_z);  // (b) the upper envelope
    m.fit_points = env.points;
    m.fit_intercept = env.points >= 3 ? env.intercept : 0;
    m.fit_slope = env.points >= 3 ? env.slope : 0;
    m.fit_r_min = env.r_min;
    m.fit_r_max = env.r_max;
    m.angle_fit_deg = deg(std::atan(-env.slope));
    m.angle_fit_stderr_deg = deg(env.slope_stderr / (1 + env.slope * env.slope));

    // (c) per sector; (d) the azimuth-averaged surface, an empty cell being the bare base
    m.profile_mean.assign(bins, 0);
    m.profile_sd.assign(bins, 0);
    for (int b = 0; b < bins; ++b) {
        double s1 = 0, s2 = 0;
        for (double z : cell[b]) {
            const double v = std::isnan(z) ? 0 : z;
            s1 += v;
            s2 += v * v;
        }
        m.profile_mean[b] = s1 / kSectors;
        m.profile_sd[b] = std::sqrt(std::max(0.0, (s2 - s1 * s1 / kSectors) / (kSectors - 1)));
    }
    std::vector<double> angles, intercepts;
    for (int s = 0; s < kSectors; ++s) {
        std::vector<double> r, z;
        for (int b = 0; b < bins; ++b)
            if (!std::isnan(cell[b][s])) {
                r.push_back(m.profile_r[b]);
                z.push_back(cell[b][s]);
            }
        const Line l = flank_line(r, z);
        if (l.points < 3) continue;
        angles.push_back(deg(std::atan(-l.slope)));
        intercepts.push_back(l.intercept);
    }
    auto mean_sd = [](const std::vector<double>& v) {
        if (v.empty()) return std::pair{kNaN, kNaN};
        const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
        double ss = 0;
        for (double x : v) ss += (x - mean) * (x - mean);
        return std::pair{mean, v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : kNaN};
    };
    m.flank_sectors = static_cast<int>(angles.size());
    std::tie(m.angle_flank_deg, m.angle_flank_sd_deg) = mean_sd(angles);
    const auto [apex, apex_sd] = mean_sd(intercepts);
    m.apex_height = apex;
    m.apex_height_stderr = intercepts.size() > 1 ? apex_sd / std::sqrt(static_cast<double>(intercepts.size())) : kNaN;
    m.angle_apex_deg = height_method_angle_deg(apex, g.base_diameter);
    const double c = std::cos(std::atan(2 * apex / g.base_diameter));
    m.angle_apex_stderr_deg = deg(2 * m.apex_height_stderr / g.base_diameter * c * c);

    // the heap's own edge: where the averaged surface falls through half a diameter (linear between bins)
    const double z_edge = 0.5 * d;
    m.base_radius = 0;
    for (int b = bins - 1; b >= 0; --b)
        if (m.profile_mean[b] >= z_edge) {
            const double z1 = b + 1 < bins ? m.profile_mean[b + 1] : 0;
            const double r1 = b + 1 < bins ? m.profile_r[b + 1] : base_r;
            m.base_radius = m.profile_r[b] + (r1 - m.profile_r[b]) * (m.profile_mean[b] - z_edge) / (m.profile_mean[b] - z1);
            break;
        }
    m.angle_base_deg = !m.reached_base_edge && m.base_radius > 0 && m.height > z_edge
                           ? deg(std::atan((m.height - z_edge) / m.base_radius))
                           : kNaN;

    // (e) the state
    double area = 0, weighted = 0;
    for (int b = 0; b < bins && m.profile_r[b] < cyl_r; ++b) {
        area += m.profile_r[b];
        weighted += m.profile_r[b] * m.profile_mean[b];
    }
    m.flatness = m.height > 0 && area > 0 ? weighted / area / m.height : 0;
    if (carried_fraction > kCarriedColumn) m.state = HeapState::standing_column;
    else if (m.outside_footprint_fraction < kColumnOutsideFlowed ||
             (m.flatness >= kColumnFlatness && m.outside_footprint_fraction < kColumnOutside))
        m.state = m.height >= kStandingHeight * g.fill_height ? HeapState::standing_column : HeapState::sagged_column;
    else m.state = HeapState::heap;
    m.collapsed = m.state == HeapState::heap;
    return m;
}

/// Q6 = sqrt(4 pi / 13 sum_{m=-6..6} |(1/N) sum_b Y_6m(n_b)|^2); Y_6,-m = (-1)^m conj(Y_6m) gives |S_-m| = |S_m|.
double order_q6(const std::vector<Vec3>& bonds) {
    if (bonds.empty()) return 0;
    std::array<double, 7> re{}, im{};
    for (const Vec3& b : bonds) {
        const double ct = std::clamp(b.z(), -1.0, 1.0), phi = std::atan2(b.y(), b.x());
        for (int m = 0; m <= 6; ++m) {
            const double plm = gsl_sf_legendre_sphPlm(6, m, ct);  // includes sqrt((2l+1)/4pi (l-m)!/(l+m)!)
            re[m] += plm * std::cos(m * phi);
            im[m] += plm * std::sin(m * phi);
        }
    }
    double sum = re[0] * re[0] + im[0] * im[0];
    for (int m = 1; m <= 6; ++m) sum += 2 * (re[m] * re[m] + im[m] * im[m]);
    const double nb = static_cast<double>(bonds.size());
    return std::sqrt(4 * M_PI / 13 * sum) / nb;
}

PackingMeasurement measure_packing(const std::vector<Vec3>& position, const std::vector<double>& radius,
                                   double density, double cylinder_radius, double fill_height, double d) {
    PackingMeasurement p;
    const std::size_t n = position.size();
    for (std::size_t i = 0; i < n; ++i) p.mass_kg += density * 4.0 / 3.0 * M_PI * std::pow(radius[i], 3);
    const double r_in = cylinder_radius - 1.5 * d, z_lo = 1.5 * d, z_hi = fill_height - 1.5 * d;
    if (r_in <= 0 || z_hi <= z_lo) return p;
    auto interior = [&](const Vec3& x) { return std::hypot(x.x(), x.y()) < r_in && x.z() > z_lo && x.z() < z_hi; };

    // solid fraction: grid points of the interior covered by a sphere (spacing d/16, coarser for very large
    // packings so the grid stays below 2e7 points), one bit a point: as bytes, this one measurement was the
    // run's largest allocation below 10^5 spheres (20 MB of a 10^4-sphere run's 38 MB heap peak, massif)
    const double volume = M_PI * r_in * r_in * (z_hi - z_lo);
    const double h = std::max(d / 16, std::cbrt(volume / 2e7));
    const int nxy = static_cast<int>(std::ceil(2 * r_in / h)), nz = static_cast<int>(std::ceil((z_hi - z_lo) / h));
    auto coord = [&](int k, double lo) { return lo + (k + 0.5) * h; };
    std::vector<bool> covered(static_cast<std::size_t>(nxy) * nxy * nz, false);
    double r_max = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& c = position[i];
        const double R = radius[i];
        r_max = std::max(r_max, R);
        const int x0 = std::max(0, static_cast<int>((c.x() - R + r_in) / h)), x1 = std::min(nxy - 1, static_cast<int>((c.x() + R + r_in) / h));
        const int y0 = std::max(0, static_cast<int>((c.y() - R + r_in) / h)), y1 = std::min(nxy - 1, static_cast<int>((c.y() + R + r_in) / h));
        const int k0 = std::max(0, static_cast<int>((c.z() - R - z_lo) / h)), k1 = std::min(nz - 1, static_cast<int>((c.z() + R - z_lo) / h));
        for (int k = k0; k <= k1; ++k)
            for (int jy = y0; jy <= y1; ++jy)
                for (int jx = x0; jx <= x1; ++jx) {
                    const Vec3 q(coord(jx, -r_in), coord(jy, -r_in), coord(k, z_lo));
                    if ((q - c).squaredNorm() <= R * R) covered[(static_cast<std::size_t>(k) * nxy + jy) * nxy + jx] = true;
                }
    }
    std::size_t inside = 0, hit = 0;
    for (int k = 0; k < nz; ++k)
        for (int jy = 0; jy < nxy; ++jy)
            for (int jx = 0; jx < nxy; ++jx) {
                const double x = coord(jx, -r_in), y = coord(jy, -r_in);
                if (x * x + y * y >= r_in * r_in) continue;
                ++inside;
                hit += covered[(static_cast<std::size_t>(k) * nxy + jy) * nxy + jx];
            }
    p.solid_fraction = inside ? static_cast<double>(hit) / inside : 0;

    // contacts: touching pairs, found through a hashed cell list of cell size 2 r_max
    const double cell = 2 * r_max;
    auto key = [&](const Vec3& x) {
        return std::array<long, 3>{static_cast<long>(std::floor(x.x() / cell)), static_cast<long>(std::floor(x.y() / cell)),
                                   static_cast<long>(std::floor(x.z() / cell))};
    };
    std::map<std::array<long, 3>, std::vector<std::size_t>> cells;
    for (std::size_t i = 0; i < n; ++i) cells[key(position[i])].push_back(i);
    std::vector<Vec3> bonds;
    std::size_t contacts = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool in_i = interior(position[i]);
        p.interior_particles += in_i;
        const auto c = key(position[i]);
        for (long dz = -1; dz <= 1; ++dz)
            for (long dy = -1; dy <= 1; ++dy)
                for (long dx = -1; dx <= 1; ++dx) {
                    const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
                    if (it == cells.end()) continue;
                    for (std::size_t j : it->second) {
                        if (j <= i) continue;
                        const Vec3 b = position[j] - position[i];
                        const double reach = radius[i] + radius[j];
                        if (b.squaredNorm() >= reach * reach) continue;
                        const bool in_j = interior(position[j]);
                        contacts += in_i + in_j;
                        if (in_i || in_j) bonds.push_back(b.normalized());
                    }
                }
    }
    p.coordination = p.interior_particles ? static_cast<double>(contacts) / p.interior_particles : 0;
    p.interior_bonds = bonds.size();
    p.order_q6 = order_q6(bonds);
    return p;
}

double height_method_angle_deg(double height_m, double base_diameter_m) {
    return std::atan(2 * height_m / base_diameter_m) * 180 / M_PI;
}

}  // namespace soildem
