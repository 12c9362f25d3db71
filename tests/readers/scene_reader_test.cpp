// The FBX and glTF reader on small files the tests write (tests/readers/scene_test_files.hpp):
// every case runs without ../shared. World positions are checked against plain matrix
// products of the files' own numbers.
#include "keypose/readers/scene_reader.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "keypose/core/body_points.hpp"
#include "keypose/core/forward_kinematics.hpp"
#include "keypose/core/motion.hpp"
#include "reader_test_support.hpp"
#include "scene_test_files.hpp"

namespace keypose {
namespace {

namespace fs = std::filesystem;
using test::GltfBuffer;
using test::TestScene;

/// A folder that removes itself, for a .gltf and its .bin.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ =
        fs::temp_directory_path() / ("keypose_scene_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string write(const std::string& name, const std::string& content) const {
    std::ofstream out(path_ / name, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    return (path_ / name).string();
  }

 private:
  fs::path path_;
};

Result<Motion> read_bytes(const std::string& bytes, const std::string& name, const SceneOptions& options = {}) {
  Warnings w;
  Result<std::unique_ptr<FrameSource>> source = open_scene_motion_from_memory(bytes, name, options, w);
  if (!source) return std::move(source).error();
  return read_all_frames(**source);
}

Result<Motion> read_path(const std::string& path, const SceneOptions& options = {}) {
  Warnings w;
  Result<std::unique_ptr<FrameSource>> source = open_scene_motion(path, options, w);
  if (!source) return std::move(source).error();
  return read_all_frames(**source);
}

Motion ok(Result<Motion> m) {
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().to_string());
  return m.ok() ? std::move(m).value() : Motion{};
}

bool has_warning(const Motion& m, const std::string& fragment) {
  for (const Warning& w : m.warnings) {
    if (w.message.find(fragment) != std::string::npos) return true;
  }
  return false;
}

/// Largest distance between the reader's FK positions and the expected ones (scaled by
/// `metres_per_unit`), over every node that is a joint (every node but those left out as no
/// bones) and every frame.
double worst_error(const Motion& m, const TestScene& scene, int animation, double metres_per_unit) {
  const std::vector<double> fk = forward_kinematics_all(m);
  const std::size_t n = m.skeleton.joint_count();
  double worst = 0;
  for (std::size_t f = 0; f < m.frame_count(); ++f) {
    const double t = static_cast<double>(f) * m.header.frame_time;
    const std::vector<Vec3> expected = test::expected_positions(scene, animation, t);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
      const int j = m.skeleton.find(scene.nodes[i].name);
      if (j < 0 && std::any_of(m.header.left_out_nodes.begin(), m.header.left_out_nodes.end(),
                               [&](const LeftOutNode& left) { return left.name == scene.nodes[i].name; })) {
        continue;  // not a bone: not a joint
      }
      EXPECT_GE(j, 0) << scene.nodes[i].name;
      if (j < 0) continue;
      const double* p = &fk[(f * n + static_cast<std::size_t>(j)) * 3];
      worst = std::max(worst, norm(Vec3{p[0], p[1], p[2]} - metres_per_unit * expected[i]));
    }
  }
  return worst;
}

// ------------------------------------------------------------------------------ sniffing

TEST(SceneFormat, SniffsEachFormatByItsFirstBytes) {
  EXPECT_EQ(sniff_scene_format(std::string("Kaydara FBX Binary  \0\x1a\0", 23)), SceneFormat::fbx_binary);
  EXPECT_EQ(sniff_scene_format("; FBX 7.4.0 project file\n"), SceneFormat::fbx_ascii);
  EXPECT_EQ(sniff_scene_format("\xEF\xBB\xBF\n; FBX 6.1.0 project file"), SceneFormat::fbx_ascii);
  EXPECT_EQ(sniff_scene_format("FBXHeaderExtension:  {\n"), SceneFormat::fbx_ascii);
  EXPECT_EQ(sniff_scene_format("{\n  \"asset\": {\"version\": \"2.0\"}}"), SceneFormat::gltf_json);
  EXPECT_EQ(sniff_scene_format(std::string("glTF\2\0\0\0", 8)), SceneFormat::glb);
  EXPECT_EQ(sniff_scene_format("{\"frames\": []}"), SceneFormat::unknown);  // JSON, not glTF
  EXPECT_EQ(sniff_scene_format("HIERARCHY\nROOT Hips"), SceneFormat::unknown);
  EXPECT_EQ(sniff_scene_format(""), SceneFormat::unknown);
  EXPECT_TRUE(has_scene_extension("a/walk.FBX"));
  EXPECT_TRUE(has_scene_extension("x.glb"));
  EXPECT_FALSE(has_scene_extension("x.bvh"));
}

