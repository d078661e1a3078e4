// The vector pair loop's kernel: the model's own laws (contact_laws/lanes.hpp vocabulary) and the pair's
// kinematics (pair_math.hpp), instantiated with a pack of W lanes. Included only by the instruction-set files.
#pragma once

#include "pack.hpp"
#include "pair_kernel.hpp"
#include "repose/pair_math.hpp"

namespace soildem {

/// The block's history rows as packs (a row per double; a flag row holds 0 or 1), and back.
template <class Histories, int W, int N>
inline void load_histories(Histories& h, const PairBlock<W, N>& b) {
    using P = simd::Pack<W>;
    for_each_history_field(h, [&](auto& x, int row) {
        using X = std::remove_cvref_t<decltype(x)>;
        if constexpr (std::is_same_v<X, simd::V3P<W>>) x = {P::load(b.history[row]), P::load(b.history[row + 1]), P::load(b.history[row + 2])};
        else if constexpr (std::is_same_v<X, simd::Mask<W>>) x = P::load(b.history[row]) != P(0.0);
        else x = P::load(b.history[row]);
    });
}
template <class Histories, int W, int N>
inline void store_histories(Histories& h, PairBlock<W, N>& b) {
    using P = simd::Pack<W>;
    for_each_history_field(h, [&](auto& x, int row) {
        using X = std::remove_cvref_t<decltype(x)>;
        if constexpr (std::is_same_v<X, simd::V3P<W>>) {
            x.x.store(b.history[row]);
            x.y.store(b.history[row + 1]);
            x.z.store(b.history[row + 2]);
        } else if constexpr (std::is_same_v<X, simd::Mask<W>>) {
            select(x, P(1.0), P(0.0)).store(b.history[row]);
        } else {
            x.store(b.history[row]);
        }
    });
}

template <class Model, int W>
[[gnu::flatten]] void pair_kernel(const typename Model::Params& p, double range, double dt, AddedCohesion::History& added,
                                  PairBlockFor<Model, W>& b) {
    using P = simd::Pack<W>;
    using V = simd::V3P<W>;
    const auto load3 = [](const double (&a)[3][W]) { return V{P::load(a[0]), P::load(a[1]), P::load(a[2])}; };
    const auto store3 = [](const V& v, double (&a)[3][W]) {
        v.x.store(a[0]);
        v.y.store(a[1]);
        v.z.store(a[2]);
    };
    const V d = load3(b.d);
    const P ri = P::load(b.ri), rj = P::load(b.rj);
    const P dist2 = d.squaredNorm();
    const P reach = ri + rj + range;
    const simd::Mask<W> in = !(dist2 >= reach * reach);  // the scalar loop goes on unless dist2 >= reach^2
    b.reach = in.bits();
    b.active = 0;
    if (none(in)) return;
    const KinematicsT<P> kin = pair_kinematics<P>(d, dist2, ri, rj, load3(b.dv), load3(b.wi), load3(b.wj), dt);
    kin.s_dot.store(b.s_dot);
    typename Model::template LawHistoriesT<P> h;
    load_histories(h, b);
    const ContactForceT<P> c = Model::template force<false>(p, h, added, kin);
    store_histories(h, b);
    b.active = (in & c.active).bits();
    if (b.active == 0) return;
    V force, torque_i, torque_j;
    P overlap_ratio;
    pair_load<P>(kin, c, ri, rj, force, torque_i, torque_j, overlap_ratio);
    store3(force, b.force);
    store3(torque_i, b.torque_i);
    store3(torque_j, b.torque_j);
    overlap_ratio.store(b.overlap_ratio);
}

}  // namespace soildem

/// The explicit kernels of every model in vector_models.hpp at W lanes (each instruction-set file names its W).
#define SOILDEM_PAIR_KERNEL_AT(W, N, T, C, R)                                                                      \
    template void soildem::pair_kernel<soildem::Combination<soildem::N, soildem::T, soildem::C, soildem::R>, W>(   \
        const soildem::Combination<soildem::N, soildem::T, soildem::C, soildem::R>::Params&, double, double,      \
        soildem::AddedCohesion::History&,                                                                          \
        soildem::PairBlockFor<soildem::Combination<soildem::N, soildem::T, soildem::C, soildem::R>, W>&);
