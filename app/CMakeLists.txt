add_executable(wap
  main.cpp
  cmd_bench.cpp
  cmd_demo.cpp
  cmd_levbm.cpp
  cmd_run.cpp
  cmd_sea_state.cpp
)
target_link_libraries(wap PRIVATE wap_solver CLI11::CLI11)
set_target_properties(wap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
