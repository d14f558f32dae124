# Third-party libraries, all from Debian's registry (see scripts in .ci/ and README).
find_package(PkgConfig REQUIRED)
# Double-precision Bullet: Debian ships it as the *-float64 libraries with bullet-float64.pc.
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
find_library(GRIPLAB_HACD_LIB NAMES HACD-float64 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
# URDF robot descriptions (engine/robot/); TinyXML (urdfdom's own XML parser) reads the joints
# in file order, which urdfdom keeps only in name-sorted maps.
find_package(urdfdom REQUIRED)
# Distance queries between objects (engine/object_geometry.h); FCL brings libccd.
find_package(fcl REQUIRED)
# Embree 3: the ray-cast depth camera (engine/camera/).
find_package(embree 3 REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(tomlplusplus QUIET)
if(NOT TARGET tomlplusplus::tomlplusplus)
  pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
  add_library(tomlplusplus::tomlplusplus ALIAS PkgConfig::TOMLPP)
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
# libpng: snapshot pictures (experiments/png_image.h).
find_package(PNG REQUIRED)
find_package(MPI QUIET COMPONENTS CXX)
find_program(GNUPLOT_EXECUTABLE gnuplot)
