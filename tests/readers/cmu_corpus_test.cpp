// Every reader on every file of ../shared/data/cmu: all load, all map to 16 points, the
// frame counts are those SOURCES.md lists, and every cgspeed BVH's T-pose is found.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "keypose/core/motion_analysis.hpp"
#include "keypose/readers/motion_file.hpp"
#include "test_support.hpp"

namespace keypose {
namespace {

namespace fs = std::filesystem;

Result<MotionAnalysis> analyse(const std::string& path) {
  Warnings w;
  auto source = open_motion(path, {}, w);
  if (!source) return std::move(source).error();
  return analyze_motion(**source, {}, std::move(w));
}

TEST(CmuCorpus, EveryFileLoadsAndMaps) {
  if (!test::have_shared_cmu()) GTEST_SKIP() << "../shared/data/cmu not present";
  // Frame counts from SOURCES.md (BVH counts include the T-pose frame).
  const std::map<std::string, std::size_t> frames = {
      {"01_01.amc", 2751}, {"07_01.amc", 316},  {"07_02.amc", 329},  {"07_03.amc", 415},  {"09_01.amc", 148},
      {"09_02.amc", 130},  {"09_03.amc", 128},  {"09_11.amc", 165},  {"10_05.amc", 436},  {"10_06.amc", 572},
      {"124_01.amc", 643}, {"124_02.amc", 1319}, {"93_04.amc", 506}, {"93_05.amc", 546},
      {"bvh-mb/01_01.bvh", 2752}, {"bvh-mb/05_20.bvh", 1096}, {"bvh-daz/05_20.bvh", 1096},
      {"bvh-daz/10_01.bvh", 802}, {"bvh-iclone/07_01.bvh", 157}, {"bvh-iclone/07_02.bvh", 164},
      {"bvh-iclone/07_03.bvh", 208}};
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(test::shared_cmu_dir())) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".bvh" && ext != ".amc") continue;
    ++files;
    const std::string path = entry.path().string();
    Result<MotionAnalysis> a = analyse(path);
    ASSERT_TRUE(a.ok()) << a.error().to_string();
    EXPECT_EQ(a->point_count(), 16u) << path;
    for (const MappedPoint& p : a->mapping.points) EXPECT_NE(p.source, MappingSource::substituted) << path;
    const std::string folder = entry.path().parent_path().filename().string();
    const std::string key = ext == ".amc" ? entry.path().filename().string() : folder + "/" + entry.path().filename().string();
    ASSERT_TRUE(frames.contains(key)) << key;
    EXPECT_EQ(a->frame_count, frames.at(key)) << path;
    EXPECT_EQ(a->gv.size(), a->frame_count);
    for (double g : a->gv) ASSERT_GT(g, 0) << path;
    if (folder == "bvh-mb" || folder == "bvh-daz") {
      EXPECT_EQ(a->first_frame, 1u) << "cgspeed T-pose not found in " << path;
    }
    if (ext == ".amc") {
      EXPECT_EQ(a->first_frame, 0u) << "no T-pose in CMU AMC, but one was found in " << path;
    }
  }
  EXPECT_EQ(files, frames.size());
}

TEST(CmuCorpus, ConventionsAreRecognised) {
  KEYPOSE_REQUIRE_SHARED(daz, "bvh-daz/10_01.bvh");
  const fs::path root = test::shared_cmu_dir();
  EXPECT_EQ(analyse(daz)->mapping.convention, "CMU Daz/Poser-friendly BVH");
  EXPECT_EQ(analyse((root / "bvh-mb/01_01.bvh").string())->mapping.convention, "CMU cgspeed MotionBuilder BVH (2008 names)");
  EXPECT_EQ(analyse((root / "bvh-mb/05_20.bvh").string())->mapping.convention, "CMU cgspeed MotionBuilder BVH (2010 names)");
  EXPECT_EQ(analyse((root / "bvh-iclone/07_01.bvh").string())->mapping.convention, "Reallusion CC_Base (iClone)");
  EXPECT_EQ(analyse((root / "asf-amc/07_01.amc").string())->mapping.convention, "CMU ASF");
}

TEST(CmuCorpus, BundledSampleLoadsWithoutTheCorpus) {
  Result<MotionAnalysis> a = analyse((test::sample_dir() / "07_01.amc").string());
  ASSERT_TRUE(a.ok()) << a.error().to_string();
  EXPECT_EQ(a->frame_count, 316u);
  EXPECT_EQ(a->header.skeleton_file, (test::sample_dir() / "07.asf").string());
}

}  // namespace
}  // namespace keypose
