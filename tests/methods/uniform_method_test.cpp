#include "keypose/methods/uniform_method.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "methods/synthetic_motion.hpp"

namespace keypose {
namespace {

TEST(UniformFrames, AreTheCentresOfEqualSegments) {
  EXPECT_EQ(uniform_frames(0, 10, 2), (std::vector<std::size_t>{2, 7}));
  EXPECT_EQ(uniform_frames(0, 10, 5), (std::vector<std::size_t>{1, 3, 5, 7, 9}));
  EXPECT_EQ(uniform_frames(0, 3, 1), (std::vector<std::size_t>{1}));
  EXPECT_EQ(uniform_frames(0, 4, 4), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(uniform_frames(5, 100, 4), (std::vector<std::size_t>{17, 42, 67, 92}));
}

TEST(UniformFrames, EachKeyHoldsItsSegmentsCentre) {
  // Frame f covers [f, f + 1); segment i's centre is (2i + 1) m / (2k), in exact integers.
  for (std::size_t m = 1; m <= 60; ++m) {
    for (std::size_t k = 1; k <= m; ++k) {
      const std::vector<std::size_t> frames = uniform_frames(0, m, k);
      ASSERT_EQ(frames.size(), k);
      for (std::size_t i = 0; i < k; ++i) {
        EXPECT_LE(2 * k * frames[i], (2 * i + 1) * m) << m << " " << k << " " << i;
        EXPECT_LT((2 * i + 1) * m, 2 * k * (frames[i] + 1)) << m << " " << k << " " << i;
        if (i > 0) {
          EXPECT_LT(frames[i - 1], frames[i]);
        }
      }
    }
  }
}

std::vector<test::Pose> frames(std::size_t n) {
  std::vector<test::Pose> out;
  for (std::size_t f = 0; f < n; ++f) out.push_back(test::scaled(test::standing_body(), 1.0 + 0.01 * double(f)));
  return out;
}

TEST(UniformMethod, TakesTheCountFromTheRequestOrItsParameter) {
  const MotionAnalysis a = test::synthetic_analysis(frames(21), 0.5, 1);  // 20 kept frames
  auto from_request = make_method("uniform");
  ASSERT_TRUE(from_request.ok());
  EXPECT_FALSE((*from_request)->needs_body_points());
  MethodRequest request;
  request.keypose_count = 4;
  const auto k = (*from_request)->extract(a, request);
  ASSERT_TRUE(k.ok());
  ASSERT_EQ(k->size(), 4u);
  const std::size_t expected[] = {3, 8, 13, 18};  // 1 + centres 2.5, 7.5, 12.5, 17.5
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ((*k)[i].frame, expected[i]);
    EXPECT_DOUBLE_EQ((*k)[i].time, 0.5 * static_cast<double>(expected[i]));
    EXPECT_EQ((*k)[i].kind, KeyposeKind::key);
    EXPECT_DOUBLE_EQ((*k)[i].gv, a.gv[expected[i]]);
    EXPECT_TRUE(std::isnan((*k)[i].prominence));
  }
  // An explicit count wins over the request.
  auto fixed = make_method("uniform:count=2");
  ASSERT_TRUE(fixed.ok());
  EXPECT_EQ((*fixed)->extract(a, request)->size(), 2u);
  EXPECT_EQ((*fixed)->settings()["count"], 2);
}

TEST(UniformMethod, RefusesAMissingOrImpossibleCount) {
  const MotionAnalysis a = test::synthetic_analysis(frames(5));
  auto m = make_method("uniform");
  const auto none = (*m)->extract(a, {});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::bad_usage);
  EXPECT_NE(none.error().hint.find("count"), std::string::npos);
  MethodRequest too_many;
  too_many.keypose_count = 6;
  EXPECT_FALSE((*m)->extract(a, too_many).ok());
  EXPECT_FALSE(make_method("uniform:count=0").ok());
  EXPECT_FALSE(make_method("uniform:count=2.5").ok());
  EXPECT_FALSE(make_method("uniform:count=-1").ok());
}

}  // namespace
}  // namespace keypose