TEST(SceneFormat, NonFbxNamedFbxIsRefusedClearly) {
  const std::string bvh = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n";
  Result<Motion> m = read_bytes(bvh, "walk.fbx");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().where.file, "walk.fbx");
  EXPECT_NE(m.error().message.find("not an FBX file"), std::string::npos) << m.error().to_string();
  EXPECT_FALSE(m.error().hint.empty());

  const std::string gltf = test::gltf_json(test::humanoid(), GltfBuffer::embedded);
  m = read_bytes(gltf, "walk.fbx");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("the content is glTF (JSON)"), std::string::npos) << m.error().to_string();
  EXPECT_EQ(m.error().hint, "rename it to .gltf");

  m = read_bytes(test::fbx_binary(test::fbx_records(test::humanoid())), "walk.glb");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("FBX (binary)"), std::string::npos) << m.error().to_string();
}

// ------------------------------------------------------------------------------- glTF

TEST(SceneGltf, EmbeddedBufferGivesTheNodesWorldPositions) {
  const TestScene scene = test::humanoid();
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "wave.gltf"));
  EXPECT_EQ(m.header.format, "gltf");
  EXPECT_EQ(m.skeleton.length_unit, "m");
  // Keys every 0.1 s: sampled at 10 fps, one frame per key.
  EXPECT_DOUBLE_EQ(m.header.fps(), 10);
  EXPECT_EQ(m.header.frame_rate_source, "key spacing (keys every 1/10 s)");
  EXPECT_EQ(m.frame_count(), 5u);
  // glTF is in metres: the file's numbers are positions. Float keys: 1e-5 of a 170-unit body.
  EXPECT_LT(worst_error(m, scene, 0, 1.0), 1e-4);
}

TEST(SceneGltf, BetweenKeysTranslationsLerpAndRotationsSlerp) {
  const TestScene scene = test::humanoid();
  SceneOptions options;
  options.fps = 40;  // three frames between keys
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "wave.gltf", options));
  EXPECT_EQ(m.frame_count(), 17u);
  EXPECT_EQ(m.header.frame_rate_source, "--fps");
  EXPECT_LT(worst_error(m, scene, 0, 1.0), 1e-4);
}

TEST(SceneGltf, ExternalBufferAndGlbReadTheSameAsEmbedded) {
  const TestScene scene = test::humanoid();
  const Motion embedded = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "wave.gltf"));
  TempDir dir;
  std::string bin;
  const std::string json = test::gltf_json(scene, GltfBuffer::external, &bin, "wave_data.bin");
  (void)dir.write("wave_data.bin", bin);
  const Motion external = ok(read_path(dir.write("wave.gltf", json)));
  const Motion binary = ok(read_path(dir.write("wave.glb", test::glb(scene))));
  EXPECT_EQ(external.values, embedded.values);
  EXPECT_EQ(binary.values, embedded.values);
  EXPECT_EQ(binary.skeleton.joint_count(), embedded.skeleton.joint_count());

  // From memory nothing but the given bytes is read: the external buffer is missing.
  Result<Motion> missing = read_bytes(json, "wave.gltf");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("Assimp cannot read"), std::string::npos) << missing.error().to_string();
}

TEST(SceneGltf, StepHoldsTheEarlierKey) {
  TestScene scene = test::humanoid();
  for (test::SceneTrack& t : scene.animations[0].tracks) t.interpolation = "STEP";
  SceneOptions options;
  options.fps = 40;
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "step.gltf", options));
  EXPECT_LT(worst_error(m, scene, 0, 1.0), 1e-4);  // the expectation holds keys too
  // And it is not linear: frame 2 (0.05 s) equals frame 0.
  const std::size_t c = m.skeleton.channel_count();
  for (std::size_t i = 0; i < c; ++i) EXPECT_EQ(m.frame(1)[i], m.frame(0)[i]) << i;
}

