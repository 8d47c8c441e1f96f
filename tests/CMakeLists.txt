include(GoogleTest)
# One binary; the sources follow solver/'s folders, then render/ and report/.
set(WAP_TEST_SOURCES
  allocation_counter.cpp
  core/test_config_reader.cpp
  core/test_random.cpp
  waves/test_spectrum.cpp
  waves/test_sea_state.cpp
  waves/test_heave.cpp
  waves/test_measured_spectrum.cpp
  design/test_lev_model.cpp
  flow/test_grid.cpp
  flow/test_body.cpp
  flow/test_flow.cpp
  flow/test_poisson.cpp
  flow/test_multigrid.cpp
  flow/test_cylinder.cpp
  flow/test_field_output.cpp
  flow/test_motion_path.cpp
  flow/test_ogrid.cpp
  flow/test_added_inertia.cpp
  fsi/test_pitch.cpp
  runs/test_wap_run.cpp
  runs/test_run_frames.cpp
  runs/test_run_resume.cpp
  runs/test_run_start_from.cpp
  runs/test_flow_samples.cpp
  runs/test_metrics.cpp
  runs/test_study_members.cpp
  runs/test_history_compare.cpp
  render/test_render.cpp
  render/test_field_raster.cpp
  render/test_chart_svg.cpp
  report/test_page_template.cpp
  report/test_validation_section.cpp
  report/test_run_facts.cpp
)
add_executable(wap_tests ${WAP_TEST_SOURCES})
target_include_directories(wap_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wap_tests PRIVATE wap_report wap_render wap_runs GTest::gtest_main)
set_target_properties(wap_tests PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(wap_tests PRIVATE
  WAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WAP_BINARY="$<TARGET_FILE:wap>")
gtest_discover_tests(wap_tests DISCOVERY_TIMEOUT 60)

# The command line, end to end: exit codes and JSON of the installed binary.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -E env WAP=$<TARGET_FILE:wap>
  bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${PROJECT_SOURCE_DIR})

# A tiny study through the CLI: study run/resume, render + movie, report files and links.
add_test(NAME report COMMAND ${CMAKE_COMMAND} -E env WAP=$<TARGET_FILE:wap> OMP_NUM_THREADS=1
  bash ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli report PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
add_test(NAME interruptions COMMAND ${CMAKE_COMMAND} -E env WAP=$<TARGET_FILE:wap>
  bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.sh)

# ParaView (pvpython) opens a WAP run, a heave-frame run and two generic runs; skipped (exit 77)
# where pvpython is missing: .ci/run installs python3-paraview after the build and runs it.
add_test(NAME paraview COMMAND ${CMAKE_COMMAND} -E env WAP=$<TARGET_FILE:wap> OMP_NUM_THREADS=1
  bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(paraview PROPERTIES SKIP_RETURN_CODE 77)

# The validation scripts (scripts/*.py) on synthetic runs with known answers.
add_test(NAME scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts_test.sh ${PROJECT_SOURCE_DIR})
