// Keeps a stored tangential vector (spring force, displacement or moment) in the current tangent plane:
// the contact frame turns as the bodies move, so the stored vector is projected onto the new plane and
// rescaled to its old length (frame rotation must not change the spring's energy).
#pragma once

#include "../kinematics.hpp"

namespace soildem {

inline void rotate_onto_plane(Vec3& v, const Vec3& n) {
    const double before = v.squaredNorm();
    if (before == 0) return;
    v -= v.dot(n) * n;
    const double after = v.squaredNorm();
    if (after > 0) v *= std::sqrt(before / after);
}

}  // namespace soildem
