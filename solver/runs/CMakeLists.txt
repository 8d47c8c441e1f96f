# Case files, run directories (checkpoints, --resume, metrics), studies, cycle statistics and
# the comparison of a run's histories with a reference: what turns a case into files.
add_library(wap_runs STATIC case_config.cpp checkpoint.cpp flow_samples.cpp history_compare.cpp metrics.cpp run.cpp study.cpp
  wap_run.cpp)
target_include_directories(wap_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wap_runs PUBLIC wap_fsi wap_design nlohmann_json::nlohmann_json)
