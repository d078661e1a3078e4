// A pair's kinematics and its force's resultants, written once for one pair (T = double, Engine::pair_contact)
// and for several pairs at once (T = a pack, repose/simd/pair_kernel_impl.hpp): the same operations in the same
// order, so the vector pair loop's lanes are bit-identical to the scalar loop (contact_laws/lanes.hpp).
#pragma once

#include "contact_laws/kinematics.hpp"

namespace soildem {

/// The contact kinematics of spheres i and j (radii ri, rj) from d = x_j - x_i, its squared length, the
/// velocity difference dv = v_i - v_j (for one pair, Eigen's unevaluated v_i - v_j: no copy) and the angular
/// velocities.
template <class T, class DV>
inline KinematicsT<T> pair_kinematics(const vec_t<T>& d, const T& dist2, const T& ri, const T& rj, const DV& dv,
                                      const vec_t<T>& wi, const vec_t<T>& wj, double dt) {
    const T dist = sqrt(dist2);
    KinematicsT<T> kin;
    kin.n = d * (1 / dist);  // one division, not three
    kin.s = ri + rj - dist;
    const vec_t<T> v_rel = dv + (ri * wi + rj * wj).cross(kin.n);
    kin.s_dot = v_rel.dot(kin.n);
    kin.v_t = v_rel - kin.s_dot * kin.n;
    const vec_t<T> w_rel = wi - wj;
    kin.w_roll = w_rel - w_rel.dot(kin.n) * kin.n;
    kin.dt = dt;
    return kin;
}

/// What a contact's force puts on the pair, written to the caller's fields: the force on i (j gets its opposite),
/// the torques on i and j, and the overlap over the smaller radius.
template <class T>
inline void pair_load(const KinematicsT<T>& kin, const ContactForceT<T>& c, const T& ri, const T& rj, vec_t<T>& force,
                      vec_t<T>& torque_i, vec_t<T>& torque_j, T& overlap_ratio) {
    force = -c.normal * kin.n + c.tangential;
    const vec_t<T> lever_t = kin.n.cross(c.tangential);
    torque_i = ri * lever_t + c.rolling_moment;
    torque_j = rj * lever_t - c.rolling_moment;
    overlap_ratio = kin.s / smin(ri, rj);
}

}  // namespace soildem
