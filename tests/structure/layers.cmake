# The layers, checked on the sources (cmake -P tests/structure/layers.cmake, run by CTest). From the bottom:
#   1. framework/ (not cli/)  the engine: includes only framework/
#   2. contact_laws/          the laws: include the engine's loop interface and config, and each other
#   3. components/            packers, controllers, modifiers, recorders, analysis: the engine, the laws, components/
#   4. framework/cli/         the application: anything
# Also: the templated contact loop is compiled only where laws are registered, and no source file is over
# 500 lines.
cmake_minimum_required(VERSION 3.22)
get_filename_component(root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
set(failures "")

function(check_includes folder exclude allowed_regex)
  file(GLOB_RECURSE files RELATIVE "${root}" "${root}/${folder}/*.hpp" "${root}/${folder}/*.cpp")
  foreach(f IN LISTS files)
    if(NOT exclude STREQUAL "" AND f MATCHES "${exclude}")
      continue()
    endif()
    file(STRINGS "${root}/${f}" lines REGEX "^#include \"")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" inc "${line}")
      if(NOT inc MATCHES "${allowed_regex}")
        string(APPEND failures "${f} includes ${inc} (a layer above it)\n")
      endif()
    endforeach()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

check_includes(framework "^framework/cli/" "^framework/[a-z_0-9]+\\.hpp$")
check_includes(contact_laws "" "^(framework/(break_modes|config|contact_model|contact_loop|random|registry|units)|contact_laws/[a-z_0-9]+)\\.hpp$")
check_includes(components "" "^(framework/[a-z_0-9]+|contact_laws/[a-z_0-9]+|components/[a-z_0-9/]+)\\.hpp$")

# The loop compiled for a law: only where the laws are registered.
foreach(folder framework components contact_laws)
  file(GLOB_RECURSE files RELATIVE "${root}" "${root}/${folder}/*.hpp" "${root}/${folder}/*.cpp")
  foreach(f IN LISTS files)
    file(STRINGS "${root}/${f}" hits REGEX "^#include \"framework/contact_loop.hpp\"")
    if(hits AND NOT f STREQUAL "contact_laws/registration.hpp")
      string(APPEND failures "${f} includes framework/contact_loop.hpp (only contact_laws/registration.hpp instantiates the loop)\n")
    endif()
    # Counted as newlines: file(STRINGS) makes a CMake list, in which a ';' splits a line and an unclosed '['
    # joins lines, so it counted framework/config.cpp's 608 lines as 61.
    file(READ "${root}/${f}" text)
    string(REGEX MATCHALL "\n" newlines "${text}")
    list(LENGTH newlines n)
    if(n GREATER 500)
      string(APPEND failures "${f} has ${n} lines (over 500)\n")
    endif()
  endforeach()
endforeach()

if(failures)
  message(FATAL_ERROR "layer check failed:\n${failures}")
endif()
message(STATUS "layers: every include points down; the loop is instantiated only through contact_laws/registration.hpp")
