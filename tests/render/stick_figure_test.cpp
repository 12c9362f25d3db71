#include "keypose/render/stick_figure.hpp"

#include <set>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(StickFigure, BonesJoinEveryPointIntoOneBodyWithSidesByName) {
  std::set<FigureJoint> reached;
  for (const FigureBone& b : figure_bones()) {
    reached.insert(b.from);
    reached.insert(b.to);
    // A bone is coloured by its outer end's side.
    EXPECT_EQ(b.side, body_side(b.to)) << static_cast<int>(b.to);
  }
  EXPECT_EQ(figure_bones().size(), 18u);
  EXPECT_EQ(reached.size(), stored_figure_joint_count + 1);  // every joint and the pelvis
  EXPECT_EQ(body_side(FigureJoint::left_toe), BodySide::left);
  EXPECT_EQ(body_side(FigureJoint::right_elbow), BodySide::right);
  EXPECT_EQ(body_side(FigureJoint::right_hip), BodySide::right);
  EXPECT_EQ(body_side(FigureJoint::neck), BodySide::centre);
  EXPECT_EQ(figure_joint(BodyPoint::right_ankle), FigureJoint::right_ankle);
}

TEST(StickFigure, ThePelvisIsTheMidpointOfTheHips) {
  StickFigurePose pose;
  EXPECT_FALSE(pose.position(FigureJoint::pelvis));
  pose.set(FigureJoint::left_hip, {1, 2, 3});
  EXPECT_FALSE(pose.position(FigureJoint::pelvis));
  pose.set(FigureJoint::right_hip, {3, 2, 1});
  ASSERT_TRUE(pose.position(FigureJoint::pelvis));
  EXPECT_EQ(*pose.position(FigureJoint::pelvis), (Vec3{2, 2, 2}));
}

}  // namespace
}  // namespace keypose
