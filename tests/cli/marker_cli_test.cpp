// Marker files through every front-end of the command line: the bundled seeds of fuzz/seeds
// (a made-up Plug-in Gait take in C3D and TRC, a gap and two events), and the Vicon and CMU
// takes of ../shared/data/c3d when they are there.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"
#include "test_support.hpp"

namespace keypose {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class MarkerCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("keypose_markers_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  test::CliRun run(const std::string& args) { return test::run_keypose(dir_, dir_, args); }
  static std::string seed(const std::string& name) { return (test::source_dir() / "fuzz" / "seeds" / name).string(); }
  fs::path dir_;
};

TEST_F(MarkerCli, InfoShowsTheMarkerSetWhatEachPointIsMadeOfTheEventsAndTheGaps) {
  const test::CliRun r = run("info '" + seed("c3d/plug_in_gait_intel_float.c3d") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("markers    26 labelled, 0 unlabelled, 1 model outputs (1 angle)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("marker set Vicon Plug-in Gait (full body)"), std::string::npos);
  EXPECT_NE(r.out.find("    head            LFHD + RFHD + LBHD + RBHD    marker set"), std::string::npos);
  EXPECT_NE(r.out.find("    left_hip        LASI + LPSI"), std::string::npos);
  EXPECT_NE(r.out.find("    Foot Strike    Right       0.080 s  frame 8"), std::string::npos);
  EXPECT_NE(r.out.find("gaps       1 filled (at most 10 frames each, in 3 frames); frames 0..0 left out: LFHD (head)"),
            std::string::npos);

  const test::CliRun j = run("info '" + seed("c3d/plug_in_gait_intel_float.c3d") + "' --format json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json info = json::parse(j.out);
  EXPECT_EQ(info["markers"]["marker_set"], "Vicon Plug-in Gait (full body)");
  EXPECT_EQ(info["markers"]["file_points"].size(), 27u);
  EXPECT_EQ(info["markers"]["file_points"][26]["kind"], "model output");
  EXPECT_EQ(info["markers"]["file_events"][0]["frame"], 3);
  EXPECT_EQ(info["body_points"]["mapping"][6]["markers"], json({"LWRA", "LWRB"}));
}

TEST_F(MarkerCli, ExtractSaysWhatWasFilledAndLeftOutAndTrcGivesWhatC3dGives) {
  const test::CliRun c =
      run("extract '" + seed("c3d/plug_in_gait_intel_float.c3d") + "' --format json --method gv --mode both");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const json k = json::parse(c.out);
  const json& gaps = k["markers"]["gaps"];
  ASSERT_EQ(gaps["filled"].size(), 1u);
  EXPECT_EQ(gaps["filled"][0], json({{"marker", "LWRA (left_wrist)"}, {"first_frame", 4}, {"frames", 3}}));
  EXPECT_EQ(gaps["left_out"][0]["last"], 0);
  EXPECT_EQ(k["skipped_frames"]["frames"], json({0}));
  EXPECT_NE(c.err.find("warning: 1 gaps of markers filled by linear interpolation"), std::string::npos) << c.err;

  const test::CliRun t = run("extract '" + seed("trc/plug_in_gait.trc") + "' --format json --method gv --mode both");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const json tk = json::parse(t.out);
  EXPECT_EQ(tk["source"]["format"], "trc");
  ASSERT_EQ(tk["keyposes"].size(), k["keyposes"].size());
  for (std::size_t i = 0; i < k["keyposes"].size(); ++i)
    EXPECT_EQ(tk["keyposes"][i]["frame"], k["keyposes"][i]["frame"]);
}

TEST_F(MarkerCli, LabelEventsWritesTheLabsEventsAsGroundTruth) {
  const test::CliRun r = run("label events '" + seed("c3d/plug_in_gait_dec_int.c3d") + "' -o gt.json --category walk");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json gt = json::parse(test::slurp(dir_ / "gt.json"));
  EXPECT_EQ(gt["category"], "walk");
  EXPECT_EQ(gt["periodic"], true);
  ASSERT_EQ(gt["keyposes"].size(), 2u);
  EXPECT_EQ(gt["keyposes"][0], json({{"frame", 3}, {"label", "left foot strike"}}));
  EXPECT_EQ(gt["keyposes"][1], json({{"frame", 8}, {"label", "right foot strike"}}));

  const test::CliRun other = run("label events '" + seed("c3d/plug_in_gait_dec_int.c3d") + "' --event 'Foot Off'");
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("no 'Foot Off' event"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("'Foot Strike' (2)"), std::string::npos);
  const test::CliRun none = run("label events '" + seed("trc/plug_in_gait.trc") + "'");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no events of its own"), std::string::npos);
}

TEST_F(MarkerCli, AnUnknownMarkerSetIsRefusedWithTheMarkersFoundAndAMappingFileMapsIt) {
  const test::CliRun r = run("extract '" + seed("c3d/no_labels_no_events.c3d") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot map these markers to the 16 body points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no labelled marker; 27 unlabelled points"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir_));

  // The seed's points in Plug-in Gait's order; a mapping file names them, means and all.
  std::ofstream(dir_ / "m.json") << R"({"head": ["*1", "*2", "*3", "*4"], "neck": ["*5", "*6"],
    "left_shoulder": "*7", "left_elbow": "*8", "left_wrist": ["*9", "*10"], "left_finger": "*11",
    "right_shoulder": "*12", "right_elbow": "*13", "right_wrist": ["*14", "*15"], "right_finger": "*16",
    "pelvis": ["*17", "*18", "*19", "*20"], "left_hip": ["*17", "*19"], "right_hip": ["*18", "*20"],
    "left_knee": "*21", "left_ankle": "*22", "left_toe": "*23", "right_knee": "*24", "right_ankle": "*25",
    "right_toe": "*26"})";
  const test::CliRun mapped =
      run("extract '" + seed("c3d/no_labels_no_events.c3d") + "' --mapping m.json --format json");
  ASSERT_EQ(mapped.exit_code, 0) << mapped.err;
  const test::CliRun named = run("extract '" + seed("c3d/plug_in_gait_intel_float.c3d") + "' --format json");
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(json::parse(mapped.out)["body_points"]["convention"], "mapping file");
  EXPECT_EQ(json::parse(mapped.out)["keyposes"], json::parse(named.out)["keyposes"]);

  // A list is for markers: on a skeleton it is refused where it is written.
  std::ofstream(dir_ / "list.json") << "{\n  \"head\": [\"Head\", \"Neck\"]\n}\n";
  const test::CliRun skeleton =
      run("extract '" + (test::sample_dir() / "07_01.amc").string() + "' --mapping list.json");
  EXPECT_EQ(skeleton.exit_code, 1);
  EXPECT_NE(skeleton.err.find("list.json:2:11: error: 'head' lists 2 names"), std::string::npos) << skeleton.err;
}

TEST_F(MarkerCli, ViewDrawsTheMarkersAndExportWritesTheBodyPointsAsABvhOfPositions) {
  const test::CliRun v = run("view '" + seed("c3d/plug_in_gait_mips_float.c3d") + "' -o v.html");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const std::string page = test::slurp(dir_ / "v.html");
  EXPECT_NE(page.find(R"("name":"LFHD","parent":-1,"side":"centre","marker":true)"), std::string::npos);
  EXPECT_NE(page.find(R"("name":"left_knee","parent":)"), std::string::npos);

  const test::CliRun e = run("export '" + seed("c3d/plug_in_gait_mips_float.c3d") + "' --as full -o e.bvh");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("19 joints, 57 channels per frame"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("conversion RMS 0 mm"), std::string::npos) << e.out;
  const std::string bvh = test::slurp(dir_ / "e.bvh");
  EXPECT_TRUE(bvh.starts_with("HIERARCHY\nROOT pelvis\n"));
  // keypose reads its own export back to the same 16 points.
  const test::CliRun back = run("info e.bvh --format json");
  ASSERT_EQ(back.exit_code, 0) << back.err;
  const json back_info = json::parse(back.out);  // named: a loop over a temporary's member would dangle
  for (const json& p : back_info["body_points"]["mapping"]) EXPECT_EQ(p["source"], "alias") << p;
}

TEST_F(MarkerCli, ThePlugInGaitWalkAndTheCmuTakeMapAllSixteenPoints) {
  KEYPOSE_REQUIRE_SHARED_C3D(folder, "");
  const test::CliRun pig = run("extract '" + folder + "/pig/PiG_Motion-FlatFoot-Full.c3d' --format json");
  ASSERT_EQ(pig.exit_code, 0) << pig.err;
  const json p = json::parse(pig.out);
  EXPECT_EQ(p["body_points"]["count"], 16);
  EXPECT_EQ(p["body_points"]["convention"], "Vicon Plug-in Gait (full body)");
  for (const json& m : p["body_points"]["mapping"]) EXPECT_EQ(m["source"], "marker set") << m;
  EXPECT_EQ(p["markers"]["events"], 12);
  EXPECT_EQ(p["up"]["axis"], "+Z");
  // info lists the lab's events as they happened (the file groups them by label and side).
  const test::CliRun info = run("info '" + folder + "/pig/PiG_Motion-FlatFoot-Full.c3d' --format json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const json events = json::parse(info.out)["markers"]["file_events"];
  ASSERT_EQ(events.size(), 12u);
  std::set<std::string> sides;
  for (std::size_t i = 0; i < events.size(); ++i) {
    sides.insert(events[i]["context"].get<std::string>() + " " + events[i]["label"].get<std::string>());
    if (i > 0) {
      EXPECT_LE(events[i - 1]["time"].get<double>(), events[i]["time"].get<double>()) << i;
    }
  }
  EXPECT_GE(sides.size(), 4u);  // left and right, strikes and offs, interleaved in time
  EXPECT_TRUE(p["body_check"]["upright_biped"].get<bool>());

  const test::CliRun cmu = run("extract '" + folder + "/cmu/85_02.c3d' --format json");
  ASSERT_EQ(cmu.exit_code, 0) << cmu.err;
  const json c = json::parse(cmu.out);
  EXPECT_EQ(c["body_points"]["convention"], "CMU / HDM05 (41 markers)");
  EXPECT_EQ(c["body_points"]["count"], 16);
  EXPECT_EQ(c["markers"]["subject"], "Male");
  EXPECT_EQ(c["markers"]["landmarks"]["pelvis"], json({"Male:LFWT", "Male:RFWT", "Male:LBWT", "Male:RBWT"}));
  EXPECT_TRUE(c["skipped_frames"]["frames"].empty());

  // The unmappable samples are refused with their markers (the quirky ones as their notes say:
  // tests/readers/c3d_reader_test.cpp).
  const test::CliRun gait = run("extract '" + folder + "/others/Gait.c3d'");
  EXPECT_EQ(gait.exit_code, 1);
  EXPECT_NE(gait.err.find("markers in the file: RSHO, ROFF, RELB"), std::string::npos) << gait.err;
  EXPECT_NE(gait.err.find("RKNE#2"), std::string::npos) << gait.err;
}

}  // namespace
}  // namespace keypose
