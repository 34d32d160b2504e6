vantage_add_shaders(
  TARGET vantage_shaders
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES skin.comp mesh.vert mesh.frag crowd_cull.comp crowd_map.comp crowd_finalize.comp crowd_blend.comp
          crowd.vert crowd.frag copy.comp crowd_skin.comp crowd_skinned.vert
          crowd_impostor.vert crowd_impostor.frag crowd_impostor_depth.frag crowd_shadowed.frag
          crowd_impostor_point.vert crowd_impostor_point.frag crowd_impostor_point_depth.frag
          crowd_impostor_line.vert crowd_impostor_line.frag crowd_place.comp crowd_pair.comp
          environment.vert environment.frag)
add_library(Vantage::shaders ALIAS vantage_shaders)
# Each descriptor set with the shaders that use it: its layout is reflected from them
# (vantage_sets/NAME.h, gpu/descriptors.h).
vantage_shader_set(TARGET vantage_shaders NAME copy SHADERS copy.comp)
vantage_shader_set(TARGET vantage_shaders NAME character_skin SHADERS skin.comp)
vantage_shader_set(TARGET vantage_shaders NAME character_draw SHADERS mesh.vert mesh.frag)
vantage_shader_set(TARGET vantage_shaders NAME scenery SHADERS environment.vert environment.frag)
# The crowd: culling's set is also the map, pair and place passes'.
vantage_shader_set(TARGET vantage_shaders NAME crowd_cull
                   SHADERS crowd_cull.comp crowd_map.comp crowd_pair.comp crowd_place.comp)
vantage_shader_set(TARGET vantage_shaders NAME crowd_finalize SHADERS crowd_finalize.comp)
vantage_shader_set(TARGET vantage_shaders NAME crowd_blend SHADERS crowd_blend.comp)
vantage_shader_set(TARGET vantage_shaders NAME crowd_skin SHADERS crowd_skin.comp)
# The mesh draws, with the shadow map (crowd_shadowed.frag) or without.
vantage_shader_set(TARGET vantage_shaders NAME crowd_draw SHADERS crowd.vert crowd.frag)
vantage_shader_set(TARGET vantage_shaders NAME crowd_draw_shadowed SHADERS crowd.vert crowd_shadowed.frag)
vantage_shader_set(TARGET vantage_shaders NAME crowd_draw_skinned SHADERS crowd_skinned.vert crowd.frag)
vantage_shader_set(TARGET vantage_shaders NAME crowd_draw_skinned_shadowed
                   SHADERS crowd_skinned.vert crowd_shadowed.frag)
# The far level's sprites (quads, points, lines; their depth-only shadow variants).
vantage_shader_set(TARGET vantage_shaders NAME crowd_impostor
                   SHADERS crowd_impostor.vert crowd_impostor.frag crowd_impostor_depth.frag
                           crowd_impostor_point.vert crowd_impostor_point.frag
                           crowd_impostor_point_depth.frag crowd_impostor_line.vert
                           crowd_impostor_line.frag)
# The header shared by C++ and GLSL (buffer layouts).
target_include_directories(vantage_shaders PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The generated set headers name their slots in gpu/descriptors.h.
target_link_libraries(vantage_shaders PUBLIC glm::glm vantage_gpu)
