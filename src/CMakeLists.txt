# Each layer is one library; each links only the layers below it. keypose_add_library (in the
# root CMakeLists.txt) makes keypose_NAME, its alias keypose::NAME, and installs and exports it.

keypose_add_library(core SOURCES
  core/biped_check.cpp
  core/body_height.cpp
  core/body_orientation.cpp
  core/body_points.cpp
  core/block_kinematics.cpp
  core/body_tracks.cpp
  core/error.cpp
  core/euler_angles.cpp
  core/extrema.cpp
  core/forward_kinematics.cpp
  core/frame_analysis.cpp
  core/generalized_variance.cpp
  core/gv_keyposes.cpp
  core/joint_pose.cpp
  core/keypose.cpp
  core/kinematic_plan.cpp
  core/limits.cpp
  core/marker_body_source.cpp
  core/marker_sets.cpp
  core/marker_take.cpp
  core/motion.cpp
  core/motion_analysis.cpp
  core/percentile.cpp
  core/point_analysis.cpp
  core/posture_sample.cpp
  core/printable_text.cpp
  core/pose_speed_tracks.cpp
  core/quaternion.cpp
  core/reconstruction_error.cpp
  core/rest_pose.cpp
  core/setting_names.cpp
  core/simd_path.cpp
  core/setting_value.cpp
  core/skeleton.cpp
  core/smoothing.cpp
)
# No fused multiply-adds, even where -march allows them: the block forward kinematics (its
# SSE2 and AVX2 versions) must give the numbers of the frame-by-frame one bit for bit.
target_compile_options(keypose_core PRIVATE -ffp-contract=off)
if(KEYPOSE_SIMD_REFERENCE)
  target_compile_definitions(keypose_core PRIVATE KEYPOSE_SIMD_REFERENCE)
endif()
# keypose/core/version.hpp: the project's version, generated.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/keypose/core/version.hpp @ONLY)
target_sources(keypose_core PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_BINARY_DIR}/include
                                   FILES ${PROJECT_BINARY_DIR}/include/keypose/core/version.hpp)

# Files in and out that know no format of motion: JSON documents with located errors,
# atomic writes, the analysis as JSON, BVH text.
keypose_add_library(io SOURCES
  io/analysis_json.cpp
  io/atomic_file.cpp
  io/bvh_writer.cpp
  io/folder_lock.cpp
  io/input_file.cpp
  io/json_document.cpp
  io/json_tree.cpp
  PUBLIC keypose_core nlohmann_json::nlohmann_json
)

# FBX and glTF through Assimp (libassimp-dev), private to the readers: no header of keypose
# names an Assimp type. Only readers/assimp_backend.cpp calls into Assimp: the programs that
# link keypose_assimp_backend have it built in, the others (the keypose command) load it from
# the plugin libkeypose_assimp.so the first time a scene is read (readers/assimp_backend.hpp).
keypose_add_library(readers SOURCES
  readers/assimp_loader.cpp
  readers/amc_reader.cpp
  readers/asf_cache.cpp
  readers/asf_reader.cpp
  readers/bvh_reader.cpp
  readers/c3d_parameters.cpp
  readers/c3d_reader.cpp
  readers/frame_rate.cpp
  readers/fbx_syntax.cpp
  readers/gltf_buffers.cpp
  readers/gltf_interpolation.cpp
  readers/mapping_file.cpp
  readers/marker_labels.cpp
  readers/motion_file.cpp
  readers/motion_folder.cpp
  readers/motion_formats.cpp
  readers/scene_format.cpp
  readers/scene_import.cpp
  readers/scene_keys.cpp
  readers/scene_math.cpp
  readers/scene_reader.cpp
  readers/scene_rig.cpp
  readers/scene_space_time.cpp
  readers/scene_structure.cpp
  readers/short_decimals.cpp
  readers/text_scanner.cpp
  readers/trc_reader.cpp
  PUBLIC keypose_core
  PRIVATE keypose_io fmt::fmt ${CMAKE_DL_LIBS}
)
if(KEYPOSE_SIMD_REFERENCE)
  target_compile_definitions(keypose_readers PRIVATE KEYPOSE_SIMD_REFERENCE)