TEST(SceneGltf, CubicSplineIsReadThroughItsKeyValuesWithAWarning) {
  const TestScene scene = test::humanoid();
  // The tangents are written as 5 everywhere: had the reader taken a tangent for a value,
  // the positions would be far off.
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded, nullptr, "", 5.0), "cubic.gltf"));
  EXPECT_TRUE(has_warning(m, "CUBICSPLINE")) << (m.warnings.empty() ? "" : m.warnings[0].message);
  EXPECT_LT(worst_error(m, scene, 0, 1.0), 1e-4);  // at the keys
}

TEST(SceneGltf, MixamoPrefixMapsTheSixteenPoints) {
  const Motion m = ok(read_bytes(test::gltf_json(test::humanoid("mixamorig:"), GltfBuffer::embedded), "mixamo.gltf"));
  Warnings w;
  Result<BodyPointMapping> mapping = map_body_points(m.skeleton, {}, MissingPointPolicy::fail, "mixamo.gltf", w);
  ASSERT_TRUE(mapping.ok()) << mapping.error().to_string();
  EXPECT_EQ(mapping->convention, "Mixamo / HumanIK");
  for (const MappedPoint& p : mapping->points) EXPECT_EQ(p.source, MappingSource::alias) << body_point_name(p.target);
  EXPECT_EQ(mapping->points[static_cast<int>(BodyPoint::left_toe)].joint_name, "mixamorig:LeftToeBase");
  EXPECT_EQ(mapping->points[static_cast<int>(BodyPoint::right_finger)].joint_name, "mixamorig:RightHandIndex1");
}

TEST(SceneGltf, StaticLeavesAreEndPointsAndMovingLeavesHavePositions) {
  TestScene scene = test::humanoid();
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "wave.gltf"));
  const Joint& top = m.skeleton.joints[m.skeleton.find("HeadTop_End")];
  EXPECT_TRUE(top.is_end_point);
  EXPECT_EQ(top.channel_count, 0);
  EXPECT_NEAR(top.offset.y, 18, 1e-5);
  const Joint& hips = m.skeleton.joints[m.skeleton.find("Hips")];
  EXPECT_EQ(hips.channel_count, 6);
  EXPECT_EQ(m.skeleton.channels[hips.first_channel + 3], ChannelKind::z_rotation);
  EXPECT_DOUBLE_EQ(m.skeleton.angle_to_radians, 1.0);

  // A leaf with its own keys gets the three position channels.
  const int toe = m.skeleton.find("LeftToe_End");
  int toe_node = 0;
  while (scene.nodes[toe_node].name != "LeftToe_End") ++toe_node;
  scene.animations[0].tracks.push_back({toe_node, {0, 0.4}, {{0, 0, 5}, {0, 2, 5}}, {}, {}});
  const Motion moving = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "wave.gltf"));
  EXPECT_TRUE(m.skeleton.joints[toe].is_end_point);
  EXPECT_FALSE(moving.skeleton.joints[toe].is_end_point);
  EXPECT_EQ(moving.skeleton.joints[toe].channel_count, 3);
  EXPECT_LT(worst_error(moving, scene, 0, 1.0), 1e-4);
}

TEST(SceneGltf, UnnamedNodesAreNamedByTheirIndex) {
  TestScene scene = test::humanoid();
  scene.nodes[1].name.clear();  // Spine
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "wave.gltf"));
  EXPECT_GE(m.skeleton.find("nodes[1]"), 0);
}

// ------------------------------------------------------------------------ helper nodes

