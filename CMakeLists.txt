cmake_minimum_required(VERSION 3.22)
project(griplab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRIPLAB_WERROR "Treat compiler warnings as errors" OFF)
option(GRIPLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/GriplabWarnings.cmake)
include(cmake/GriplabDependencies.cmake)

# The git sha for the context block of every output, refreshed at every build
# (cmake/GriplabGitSha.cmake) into a generated header that experiments/run_context.cpp reads.
set(GRIPLAB_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(griplab_git_sha
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${GRIPLAB_GENERATED_DIR}/griplab_git_sha.h
          -P ${PROJECT_SOURCE_DIR}/cmake/GriplabGitSha.cmake
  BYPRODUCTS ${GRIPLAB_GENERATED_DIR}/griplab_git_sha.h
  COMMENT "Recording the git sha"
  VERBATIM)

add_subdirectory(engine)
add_subdirectory(policies)
add_subdirectory(experiments)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
