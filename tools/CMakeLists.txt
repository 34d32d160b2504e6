# The command line's pure parts (flags, output names): tested and fuzzed without a device.
add_library(vantage_cli STATIC vantage/cli.cpp vantage/output_name.cpp)
target_include_directories(vantage_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/vantage)
target_link_libraries(vantage_cli PUBLIC vantage_core)
vantage_target_warnings(vantage_cli)

add_executable(vantage vantage/main.cpp vantage/commands.cpp vantage/app.cpp
               vantage/viewer.cpp vantage/pose_command.cpp
               vantage/bench_command.cpp vantage/scene_render.cpp vantage/frame_sink.cpp
               vantage/interrupt.cpp vantage/stadium_command.cpp)
target_link_libraries(vantage PRIVATE vantage_cli vantage_render vantage_io vantage_humanoid vantage_tinygltf
                                      vantage_imgui)
target_compile_definitions(vantage PRIVATE VANTAGE_VERSION="${PROJECT_VERSION}")
vantage_target_warnings(vantage)
add_subdirectory(humanoid)