/// The humanoid under a "reference" root at the floor origin (as Brekel captures have), with
/// what 3ds Max puts beside a Biped (pab_jog.fbx): cameras with their targets, a sky light,
/// "Bip01 Footsteps" under the hips, and a prop far from the body.
TestScene humanoid_with_helpers() {
  const TestScene body = test::humanoid();
  TestScene s = body;
  s.nodes.clear();
  s.nodes.push_back({"reference", -1, {0, 0, 0}, {}, {1, 1, 1}, {}});
  for (test::SceneNode n : body.nodes) {
    n.parent += 1;  // the hips (-1) go under the reference root, the rest keep their parents
    s.nodes.push_back(n);
  }
  for (test::SceneAnimation& a : s.animations)
    for (test::SceneTrack& t : a.tracks) t.node += 1;
  const auto hips = 1, spine1 = 3;
  s.nodes.push_back({"Bip01 Footsteps", hips, {0, -100, 0}, {}, {1, 1, 1}, {}});
  s.nodes.push_back({"Camera01", -1, {400, 150, 600}, {}, {1, 1, 1}, {}});
  s.nodes.push_back({"Camera01.Target", -1, {0, 100, 0}, {}, {1, 1, 1}, {}});
  s.nodes.push_back({"Sky01", -1, {0, 800, 0}, {}, {1, 1, 1}, {}});
  s.nodes.push_back({"Balloon", spine1, {0, 900, 0}, {}, {1, 1, 1}, {}});
  return s;
}

TEST(SceneHelpers, CamerasLightsFootstepsAReferenceRootAndFarLeavesAreLeftOut) {
  const TestScene scene = humanoid_with_helpers();
  for (const std::string& bytes :
       {test::gltf_json(scene, GltfBuffer::embedded), test::fbx_binary(test::fbx_records(scene))}) {
    const bool fbx = bytes.front() != '{';
    SceneOptions at_keys;  // the keys are 0.1 s apart: compared where they are
    at_keys.fps = 10;
    const Motion m = ok(read_bytes(bytes, fbx ? "brekel.fbx" : "brekel.gltf", at_keys));
    std::map<std::string, std::string> left_out;
    for (const LeftOutNode& n : m.header.left_out_nodes) left_out[n.name] = n.reason;
    EXPECT_EQ(left_out["reference"], "above the body and never moves (a scene or reference root)");
    EXPECT_EQ(left_out["Bip01 Footsteps"], "a 3ds Max Biped footsteps helper (by its name)");
    EXPECT_EQ(left_out["Camera01"], "a camera or light (by its name)");
    EXPECT_EQ(left_out["Camera01.Target"], "a camera or light target (by its name)");
    EXPECT_EQ(left_out["Sky01"], "a camera or light (by its name)");
    EXPECT_TRUE(left_out["Balloon"].starts_with("far outside the body")) << left_out["Balloon"];
    for (const auto& [name, reason] : left_out) EXPECT_LT(m.skeleton.find(name), 0) << name;
    // The body is whole, the hips its root, and every joint where it was.
    EXPECT_EQ(m.skeleton.joints[0].name, "Hips");
    EXPECT_EQ(m.skeleton.joints[0].parent, -1);
    EXPECT_EQ(m.skeleton.joint_count(), test::humanoid().nodes.size());
    EXPECT_LT(worst_error(m, test::humanoid(), 0, fbx ? 0.01 : 1.0), 1e-4);
  }
}

// -------------------------------------------------------------------------------- FBX

TEST(SceneFbx, AsciiAndBinaryGiveTheNodesWorldPositions) {
  // Pre-rotations on the upper arms make Assimp add pivot helper nodes, which are folded.
  const TestScene scene = test::humanoid("", true);
  const std::vector<test::FbxRecord> records = test::fbx_records(scene);
  const Motion ascii = ok(read_bytes(test::fbx_ascii(records), "wave.fbx"));
  const Motion binary = ok(read_bytes(test::fbx_binary(records), "wave.fbx"));
  EXPECT_EQ(ascii.header.format, "fbx");
  EXPECT_DOUBLE_EQ(ascii.header.fps(), 30);  // time mode 6
  EXPECT_EQ(ascii.header.frame_rate_source, "file");
  EXPECT_EQ(ascii.frame_count(), 13u);  // 0.4 s at 30 fps
  for (const Joint& j : ascii.skeleton.joints) EXPECT_EQ(j.name.find("$AssimpFbx$"), std::string::npos) << j.name;
  EXPECT_EQ(binary.values, ascii.values);
  // Centimetres to metres. Between the keys (0.1 s) the reader slerps Assimp's quaternion
  // keys, which Assimp makes at the FBX key times only: compare at the keys (frames 0, 3, ...).
  SceneOptions ten;
  ten.fps = 10;
  const Motion at_keys = ok(read_bytes(test::fbx_binary(records), "wave.fbx", ten));
  EXPECT_EQ(at_keys.frame_count(), 5u);
  EXPECT_LT(worst_error(at_keys, scene, 0, 0.01), 1e-6);
}

