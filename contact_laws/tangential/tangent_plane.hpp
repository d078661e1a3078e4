// Keeps a stored tangential vector (spring force, displacement or moment) in the current tangent plane:
// the contact frame turns as the bodies move, so the stored vector is projected onto the new plane and
// rescaled to its old length (frame rotation must not change the spring's energy).
#pragma once

#include "../kinematics.hpp"

namespace soildem {

inline void rotate_onto_plane(Vec3& v, const Vec3& n) {
    const double out = v.dot(n);
    if (out == 0) return;
    const double before = v.squaredNorm();
    v -= out * n;
    const double after = before - out * out;
    if (after <= 0) return;
    // |v| restored: sqrt(before/after) = sqrt(1 + q), q = out^2/after; the frame turns by ~w dt per step, so
    // q is tiny and 1 + q/2 - q^2/8 is exact to rounding for q < 1e-4 (no sqrt, no division in the common case)
    const double q = out * out / after;
    v *= q < 1e-4 ? 1 + q * (0.5 - 0.125 * q) : std::sqrt(1 + q);
}

}  // namespace soildem
