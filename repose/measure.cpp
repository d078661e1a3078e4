#include "measure.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <limits>

namespace soildem {

HeapMeasurement measure_heap(const std::vector<Vec3>& position, const std::vector<double>& radius,
                             const HeapGeometry& g, std::size_t spilled) {
    HeapMeasurement m;
    const double d = g.particle_diameter, base_r = 0.5 * g.base_diameter;
    const double bin = 0.5 * d;
    const int bins = static_cast<int>(std::ceil(base_r / bin));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.profile_r.resize(bins);
    m.profile_z.assign(bins, nan);
    for (int b = 0; b < bins; ++b) m.profile_r[b] = (b + 0.5) * bin;
    double outermost = 0;
    for (std::size_t i = 0; i < position.size(); ++i) {
        const Vec3& x = position[i];
        const double R = radius[i];
        const double r = std::hypot(x.x(), x.y()), top = x.z() + R;
        outermost = std::max(outermost, r + R);
        if (r <= d) m.height = std::max(m.height, top);
        // the sphere's upper surface over every bin it spans (a bin near the axis is a small annulus that
        // few centres fall in; without this its "highest particle" could be a low one)
        const int b0 = std::max(0, static_cast<int>((r - R) / bin)), b1 = std::min(bins - 1, static_cast<int>((r + R) / bin));
        for (int b = b0; b <= b1; ++b) {
            const double off = m.profile_r[b] - r;
            if (std::abs(off) > R) continue;
            const double z = x.z() + std::sqrt(R * R - off * off);
            if (!(z <= m.profile_z[b])) m.profile_z[b] = z;
        }
    }
    m.angle_height_deg = std::atan(2 * m.height / g.base_diameter) * 180 / M_PI;
    m.reached_base_edge = spilled > 0 || outermost > base_r - d;
    m.collapsed = m.height < 0.9 * g.fill_height;

    double top = 0, r_peak = 0;
    for (int b = 0; b < bins; ++b)
        if (m.profile_z[b] > top) {
            top = m.profile_z[b];
            r_peak = m.profile_r[b];
        }
    std::vector<double> rs, zs;
    for (int b = 0; b < bins; ++b) {  // the flank: outside the peak, between 20 % and 80 % of its height
        const double z = m.profile_z[b];
        if (m.profile_r[b] > r_peak && z >= 0.2 * top && z <= 0.8 * top) {
            rs.push_back(m.profile_r[b]);
            zs.push_back(z);
        }
    }
    m.fit_points = static_cast<int>(rs.size());
    if (rs.size() >= 3) {
        double c0, c1, cov00, cov01, cov11, sumsq;
        gsl_fit_linear(rs.data(), 1, zs.data(), 1, rs.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
        const double dof = static_cast<double>(rs.size()) - 2;
        (void)sumsq;
        const double var_b = dof > 0 ? cov11 : 0;  // gsl estimates it from the scatter about the line
        m.fit_intercept = c0;
        m.fit_slope = c1;
        m.angle_fit_deg = std::atan(-c1) * 180 / M_PI;
        m.angle_fit_stderr_deg = std::sqrt(var_b) / (1 + c1 * c1) * 180 / M_PI;
        m.fit_r_min = *std::min_element(rs.begin(), rs.end());
        m.fit_r_max = *std::max_element(rs.begin(), rs.end());
    } else {
        m.angle_fit_deg = nan;
        m.angle_fit_stderr_deg = nan;
    }
    return m;
}

}  // namespace soildem
