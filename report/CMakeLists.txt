# The HTML report of a study directory. Reads run directories; never calls the solver.
# The page template, stylesheet and script are assets/report/*, compiled in at build time.
set(WAP_REPORT_ASSETS ${PROJECT_SOURCE_DIR}/assets/report)
file(READ ${WAP_REPORT_ASSETS}/page.html WAP_REPORT_PAGE)
file(READ ${WAP_REPORT_ASSETS}/style.css WAP_REPORT_STYLE)
file(READ ${WAP_REPORT_ASSETS}/check.js WAP_REPORT_SCRIPT)
configure_file(report_assets.h.in ${CMAKE_CURRENT_BINARY_DIR}/report_assets.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${WAP_REPORT_ASSETS}/page.html
  ${WAP_REPORT_ASSETS}/style.css ${WAP_REPORT_ASSETS}/check.js)
add_library(wap_report STATIC page_template.cpp report.cpp validation_section.cpp)
target_include_directories(wap_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(wap_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(wap_report PUBLIC wap_render nlohmann_json::nlohmann_json)
# write_file_atomic from solver/core (no solver types).
target_link_libraries(wap_report PRIVATE wap_core)
