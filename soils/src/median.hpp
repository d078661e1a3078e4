// The median of a sample, written once (the run report's costs, the next measurement's sigma_m).
#pragma once

#include <algorithm>
#include <vector>

namespace soildem {

/// The median (the mean of the middle two for an even count); 0 for an empty sample.
inline double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace soildem
