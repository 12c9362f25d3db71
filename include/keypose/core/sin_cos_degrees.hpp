// Sine and cosine of an angle in degrees, the unit of nearly every BVH and AMC file: the
// hot spot of forward kinematics. Reducing by whole quarter turns is exact in degrees (no
// multiple of pi/2 to approximate), so a short polynomial on [-45, 45] degrees suffices.
#pragma once

#include <cmath>

#include "keypose/core/geometry.hpp"

namespace keypose {

/// sin and cos of `degrees`, within about 1 ulp of the exact values (tests/core compares with
/// std::sin and std::cos). Non-finite and huge angles (above 1e15) go to std::sin and std::cos.
inline void sin_cos_degrees(double degrees, double& sine, double& cosine) {
  if (!(std::abs(degrees) < 1e15)) {
    sine = std::sin(degrees * degrees_to_radians);
    cosine = std::cos(degrees * degrees_to_radians);
    return;
  }
  // degrees - 90 q is exact (Sterbenz), so the only rounding before the polynomials is the
  // one that turns degrees into radians, as in std::sin(degrees * pi / 180).
  // Nearest whole number of quarter turns; truncating the shifted value compiles to one
  // instruction where std::nearbyint is a library call.
  const double quotient = degrees / 90.0;
  const auto turns = static_cast<long long>(quotient + (quotient < 0 ? -0.5 : 0.5));
  const auto quarter_turns = static_cast<double>(turns);
  const double x = (degrees - 90.0 * quarter_turns) * degrees_to_radians;  // |x| <= pi/4
  // fdlibm's __kernel_sin and __kernel_cos (Sun Microsystems, 1993): error below 1 ulp on |x| <= pi/4.
  const double z = x * x;
  const double s = x + z * x * (-1.66666666666666324348e-01 +
                                z * (8.33333333332248946124e-03 +
                                     z * (-1.98412698298579493134e-04 +
                                          z * (2.75573137070700676789e-06 +
                                               z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double r = z * (4.16666666666666019037e-02 +
                        z * (-1.38888888888741095749e-03 +
                             z * (2.48015872894767294178e-05 +
                                  z * (-2.75573143513906633035e-07 +
                                       z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double half_z = 0.5 * z;
  const double w = 1.0 - half_z;
  const double c = w + (((1.0 - w) - half_z) + z * r);
  switch (turns & 3) {
    case 0: sine = s; cosine = c; break;
    case 1: sine = c; cosine = -s; break;
    case 2: sine = -s; cosine = -c; break;
    default: sine = -c; cosine = s; break;
  }
}

}  // namespace keypose
