// The vector pair loop's interface, seen by the engine (generic code): a block of W pairs staged as arrays, and
// the kernel that evaluates them at once, defined only in the instruction-set files (pair_kernel_avx2.cpp,
// pair_kernel_avx512.cpp) for the vector-ready models (vector_models.hpp).
//
// The engine stages each pair's inputs (scalar copies: the same doubles the scalar loop reads), calls the kernel,
// and then does per pair exactly what the scalar loop does with the reach, the onset and the history
// (Engine::vector_block), so only the arithmetic runs in vector registers.
#pragma once

#include "contact_laws/cohesion/added_cohesion.hpp"

namespace soildem {

template <int W>
struct alignas(64) PairBlock {
    // in: d = x_j - x_i, dv = v_i - v_j, the angular velocities and the radii, one column a lane
    double d[3][W], dv[3][W], wi[3][W], wj[3][W], ri[W], rj[W];
    // out, for the lanes within reach: the force on i, the torques on i and j, overlap / min radius, s_dot
    double force[3][W], torque_i[3][W], torque_j[3][W], overlap_ratio[W], s_dot[W];
    unsigned reach = 0;   ///< bit l: lane l within reach (touching or within the cohesion's range)
    unsigned active = 0;  ///< bit l: lane l within reach and exerting a force
};

/// Evaluates a block with the model's parameters `p` (one species), `range` = Model::range(p) and the time step.
/// `h` and `added` are the (empty, unused) histories the model's force takes.
template <class Model, int W>
void pair_kernel(const typename Model::Params& p, double range, double dt, typename Model::LawHistories& h,
                 AddedCohesion::History& added, PairBlock<W>& b);

}  // namespace soildem
