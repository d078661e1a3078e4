// Shared helpers of the verification suites: materials of the scenarios and a relative-error check that
// logs the measured error (run a suite with --log_level=message to see every number).
#pragma once

#include "verification/closed_forms.hpp"
#include "verification/two_body.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

namespace soildem::test {

namespace cf = closed_forms;

/// |measured/expected - 1| <= tol, logging the numbers and the error.
inline void check_rel(double measured, double expected, double tol, const std::string& what) {
    const double err = std::abs(measured / expected - 1);
    BOOST_TEST_MESSAGE(what << ": measured " << measured << ", expected " << expected << ", rel. error " << err
                            << " (tol " << tol << ")");
    BOOST_CHECK_MESSAGE(err <= tol, what << ": measured " << measured << " vs expected " << expected
                                         << ", rel. error " << err << " > " << tol);
}

/// |measured - expected| <= tol (absolute), logging.
inline void check_abs(double measured, double expected, double tol, const std::string& what) {
    const double err = std::abs(measured - expected);
    BOOST_TEST_MESSAGE(what << ": measured " << measured << ", expected " << expected << ", abs. error " << err
                            << " (tol " << tol << ")");
    BOOST_CHECK_MESSAGE(err <= tol, what << ": measured " << measured << " vs expected " << expected
                                         << ", abs. error " << err << " > " << tol);
}

inline Body sphere(double radius, double young, double poisson, double density) {
    Body b;
    b.radius = radius;
    b.material = {young, poisson, density};
    return b;
}

/// Chung & Ooi test 1 glass sphere: R = 10 mm, E = 48 GPa, nu = 0.2, rho = 2800 kg/m^3.
inline Body glass() { return sphere(10e-3, 48e9, 0.20, 2800); }
/// The soil grain of the study (and of the peer runs): R = 2.5 mm, E = 1.4 MPa, nu = 0.35.
inline Body soil_grain(double density = 2650) { return sphere(2.5e-3, 1.4e6, 0.35, density); }

/// Two soil grains in contact, the pair of the cohesion suites (`using namespace soildem::test::grain_pair;`).
namespace grain_pair {
inline const Body kGrain = soil_grain();
inline const double kMass = kGrain.mass();
inline const PairMaterial kMix = mix(kGrain.material, kGrain.material);
inline const PairGeometry kGeom = sphere_sphere(kGrain.radius, kMass, kGrain.radius, kMass);
}  // namespace grain_pair

inline ModelChoice choice(NormalId n, TangentialId t = law_id<NoFriction>, CohesionId c = law_id<NoCohesion>,
                          RollingId r = law_id<NoRolling>) {
    return {n, t, c, r};
}

}  // namespace soildem::test
