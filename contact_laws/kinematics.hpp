// What a contact law may read about one contact at one step, and what it returns.
//
// Conventions (all SI):
//   n      unit normal pointing from body 1 to body 2 (for a wall: from the sphere's centre into the wall);
//   s      overlap [m], s = R1 + R2 - |x2 - x1| (> 0 in contact, < 0 a gap);
//   s_dot  overlap rate [m/s] = (v_c1 - v_c2) . n  (> 0 while approaching);
//   v_t    tangential relative velocity of the contact point of body 1 w.r.t. body 2 [m/s];
//   w_roll rolling relative angular velocity, (w1 - w2) with its twist about n removed [rad/s].
// Forces are those acting on body 1; body 2 receives the opposite force (and the torques the engine
// derives from the lever arms). A positive normal force is repulsive.
#pragma once

#include "lanes.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace soildem {

using Vec3 = Eigen::Vector3d;

/// Geometry and inertia of one pair, fixed for the pair (computed once per pair of particle types).
struct PairGeometry {
    double radius_eff = 0;    ///< R* = R1 R2/(R1+R2); R for a wall [m]
    double mass_eff = 0;      ///< m* = m1 m2/(m1+m2); m for a wall [kg]
    double mass_tangential = 0; ///< effective mass of the contact point in tangential motion [kg]:
                                ///< 1/m_t = sum_i (1/m_i + R_i^2/I_i) = (7/2)/m* for solid spheres
    double inertia_rolling = 0; ///< effective rolling inertia [kg m^2]: 1/I_r = sum_i 1/(I_i + m_i R_i^2)
    double rolling_radius = 0;  ///< lever arm of rolling resistance R_r = R* [m]
    double mass_min = 0;        ///< min(m1, m2), m for a wall [kg]  (constant cohesion scales with its weight)
    double size_1 = 0, size_2 = 0; ///< particle sizes L_i (diameters) for the linear stiffness E*L; size_2 = L_1 for a wall [m]
};

// Each type below is a template on the lane type T (lanes.hpp): T = double is one contact, and its alias without
// the T (Kinematics = KinematicsT<double>) is what every law and caller uses; a vector-ready law
// (`vector_ready`) is also instantiated with a SIMD pack, one contact per lane (repose/simd/).

/// Kinematics of one contact at one step. (Everything fixed for the pair lives in the laws' Params.)
template <class T>
struct KinematicsT {
    T s = 0;      ///< overlap [m]
    T s_dot = 0;  ///< overlap rate [m/s]
    vec_t<T> n = vec_t<T>::UnitZ();
    vec_t<T> v_t = vec_t<T>::Zero();
    vec_t<T> w_roll = vec_t<T>::Zero();
    double dt = 0;  ///< time step [s] (incremental laws integrate their springs with it), the same in every lane
};
using Kinematics = KinematicsT<double>;

/// The normal load the tangential and rolling laws see.
template <class T>
struct NormalLoadT {
    T cap = 0;        ///< load N that sets the Coulomb and rolling limits [N], >= 0
    T stiffness = 0;  ///< normal tangent stiffness k_n [N/m]
};
using NormalLoad = NormalLoadT<double>;

/// What the normal law hands on to the other slots.
template <class T>
struct NormalForceT {
    T force = 0;      ///< normal force incl. damping [N], > 0 repulsive
    T stiffness = 0;  ///< current elastic tangent stiffness dF/ds [N/m] (tangential/rolling springs scale with it)
    mask_t<T> contact = mask_t<T>(false);  ///< the normal law sees a contact (it resets its history when false)
};
using NormalForce = NormalForceT<double>;

/// What a cohesion law adds.
template <class T>
struct CohesionForceT {
    T force = 0;      ///< adhesive normal force [N] (< 0 attractive), added to the normal force
    T pull_off = 0;   ///< characteristic adhesion force F_adh >= 0 [N]; raises the friction cap to
                      ///< mu * (F_total + 2 F_adh) (Thornton & Yin 1991; LAMMPS granular)
    mask_t<T> contact = mask_t<T>(false);  ///< a physical contact persists (JKR neck at negative overlap)
};
using CohesionForce = CohesionForceT<double>;

/// What a cohesion law that replaces the normal force (LawInfo::replaces_normal: JKR, EEPA) returns: the whole
/// normal force, and what the normal law and the cohesion law would have handed on separately.
struct NormalAdhesiveForce {
    double force = 0;      ///< total normal force incl. adhesion and damping [N], > 0 repulsive
    double stiffness = 0;  ///< elastic tangent stiffness [N/m]
    double pull_off = 0;   ///< F_adh >= 0 [N] for the friction cap mu (F + 2 F_adh)
    bool contact = false;  ///< a physical contact (overlap or an adhesive neck)
};

/// The composed force of one contact (on body 1).
template <class T>
struct ContactForceT {
    T normal = 0;                                ///< total normal force [N], > 0 repulsive; force on body 1 is -normal*n
    vec_t<T> tangential = vec_t<T>::Zero();      ///< tangential force on body 1 [N], acting at the contact point
    vec_t<T> rolling_moment = vec_t<T>::Zero();  ///< rolling-resistance moment on body 1 [N m] (body 2 gets -M)
    mask_t<T> active = mask_t<T>(false);         ///< any force acts
    mask_t<T> touching = mask_t<T>(false);       ///< a physical contact exists (overlap or an adhesive neck)
};
using ContactForce = ContactForceT<double>;

}  // namespace soildem
