// The largest angle the lifted-cylinder test can show: the one place it is computed (the diagnosis's scoring, the
// match report, the recommendations and the calibration figure read it here; the claims ledger computes the paper's
// own from the paper's stated geometry, which is the claim it checks).
#pragma once

#include "repose/config.hpp"
#include "repose/measure.hpp"  // height_method_angle_deg

namespace soildem {

/// A column standing at the fill's height: atan(2 H_fill / D_base) [deg], 42.7 deg for the paper's 60 mm fill on its
/// 130 mm base (ReposeConfig's defaults, which every scenario of the study keeps).
inline double reach_deg(const ReposeConfig& c) { return height_method_angle_deg(c.protocol.fill_height, c.geometry.base_diameter); }

}  // namespace soildem
