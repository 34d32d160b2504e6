add_executable(vantage vantage/main.cpp vantage/commands.cpp vantage/cli.cpp vantage/app.cpp
               vantage/viewer.cpp vantage/pose_command.cpp
               vantage/bench_command.cpp vantage/scene_render.cpp
               vantage/stadium_command.cpp)
target_link_libraries(vantage PRIVATE vantage_render vantage_io vantage_humanoid vantage_tinygltf vantage_imgui)
target_compile_definitions(vantage PRIVATE VANTAGE_VERSION="${PROJECT_VERSION}")
vantage_target_warnings(vantage)
add_subdirectory(humanoid)
