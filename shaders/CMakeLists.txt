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
# The header shared by C++ and GLSL (buffer layouts).
target_include_directories(vantage_shaders PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(vantage_shaders PUBLIC glm::glm)
