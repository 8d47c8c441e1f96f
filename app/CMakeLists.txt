# The embedded default study: cases/quick.toml compiled into the binary.
file(READ ${PROJECT_SOURCE_DIR}/cases/quick.toml WAP_QUICK_TOML)
configure_file(quick_study.h.in ${CMAKE_CURRENT_BINARY_DIR}/quick_study.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/quick.toml)
# The ParaView view script's template (assets/ holds what is not code).
file(READ ${PROJECT_SOURCE_DIR}/assets/paraview_view.py.in WAP_PARAVIEW_TEMPLATE)
configure_file(paraview_template.h.in ${CMAKE_CURRENT_BINARY_DIR}/paraview_template.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/assets/paraview_view.py.in)
add_executable(wap
  main.cpp
  cmd_bench.cpp
  cmd_compare.cpp
  cmd_demo.cpp
  cmd_figure.cpp
  cmd_levbm.cpp
  cmd_paraview.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_sample.cpp
  cmd_study.cpp
  cmd_tune.cpp
  cmd_sea_state.cpp
  paraview_view.cpp
)
target_include_directories(wap PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(wap PRIVATE wap_report wap_render wap_runs CLI11::CLI11)
# The GLX answers in render/offscreen.cpp must be visible to libGLEW.
set_target_properties(wap PROPERTIES ENABLE_EXPORTS ON)
set_target_properties(wap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
