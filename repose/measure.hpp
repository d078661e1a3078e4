// Measuring a heap on the base disk: the paper's height method and a flank fit.
//  (a) H = height of the highest particle top within one particle diameter of the axis ("central rod");
//      phi_H = atan(2H/D), D the base diameter (the paper's definition).
//  (b) surface profile: highest point of any particle's surface over each radial bin (half a diameter wide,
//      all azimuths); a least-squares line z = a + b r through the bins outside the profile's peak whose
//      height lies within [20 %, 80 %] of the peak;
//      phi_fit = atan(-b), with the standard error from the fit's covariance.
//  (c) flags: the heap reached the base's edge (a particle within one diameter of the rim, or any spilled),
//      the column did not collapse (H >= 90 % of the fill height).
#pragma once

#include "contact_laws/kinematics.hpp"

#include <vector>

namespace soildem {

struct HeapMeasurement {
    double height = 0;               ///< H [m]
    double angle_height_deg = 0;     ///< atan(2H/D)
    double angle_fit_deg = 0;        ///< flank fit (NaN if fewer than 3 flank bins)
    double angle_fit_stderr_deg = 0;
    double fit_intercept = 0, fit_slope = 0;   ///< z = a + b r of the flank line [m], [-]
    double fit_r_min = 0, fit_r_max = 0;       ///< radial range of the bins used [m]
    int fit_points = 0;
    bool reached_base_edge = false;
    bool collapsed = true;
    std::vector<double> profile_r, profile_z;  ///< bin centres [m] and highest tops [m] (NaN: empty bin)
};

struct HeapGeometry {
    double base_diameter = 0.13, particle_diameter = 5e-3, fill_height = 60e-3;
};

HeapMeasurement measure_heap(const std::vector<Vec3>& position, const std::vector<double>& radius,
                             const HeapGeometry& g, std::size_t spilled);

}  // namespace soildem
