find_package(GTest REQUIRED)
include(GoogleTest)

set(VANTAGE_ASSETS_DIR ${PROJECT_SOURCE_DIR}/demos/assets)
set(VANTAGE_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# vantage_add_test(NAME SOURCES ... DEPENDS ...): one GoogleTest executable, its cases
# registered with CTest individually. Every test sees the asset and test-data folders.
function(vantage_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    VANTAGE_ASSETS_DIR="${VANTAGE_ASSETS_DIR}"
    VANTAGE_TEST_DATA_DIR="${VANTAGE_TEST_DATA_DIR}"
    VANTAGE_DEMOS_DIR="${PROJECT_SOURCE_DIR}/demos")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  vantage_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${ARG_LABELS}"
                       TIMEOUT 300)
endfunction()

vantage_add_test(vantage_asset_tests SOURCES asset_test.cpp DEPENDS vantage_asset LABELS cpu)
vantage_add_test(vantage_anim_tests SOURCES anim_test.cpp DEPENDS vantage_anim LABELS cpu)
vantage_add_test(vantage_viewspace_tests SOURCES viewspace_test.cpp DEPENDS vantage_io LABELS cpu)
vantage_add_test(vantage_gpu_tests SOURCES gpu_test.cpp DEPENDS vantage_render LABELS gpu)

# CLI: exit codes and one-line messages for bad input, and the window path under Xvfb.
set(cli_script ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_case.sh)
foreach(case version render_png validate_ok missing_file empty_file truncated_glb wrong_magic
             joints_out_of_range skin_missing_node node_cycle uri_escape bad_size unknown_option
             unknown_clip pose_json pose_camera_at_lookat pose_barycentric_needs_sphere
             pose_bad_weights render_viewspace)
  add_test(NAME cli.${case}
           COMMAND bash ${cli_script} ${case} $<TARGET_FILE:vantage> ${VANTAGE_ASSETS_DIR}
                   ${VANTAGE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME cli.view_window_xvfb
           COMMAND bash ${cli_script} view_xvfb $<TARGET_FILE:vantage> ${VANTAGE_ASSETS_DIR}
                   ${VANTAGE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
  set_tests_properties(cli.view_window_xvfb PROPERTIES LABELS "cli;gpu" TIMEOUT 300)
endif()
