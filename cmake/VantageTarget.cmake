# Warnings for the project's own targets. PRIVATE so that consumers of the installed library
# never inherit them.
function(vantage_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Wno-missing-field-initializers)
  if(VANTAGE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One static library per engine module: vantage_add_library(NAME SOURCES ... DEPENDS ...).
# Headers are included as "module/file.h" relative to engine/.
function(vantage_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(vantage_${name} STATIC ${ARG_SOURCES})
  add_library(Vantage::${name} ALIAS vantage_${name})
  target_include_directories(vantage_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine>)
  target_link_libraries(vantage_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  vantage_target_warnings(vantage_${name})
endfunction()
