file(GLOB GRIPLAB_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER GRIPLAB_EXPERIMENTS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(griplab_experiments STATIC ${GRIPLAB_EXPERIMENTS_SOURCES})
target_include_directories(griplab_experiments PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${GRIPLAB_GENERATED_DIR})
add_dependencies(griplab_experiments griplab_git_sha)
target_link_libraries(griplab_experiments
  PUBLIC griplab_engine griplab_policies
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads PNG::PNG)
target_compile_definitions(griplab_experiments PRIVATE
  GRIPLAB_VERSION="${PROJECT_VERSION}"
  GRIPLAB_BUILD_TYPE="${CMAKE_BUILD_TYPE}" GRIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  $<$<BOOL:${GNUPLOT_EXECUTABLE}>:GRIPLAB_GNUPLOT="${GNUPLOT_EXECUTABLE}">)
griplab_warnings(griplab_experiments)
# `mpirun -n K griplab run ...` (mpi_runner.h), only when MPI is installed.
if(MPI_FOUND)
  target_link_libraries(griplab_experiments PRIVATE MPI::MPI_CXX)
  target_compile_definitions(griplab_experiments PRIVATE GRIPLAB_HAVE_MPI)
endif()

add_executable(griplab ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(griplab PRIVATE griplab_experiments CLI11::CLI11)
set_target_properties(griplab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
griplab_warnings(griplab)
