// Duration of one binary collision, for choosing time steps (not for verification: the suites use the
// closed forms in verification/closed_forms.hpp).
//   HSD: elastic Hertz t_c = 2.868266 (m*^2 / (R* E*^2 v))^(1/5) at impact speed v (Johnson 1985)
//   LSD: undamped pi sqrt(m*/K);  HLS: pi sqrt(m*/K2) with the stiffer unloading branch K2 = K/eps^2
//   Rayleigh time of a sphere: T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2(1+nu))
#pragma once

#include "registry.hpp"

#include <cmath>

namespace soildem {

inline double contact_time_estimate(NormalKind normal, const PairMaterial& m, const PairGeometry& g,
                                    const InteractionSpec& spec, double speed) {
    if (normal == NormalKind::HSD)
        return 2.868266 * std::pow(g.mass_eff * g.mass_eff / (g.radius_eff * m.young_eff * m.young_eff * speed), 0.2);
    double k = linear_stiffness(m, g, spec);
    if (normal == NormalKind::HLS) k /= spec.restitution * spec.restitution;
    return M_PI * std::sqrt(g.mass_eff / k);
}

inline double rayleigh_time(const Material& m, double radius) {
    const double shear = m.young / (2 * (1 + m.poisson));
    return M_PI * radius * std::sqrt(m.density / shear) / (0.1631 * m.poisson + 0.8766);
}

}  // namespace soildem
