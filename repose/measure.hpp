// Measuring a heap on the base disk, and the packing the fill made.
//
// The heap (all from the particles on the base; those still carried in the lifted cylinder are left out):
//  (a) H = height of the highest particle top within one particle diameter of the axis ("central rod");
//      phi_H = atan(2H/D), D the base diameter (the paper's definition). One 5 mm layer of H is worth
//      (2 d / D) cos^2(phi) rad: 4.4 deg at 0, 3.3 deg at 30 deg, 2.2 deg at 45 deg.
//  (b) upper-envelope profile: highest point of any particle's surface over each radial bin (half a
//      diameter wide, all azimuths); a least-squares line z = a + b r through the bins outside the peak
//      whose height lies within [20 %, 80 %] of the peak; phi_fit = atan(-b) with the fit's standard error.
//  (c) per-azimuth profiles: the same surface in kSectors sectors of 360/kSectors deg, on each bin's centre
//      arc. Each sector's flank
//      gets its own line (same 20-80 % rule, on the sector's own peak); phi_flank = the mean of the
//      sectors' angles, their standard deviation its spread. The apex is the cone the flank lines define:
//      H_apex = mean intercept a_s, with the standard error of that mean; phi_apex = atan(2 H_apex / D).
//      A single sphere on the top does not move it.
//  (d) the heap's own base radius R_heap: where the azimuth-averaged surface (an empty sector cell counts as
//      the bare base, z = 0) falls through half a diameter, interpolated between bins; phi_base =
//      atan((H - d/2) / R_heap), the slope from the top to that edge, only when the heap does not reach the
//      base's edge (NaN otherwise).
//  (e) the state, from the shape (thresholds below, stated once). A column is fill that did not flow out of
//      the cylinder's footprint: fewer than kColumnOutsideFlowed of the particles on the base centred outside
//      it, or a top still flat across the footprint (flatness >= kColumnFlatness) with fewer than
//      kColumnOutside outside (a column slumped to half its height, radius 25 mm x sqrt 2, has 41-49 %).
//      - standing_column: more than kCarriedColumn of the fill is still in the lifted cylinder, or a column
//        with H >= kStandingHeight of the fill height;
//      - sagged_column: a column lower than that;
//      - heap: otherwise.
//      flatness = area-weighted mean of the azimuth-averaged surface over the disk r < cylinder radius,
//      divided by H: a cone of base radius R gives 1 - 2a/(3R) (0.74 for R = 65 mm, 0.59 at 59 deg), a
//      flat-topped column about 0.95. A cone holds a fraction 3x^2 - 2x^3 of its volume over the footprint
//      (x = a/R): fewer than 25 % outside needs R < 1.47 a, a cone taller than the fill, i.e. no heap. A low
//      heap that spills over the base edge is nearly flat (0.83-0.97 measured) but has ~70 % outside.
//      `collapsed` is heap_state == heap.
//  (f) reached_base_edge: a particle within one diameter of the rim, or any spilled.
#pragma once

#include "contact_laws/kinematics.hpp"

#include <string>
#include <vector>

