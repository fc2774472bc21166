# Bullet hull + force module, and the RK4 reference (design.md §3: physics adds Bullet to the model).
add_library(divesim_physics STATIC
  compensated_wrench.cpp
  hull_world.cpp
  bullet_plant.cpp
  rk4_plant.cpp
  thesis_tf_plant.cpp
  plant_factory.cpp)
target_include_directories(divesim_physics PUBLIC ${PROJECT_SOURCE_DIR}/engine)
# Bullet stays PRIVATE: no public header includes it except hull_world.hpp / bullet_convert.hpp,
# whose users (benchmarks) link PkgConfig::BULLET themselves.
target_link_libraries(divesim_physics PUBLIC divesim_model PRIVATE PkgConfig::BULLET divesim_warnings)
