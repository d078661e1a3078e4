// The vector pair loop's kernel: the model's own laws (contact_laws/lanes.hpp vocabulary) and the pair's
// kinematics (pair_math.hpp), instantiated with a pack of W lanes. Included only by the instruction-set files.
#pragma once

#include "pack.hpp"
#include "pair_kernel.hpp"
#include "repose/pair_math.hpp"

namespace soildem {

template <class Model, int W>
[[gnu::flatten]] void pair_kernel(const typename Model::Params& p, double range, double dt,
                                  typename Model::LawHistories& h, AddedCohesion::History& added, PairBlock<W>& b) {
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
    const ContactForceT<P> c = Model::template force<false>(p, h, added, kin);
    b.active = (in & c.active).bits();
    if (b.active == 0) {
        kin.s_dot.store(b.s_dot);
        return;
    }
    const PairLoadT<P> o = pair_load<P>(kin, c, ri, rj);
    store3(o.force, b.force);
    store3(o.torque_i, b.torque_i);
    store3(o.torque_j, b.torque_j);
    o.overlap_ratio.store(b.overlap_ratio);
    kin.s_dot.store(b.s_dot);
}

}  // namespace soildem
