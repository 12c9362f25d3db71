// Volume of the 3-D convex hull of a few points, by Qhull (Debian's libqhull_r, reentrant).
#pragma once

#include <span>

#include "keypose/core/error.hpp"

namespace keypose {

/// Volume of the convex hull of `points` (J x 3 coordinates; units: length^3). Degenerate sets
/// (fewer than 4 points, or all on one plane, line or point, as Qhull judges within its
/// rounding tolerance) have no interior and give 0. Fails (bad input) only when Qhull fails
/// for another reason (memory, an internal error), naming its exit code.
[[nodiscard]] Result<double> convex_hull_volume(std::span<const double> points);

}  // namespace keypose
