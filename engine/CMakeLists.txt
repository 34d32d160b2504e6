# One static library per module; a module may depend only on the modules listed here
# (docs/OVERVIEW.md explains each).
vantage_add_library(core SOURCES core/log.cpp core/file.cpp core/camera.cpp core/text.cpp
                    core/json_check.cpp DEPENDS glm::glm PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
vantage_add_library(asset SOURCES asset/character.cpp asset/gltf_import.cpp
                    DEPENDS vantage_core PRIVATE_DEPENDS vantage_tinygltf vantage_stb)
vantage_add_library(anim SOURCES anim/pose.cpp anim/ik.cpp DEPENDS vantage_asset)
find_package(Qhull REQUIRED)
vantage_add_library(viewspace SOURCES viewspace/view_space.cpp viewspace/hull.cpp
                    viewspace/stencil.cpp viewspace/blend.cpp viewspace/camera_path.cpp
                    viewspace/evaluator.cpp
                    DEPENDS vantage_anim PRIVATE_DEPENDS Qhull::qhull_r)
vantage_add_library(crowd SOURCES crowd/crowd.cpp crowd/reference.cpp crowd/scenes.cpp
                    crowd/stadium.cpp crowd/placement.cpp crowd/picking.cpp crowd/shadow_receivers.cpp
                    crowd/far_poses.cpp
                    DEPENDS vantage_viewspace PRIVATE_DEPENDS embree)
vantage_add_library(io SOURCES io/json_read.cpp io/viewspace_json.cpp io/scene_json.cpp
                    DEPENDS vantage_viewspace vantage_crowd nlohmann_json::nlohmann_json)
vantage_add_library(gpu SOURCES gpu/context.cpp gpu/resources.cpp gpu/commands.cpp gpu/pipeline.cpp
                    gpu/swapchain.cpp gpu/image_io.cpp gpu/faults.cpp gpu/descriptors.cpp
                    DEPENDS vantage_core Vulkan::Vulkan glfw PRIVATE_DEPENDS vantage_stb)
vantage_add_library(render SOURCES render/character_renderer.cpp render/camera.cpp render/target.cpp
                    render/crowd_tables.cpp render/crowd_resources.cpp render/crowd_compute.cpp
                    render/crowd_draw.cpp render/crowd_renderer.cpp render/crowd_instruments.cpp
                    render/ceilings.cpp render/impostor_atlas.cpp
                    render/environment_renderer.cpp render/scene_renderer.cpp
                    DEPENDS vantage_gpu vantage_anim vantage_crowd vantage_shaders)
