// Which result fields of a run measure the machine rather than the physics. One rule, used wherever runs are
// compared (soildem compare, the kill-and-resume test), so a new stage timing cannot be mistaken for a change.
#pragma once

#include <string_view>

namespace soildem {

/// Wall times (wall_time_s, lift_wall_time_s, ...), particle-steps per second and the thread count.
inline bool is_timing_field(std::string_view key) {
    return key.ends_with("wall_time_s") || key.ends_with("particle_steps_per_s") || key == "threads";
}

/// How the run was computed, not what it computed: the build (repose/build_info.hpp) and the pair loop it used
/// (bit-identical by construction: scalar, avx2 or avx512; a run with the energy ledger always takes the scalar loop).
inline bool is_provenance_field(std::string_view key) { return key == "build" || key == "pair_loop"; }

}  // namespace soildem