endif()
# The scene readers read aiScene's plain structures (headers only).
target_include_directories(keypose_readers PRIVATE $<TARGET_PROPERTY:assimp::assimp,INTERFACE_INCLUDE_DIRECTORIES>)

add_library(keypose_assimp_backend OBJECT readers/assimp_backend.cpp)
# Position-independent in every build: its objects go into the plugin, a shared module.
set_target_properties(keypose_assimp_backend PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(keypose_assimp_backend PUBLIC assimp::assimp PRIVATE keypose_warnings)
add_library(keypose_assimp MODULE)
target_link_libraries(keypose_assimp PRIVATE keypose_assimp_backend)
add_dependencies(keypose_readers keypose_assimp)  # so that every program built here finds it
file(RELATIVE_PATH plugin_dir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/keypose)
set_source_files_properties(readers/assimp_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "KEYPOSE_ASSIMP_PLUGIN_NAME=\"$<TARGET_FILE_NAME:keypose_assimp>\";KEYPOSE_PLUGIN_DIR_FROM_BINDIR=\"${plugin_dir_from_bindir}\";KEYPOSE_PLUGIN_INSTALL_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/keypose\";KEYPOSE_ASSIMP_PLUGIN_BUILT=\"$<TARGET_FILE:keypose_assimp>\"")

keypose_add_library(methods SOURCES
  methods/body_axes.cpp
  methods/body_events.cpp
  methods/chord_search.cpp
  methods/convex_hull.cpp
  methods/curve_simplification_method.cpp
  methods/error_splits.cpp
  methods/events_method.cpp
  methods/gv_method.cpp
  methods/gv_stops_method.cpp
  methods/holds.cpp
  methods/keypose_method.cpp
  methods/keypose_selection.cpp
  methods/keys_method.cpp
  methods/kinesphere_method.cpp
  methods/limb_stops.cpp
  methods/method_parameters.cpp
  methods/method_registry.cpp
  methods/motion_stops.cpp
  methods/noise_level.cpp
  methods/pose_speed.cpp
  methods/pose_speeds.cpp
  methods/pose_trajectory.cpp
  methods/salient_poses_method.cpp
  methods/sequential_clustering_method.cpp
  methods/uniform_method.cpp
  PUBLIC keypose_core nlohmann_json::nlohmann_json
  PRIVATE Qhull::qhull_r
)

keypose_add_library(evaluation SOURCES
  evaluation/baseball_pitch_labels.cpp
  evaluation/category_summary.cpp
  evaluation/charleston_labels.cpp
  evaluation/cross_validation.cpp
  evaluation/dataset_manifest.cpp
  evaluation/f_measure.cpp
  evaluation/gait_events.cpp
  evaluation/ground_truth.cpp
  evaluation/heel_strike_labels.cpp
  evaluation/jump_labels.cpp
  evaluation/kinematic_signals.cpp
  evaluation/keypose_matching.cpp
  evaluation/labelling_motion.cpp
  evaluation/labelling_rules.cpp
  evaluation/match_tolerance.cpp
  evaluation/miss_explanation.cpp
  evaluation/soccer_kick_labels.cpp
  PUBLIC keypose_methods keypose_readers
  PRIVATE keypose_io fmt::fmt nlohmann_json::nlohmann_json
)

# Pose search over a library's keyposes: the pose descriptor, exact search, the index file, and
# the approximate graph from hnswlib (libhnswlib-dev, header-only and private: no header of keypose
# names an hnswlib type, and the installed package needs nothing of it).
find_path(KEYPOSE_HNSWLIB_INCLUDE_DIR hnswlib/hnswlib.h)
if(NOT KEYPOSE_HNSWLIB_INCLUDE_DIR)
  message(FATAL_ERROR "keypose: hnswlib/hnswlib.h is missing: run scripts/setup.sh (it installs libhnswlib-dev)")
endif()
keypose_add_library(search SOURCES
  search/nearest_poses.cpp
  search/pose_descriptor.cpp
  search/pose_graph.cpp
  search/pose_index.cpp
  PUBLIC keypose_core nlohmann_json::nlohmann_json
  PRIVATE keypose_io
)
target_include_directories(keypose_search SYSTEM PRIVATE ${KEYPOSE_HNSWLIB_INCLUDE_DIR})
# Every vector version of the distances gives the same bits (nearest_poses.hpp).
target_compile_options(keypose_search PRIVATE -ffp-contract=off)
# hnswlib 0.6.2 prefetches the entry after the last link of an upper layer while inserting (reading
# 3 bytes past its list, inside malloc's rounding; fixed upstream in 0.7): AddressSanitizer would
# stop every graph build, so the one file that calls hnswlib is built without it (UBSan stays).
if(KEYPOSE_SANITIZE MATCHES "address")
  set_source_files_properties(search/pose_graph.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=address")
endif()

# Pictures with cairo (PNG and SVG) and HTML pages, which carry the scripts bundled from web/
# (web/CMakeLists.txt). Takes plain data, so it needs only the core (and io for atomic writes).
keypose_add_library(render SOURCES
  render/axis_ticks.cpp
  render/camera.cpp
  render/canvas.cpp
  render/contact_sheet.cpp
  render/curve_plot.cpp
  render/f_measure_chart.cpp
  render/image_format.cpp
  render/index_poses.cpp
  render/index_site.cpp
  render/markers.cpp
  render/page_text.cpp
  render/rate_distortion_chart.cpp
  render/stick_figure.cpp
  render/text.cpp
  render/viewer_motion.cpp
  render/viewer_page.cpp
  PUBLIC keypose_core nlohmann_json::nlohmann_json
  PRIVATE keypose_io keypose_web_bundle PkgConfig::CAIRO fmt::fmt
)

# Animations made from keyposes (pose library, blocking, key-reduced) and the conversion of any
# skeleton to BVH form. Links the core (the math) and io (nlohmann for the report).
keypose_add_library(animation SOURCES
  animation/animation_error.cpp
  animation/bvh_form.cpp
  animation/key_animation.cpp
  animation/key_export.cpp
  PUBLIC keypose_core keypose_io
)

# The application layer: what the commands do (load, extract, report; batches; evaluation of
# a dataset; pictures, pages, exports), shared by the CLI, the benchmark and the bindings.
keypose_add_library(app SOURCES
  app/batch_extraction.cpp
  app/batch_records.cpp
  app/batch_resume.cpp
  app/batch_settings.cpp
  app/dataset_evaluation.cpp
  app/eval_chart.cpp
  app/eval_report.cpp
  app/eval_tuning.cpp
  app/evaluation_settings.cpp
  app/event_ground_truth.cpp
  app/extraction.cpp
  app/extraction_settings.cpp
  app/file_stamp.cpp
  app/ground_truth_check.cpp
  app/ground_truth_labelling.cpp
  app/jsonl_journal.cpp
  app/key_reconstruction.cpp
  app/library_index.cpp
  app/marker_input.cpp
  app/motion_export.cpp
  app/motion_info.cpp
  app/motion_input.cpp
  app/parallel_motions.cpp
  app/picture_batch.cpp
  app/picture_settings.cpp
  app/pose_search.cpp
  app/search_settings.cpp
  app/pictures.cpp
  app/settings.cpp
  app/settings_table.cpp
  app/skeleton_match.cpp
  app/text_reports.cpp
  app/viewer_content.cpp
  app/viewer_settings.cpp
  app/warning_digest.cpp
  PUBLIC keypose_animation keypose_evaluation keypose_io keypose_methods keypose_readers keypose_render
         keypose_search
  PRIVATE fmt::fmt
)
