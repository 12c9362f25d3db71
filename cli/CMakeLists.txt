# The command line: argument parsing and printing only; the work is in keypose_app.
add_library(keypose_cli_support STATIC
  batch_summary.cpp
  command_options.cpp
  output.cpp
  picture_command.cpp
  progress_bar.cpp
  setting_options.cpp
  command_curve.cpp
  command_eval.cpp
  command_export.cpp
  command_extract.cpp
  command_info.cpp
  command_label.cpp
  command_plot.cpp
  command_sheet.cpp
  command_view.cpp
  command_index.cpp
  command_search.cpp
)
target_link_libraries(keypose_cli_support PUBLIC keypose_app CLI11::CLI11 fmt::fmt PRIVATE keypose_warnings)

add_executable(keypose main.cpp)
if(KEYPOSE_SANITIZE)
  target_sources(keypose PRIVATE lsan_suppressions.cpp)
endif()
target_link_libraries(keypose PRIVATE keypose_cli_support keypose_warnings)