TEST(SceneFbx, ZUpInchesAreConvertedToYUpMetres) {
  // The same figure stood up in a Z-up file (a root turned +90 degrees about X), declared as
  // 3ds Max does (Z up, -Y front) in inches at 24 fps.
  const TestScene y_up = test::humanoid("", true);
  TestScene z_up = y_up;
  z_up.nodes.insert(z_up.nodes.begin(), test::SceneNode{"ZUp", -1, {}, {90, 0, 0}, {1, 1, 1}, {}});
  for (std::size_t i = 1; i < z_up.nodes.size(); ++i) z_up.nodes[i].parent += 1;
  for (test::SceneTrack& t : z_up.animations[0].tracks) {
    t.node += 1;
    for (double& s : t.times) s *= 2.4;  // keys every 0.24 s: 24 fps has them on frames
  }
  z_up.up_axis = 2, z_up.front_axis = 1, z_up.front_sign = -1, z_up.unit_cm = 2.54, z_up.time_mode = 11;
  SceneOptions at_keys;
  at_keys.fps = 1 / 0.24;
  const Motion m = ok(read_bytes(test::fbx_ascii(test::fbx_records(z_up)), "zup.fbx", at_keys));
  ASSERT_EQ(m.frame_count(), 5u);
  TestScene expected = y_up;
  for (test::SceneTrack& t : expected.animations[0].tracks)
    for (double& s : t.times) s *= 2.4;
  EXPECT_LT(worst_error(m, expected, 0, 0.0254), 1e-6);
  // The file's own rate.
  const Motion native = ok(read_bytes(test::fbx_ascii(test::fbx_records(z_up)), "zup.fbx"));
  EXPECT_DOUBLE_EQ(native.header.fps(), 24);
  EXPECT_DOUBLE_EQ(native.header.frame_time_in_file, 1.0 / 24);
}

// ---------------------------------------------------------------- animations and errors

TEST(SceneAnimations, TheFirstIsReadWithANoteAndOthersByNameOrIndex) {
  TestScene scene = test::humanoid();
  test::SceneAnimation still = scene.animations[0];
  still.name = "still";
  for (test::SceneTrack& t : still.tracks) {
    for (auto* v : {&t.translations, &t.rotations}) {
      if (!v->empty()) std::fill(v->begin(), v->end(), v->front());
    }
  }
  scene.animations.push_back(still);
  const std::string file = test::gltf_json(scene, GltfBuffer::embedded);
  const Motion first = ok(read_bytes(file, "two.gltf"));
  EXPECT_TRUE(has_warning(first, "2 animations (0 'wave', 1 'still')"));
  EXPECT_TRUE(has_warning(first, "--animation"));

  SceneOptions by_name;
  by_name.animation_name = "still";
  const Motion still_motion = ok(read_bytes(file, "two.gltf", by_name));
  EXPECT_FALSE(has_warning(still_motion, "animations"));
  EXPECT_LT(worst_error(still_motion, scene, 1, 1.0), 1e-4);
  SceneOptions by_index;
  by_index.animation_index = 1;
  EXPECT_EQ(ok(read_bytes(file, "two.gltf", by_index)).values, still_motion.values);

  by_name.animation_name = "run";
  Result<Motion> none = read_bytes(file, "two.gltf", by_name);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::bad_usage);
  EXPECT_NE(none.error().message.find("no animation named 'run': the file has 0 'wave', 1 'still'"), std::string::npos)
      << none.error().to_string();
  by_index.animation_index = 2;
  EXPECT_EQ(read_bytes(file, "two.gltf", by_index).error().kind, ErrorKind::bad_usage);
}

