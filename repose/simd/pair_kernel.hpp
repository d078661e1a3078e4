// The vector pair loop's interface, seen by the engine (generic code): a block of W pairs staged as arrays, and
// the kernel that evaluates them at once, defined only in the instruction-set files (pair_kernel_avx2.cpp,
// pair_kernel_avx512.cpp) for the vector-ready models (vector_models.hpp).
//
// The engine stages each pair's inputs (scalar copies: the same doubles the scalar loop reads), calls the kernel,
// and then does per pair exactly what the scalar loop does with the reach, the onset and the history
// (Engine::vector_block), so only the arithmetic runs in vector registers.
#pragma once

#include "contact_laws/cohesion/added_cohesion.hpp"
#include "contact_laws/lanes.hpp"

#include <tuple>

namespace soildem {

/// W pairs; N: the doubles of one pair's law histories (lanes.hpp's history_doubles).
template <int W, int N>
struct alignas(64) PairBlock {
    // in: d = x_j - x_i, dv = v_i - v_j, the angular velocities and the radii, one column a lane
    double d[3][W], dv[3][W], wi[3][W], wj[3][W], ri[W], rj[W];
    // in and out: the law histories' fields, one double each (a vector 3, a flag 0 or 1)
    double history[N > 0 ? N : 1][W];
    // out, for the lanes within reach: the force on i, the torques on i and j, overlap / min radius, s_dot
    double force[3][W], torque_i[3][W], torque_j[3][W], overlap_ratio[W], s_dot[W];
    unsigned reach = 0;   ///< bit l: lane l within reach (touching or within the cohesion's range)
    unsigned active = 0;  ///< bit l: lane l within reach and exerting a force
};

template <class Model>
constexpr int history_lane_doubles() {
    using H = typename Model::LawHistories;
    return history_doubles<decltype(H::normal)>() + history_doubles<decltype(H::tangential)>() +
           history_doubles<decltype(H::cohesion)>() + history_doubles<decltype(H::rolling)>();
}
template <class Model, int W>
using PairBlockFor = PairBlock<W, history_lane_doubles<Model>()>;

/// f(field, its first row in the block) for every history field of one pair (or of a pack's lanes), in a fixed order:
/// the one walk the engine's staging and the kernel's loads and stores share.
template <class Histories, class F>
inline void for_each_history_field(Histories& h, F&& f) {
    int row = 0;
    std::apply([&](auto&... law) {
        (for_each_field(law, [&](auto& x) {
             f(x, row);
             row += field_rows<std::remove_cvref_t<decltype(x)>>;
         }), ...);
    }, h.laws());
}

/// Lane l of the block from one pair's histories, and back.
template <int W, int N, class Histories>
inline void put_histories(Histories& h, PairBlock<W, N>& b, int l) {
    for_each_history_field(h, [&](auto& x, int row) {
        using X = std::remove_cvref_t<decltype(x)>;
        if constexpr (std::is_same_v<X, Eigen::Vector3d>)
            for (int c = 0; c < 3; ++c) b.history[row + c][l] = x[c];
        else if constexpr (std::is_same_v<X, bool>) b.history[row][l] = x ? 1.0 : 0.0;
        else b.history[row][l] = x;
    });
}
template <int W, int N, class Histories>
inline void take_histories(Histories& h, const PairBlock<W, N>& b, int l) {
    for_each_history_field(h, [&](auto& x, int row) {
        using X = std::remove_cvref_t<decltype(x)>;
        if constexpr (std::is_same_v<X, Eigen::Vector3d>)
            for (int c = 0; c < 3; ++c) x[c] = b.history[row + c][l];
        else if constexpr (std::is_same_v<X, bool>) x = b.history[row][l] != 0;
        else x = b.history[row][l];
    });
}

/// Evaluates a block with the model's parameters `p` (one species), `range` = Model::range(p) and the time step;
/// the histories in the block are read and written. `added` is the (unused) added-cohesion history.
template <class Model, int W>
void pair_kernel(const typename Model::Params& p, double range, double dt, AddedCohesion::History& added,
                 PairBlockFor<Model, W>& b);

}  // namespace soildem
