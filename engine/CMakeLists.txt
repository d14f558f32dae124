file(GLOB GRIPLAB_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/camera/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/grasp/*.cpp)
add_library(griplab_engine STATIC ${GRIPLAB_ENGINE_SOURCES})
target_include_directories(griplab_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(griplab_engine
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::BULLET64 ${GRIPLAB_HACD_LIB} assimp::assimp
          urdfdom::urdfdom_model PkgConfig::TINYXML fcl embree)
# Bullet's headers must be compiled with the same precision as the library.
target_compile_definitions(griplab_engine PRIVATE BT_USE_DOUBLE_PRECISION)
griplab_warnings(griplab_engine)
