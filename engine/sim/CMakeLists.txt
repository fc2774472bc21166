add_library(divesim_sim STATIC
  paths.cpp)
target_include_directories(divesim_sim PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_compile_definitions(divesim_sim PRIVATE DIVESIM_SOURCE_DIR="${DIVESIM_SOURCE_DIR}")
target_link_libraries(divesim_sim PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus PRIVATE divesim_warnings)

# Currents, waves, sensors, estimators and model uncertainty (their own target, pure maths).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/env/CMakeLists.txt)
  add_subdirectory(env)
endif()