namespace soildem {

enum class HeapState { heap, sagged_column, standing_column };
const char* to_string(HeapState);

constexpr int kSectors = 8;                  ///< azimuthal sectors of the per-azimuth profiles
constexpr double kColumnFlatness = 0.85;     ///< flatness at and above which the top is a column's
constexpr double kColumnOutsideFlowed = 0.25;  ///< fewer particles than this outside the footprint: a column
constexpr double kColumnOutside = 0.6;       ///< ... or fewer than this with a flat top
constexpr double kStandingHeight = 0.9;      ///< H / fill height at and above which a column stands
constexpr double kCarriedColumn = 0.5;       ///< fraction of the fill still in the cylinder: it stood

struct HeapMeasurement {
    double height = 0;               ///< H [m]
    double angle_height_deg = 0;     ///< atan(2H/D)
    double angle_fit_deg = 0;        ///< upper-envelope flank fit (NaN if fewer than 3 flank bins)
    double angle_fit_stderr_deg = 0;
    double fit_intercept = 0, fit_slope = 0;   ///< z = a + b r of the flank line [m], [-]
    double fit_r_min = 0, fit_r_max = 0;       ///< radial range of the bins used [m]
    int fit_points = 0;
    double angle_flank_deg = 0;      ///< mean of the per-sector flank angles (NaN if no sector has a flank)
    double angle_flank_sd_deg = 0;   ///< their standard deviation over sectors
    int flank_sectors = 0;           ///< sectors with a flank fit (>= 3 bins)
    double apex_height = 0;          ///< H_apex [m]: mean intercept of the sectors' flank lines
    double apex_height_stderr = 0;   ///< [m] standard error of that mean
    double angle_apex_deg = 0, angle_apex_stderr_deg = 0;  ///< atan(2 H_apex / D)
    double base_radius = 0;          ///< R_heap [m]
    double angle_base_deg = 0;       ///< atan((H - d/2) / R_heap); NaN when the heap reaches the base's edge
    double flatness = 0;             ///< mean surface over the cylinder's footprint / H
    double outside_footprint_fraction = 0;  ///< particles on the base centred outside the cylinder's radius
    bool reached_base_edge = false;
    HeapState state = HeapState::heap;
    bool collapsed = true;           ///< state == heap
    std::vector<double> profile_r, profile_z;  ///< bin centres [m] and highest tops [m] (NaN: empty bin)
    std::vector<double> profile_mean, profile_sd;  ///< azimuth-averaged surface and its spread over sectors [m]
};

/// The paper's angle of repose by the height method, phi = arctan(2H/D) [deg].
double height_method_angle_deg(double height_m, double base_diameter_m);

struct HeapGeometry {
    double base_diameter = 0.13, particle_diameter = 5e-3, fill_height = 60e-3, cylinder_diameter = 50e-3;
};

/// `carried_fraction`: particles still in the lifted cylinder / particles filled.
HeapMeasurement measure_heap(const std::vector<Vec3>& position, const std::vector<double>& radius,
                             const HeapGeometry& g, std::size_t spilled, double carried_fraction = 0);

/// H alone (the height method), cheap enough to follow during the final settle [m].
double heap_height(const std::vector<Vec3>& position, const std::vector<double>& radius, double particle_diameter);

/// The fill's packing, measured in its interior: the cylinder r < R_cyl - 1.5 d, z in [1.5 d, fill_height -
/// 1.5 d], away from the wall's and the base's first layer and from the free top (every sphere touching one
/// centred there is a particle, not a wall).
///  - solid_fraction: volume of spheres inside the interior / its volume, sampled on a cubic grid of
///    spacing d/16 (the sampling error is below 0.002 for this region);
///  - coordination: mean number of touching particles (centre distance < r_i + r_j) of the particles
///    centred in the interior; wall contacts are not counted;
///  - order_q6: global bond-orientational order Q6 = sqrt(4 pi / 13 sum_m |<Y_6m>|^2) over the contact
///    bonds with at least one end in the interior (Steinhardt, Nelson & Ronchetti 1983), computed with the
///    spherical harmonics of GSL. Simple cubic bonds give 0.354, FCC 0.575, an isotropic random packing of
///    N_b bonds about 1/sqrt(N_b).
struct PackingMeasurement {
    double solid_fraction = 0, coordination = 0, order_q6 = 0, mass_kg = 0;
    std::size_t interior_particles = 0, interior_bonds = 0;
};
/// Q6 of a set of unit bond vectors (0 for none).
double order_q6(const std::vector<Vec3>& bonds);
PackingMeasurement measure_packing(const std::vector<Vec3>& position, const std::vector<double>& radius,
                                   double density, double cylinder_radius, double fill_height, double particle_diameter);

}  // namespace soildem