TEST(SceneAnimations, SummaryListsThem) {
  TestScene scene = test::humanoid();
  scene.animations.push_back(scene.animations[0]);
  scene.animations[1].name = "slow";
  for (test::SceneTrack& t : scene.animations[1].tracks)
    for (double& s : t.times) s *= 3;
  TempDir dir;
  Warnings w;
  Result<SceneSummary> summary =
      read_scene_summary(dir.write("two.gltf", test::gltf_json(scene, GltfBuffer::embedded)), w);
  ASSERT_TRUE(summary.ok()) << summary.error().to_string();
  EXPECT_EQ(summary->format, SceneFormat::gltf_json);
  EXPECT_EQ(summary->node_count, scene.nodes.size());
  ASSERT_EQ(summary->animations.size(), 2u);
  EXPECT_EQ(summary->animations[1].name, "slow");
  EXPECT_NEAR(summary->animations[1].duration_seconds, 1.2, 1e-6);
  EXPECT_DOUBLE_EQ(summary->animations[1].ticks_per_second, 1000);  // Assimp's glTF time unit
  EXPECT_EQ(summary->animations[1].channel_count, scene.animations[1].tracks.size());
  EXPECT_NEAR(summary->animations[1].frame_rate, 10.0 / 3, 1e-9);
  EXPECT_EQ(summary->animations[1].frame_count, 5u);
  EXPECT_TRUE(summary->animations[1].problem.empty());
}

TEST(SceneErrors, SkeletonWithoutAnimation) {
  TestScene scene = test::humanoid();
  scene.animations.clear();
  for (const std::string& file :
       {test::gltf_json(scene, GltfBuffer::embedded), test::fbx_binary(test::fbx_records(scene))}) {
    const bool gltf = file.front() == '{';
    Result<Motion> m = read_bytes(file, gltf ? "rig.gltf" : "rig.fbx");
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().kind, ErrorKind::bad_input);
    EXPECT_NE(m.error().message.find("but no animation"), std::string::npos) << m.error().to_string();
    EXPECT_FALSE(m.error().hint.empty());
  }
}

TEST(SceneErrors, AnimationThatMovesNothing) {
  TestScene scene = test::humanoid();
  for (test::SceneTrack& t : scene.animations[0].tracks) {
    t.times.resize(1);
    if (!t.translations.empty()) t.translations.resize(1);
    if (!t.rotations.empty()) t.rotations.resize(1);
  }
  Result<Motion> m = read_bytes(test::fbx_ascii(test::fbx_records(scene)), "pose.fbx");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("moves nothing"), std::string::npos) << m.error().to_string();
  EXPECT_NE(m.error().hint.find("pose"), std::string::npos);
}

TEST(SceneErrors, NoHumanoidSkeletonIsReadAndThenNotMapped) {
  TestScene crane;
  crane.nodes = {{"Base", -1, {0, 0, 0}, {}, {1, 1, 1}, {}},
                 {"Boom", 0, {0, 2, 0}, {}, {1, 1, 1}, {}},
                 {"Hook", 1, {3, 0, 0}, {}, {1, 1, 1}, {}}};
  crane.animations = {{"swing", {{1, {0, 1}, {}, {{0, 0, 0}, {0, 90, 0}}, {}}}}};
  const Motion m = ok(read_bytes(test::gltf_json(crane, GltfBuffer::embedded), "crane.gltf"));
  EXPECT_LT(worst_error(m, crane, 0, 1.0), 1e-6);
  Warnings w;
  Result<BodyPointMapping> mapping = map_body_points(m.skeleton, {}, MissingPointPolicy::substitute, "crane.gltf", w);
  ASSERT_FALSE(mapping.ok());
  EXPECT_NE(mapping.error().message.find("cannot map this skeleton"), std::string::npos);
  EXPECT_NE(mapping.error().hint.find("joints in the file: Boom."), std::string::npos) << mapping.error().hint;
  // The base never moves and only carries the boom: a root above the moving part, left out.
  ASSERT_EQ(m.header.left_out_nodes.size(), 1u);
  EXPECT_EQ(m.header.left_out_nodes[0].name, "Base");
}

