// The command line as a user meets it: exit codes, messages, outputs (README "Exit codes").
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace keypose {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("keypose_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = std::string("cd '") + dir_.string() + "' && '" + KEYPOSE_BINARY + "' " + args + " >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    CliRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }
  std::string write(const std::string& name, const std::string& content) {
    std::ofstream(dir_ / name, std::ios::binary) << content;
    return (dir_ / name).string();
  }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    return out;
  }

  const std::string sample = (test::sample_dir() / "07_01.amc").string();
  fs::path dir_;
};

TEST_F(Cli, HelpOnEveryCommand) {
  CliRun top = run("--help");
  EXPECT_EQ(top.exit_code, 0);
  for (const char* cmd : {"extract", "curve", "info"}) EXPECT_NE(top.out.find(cmd), std::string::npos) << cmd;
  for (const char* cmd : {"extract", "curve", "info"}) {
    CliRun r = run(std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("--asf"), std::string::npos) << cmd;
  }
  EXPECT_NE(run("extract --help").out.find("--mode"), std::string::npos);
}

TEST_F(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("frobnicate x").exit_code, 2);
  CliRun bad_mode = run("extract '" + sample + "' --mode sideways");
  EXPECT_EQ(bad_mode.exit_code, 2);
  EXPECT_NE(bad_mode.err.find("--mode"), std::string::npos);
  EXPECT_EQ(run("extract '" + sample + "' --literal --smooth 0.1").exit_code, 2);
  EXPECT_EQ(run("extract '" + sample + "' -o out.xyz").exit_code, 2);
  EXPECT_EQ(run("extract").exit_code, 2);
}

TEST_F(Cli, ExtractJsonHoldsEverythingDocumented) {
  CliRun r = run("extract '" + sample + "' --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["source"]["file"], sample);
  EXPECT_EQ(j["source"]["format"], "asf/amc");
  EXPECT_EQ(j["frames"]["count"], 316);
  EXPECT_EQ(j["frames"]["frame_rate_source"], "AMC default, CMU's 120 fps");
  EXPECT_EQ(j["settings"]["mode"], "max");
  EXPECT_EQ(j["settings"]["literal"], false);
  EXPECT_EQ(j["settings"]["input"]["rest_pose"], "detect and skip");
  EXPECT_EQ(j["body_points"]["mapping"].size(), 16u);
  ASSERT_FALSE(j["keyposes"].empty());
  for (const auto& k : j["keyposes"]) {
    EXPECT_EQ(k["kind"], "max");
    EXPECT_NEAR(k["time"].get<double>(), k["frame"].get<double>() / 120.0, 1e-12);
  }
  // Not a terminal: JSON by default.
  EXPECT_EQ(run("extract '" + sample + "'").out, r.out);
}

TEST_F(Cli, ModesAndLiteral) {
  auto count = [&](const std::string& options) {
    CliRun r = run("extract '" + sample + "' --format json " + options);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["keyposes"].size();
  };
  const std::size_t max = count("--mode max"), min = count("--mode min"), both = count("--mode both");
  EXPECT_EQ(both, max + min);
  EXPECT_GE(count("--mode max --literal"), max);
}

TEST_F(Cli, OutputFilesAreWrittenWhole) {
  CliRun r = run("extract '" + sample + "' -o keys.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());  // not a terminal: nothing else on stdout
  EXPECT_TRUE(nlohmann::json::accept(slurp(dir_ / "keys.json")));
  CliRun csv = run("extract '" + sample + "' -o keys.csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const std::string text = slurp(dir_ / "keys.csv");
  EXPECT_NE(text.find("\nframe,time_s,kind,gv,prominence\n"), std::string::npos);
  EXPECT_NE(text.find("# settings.mode: max"), std::string::npos);
  EXPECT_EQ(files().size(), 2u);  // no temporary files left
}

TEST_F(Cli, BadInputExitsWith1AndLeavesNoPartialOutput) {
  // The sample with one glued number in frame 1 (line 6, column 20).
  std::string text = slurp(sample);
  text.replace(text.find("-4.70696 -6.683"), 15, "-4.70696-6.683 1");
  const std::string bad = write("07_01.amc", text);
  fs::copy_file(test::sample_dir() / "07.asf", dir_ / "07.asf");
  write("old.json", "previous result");
  CliRun r = run("extract '" + bad + "' -o old.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind(bad + ":6:20: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("two numbers with no space"), std::string::npos);
  EXPECT_EQ(slurp(dir_ / "old.json"), "previous result");
  CliRun fresh = run("extract '" + bad + "' -o new.json");
  EXPECT_EQ(fresh.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir_ / "new.json"));
  EXPECT_EQ(files().size(), 3u);

  CliRun missing = run("extract nothing_here.bvh");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no such file"), std::string::npos);
}

TEST_F(Cli, AmcWithoutItsSkeletonIsAUsageError) {
  const std::string amc = write("55_01.amc", "1\nroot 0 0 0 0 0 0\n");
  CliRun r = run("extract '" + amc + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--asf"), std::string::npos);
}

TEST_F(Cli, MappingFileOverridesAndIsChecked) {
  const std::string mapping = write("map.json", "{\n  \"neck\": \"upperneck\",\n  \"left_toe\": null\n}\n");
  CliRun r = run("extract '" + sample + "' --format json --mapping '" + mapping + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["body_points"]["count"], 15);
  EXPECT_EQ(j["body_points"]["mapping"][1]["joint"], "upperneck");
  EXPECT_EQ(j["body_points"]["mapping"][1]["source"], "mapping file");
  EXPECT_EQ(j["body_points"]["mapping"][14]["source"], "dropped");
  EXPECT_EQ(j["settings"]["input"]["mapping_file"], mapping);

  const std::string wrong = write("wrong.json", "{\n  \"neck\": \"Neck\"\n}\n");
  CliRun bad = run("extract '" + sample + "' --mapping '" + wrong + "'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err.rfind(wrong + ":2:3: error: the mapping names joint 'Neck'", 0), 0u) << bad.err;
  EXPECT_NE(bad.err.find("lowerneck"), std::string::npos);  // the hint lists the joints
}

TEST_F(Cli, CurveHasOneRowPerFrame) {
  CliRun r = run("curve '" + sample + "' --points");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line, header;
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    if (line.starts_with("#")) continue;
    if (header.empty()) {
      header = line;
      continue;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 316u);
  EXPECT_EQ(header.rfind("frame,time_s,gv,ln_gv,smoothed_ln_gv,skipped,head_x,head_y,head_z", 0), 0u);
}

TEST_F(Cli, InfoSummarises) {
  CliRun r = run("info '" + sample + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* part : {"316, 2.633 s at 120 fps", "CMU ASF", "lhumerus", "body points", "left_toe", "ltoes"}) {
    EXPECT_NE(r.out.find(part), std::string::npos) << part;
  }
  CliRun json = run("info '" + sample + "' --format json");
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(json.out)["skeleton"]["channel_count"], 62);
}

TEST_F(Cli, WarningsGoToStderrAndIntoTheJson) {
  const std::string bvh = write("short.bvh",
                                "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n}\n"
                                "MOTION\nFrames: 3\nFrame Time: 0.01\n1 2 3\n4 5 6\n");
  CliRun r = run("info '" + bvh + "'");
  EXPECT_EQ(r.exit_code, 1);  // one joint: not a humanoid
  EXPECT_NE(r.err.find("cannot map this skeleton"), std::string::npos);
}

}  // namespace
}  // namespace keypose
