#include "keypose/methods/convex_hull.hpp"

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "keypose/core/geometry.hpp"
#include "keypose/core/motion_analysis.hpp"
#include "keypose/readers/motion_file.hpp"
#include "test_support.hpp"

namespace keypose {
namespace {

Vec3 at(const std::vector<double>& p, std::size_t i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }

/// The hull's volume by brute force, for points in general position: a triangle is a facet
/// when every other point lies strictly on one side of its plane; the volume is the sum of the
/// tetrahedra from the centroid (inside the hull) to the facets.
double brute_force_volume(const std::vector<double>& p) {
  const std::size_t n = p.size() / 3;
  Vec3 centroid;
  for (std::size_t i = 0; i < n; ++i) centroid = centroid + (1.0 / static_cast<double>(n)) * at(p, i);
  double volume = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Vec3 normal = cross(at(p, j) - at(p, i), at(p, k) - at(p, i));
        int above = 0, below = 0;
        for (std::size_t m = 0; m < n; ++m) {
          if (m == i || m == j || m == k) continue;
          (dot(normal, at(p, m) - at(p, i)) > 0 ? above : below) += 1;
        }
        if (above == 0 || below == 0) {
          volume += std::abs(dot(at(p, i) - centroid, cross(at(p, j) - centroid, at(p, k) - centroid))) / 6;
        }
      }
  return volume;
}

TEST(ConvexHullVolume, OfACubeAndATetrahedron) {
  std::vector<double> cube;
  for (int x : {0, 1})
    for (int y : {0, 1})
      for (int z : {0, 1}) cube.insert(cube.end(), {double(x), double(y), double(z)});
  EXPECT_NEAR(*convex_hull_volume(cube), 1.0, 1e-12);
  cube.insert(cube.end(), {0.5, 0.5, 0.5, 0.2, 0.9, 0.4});  // points inside change nothing
  EXPECT_NEAR(*convex_hull_volume(cube), 1.0, 1e-12);
  const std::vector<double> tetrahedron = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_NEAR(*convex_hull_volume(tetrahedron), 1.0 / 6, 1e-12);
}

TEST(ConvexHullVolume, MatchesBruteForceOnRandomPoints) {
  std::mt19937 rng(21);
  std::normal_distribution<double> n(0, 10);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> p(3 * 16);
    for (double& c : p) c = n(rng) + 100;
    const Result<double> v = convex_hull_volume(p);
    ASSERT_TRUE(v.ok());
    const double expected = brute_force_volume(p);
    EXPECT_GT(expected, 0);
    EXPECT_NEAR(*v, expected, 1e-9 * expected) << "trial " << trial;
  }
}

TEST(ConvexHullVolume, ScalesAsLengthCubedAndIgnoresRotation) {
  std::mt19937 rng(22);
  std::normal_distribution<double> n(0, 1);
  std::vector<double> p(3 * 16);
  for (double& c : p) c = n(rng);
  const Mat3 r = axis_rotation(Axis::x, 0.3) * axis_rotation(Axis::z, 1.1);
  std::vector<double> moved(p.size());
  for (std::size_t i = 0; i < 16; ++i) {
    const Vec3 q = 2.54 * (r * at(p, i));
    moved[3 * i] = q.x;
    moved[3 * i + 1] = q.y;
    moved[3 * i + 2] = q.z + 40;
  }
  EXPECT_NEAR(*convex_hull_volume(moved), std::pow(2.54, 3) * *convex_hull_volume(p),
              1e-9 * *convex_hull_volume(moved));
}

TEST(ConvexHullVolume, DegenerateSetsHaveNoVolume) {
  std::vector<double> flat;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 16; ++i) flat.insert(flat.end(), {u(rng), u(rng), 3.0});
  const Result<double> v = convex_hull_volume(flat);
  ASSERT_TRUE(v.ok()) << v.error().to_string();
  EXPECT_EQ(*v, 0.0);
  std::vector<double> line;
  for (int i = 0; i < 16; ++i) line.insert(line.end(), {double(i), 2.0 * i, -double(i)});
  EXPECT_EQ(*convex_hull_volume(line), 0.0);
  EXPECT_EQ(*convex_hull_volume(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}), 0.0);  // 3 points
  EXPECT_EQ(*convex_hull_volume(std::vector<double>(48, 7.0)), 0.0);                    // one point 16 times
}

/// convex_hull_volume (the small hull, or Qhull when it declines) within 1e-12 relative of
/// Qhull's volume; exactly 0 when Qhull's is.
void expect_as_qhull(const std::vector<double>& p, const std::string& what) {
  const Result<double> fast = convex_hull_volume(p);
  const Result<double> qhull = convex_hull_volume_qhull(p);
  ASSERT_TRUE(fast.ok() && qhull.ok()) << what;
  if (*qhull == 0) {
    EXPECT_EQ(*fast, 0.0) << what;
  } else {
    EXPECT_NEAR(*fast, *qhull, 1e-12 * *qhull) << what;
  }
}

struct HullComparison {
  std::size_t takes = 0, frames = 0, small = 0;
  double worst = 0;  ///< Largest relative difference from Qhull.
};

