// Every method on the bundled CMU walk (07_01: 316 frames, the paper's 4 keyposes).
#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>

#include "keypose/core/motion_analysis.hpp"
#include "keypose/methods/keypose_method.hpp"
#include "keypose/readers/motion_file.hpp"
#include "test_support.hpp"

namespace keypose {
namespace {

const MotionAnalysis& sample() {
  static const MotionAnalysis analysis = [] {
    Warnings w;
    auto source = open_motion((test::sample_dir() / "07_01.amc").string(), {}, w);
    if (!source) std::abort();
    auto a = analyze_motion(**source, {}, std::move(w));
    if (!a) std::abort();
    return std::move(a).value();
  }();
  return analysis;
}

TEST(SampleWalk, EveryMethodGivesOrderedKeyposesAmongTheKeptFrames) {
  const MotionAnalysis& a = sample();
  ASSERT_EQ(a.frame_count, 316u);
  MethodRequest request;
  request.keypose_count = 4;
  for (const std::string& name : method_names()) {
    auto m = make_method(name);
    ASSERT_TRUE(m.ok()) << name;
    const auto k = (*m)->extract(a, request);
    ASSERT_TRUE(k.ok()) << name << ": " << k.error().to_string();
    EXPECT_FALSE(k->empty()) << name;
    for (std::size_t i = 0; i < k->size(); ++i) {
      EXPECT_GE((*k)[i].frame, a.first_frame) << name;
      EXPECT_LT((*k)[i].frame, a.frame_count) << name;
      EXPECT_DOUBLE_EQ((*k)[i].gv, a.gv[(*k)[i].frame]) << name;
      if (i > 0) {
        EXPECT_LT((*k)[i - 1].frame, (*k)[i].frame) << name;
      }
    }
    if (name == "uniform" || name == "salient") {
      EXPECT_EQ(k->size(), 4u) << name;
    }
  }
}

TEST(SampleWalk, KinesphereHullMaximaAreTheGvMaxima) {
  // Both measure how spread out the body is: in a walk both peak at double support. A
  // cross-check of two computations, not a regression value: each hull maximum lies within
  // 0.05 s of a GV maximum.
  const MotionAnalysis& a = sample();
  const auto gv = (*make_method("gv"))->extract(a, {});
  const auto hull = (*make_method("kinesphere"))->extract(a, {});
  ASSERT_TRUE(gv.ok() && hull.ok());
  ASSERT_EQ(hull->size(), gv->size());
  for (std::size_t i = 0; i < gv->size(); ++i) {
    EXPECT_LE(std::abs((*hull)[i].time - (*gv)[i].time), 0.05) << i;
  }
}

}  // namespace
}  // namespace keypose
