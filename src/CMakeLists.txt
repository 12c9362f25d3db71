# Each layer is one library; each links only the layers below it.

add_library(keypose_core
  core/body_points.cpp
  core/error.cpp
  core/extrema.cpp
  core/forward_kinematics.cpp
  core/generalized_variance.cpp
  core/gv_keyposes.cpp
  core/motion.cpp
  core/motion_analysis.cpp
  core/rest_pose.cpp
  core/skeleton.cpp
  core/smoothing.cpp
)
add_library(keypose::core ALIAS keypose_core)
target_include_directories(keypose_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(keypose_core PUBLIC cxx_std_20)
target_link_libraries(keypose_core PRIVATE keypose_warnings)

add_library(keypose_readers
  readers/amc_reader.cpp
  readers/asf_cache.cpp
  readers/asf_reader.cpp
  readers/bvh_reader.cpp
  readers/frame_rate.cpp
  readers/mapping_file.cpp
  readers/motion_file.cpp
  readers/motion_folder.cpp
  readers/text_scanner.cpp
)
add_library(keypose::readers ALIAS keypose_readers)
target_link_libraries(keypose_readers PUBLIC keypose_core
                                      PRIVATE keypose_warnings fmt::fmt nlohmann_json::nlohmann_json)

add_library(keypose_io
  io/analysis_json.cpp
  io/atomic_file.cpp
)
add_library(keypose::io ALIAS keypose_io)
target_link_libraries(keypose_io PUBLIC keypose_core nlohmann_json::nlohmann_json PRIVATE keypose_warnings)

add_library(keypose_methods
  methods/gv_method.cpp
  methods/method_parameters.cpp
  methods/method_registry.cpp
)
add_library(keypose::methods ALIAS keypose_methods)
target_link_libraries(keypose_methods PUBLIC keypose_core nlohmann_json::nlohmann_json PRIVATE keypose_warnings)

add_library(keypose_evaluation
  evaluation/ground_truth.cpp
)
add_library(keypose::evaluation ALIAS keypose_evaluation)
target_link_libraries(keypose_evaluation PUBLIC keypose_methods keypose_readers
                                         PRIVATE keypose_warnings nlohmann_json::nlohmann_json)
