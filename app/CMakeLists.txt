add_executable(wap
  main.cpp
  cmd_bench.cpp
  cmd_demo.cpp
  cmd_levbm.cpp
  cmd_render.cpp
  cmd_run.cpp
  cmd_study.cpp
  cmd_sea_state.cpp
)
target_link_libraries(wap PRIVATE wap_render wap_solver CLI11::CLI11)
# The GLX answers in render/offscreen.cpp must be visible to libGLEW.
set_target_properties(wap PROPERTIES ENABLE_EXPORTS ON)
set_target_properties(wap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
