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

vantage_add_test(vantage_asset_tests SOURCES asset_test.cpp DEPENDS vantage_asset vantage_stb LABELS cpu)
vantage_add_test(vantage_anim_tests SOURCES anim_test.cpp DEPENDS vantage_anim LABELS cpu)
vantage_add_test(vantage_hostile_input_tests SOURCES hostile_input_test.cpp DEPENDS vantage_cli vantage_core
                 LABELS cpu)
add_subdirectory(benchmarks)

# The shipped view spaces follow the documented JSON Schema; a violating file is rejected.
file(GLOB sample_viewspaces ${PROJECT_SOURCE_DIR}/demos/viewspaces/*.json
                            ${PROJECT_SOURCE_DIR}/demos/mexican_wave/wave_*.json)
add_test(NAME schema.viewspace_samples
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_schema.py
                 ${PROJECT_SOURCE_DIR}/docs/viewspace.schema.json ${sample_viewspaces})
add_test(NAME schema.viewspace_rejects_violation
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_schema.py --expect-invalid
                 ${PROJECT_SOURCE_DIR}/docs/viewspace.schema.json
                 ${VANTAGE_TEST_DATA_DIR}/bad/viewspace_schema_violation.json)
add_test(NAME schema.scene_samples
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_schema.py
                 ${PROJECT_SOURCE_DIR}/docs/scene.schema.json ${PROJECT_SOURCE_DIR}/demos/mexican_wave/scene.json
                 ${PROJECT_SOURCE_DIR}/demos/mexican_wave/rigid_scene.json
                 ${PROJECT_SOURCE_DIR}/demos/mexican_wave/scene_near.json)
set_tests_properties(schema.viewspace_samples schema.viewspace_rejects_violation schema.scene_samples
                     PROPERTIES LABELS cpu)
vantage_add_test(vantage_viewspace_tests SOURCES viewspace_test.cpp DEPENDS vantage_io LABELS cpu)
vantage_add_test(vantage_scene_tests SOURCES scene_test.cpp DEPENDS vantage_io vantage_crowd LABELS cpu)
# The shader lint's own inputs: shaders it must flag and shaders it must pass.
vantage_add_shaders(TARGET vantage_lint_shaders NAMESPACE vantage::lint_shaders
                    INCLUDE ${PROJECT_SOURCE_DIR}/shaders/include
                    SOURCES shaders/lint_uniform_branch.vert shaders/lint_clean_branch.vert
                            shaders/lint_writeonly_read.comp)
vantage_add_test(vantage_shader_lint_tests SOURCES shader_lint_test.cpp
                 DEPENDS vantage_shaders vantage_lint_shaders LABELS cpu)
# Descriptor sets from reflection: shaders of one set that disagree fail the merge (the build);
# those that agree give typed slots; a slot of the wrong type does not compile.
set(reflect_dir ${CMAKE_CURRENT_SOURCE_DIR}/reflect)
foreach(case "agrees:a,b_agrees:ok" "type:a,b_type:binding 3 is VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER in b_type.comp but VK_DESCRIPTOR_TYPE_STORAGE_BUFFER in a.comp"
             "name:a,b_name:binding 3 is named 'Sprites' in b_name.comp but 'Counters' in a.comp")
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 inputs)
  list(GET parts 2 expect)
  add_test(NAME reflect.set_${name}
           COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/ReflectShaderSet.cmake -DDIR=${reflect_dir}
                   "-DINPUTS=${inputs}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reflect_${name}.h "-DEXPECT=${expect}"
                   -P ${reflect_dir}/run.cmake)
  set_tests_properties(reflect.set_${name} PROPERTIES LABELS cpu)
endforeach()
foreach(case wrong_slot_type right_slot_type)
  add_test(NAME reflect.${case}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/engine
                   ${reflect_dir}/${case}.cpp)
  set_tests_properties(reflect.${case} PROPERTIES LABELS cpu)
endforeach()
# The compiler's own words for a slot of the wrong type, gcc's or clang's (its exit status is not
# enough: any error would do).
set_tests_properties(reflect.wrong_slot_type PROPERTIES PASS_REGULAR_EXPRESSION
                     "(cannot convert|no viable conversion from)[^\n]*STORAGE_BUFFER[^\n]*to[^\n]*UNIFORM_TEXEL_BUFFER")
vantage_add_test(vantage_descriptor_tests SOURCES descriptors_test.cpp DEPENDS vantage_shaders LABELS cpu)
vantage_add_test(vantage_crowd_tables_tests SOURCES crowd_tables_test.cpp DEPENDS vantage_render vantage_io
                 LABELS cpu)
vantage_add_test(vantage_far_pose_tests SOURCES far_poses_test.cpp DEPENDS vantage_render vantage_io LABELS cpu)
vantage_add_test(vantage_gpu_tests SOURCES gpu_test.cpp DEPENDS vantage_render LABELS gpu)
vantage_add_test(vantage_crowd_tests SOURCES crowd_test.cpp DEPENDS vantage_render vantage_io LABELS gpu)
vantage_add_test(vantage_wave_tests SOURCES wave_test.cpp DEPENDS vantage_render vantage_io LABELS gpu)
vantage_add_test(vantage_scene_render_tests SOURCES scene_render_test.cpp DEPENDS vantage_render vantage_io LABELS gpu)
vantage_add_test(vantage_frame_hash_tests SOURCES frame_hashes_test.cpp DEPENDS vantage_render vantage_io LABELS gpu)
vantage_add_test(vantage_culling_oracle_tests SOURCES culling_oracle_test.cpp
                 DEPENDS vantage_render vantage_io embree LABELS gpu)

# CLI: exit codes and one-line messages for bad input, and the window path under Xvfb.
set(cli_script ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_case.sh)
foreach(case version render_png validate_ok missing_file empty_file truncated_glb wrong_magic
             joints_out_of_range skin_missing_node node_cycle uri_escape bad_size character_not_png unknown_option
             unknown_clip pose_json pose_camera_at_lookat pose_barycentric_needs_sphere
             pose_bad_weights pose_bad_viewspace pose_asset_escape render_viewspace bench_smoke bench_layers
             bench_bad_count bench_bad_seconds bench_more_than_seats outputs_in_new_folders output_unwritable
             scene_frames scene_one_png scene_mp4 scene_mp4_ffmpeg_fails scene_bad scene_rigid
             out_pattern_refused out_pattern_numbers deep_json write_fails scene_interrupt_mp4
             scene_interrupt_frames scene_missing_or_malformed gltf_float_overflow viewspace_unused_pose
             flags_not_applying scene_time command_help output_extensions control_chars duplicate_keys
             usage_before_startup wording faults deterministic_frames long_render)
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
  add_test(NAME cli.view_scene_xvfb
           COMMAND bash ${cli_script} view_scene_xvfb $<TARGET_FILE:vantage> ${VANTAGE_ASSETS_DIR}
                   ${VANTAGE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
  add_test(NAME cli.view_viewspace_xvfb
           COMMAND bash ${cli_script} view_viewspace_xvfb $<TARGET_FILE:vantage> ${VANTAGE_ASSETS_DIR}
                   ${VANTAGE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
  add_test(NAME cli.fault_first_frame_xvfb
           COMMAND bash ${cli_script} fault_first_frame_xvfb $<TARGET_FILE:vantage> ${VANTAGE_ASSETS_DIR}
                   ${VANTAGE_TEST_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
  set_tests_properties(cli.view_window_xvfb cli.view_scene_xvfb cli.view_viewspace_xvfb cli.fault_first_frame_xvfb
                       PROPERTIES LABELS "cli;gpu" TIMEOUT 300)
endif()

vantage_add_test(vantage_humanoid_tests SOURCES humanoid_test.cpp DEPENDS vantage_humanoid vantage_asset LABELS cpu)

# The Khronos glTF validator on what vantage-humanoid writes; fails on any error or warning.
# Registered only where Node.js and the validator (npm ci --prefix tests/validator) exist at
# configure time.
find_program(NODE_EXECUTABLE node)
set(validator_dir ${CMAKE_CURRENT_SOURCE_DIR}/validator)
if(NODE_EXECUTABLE AND EXISTS ${validator_dir}/node_modules/gltf-validator)
  set(humanoid_work ${CMAKE_CURRENT_BINARY_DIR}/humanoid_work)
  add_test(NAME validator.humanoid_glb
           COMMAND bash ${validator_dir}/check_humanoid.sh $<TARGET_FILE:vantage-humanoid>
                   ${NODE_EXECUTABLE} ${humanoid_work}/default.glb)
  add_test(NAME validator.humanoid_gltf
           COMMAND bash ${validator_dir}/check_humanoid.sh $<TARGET_FILE:vantage-humanoid>
                   ${NODE_EXECUTABLE} ${humanoid_work}/varied.gltf --height 1.2 --head-size 1.5
                   --limb-thickness 1.6 --leg-length 0.7 --shirt 0.6,0.1,0.05)
  add_test(NAME validator.stadium_glb
           COMMAND bash -c "mkdir -p ${humanoid_work} && $<TARGET_FILE:vantage> stadium --rows 12 --out ${humanoid_work}/stadium.glb && ${NODE_EXECUTABLE} ${validator_dir}/validate.js ${humanoid_work}/stadium.glb")
  set_tests_properties(validator.humanoid_glb validator.humanoid_gltf validator.stadium_glb
                       PROPERTIES LABELS "cpu;validator" TIMEOUT 120)
endif()
