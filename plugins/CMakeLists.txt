# Inputs and outputs of the live rig, one folder each (see plugins/template/).
# facsrig_plugin(NAME [TEMPLATE] SOURCES ... [LIBS ...]) makes the target
# facsrig_plugin_NAME, linked into the table unless TEMPLATE;
# plugin_table.cpp lists every plug-in once. A plug-in's tests live in its
# folder (facsrig_test, cmake/FacsrigTest.cmake).

function(facsrig_plugin name)
  cmake_parse_arguments(P "TEMPLATE" "" "SOURCES;LIBS" ${ARGN})
  add_library(facsrig_plugin_${name} STATIC ${P_SOURCES})
  target_include_directories(facsrig_plugin_${name} PUBLIC ${FACSRIG_INCLUDE_ROOTS})
  target_link_libraries(facsrig_plugin_${name} PUBLIC facsrig_runtime ${P_LIBS})
  if(NOT P_TEMPLATE)
    set_property(GLOBAL APPEND PROPERTY FACSRIG_PLUGINS facsrig_plugin_${name})
  endif()
endfunction()

add_subdirectory(record)
add_subdirectory(devices)
add_subdirectory(template)
add_subdirectory(speech)
add_subdirectory(streams)
add_subdirectory(osc)
add_subdirectory(vmc)
add_subdirectory(livelink)
add_subdirectory(panel)

# The table links every plug-in; the app and tests link the table.
get_property(plugin_targets GLOBAL PROPERTY FACSRIG_PLUGINS)
add_library(facsrig_plugins STATIC plugin_table.cpp)
target_include_directories(facsrig_plugins PUBLIC ${FACSRIG_INCLUDE_ROOTS})
target_link_libraries(facsrig_plugins PUBLIC ${plugin_targets})
