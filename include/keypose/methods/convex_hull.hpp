// Volume of the 3-D convex hull of a few points: a small incremental hull where every decision
// clears a wide margin, else Qhull (Debian's libqhull_r, reentrant), the reference.
#pragma once

#include <optional>
#include <span>

#include "keypose/core/error.hpp"

namespace keypose {

/// Volume of the convex hull of `points` (J x 3 coordinates; units: length^3). Degenerate sets
/// (fewer than 4 points, or all on one plane, line or point, as Qhull judges within its
/// rounding tolerance) have no interior and give 0. Fails (bad input) only when Qhull fails
/// for another reason (memory, an internal error), naming its exit code.
/// Small sets in clearly general position (every frame of a mocap take, in practice) are
/// measured by small_convex_hull_volume, the rest by Qhull: within 1e-12 relative of Qhull's
/// volume either way (tests/methods/convex_hull_test.cpp checks every frame of the bundled takes).
[[nodiscard]] Result<double> convex_hull_volume(std::span<const double> points);

/// The same volume, always by Qhull (the reference, and what convex_hull_volume falls back to).
[[nodiscard]] Result<double> convex_hull_volume_qhull(std::span<const double> points);

/// The hull of 4..64 points built incrementally (quickhull-like, a few microseconds for 16
/// points), when every decision it takes clears a margin of 1e-9 of the points' extent
/// (about 10^4 times Qhull's rounding tolerance): the first tetrahedron is clearly not flat,
/// every point is clearly in front of or behind every face it is tested against, and the
/// result holds every other point clearly inside. Then Qhull finds the same hull, and the two
/// volumes differ by rounding only. Otherwise (flat, collinear, repeated or nearly so; more
/// than 64 points) nothing, and Qhull is to decide.
[[nodiscard]] std::optional<double> small_convex_hull_volume(std::span<const double> points);

}  // namespace keypose
