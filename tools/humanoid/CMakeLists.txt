# The procedural humanoid: a library (used by tests and, later, by asset tools) and its CLI.
find_package(meshoptimizer REQUIRED)

add_library(vantage_humanoid STATIC humanoid.cpp body.cpp lod.cpp gltf_out.cpp)
# Included as "humanoid/humanoid.h".
target_include_directories(vantage_humanoid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# tinygltf is public: build() returns a tinygltf::Model.
target_link_libraries(vantage_humanoid PUBLIC vantage_core vantage_tinygltf
                                       PRIVATE meshoptimizer::meshoptimizer)
vantage_target_warnings(vantage_humanoid)

add_executable(vantage-humanoid main.cpp)
target_link_libraries(vantage-humanoid PRIVATE vantage_humanoid)
vantage_target_warnings(vantage-humanoid)
