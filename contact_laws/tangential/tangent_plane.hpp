// Keeps a stored tangential vector (spring force, displacement or moment) in the current tangent plane:
// the contact frame turns as the bodies move, so the stored vector is projected onto the new plane and
// rescaled to its old length (frame rotation must not change the spring's energy).
#pragma once

#include "../kinematics.hpp"

namespace soildem {

/// V: a Vec3 (one contact) or a pack's V3P (one per lane; lanes.hpp): the same operations in the same order.
template <class V>
inline void rotate_onto_plane(V& v, const V& n) {
    using T = decltype(v.dot(n));
    const T out = v.dot(n);
    const auto keep = out == 0;
    if (all(keep)) return;
    const T before = v.squaredNorm();
    const T after = before - out * out;
    const auto flat = after <= 0;
    // |v| restored: sqrt(before/after) = sqrt(1 + q), q = out^2/after; the frame turns by ~w dt per step, so
    // q is tiny and 1 + q/2 - q^2/8 is exact to rounding for q < 1e-4 (no sqrt, no division in the common case)
    if (all(flat | keep)) {  // one contact: flat (nothing to restore)
        v = select(keep, v, V(v - out * n));
        return;
    }
    const T q = out * out / after;
    const T scale = pick(q < 1e-4, [&] { return T(1 + q * (0.5 - 0.125 * q)); }, [&] { return T(sqrt(1 + q)); });
    v = select(keep, v, V((v - out * n) * select(flat, T(1), scale)));
}

}  // namespace soildem
