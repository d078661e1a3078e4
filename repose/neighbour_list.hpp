// The neighbour search: pairs of live spheres that may interact before the list is built again, found with linked
// cells. A pure function of the positions (engine.hpp keeps the list and carries the contacts' histories over).
#pragma once

#include "particles.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace soildem {

/// Why a simulation stopped early.
struct Unstable : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Pairs (i < j) of live particles closer than r_i + r_j + `range` (a model's reach beyond touching) + `skin` (the
/// list's), sorted by (i, j), into new_i and new_j. Cells are `cell` wide (at least 2 r_max + range + skin), so a
/// pair lies in neighbouring cells. Throws Unstable (naming the time `time` [s]) on a non-finite position, or when the particles
/// spread over more than 5e7 cells.
inline void find_pairs(const Particles& p, double cell, double range, double skin, double time, std::vector<int>& new_i,
                       std::vector<int>& new_j) {
    const std::size_t n = p.size();
    new_i.clear();
    new_j.clear();
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (std::size_t i = 0; i < n; ++i) {
        if (!p.alive[i]) continue;
        if (!p.x[i].allFinite())
            throw Unstable("particle " + std::to_string(i) + " has a non-finite position at t = " +
                           std::to_string(time) + " s (NaN): the time step is too large or a force diverged");
        lo = lo.cwiseMin(p.x[i]);
        hi = hi.cwiseMax(p.x[i]);
    }
    if (lo.x() <= hi.x()) {
        const Eigen::Vector3i dims = ((hi - lo) / cell).array().floor().cast<int>() + 1;
        const long ncell = static_cast<long>(dims.x()) * dims.y() * dims.z();
        if (ncell > 50'000'000) throw Unstable("particles spread over a domain too large for the cell list");
        auto cell_of = [&](const Vec3& x) {
            const Eigen::Vector3i c = ((x - lo) / cell).array().floor().cast<int>().cwiseMin(dims.array() - 1).matrix();
            return std::array<int, 3>{c.x(), c.y(), c.z()};
        };
        std::vector<int> start(ncell + 1, 0), order(n);
        std::vector<long> id(n, -1);
        for (std::size_t i = 0; i < n; ++i) {
            if (!p.alive[i]) continue;
            const auto c = cell_of(p.x[i]);
            id[i] = (static_cast<long>(c[2]) * dims.y() + c[1]) * dims.x() + c[0];
            ++start[id[i] + 1];
        }
        for (long c = 0; c < ncell; ++c) start[c + 1] += start[c];
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            if (id[i] >= 0) order[fill[id[i]]++] = static_cast<int>(i);
        std::vector<int> found;
        for (std::size_t i = 0; i < n; ++i) {
            if (!p.alive[i]) continue;
            const auto c = cell_of(p.x[i]);
            found.clear();
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
                        if (cx < 0 || cy < 0 || cz < 0 || cx >= dims.x() || cy >= dims.y() || cz >= dims.z()) continue;
                        const long k = (static_cast<long>(cz) * dims.y() + cy) * dims.x() + cx;
                        for (int s = start[k]; s < start[k + 1]; ++s) {
                            const int j = order[s];
                            if (j <= static_cast<int>(i)) continue;
                            const double reach = p.radius[i] + p.radius[j] + range + skin;
                            if ((p.x[j] - p.x[i]).squaredNorm() < reach * reach) found.push_back(j);
                        }
                    }
            std::sort(found.begin(), found.end());
            for (int j : found) {
                new_i.push_back(static_cast<int>(i));
                new_j.push_back(j);
            }
        }
    }
}

}  // namespace soildem
