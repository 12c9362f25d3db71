add_library(keypose_cli_support STATIC
  batch_extraction.cpp
  extraction_options.cpp
  extraction_report.cpp
  input_options.cpp
  jsonl_journal.cpp
  output.cpp
  progress_bar.cpp
  report_table.cpp
  command_curve.cpp
  command_eval.cpp
  command_extract.cpp
  command_info.cpp
  command_label.cpp
  eval_chart.cpp
  eval_report.cpp
)
target_link_libraries(keypose_cli_support PUBLIC keypose_evaluation keypose_io keypose_methods keypose_readers CLI11::CLI11 fmt::fmt
                                          PRIVATE keypose_warnings)
if(KEYPOSE_BUILD_RENDER)
  target_sources(keypose_cli_support PRIVATE command_plot.cpp command_sheet.cpp figure_poses.cpp picture_text.cpp)
  target_link_libraries(keypose_cli_support PUBLIC keypose_render)
  target_compile_definitions(keypose_cli_support PUBLIC KEYPOSE_HAVE_RENDER=1)
endif()

# `eval --chart` needs the render layer's F-measure chart; without it the flag says so.
if(TARGET keypose_render AND EXISTS "${PROJECT_SOURCE_DIR}/include/keypose/render/f_measure_chart.hpp")
  target_link_libraries(keypose_cli_support PUBLIC keypose_render)
  target_compile_definitions(keypose_cli_support PRIVATE KEYPOSE_HAVE_F_MEASURE_CHART=1)
endif()

add_executable(keypose main.cpp)
target_link_libraries(keypose PRIVATE keypose_cli_support keypose_warnings)
