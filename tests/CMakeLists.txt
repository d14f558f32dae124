find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per source file: tests/<folder>/<name>_test.cpp -> <folder>_<name>_test.
function(griplab_test source)
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  get_filename_component(folder ${dir} NAME)
  set(target ${folder}_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE griplab_experiments GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    GRIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRIPLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  griplab_warnings(${target})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

# GRIPLAB_UNIT_TESTS_ONLY (the sanitizer build of .ci/run): the unit suites only, without the
# validation simulations and the benchmarks.
option(GRIPLAB_UNIT_TESTS_ONLY "Build only the engine, policy and experiment unit tests" OFF)
set(test_folders engine policies experiments)
if(NOT GRIPLAB_UNIT_TESTS_ONLY)
  list(APPEND test_folders validation)
endif()

foreach(folder ${test_folders})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source ${sources})
    griplab_test(${source})
  endforeach()
endforeach()

# The mesh import test writes its input files with assimp's exporter.
if(TARGET engine_mesh_import_test)
  target_link_libraries(engine_mesh_import_test PRIVATE assimp::assimp)
endif()

# CGAL's exact QP solver is the oracle of the contact force QP (and a benchmark peer): test code only.
if(NOT GRIPLAB_UNIT_TESTS_ONLY)
  find_package(CGAL REQUIRED)
  target_link_libraries(validation_contact_force_qp_cgal_test PRIVATE CGAL::CGAL)
endif()

# These tests build Bullet shapes themselves (engine/bullet_object_shape.h is internal).
foreach(target engine_scene_placement_test engine_object_com_offset_test)
  if(TARGET ${target})
    target_link_libraries(${target} PRIVATE PkgConfig::BULLET64)
    target_compile_definitions(${target} PRIVATE BT_USE_DOUBLE_PRECISION)
  endif()
endforeach()

# Tests that run the griplab command line need it built.
foreach(target experiments_cli_determinism_test experiments_cli_trace_trials_test
               validation_adversarial_inputs_test)
  if(TARGET ${target})
    add_dependencies(${target} griplab)
  endif()
endforeach()

# Under mpirun, trials.csv equals a single-process run's (experiments/mpi_runner.h).
if(MPI_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME experiments_mpi_compare
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/mpi_compare.sh
                   ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:griplab>)
  set_tests_properties(experiments_mpi_compare PROPERTIES
    LABELS experiments TIMEOUT 900
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT GRIPLAB_UNIT_TESTS_ONLY)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  foreach(source ${bench_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    # Bullet directly too: pinch_step_bench times a bare-Bullet pinch beside griplab's.
    target_link_libraries(${name} PRIVATE griplab_experiments benchmark::benchmark
                                          PkgConfig::BULLET64)
    target_compile_definitions(${name} PRIVATE GRIPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_definitions(${name} PRIVATE BT_USE_DOUBLE_PRECISION)
    griplab_warnings(${name})
  endforeach()
  # The contact force QP beside its peers: Ipopt (interior point) and CGAL (exact).
  # Only libipopt itself: the shared library carries its own dependencies, while ipopt.pc
  # also names -llapack -lblas, whose development links Debian's package does not install.
  pkg_check_modules(IPOPT REQUIRED ipopt)
  find_library(GRIPLAB_IPOPT_LIB NAMES ipopt HINTS ${IPOPT_LIBRARY_DIRS} REQUIRED)
  target_include_directories(contact_force_qp_bench SYSTEM PRIVATE ${IPOPT_INCLUDE_DIRS})
  target_compile_options(contact_force_qp_bench PRIVATE ${IPOPT_CFLAGS_OTHER})
  target_link_libraries(contact_force_qp_bench PRIVATE ${GRIPLAB_IPOPT_LIB} CGAL::CGAL)
endif()
