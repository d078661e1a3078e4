// Duration of one binary collision, for choosing time steps (not for verification: the suites use the
// closed forms in verification/closed_forms.hpp). Each normal law states its own (`contact_time`), and so
// may a cohesion law that replaces the normal force; this picks the chosen model's.
//   Rayleigh time of a sphere: T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2(1+nu))
#pragma once

#include "registry.hpp"

#include <cmath>

namespace soildem {

namespace detail {
using TimeFn = double (*)(const PairMaterial&, const PairGeometry&, const InteractionSpec&, double);
template <class Law>
double shortest_branch_time_of(const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, double speed) {
    if constexpr (requires { Law::shortest_branch_time(m, g, spec, speed); }) return Law::shortest_branch_time(m, g, spec, speed);
    else return Law::contact_time(m, g, spec, speed);
}
/// The law's own time if it states one (a normal law always does; a cohesion law that replaces the normal
/// force may), else nullptr.
template <class Law, bool Branch>
constexpr TimeFn time_of() {
    if constexpr (requires { &Law::contact_time; }) return Branch ? &shortest_branch_time_of<Law> : &Law::contact_time;
    else return nullptr;
}
template <bool Branch, class... Laws>
TimeFn time_in(LawList<Laws...>, std::size_t index) {
    static constexpr TimeFn table[] = {time_of<Laws, Branch>()...};
    return table[index];
}
template <bool Branch>
double estimate(const ModelChoice& c, const PairMaterial& m, const PairGeometry& g, const InteractionSpec& spec, double speed) {
    TimeFn f = info(c.cohesion).replaces_normal ? time_in<Branch>(CohesionLaws{}, c.cohesion.index) : nullptr;
    if (!f) f = time_in<Branch>(NormalLaws{}, c.normal.index);
    return f(m, g, spec, speed);
}
}  // namespace detail

/// The model's shortest loading or unloading branch [s]: a law whose contact has a stiffer part (HLS's
/// unloading on K2) states it as `shortest_branch_time`; for the others it is the contact time. The normal
/// law's, or that of a cohesion law that replaces the normal force and states its own (EEPA).
inline double shortest_branch_time_estimate(const ModelChoice& c, const PairMaterial& m, const PairGeometry& g,
                                            const InteractionSpec& spec, double speed) {
    return detail::estimate<true>(c, m, g, spec, speed);
}

/// The model's contact time at impact speed `speed` [s] (the same choice of law).
inline double contact_time_estimate(const ModelChoice& c, const PairMaterial& m, const PairGeometry& g,
                                    const InteractionSpec& spec, double speed) {
    return detail::estimate<false>(c, m, g, spec, speed);
}

inline double rayleigh_time(const Material& m, double radius) {
    const double shear = m.young / (2 * (1 + m.poisson));
    return M_PI * radius * std::sqrt(m.density / shear) / (0.1631 * m.poisson + 0.8766);
}

}  // namespace soildem