TEST(SceneErrors, TruncatedAndCorruptFilesAreErrorsNotCrashes) {
  const TestScene scene = test::humanoid();
  const std::string files[][2] = {{test::fbx_binary(test::fbx_records(scene)), "cut.fbx"},
                                  {test::fbx_ascii(test::fbx_records(scene)), "cut.fbx"},
                                  {test::gltf_json(scene, GltfBuffer::embedded), "cut.gltf"},
                                  {test::glb(scene), "cut.glb"}};
  for (const auto& [bytes, name] : files) {
    for (double fraction : {0.0, 0.05, 0.5, 0.9}) {
      const std::string cut = bytes.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(bytes.size())));
      SCOPED_TRACE(name + " cut to " + std::to_string(cut.size()) + " bytes");
      Result<Motion> m = read_bytes(cut, name);
      ASSERT_FALSE(m.ok());
      EXPECT_EQ(m.error().where.file, name);
      EXPECT_FALSE(m.error().hint.empty()) << m.error().to_string();
    }
    std::string flipped = bytes;
    for (std::size_t i = 40; i < flipped.size(); i += 97) flipped[i] = static_cast<char>(flipped[i] ^ 0x5A);
    Result<Motion> m = read_bytes(flipped, name);  // either reads or says why
    if (!m.ok()) {
      EXPECT_EQ(m.error().where.file, name) << m.error().to_string();
    }
  }
  Result<Motion> missing = read_path("/nonexistent/walk.fbx");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::io);
}

TEST(SceneErrors, ABinaryFbxRecordWhosePropertiesRunPastItsEndIsRefusedBeforeAssimpSeesIt) {
  // Assimp 5.2.5 adds the property length to a pointer; a huge one wraps round and an assertion
  // aborts the process (found by fuzz_scene; the file is fuzz/regressions/scene/).
  std::string bytes = std::string("Kaydara FBX Binary  ") + '\0' + '\x1a' + '\0';
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  auto u64 = [&](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  u32(7700);
  u64(27 + 25 + 1 + 5);  // the record's end: its header, the name "P" and one 32-bit property
  u64(1);
  u64(~std::uint64_t{0} - 1000);  // the property list's length
  bytes += '\x01';
  bytes += "PI";
  u32(5);
  bytes += std::string(25 + 160, '\0');  // the null record and padding
  Result<Motion> m = read_bytes(bytes, "damaged.fbx");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().kind, ErrorKind::bad_input);
  EXPECT_NE(m.error().message.find("the record at byte 27 says its properties take"), std::string::npos)
      << m.error().to_string();
}

TEST(SceneErrors, FbxOlderThan2011IsRefusedWithTheWayOut) {
  std::vector<test::FbxRecord> records = test::fbx_records(test::humanoid());
  records[0].children[1].values = {std::int32_t{6100}};  // FBXHeaderExtension / FBXVersion
  Result<Motion> m = read_bytes(test::fbx_ascii(records), "old.fbx");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("old format version"), std::string::npos) << m.error().to_string();
  EXPECT_NE(m.error().hint.find("FBX 2011"), std::string::npos) << m.error().hint;
}

TEST(SceneErrors, HierarchiesThatAreNoTreesAreRefusedBeforeAssimp) {
  // A Model that is its own parent sent Assimp 5.2.5 into endless recursion (fuzz_scene).
  std::vector<test::FbxRecord> records = test::fbx_records(test::humanoid());
  for (test::FbxRecord& c : records[3].children) {  // Connections: Spine (1001) -> Hips (1000) becomes Hips -> Hips
    if (std::get<std::int64_t>(c.values[1]) == 1001) c.values[1] = std::int64_t{1000};
  }
  for (const std::string& file : {test::fbx_ascii(records), test::fbx_binary(records)}) {
    Result<Motion> m = read_bytes(file, "loop.fbx");
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().message.find("FBX model 'Hips' has several parents"), std::string::npos)
        << m.error().to_string();
  }
  // A chain deeper than any rig.
  TestScene deep;
  for (int i = 0; i <= 1001; ++i) deep.nodes.push_back({"n" + std::to_string(i), i - 1, {0, 1, 0}, {}, {1, 1, 1}, {}});
  deep.animations = {{"a", {{0, {0, 1}, {{0, 0, 0}, {1, 0, 0}}, {}, {}}}}};
  for (const auto& [file, name] : {std::pair{test::fbx_binary(test::fbx_records(deep)), "deep.fbx"},
                                   {test::gltf_json(deep, GltfBuffer::embedded), "deep.gltf"}}) {
    Result<Motion> m = read_bytes(file, name);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().message.find("more than 1000 levels deep"), std::string::npos) << m.error().to_string();
  }
  deep.nodes.resize(900);
  EXPECT_TRUE(read_bytes(test::gltf_json(deep, GltfBuffer::embedded), "deep.gltf").ok());
}

