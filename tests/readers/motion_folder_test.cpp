#include "keypose/readers/motion_folder.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace keypose {
namespace {

namespace fs = std::filesystem;

TEST(MotionFolder, ListsMotionsSortedOnceEachAndNoSkeletons) {
  const fs::path dir = fs::temp_directory_path() / ("keypose_folder_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const char* name : {"b/02_01.AMC", "a.bvh", "b/02.asf", "c/x.BVH", "notes.txt"}) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << "x";
  }
  const std::vector<std::string> given = {dir.string(), (dir / "c").string(), (dir / "notes.txt").string()};
  Result<std::vector<MotionInput>> found = collect_motion_files(given);
  ASSERT_TRUE(found.ok()) << found.error().to_string();
  std::vector<std::string> relative;
  for (const MotionInput& m : *found) relative.push_back(m.relative);
  // c/x.BVH comes through the first folder only; a file given by name is taken whatever it is.
  EXPECT_EQ(relative, (std::vector<std::string>{"a.bvh", "b/02_01.AMC", "c/x.BVH", "notes.txt"}));
  EXPECT_EQ((*found)[1].path, (dir / "b/02_01.AMC").string());

  const std::vector<std::string> missing = {(dir / "nothing").string()};
  Result<std::vector<MotionInput>> none = collect_motion_files(missing);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::io);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace keypose
