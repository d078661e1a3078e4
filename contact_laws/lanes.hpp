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
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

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
/// (a reference to the side taken, no copy: assign it or return it by value within the same expression)
inline const Eigen::Vector3d& select(bool m, const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return m ? a : b; }
/// `m ? a() : b()`, lazily: for one contact only the side taken is computed (a pack computes both and selects).
template <class A, class B>
inline auto pick(bool m, A&& a, B&& b) -> decltype(a()) {
    return m ? a() : b();
}
/// std::max(a, b): `a < b ? b : a`.
inline double smax(double a, double b) { return std::max(a, b); }
/// std::min(a, b): `b < a ? b : a`.
inline double smin(double a, double b) { return std::min(a, b); }

// ---- a law's history, field by field ---------------------------------------------------------------------------
// A vector-ready law that keeps a history declares it as `template <class T> struct HistoryT` (History =
// HistoryT<double>) whose `fields()` ties its members (vec_t<T>, T or mask_t<T>): the vector loop stages them per
// lane and a pack resets the lanes whose contact ended, without a second list of the fields.

/// f(field) for each field of h (nothing for a history without fields).
template <class H, class F>
inline void for_each_field(H& h, F&& f) {
    if constexpr (requires { h.fields(); }) std::apply([&](auto&... x) { (f(x), ...); }, h.fields());
}
/// f(field of a, the same field of b) for each field.
template <class H, class F>
inline void for_each_field(H& a, H& b, F&& f) {
    if constexpr (requires { a.fields(); }) {
        auto ta = a.fields();
        auto tb = b.fields();
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            (f(std::get<I>(ta), std::get<I>(tb)), ...);
        }(std::make_index_sequence<std::tuple_size_v<decltype(ta)>>{});
    }
}
/// How many doubles one lane of a field takes: a vector 3 (a pack's V3P says so beside it), a number or a flag 1.
template <class X>
inline constexpr int field_rows = 1;
template <>
inline constexpr int field_rows<Eigen::Vector3d> = 3;
/// How many doubles a history's fields take in one lane.
template <class H>
constexpr int history_doubles() {
    int n = 0;
    if constexpr (requires(H& h) { h.fields(); }) {
        using Fields = decltype(std::declval<H&>().fields());
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            ((n += field_rows<std::remove_cvref_t<std::tuple_element_t<I, Fields>>>), ...);
        }(std::make_index_sequence<std::tuple_size_v<Fields>>{});
    }
    return n;
}
/// Lanes where `ended` holds get a fresh history (a pack; one contact returns before it has to).
template <class H, class M>
inline void reset_where(const M& ended, H& h) {
    H fresh{};
    for_each_field(h, fresh, [&](auto& x, auto& y) { x = select(ended, y, x); });
}

}  // namespace soildem
