# Helpers that give every target of our own the same flags.

# Warnings are errors in our own code; third-party headers come in as SYSTEM includes.
function(adit_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

# adit_library(NAME SOURCES ... DEPS ...): a static engine library with the repository
# root as include root, so that includes read "engine/core/pose.hpp".
function(adit_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  adit_warnings(${name})
endfunction()
