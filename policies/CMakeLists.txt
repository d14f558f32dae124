# policies/ depends on Eigen only: the same code could drive a real robot.
file(GLOB GRIPLAB_POLICIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(griplab_policies STATIC ${GRIPLAB_POLICIES_SOURCES})
target_include_directories(griplab_policies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(griplab_policies PUBLIC Eigen3::Eigen)
griplab_warnings(griplab_policies)
