// The vocabulary a law is written in so that one text serves one contact (T = double) and several at once
// (T = a SIMD pack, repose/simd/pack.hpp, whose overloads of the same names live beside it).
//
// A law written with these names, instantiated with T = double, is the very expression tree it was before:
// `all(m)` of a bool is the bool (an early return), `select(m, a, b)` is `m ? a : b`, so a branch the scalar
// code takes returns before the select and the compiler folds the select away. With a pack, every lane is
// computed and `select` keeps each lane's side; the order of every + - * / and sqrt is the scalar one, so a
// lane's result is bit-identical to the scalar result for the same contact (no FMA: -ffp-contract=off).
//
// Rules for writing a law here: keep the comparison as written (`s <= 0`, never `!(s > 0)`: they differ for NaN);
// `if (f < 0) f = 0` is `f = select(f < 0, T(0), f)`, never a max (which turns -0.0 and NaN into +0); a max of
// two values is `smax(a, b)` with std::max's operand order.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace soildem {

using std::sqrt;  // a law calls sqrt(x) unqualified: std's for double, the pack's (by ADL) for a pack

/// The types a law's arithmetic uses for one lane type T: `vec` (three T) and `mask` (a comparison's result).
template <class T>
struct Lanes;
template <>
struct Lanes<double> {
    using vec = Eigen::Vector3d;
    using mask = bool;
};
template <class T>
using vec_t = typename Lanes<T>::vec;
template <class T>
using mask_t = typename Lanes<T>::mask;

inline bool all(bool m) { return m; }
inline bool any(bool m) { return m; }
inline bool none(bool m) { return !m; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline Eigen::Vector3d select(bool m, const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return m ? a : b; }
/// std::max(a, b): `a < b ? b : a`.
inline double smax(double a, double b) { return std::max(a, b); }
/// std::min(a, b): `b < a ? b : a`.
inline double smin(double a, double b) { return std::min(a, b); }

}  // namespace soildem
