include(GoogleTest)

# One test program per layer; test files mirror the source tree.
function(keypose_add_test_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main keypose_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_definitions(${name} PRIVATE KEYPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             KEYPOSE_BINARY="$<TARGET_FILE:keypose>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

keypose_add_test_program(core_tests
  core/biped_check_test.cpp
  core/block_kinematics_test.cpp
  core/body_height_test.cpp
  core/body_orientation_test.cpp
  core/body_points_test.cpp
  core/euler_angles_test.cpp
  core/extrema_test.cpp
  core/forward_kinematics_test.cpp
  core/frame_analysis_test.cpp
  core/generalized_variance_test.cpp
  core/gv_keyposes_test.cpp
  core/joint_pose_test.cpp
  core/limits_test.cpp
  core/marker_body_source_test.cpp
  core/marker_sets_test.cpp
  core/point_analysis_test.cpp
  core/quaternion_test.cpp
  core/rest_pose_test.cpp
  core/simd_path_test.cpp
  core/sin_cos_degrees_test.cpp
  core/smoothing_test.cpp
)
target_link_libraries(core_tests PRIVATE keypose_core)

keypose_add_test_program(app_tests
  app/batch_resume_test.cpp
  app/frame_sources_test.cpp
  app/settings_docs_test.cpp
  app/settings_table_test.cpp
  app/use_cases_test.cpp
  render/lsan_suppressions.cpp
)
target_link_libraries(app_tests PRIVATE keypose_app)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)  # the fuzz drivers

# The repository as docs/architecture.md says it is: the include graph against the layer table,
# no flag spelled in the library (it runs the keypose binary for the flags), one default method.
keypose_add_test_program(repository_tests
  repository/repository_test.cpp
)
target_link_libraries(repository_tests PRIVATE keypose_methods)
add_dependencies(repository_tests keypose)

keypose_add_test_program(reader_tests
  readers/amc_fast_path_test.cpp
  readers/asf_amc_reader_test.cpp
  readers/asf_cache_test.cpp
  readers/bvh_dialects_test.cpp
  readers/bvh_reader_test.cpp
  readers/c3d_reader_test.cpp
  readers/cmu_corpus_test.cpp
  readers/cross_format_test.cpp
  readers/fuzz_regression_test.cpp
  readers/lsan_suppressions.cpp
  readers/mapping_file_test.cpp
  readers/motion_folder_test.cpp
  readers/reader_limits_test.cpp
  readers/scene_corpus_test.cpp
  readers/scene_math_test.cpp
  readers/scene_reader_test.cpp
  readers/short_decimal_test.cpp
  readers/text_scanner_test.cpp
  readers/trc_reader_test.cpp
)
# Assimp directly too: the scene corpus test cross-checks against Assimp's own transforms.
target_link_libraries(reader_tests PRIVATE keypose_readers assimp::assimp nlohmann_json::nlohmann_json)
target_include_directories(reader_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz   # the fuzz drivers
                                                ${PROJECT_SOURCE_DIR}/src/readers)  # scene_math.hpp, short_decimal.hpp

# Without lsan_suppressions.cpp: under the sanitizer build, a leak of Assimp's fails it too.
keypose_add_test_program(scene_leak_tests readers/scene_leak_test.cpp)
target_link_libraries(scene_leak_tests PRIVATE keypose_readers)

keypose_add_test_program(method_tests
  methods/body_axes_test.cpp
  methods/chord_search_test.cpp
  methods/convex_hull_test.cpp
  methods/curve_simplification_method_test.cpp
  methods/events_method_test.cpp
  methods/gv_stops_method_test.cpp
  methods/keypose_selection_test.cpp
  methods/keys_method_test.cpp
  methods/kinesphere_method_test.cpp
  methods/method_declarations_test.cpp
  methods/method_registry_test.cpp
  methods/method_table_test.cpp
  methods/motion_stops_test.cpp
  methods/noise_level_test.cpp
  methods/pose_speed_test.cpp
  methods/pose_speed_tracks_test.cpp
  methods/pose_trajectory_test.cpp
  methods/reproduce_reference_test.cpp
  methods/salient_poses_method_test.cpp
  methods/sample_methods_test.cpp
  methods/sequential_clustering_method_test.cpp
  methods/uniform_method_test.cpp
)
target_link_libraries(method_tests PRIVATE keypose_methods keypose_readers)

keypose_add_test_program(io_tests
  io/analysis_json_test.cpp
  io/atomic_file_test.cpp
  io/json_document_test.cpp
  io/bvh_writer_test.cpp
  io/files_not_ours_test.cpp
)
target_link_libraries(io_tests PRIVATE keypose_io keypose_readers)

keypose_add_test_program(animation_tests
  animation/bvh_form_test.cpp
  animation/key_animation_test.cpp
  animation/key_export_test.cpp
)
target_link_libraries(animation_tests PRIVATE keypose_animation keypose_readers)

keypose_add_test_program(evaluation_tests
  evaluation/category_summary_test.cpp
  evaluation/cross_validation_test.cpp
  evaluation/dataset_manifest_test.cpp
  evaluation/f_measure_test.cpp
  evaluation/fuzz_regression_test.cpp
  evaluation/gait_events_test.cpp
  evaluation/ground_truth_test.cpp
  evaluation/keypose_matching_test.cpp
  evaluation/labelling_rules_test.cpp
  evaluation/match_tolerance_test.cpp
  evaluation/miss_explanation_test.cpp
)
target_link_libraries(evaluation_tests PRIVATE keypose_evaluation)
target_include_directories(evaluation_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)  # the fuzz drivers


keypose_add_test_program(search_tests
  search/library_search_test.cpp
  search/pose_descriptor_test.cpp
  search/pose_index_test.cpp
)
target_link_libraries(search_tests PRIVATE keypose_search keypose_app)

keypose_add_test_program(cli_tests
  cli/batch_test.cpp
  cli/cli_test.cpp
  cli/file_reads_test.cpp
  cli/foreign_files_test.cpp
  cli/hostile_inputs_test.cpp
  cli/marker_cli_test.cpp
  cli/mixed_formats_test.cpp
  cli/export_cli_test.cpp
  cli/search_cli_test.cpp
)
target_link_libraries(cli_tests PRIVATE keypose_core nlohmann_json::nlohmann_json)
add_dependencies(cli_tests keypose)

find_package(pugixml REQUIRED)
keypose_add_test_program(render_tests
  render/axis_ticks_test.cpp
  render/camera_test.cpp
  render/contact_sheet_test.cpp
  render/curve_plot_test.cpp
  render/f_measure_chart_test.cpp
  render/rate_distortion_chart_test.cpp
  render/index_site_test.cpp
  render/stick_figure_test.cpp
  render/viewer_motion_test.cpp
  render/viewer_page_test.cpp
  render/lsan_suppressions.cpp
)
target_link_libraries(render_tests PRIVATE keypose_render PkgConfig::CAIRO pugixml::pugixml)

keypose_add_test_program(render_cli_tests
  cli/render_cli_test.cpp
  cli/viewer_cli_test.cpp
  render/lsan_suppressions.cpp
)
target_link_libraries(render_cli_tests PRIVATE keypose_render PkgConfig::CAIRO pugixml::pugixml
                                               nlohmann_json::nlohmann_json)
add_dependencies(render_cli_tests keypose)

# The code paths (core/simd_path.hpp), as ozz's SIMD_REF build runs its reference: the tests of the
# vector kernels, the number parser, the readers and every method's results (FastPass, bit for bit
# against tests/data/reference_results.json) once more on the scalar reference path, and on the
# AVX2 path (which a processor with AVX-512 does not take by itself), on the same build.
foreach(path IN ITEMS reference avx2)
  add_test(NAME simd_path_${path}.core COMMAND core_tests)
  add_test(NAME simd_path_${path}.readers COMMAND reader_tests --gtest_filter=-SceneCorpus.*)
  add_test(NAME simd_path_${path}.methods COMMAND method_tests --gtest_filter=FastPass.*:PoseSpeed*:SimdPath*)
  set_tests_properties(simd_path_${path}.core simd_path_${path}.readers simd_path_${path}.methods PROPERTIES
    ENVIRONMENT "KEYPOSE_SIMD=${path}")
endforeach()

# The committed docs/results.md is what scripts/reproduce.sh makes from the current code and
# ground truth, from the bundled takes (and, with ../shared/data/cmu beside the repository, the
# records of the extra takes are current too). Skipped without jq.
add_test(NAME reproduce_page_is_current COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/reproduce.sh --check)
set_tests_properties(reproduce_page_is_current PROPERTIES
  ENVIRONMENT "KEYPOSE=$<TARGET_FILE:keypose>" SKIP_RETURN_CODE 77 TIMEOUT 300)

# The Blender add-on and the exported BVH files in Debian's Blender, one Blender run each
# (skipped, exit 77, when blender is not installed).
set(keypose_blender_package "")
if(KEYPOSE_BUILD_PYTHON)
  set(keypose_blender_package "KEYPOSE_PYTHON_PACKAGE=${PROJECT_BINARY_DIR}/python")
endif()
foreach(mode addon exports)
  add_test(NAME blender_${mode} COMMAND bash ${PROJECT_SOURCE_DIR}/tests/blender/run_blender_tests.sh ${mode})
  set_tests_properties(blender_${mode} PROPERTIES
    ENVIRONMENT "KEYPOSE=$<TARGET_FILE:keypose>;ADDON_ZIP=${PROJECT_BINARY_DIR}/blender/keypose_blender.zip;${keypose_blender_package}"
    SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

# The pages in a real browser (web/test/*.test.mjs): Debian's Chromium, headless, driven by
# playwright-core; each test makes its page with the keypose binary and opens it from file://.
# Screenshots go to build/browser-tests/. Skipped (77) without /usr/bin/chromium or web/node_modules.
foreach(page IN ITEMS viewer index pose_search framing policy)
  add_test(NAME ${page}_page_in_chromium COMMAND ${KEYPOSE_NODE} ${PROJECT_SOURCE_DIR}/web/test/${page}.test.mjs)
  set_tests_properties(${page}_page_in_chromium PROPERTIES
    ENVIRONMENT "KEYPOSE=$<TARGET_FILE:keypose>;KEYPOSE_TEST_OUT=${CMAKE_BINARY_DIR}/browser-tests/${page}"
    SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK chromium)
endforeach()

# The CMake package (tests/package_consumer/check_package.cmake): an install of this build tree
# used through find_package(keypose) by a project of its own, and keypose as a subproject.
set(keypose_package_check
  ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGENERATOR=${CMAKE_GENERATOR}
  -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=$<CONFIG> -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
  -DVERSION=${PROJECT_VERSION} -DSANITIZE=${KEYPOSE_SANITIZE})
if(KEYPOSE_INSTALL)
  add_test(NAME package.install_and_find_package
           COMMAND ${keypose_package_check} -DMODE=install -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_install
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/check_package.cmake)
  set_tests_properties(package.install_and_find_package PROPERTIES TIMEOUT 300)
endif()
add_test(NAME package.subproject_keeps_its_flags
         COMMAND ${keypose_package_check} -DMODE=subproject -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_subproject
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/check_package.cmake)
set_tests_properties(package.subproject_keeps_its_flags PROPERTIES TIMEOUT 300)

# Every error keypose reports has a hint: the error-making calls of the sources, read (issue 26).
add_test(NAME errors_have_hints COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/error_hints_test.py ${PROJECT_SOURCE_DIR})

# The bundled CMU takes are byte-exact copies of the files their README describes.
add_test(NAME data.cmu_files_match_their_provenance
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/data/bundled_cmu_test.sh ${PROJECT_SOURCE_DIR})

# The Python package (python/): the pytest suite against the in-tree build (the module in
# build/python/keypose/ beside links to python/keypose/*.py), one CTest per test file, with
# Debian's interpreter; and the documented pip install into a venv (python/tests/check_install.sh).
if(KEYPOSE_BUILD_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE keypose_pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(keypose_pytest_missing)
    message(STATUS "keypose: ${Python_EXECUTABLE} has no pytest or numpy: the Python tests are left out "
                   "(scripts/setup.sh installs python3-pytest and python3-numpy)")
  else()
    file(GLOB keypose_python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/tests/test_*.py)
    foreach(test_file IN LISTS keypose_python_tests)
      get_filename_component(test_name ${test_file} NAME_WE)
      add_test(NAME python.${test_name}
               COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
               WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/python)
      set_tests_properties(python.${test_name} PROPERTIES
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;KEYPOSE=$<TARGET_FILE:keypose>;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
        TIMEOUT 600)
    endforeach()
    set_tests_properties(python.test_dask PROPERTIES PROCESSORS 2)
    add_test(NAME python.pip_install_in_venv
             COMMAND bash ${PROJECT_SOURCE_DIR}/python/tests/check_install.sh ${PROJECT_BINARY_DIR} ${Python_EXECUTABLE})
    set_tests_properties(python.pip_install_in_venv PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                         RESOURCE_LOCK keypose_python_build)
  endif()
endif()
