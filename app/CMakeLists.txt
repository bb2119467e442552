add_library(chute_app
  case_file.cpp
  yaml_reader.cpp
  commands/material.cpp
  commands/liner_angle.cpp
  commands/design.cpp
  commands/design_input.cpp
  commands/mesh.cpp
  commands/init.cpp
  commands/simulate.cpp
  commands/verify.cpp
  commands/calibrate.cpp
  calibration_section.cpp
  report/calibration_report.cpp
  dem_section.cpp
  uncertainty_section.cpp
  commands/output.cpp
  report/quantity_table.cpp
  report/material_report.cpp
  report/liner_angle_report.cpp
  report/uncertainty_report.cpp
  report/design_report.cpp
  report/dxf.cpp
  report/drawing.cpp
  report/chute_drawing.cpp
  report/html_page.cpp
  report/input_tables.cpp
  report/svg_plot.cpp)
target_link_libraries(chute_app PUBLIC chute_design chute_core chute_dem chute_calibration
  chute_verification
  PRIVATE chute_dem_parallel chute_geometry yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11)
chute_target_defaults(chute_app)
# `chute init` falls back to the source tree's example library when none is installed.
set_source_files_properties(commands/init.cpp PROPERTIES COMPILE_DEFINITIONS
                            CHUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(chute main.cpp)
target_link_libraries(chute PRIVATE chute_app chute_dem_parallel chute_geometry CLI11::CLI11
  fmt::fmt)
chute_target_defaults(chute)
