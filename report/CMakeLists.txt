# The HTML report of a study directory. Reads run directories; never calls the solver.
add_library(wap_report STATIC report.cpp)
target_include_directories(wap_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wap_report PUBLIC wap_render nlohmann_json::nlohmann_json)
