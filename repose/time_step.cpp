#include "repose.hpp"

#include "contact_laws/contact_time.hpp"

#include <algorithm>

namespace soildem {

namespace {

/// Shortest contact time over particle-particle, particle-cylinder and particle-base contacts of the
/// smallest particles (the lightest are the fastest).
double shortest_contact_time(const ReposeConfig& c) {
    const double d = c.geometry.particle_diameter * (1 - c.geometry.size_spread);
    const double r = 0.5 * d, m = c.particle.density * M_PI * d * d * d / 6;
    const double v = c.numerics.design_speed;
    const PairGeometry pp = sphere_sphere(r, m, r, m), pw = sphere_wall(r, m);
    return std::min({contact_time_estimate(c.model.normal, mix(c.particle, c.particle), pp, c.particle_particle, v),
                     contact_time_estimate(c.model.normal, mix(c.particle, c.cylinder_wall), pw, c.particle_cylinder, v),
                     contact_time_estimate(c.model.normal, mix(c.particle, c.base_wall), pw, c.particle_base, v)});
}

}  // namespace

double time_step_bound(const ReposeConfig& c) { return shortest_contact_time(c) / 10; }

double automatic_time_step(const ReposeConfig& c) {
    double dt = shortest_contact_time(c) / c.numerics.steps_per_contact;
    if (info(c.model.normal).hertzian)  // a Hertz contact is an elastic continuum: its Rayleigh time bounds dt
        dt = std::min(dt, 0.2 * rayleigh_time(c.particle, 0.5 * c.geometry.particle_diameter * (1 - c.geometry.size_spread)));
    return dt;
}

}  // namespace soildem