/// Compares the small hull with Qhull on every frame of the motion at `path`.
void compare_every_frame(const std::filesystem::path& path, HullComparison& c) {
  Warnings warnings;
  Result<std::unique_ptr<FrameSource>> source = open_motion(path.string(), {}, warnings);
  ASSERT_TRUE(source.ok()) << path;
  AnalysisOptions options;
  options.keep = KeptData{};
  Result<MotionAnalysis> a = analyze_motion(**source, options, std::move(warnings));
  ASSERT_TRUE(a.ok() && a->has_body_points()) << path;
  ++c.takes;
  for (std::size_t f = 0; f < a->frame_count; ++f) {
    const std::span<const double> p = a->frame_points(f);
    const Result<double> qhull = convex_hull_volume_qhull(p);
    ASSERT_TRUE(qhull.ok() && *qhull > 0);
    const std::optional<double> v = small_convex_hull_volume(p);
    ++c.frames;
    if (!v) continue;
    ++c.small;
    const double relative = std::abs(*v - *qhull) / *qhull;
    c.worst = std::max(c.worst, relative);
    ASSERT_LE(relative, 1e-12) << path << " frame " << f;
    EXPECT_EQ(*convex_hull_volume(p), *v);
  }
}

void expect_small_hull_took_nearly_all(const HullComparison& c) {
  EXPECT_GE(c.small, c.frames - c.frames / 1000)
      << "the small hull declined " << c.frames - c.small << " of " << c.frames;
  std::printf("%zu frames of %zu takes: the small hull took %zu; worst relative difference %.3g\n", c.frames, c.takes,
              c.small, c.worst);
}

// Every frame of every bundled take (the paper's 12 trials): the small hull takes them all but
// a few, and its volume is Qhull's within 1e-12 relative.
TEST(ConvexHullVolume, TheSmallHullIsQhullsOnEveryFrameOfTheBundledTakes) {
  HullComparison c;
  for (const auto& entry : std::filesystem::directory_iterator(test::cmu_dir())) {
    if (entry.path().extension() == ".amc") compare_every_frame(entry.path(), c);
  }
  EXPECT_EQ(c.takes, 12u);
  expect_small_hull_took_nearly_all(c);
}

// The same on every take of ../shared/data/cmu: the BVH dialects (MotionBuilder, Daz, iClone)
// and the ASF/AMC takes that are not bundled.
TEST(ConvexHullVolume, TheSmallHullIsQhullsOnEveryFrameOfTheSharedTakes) {
  if (!test::have_shared_cmu()) GTEST_SKIP() << "../shared/data/cmu not present";
  HullComparison c;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::shared_cmu_dir())) {
    const std::string extension = entry.path().extension().string();
    if (extension == ".amc" || extension == ".bvh") compare_every_frame(entry.path(), c);
  }
  EXPECT_GT(c.takes, 0u);
  expect_small_hull_took_nearly_all(c);
}

TEST(ConvexHullVolume, TheSmallHullIsQhullsOnRandomSets) {
  std::mt19937 rng(24);
  std::normal_distribution<double> n(0, 10);
  for (int trial = 0; trial < 2000; ++trial) {
    const int count = 4 + trial % 40;
    std::vector<double> p(3 * count);
    for (double& c : p) c = n(rng) + 50;
    expect_as_qhull(p, "trial " + std::to_string(trial));
    EXPECT_TRUE(small_convex_hull_volume(p).has_value()) << "trial " << trial;
  }
}

// Degenerate and nearly degenerate sets: the small hull declines them (Qhull decides) or
// agrees with Qhull.
TEST(ConvexHullVolume, DegenerateSetsAreQhulls) {
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> flat, line, tilted, nearly_flat;
  for (int i = 0; i < 16; ++i) {
    const double x = u(rng), y = u(rng);
    flat.insert(flat.end(), {x, y, 3.0});
    tilted.insert(tilted.end(), {x, y, 0.3 * x - 0.7 * y + 2});
    nearly_flat.insert(nearly_flat.end(), {x, y, 3.0 + 1e-13 * u(rng)});
    line.insert(line.end(), {double(i), 2.0 * i, -double(i)});
  }
  for (const auto& [p, what] : {std::pair{flat, "flat"}, std::pair{tilted, "tilted plane"},
                                std::pair{nearly_flat, "nearly flat"}, std::pair{line, "collinear"}}) {
    EXPECT_FALSE(small_convex_hull_volume(p).has_value()) << what;
    expect_as_qhull(p, what);
  }
  EXPECT_FALSE(small_convex_hull_volume(std::vector<double>(48, 7.0)).has_value());
  expect_as_qhull(std::vector<double>(48, 7.0), "one point 16 times");

  // A general set with repeated points, with points on the faces of a cube, and with a point
  // a hair outside a face.
  std::vector<double> repeated;
  for (int i = 0; i < 8; ++i) repeated.insert(repeated.end(), {u(rng), u(rng), u(rng)});
  repeated.insert(repeated.end(), repeated.begin(), repeated.begin() + 24);
  EXPECT_FALSE(small_convex_hull_volume(repeated).has_value());
  expect_as_qhull(repeated, "repeated points");
  std::vector<double> cube;
  for (int x : {0, 1})
    for (int y : {0, 1})
      for (int z : {0, 1}) cube.insert(cube.end(), {double(x), double(y), double(z)});
  expect_as_qhull(cube, "cube");  // coplanar corners: declined
  cube.insert(cube.end(), {0.5, 0.5, 1.0, 0.2, 0.0, 0.7});
  expect_as_qhull(cube, "points on faces");
  cube.insert(cube.end(), {0.5, 0.5, 1 + 1e-14});
  expect_as_qhull(cube, "a hair outside a face");
  const std::vector<double> tetrahedron = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  ASSERT_TRUE(small_convex_hull_volume(tetrahedron).has_value());
  EXPECT_NEAR(*small_convex_hull_volume(tetrahedron), 1.0 / 6, 1e-15);
}

}  // namespace
}  // namespace keypose