TEST(SceneErrors, DeepNestingIsRefusedBeforeAssimp) {
  std::string json = "{\"asset\":{\"version\":\"2.0\"},\"extras\":";
  for (int i = 0; i < 100000; ++i) json += '[';
  Result<Motion> m = read_bytes(json, "deep.gltf");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("levels deep"), std::string::npos) << m.error().to_string();
}

// ---------------------------------------------------------------------- scale and turns

TEST(SceneScale, UnequalAnimatedAndMirroredScaleKeepExactPositionsWithWarnings) {
  TestScene scene = test::humanoid();
  auto node = [&](const std::string& name) {
    int i = 0;
    while (scene.nodes[i].name != name) ++i;
    return i;
  };
  scene.nodes[node("Spine1")].scale = {1, 1.5, 0.5};
  scene.nodes[node("LeftForeArm")].scale = {-1, 1, 1};
  scene.animations[0].tracks.push_back({node("RightUpLeg"), {0, 0.4}, {}, {}, {{1, 1, 1}, {2, 2, 2}}});
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "scaled.gltf"));
  EXPECT_TRUE(has_warning(m, "node 'Spine1' scale unequally"));
  EXPECT_TRUE(has_warning(m, "node 'RightUpLeg' change scale"));
  EXPECT_TRUE(has_warning(m, "node 'LeftForeArm' are mirrored"));
  EXPECT_LT(worst_error(m, scene, 0, 1.0), 1e-4);
  SceneOptions options;
  options.fps = 40;
  EXPECT_LT(
      worst_error(ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "scaled.gltf", options)), scene, 0, 1.0),
      1e-4);
}

TEST(SceneRotation, AnglesStayContinuousThroughWholeTurns) {
  TestScene spinner;
  spinner.nodes = {{"Root", -1, {}, {}, {1, 1, 1}, {}},
                   {"Arm", 0, {1, 0, 0}, {}, {1, 1, 1}, {}},
                   {"Tip", 1, {1, 0, 0}, {}, {1, 1, 1}, {}}};
  std::vector<double> times;
  std::vector<Vec3> turns;
  for (int k = 0; k <= 24; ++k) {
    times.push_back(k / 24.0);
    turns.push_back({0, 30.0 * k, 0});  // two whole turns about y
  }
  spinner.animations = {{"spin", {{0, times, {}, turns, {}}}}};
  const Motion m = ok(read_bytes(test::gltf_json(spinner, GltfBuffer::embedded), "spin.gltf"));
  ASSERT_EQ(m.frame_count(), 25u);
  EXPECT_LT(worst_error(m, spinner, 0, 1.0), 1e-6);
  const int root = m.skeleton.find("Root");
  const int first = m.skeleton.joints[root].first_channel;
  double largest_step = 0, total = 0;
  for (std::size_t f = 1; f < m.frame_count(); ++f) {
    for (int c = 3; c < 6; ++c) {
      const double step = m.frame(f)[first + c] - m.frame(f - 1)[first + c];
      largest_step = std::max(largest_step, std::abs(step));
      if (c == 5) total += step;
    }
  }
  EXPECT_LT(largest_step, 0.6);  // 30 degrees a frame, never a jump of 2 pi
  EXPECT_NEAR(total, 4 * std::numbers::pi, 1e-6);
}

TEST(SceneTiming, IrregularKeysAreSampledAtTheDefaultRateWithAWarning) {
  TestScene scene = test::humanoid();
  for (test::SceneTrack& t : scene.animations[0].tracks) t.times = {0, 0.1, 0.17, 0.3, 0.4};
  const Motion m = ok(read_bytes(test::gltf_json(scene, GltfBuffer::embedded), "odd.gltf"));
  EXPECT_DOUBLE_EQ(m.header.fps(), scene_default_fps);
  EXPECT_EQ(m.header.frame_rate_source, "default (30 fps)");
  EXPECT_TRUE(has_warning(m, "no frame rate"));
  EXPECT_EQ(m.frame_count(), 13u);
  EXPECT_LT(worst_error(m, scene, 0, 1.0), 1e-4);
}

}  // namespace
}  // namespace keypose
