# The numerical core and the run-directory I/O. Depends on no other folder of ours.
add_library(wap_solver STATIC
  atomic_file.cpp
  case_config.cpp
  config_reader.cpp
  heave.cpp
  lev_model.cpp
  metrics.cpp
  sea_state.cpp
  spectrum.cpp
  wave_forcing.cpp
)
target_include_directories(wap_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wap_solver PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
