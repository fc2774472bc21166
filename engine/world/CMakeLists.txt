# The vehicle's surroundings: currents, waves and their loads on the hull, sensors and estimators,
# model uncertainty. Pure maths on Eigen and the standard library (no toml++, no Bullet),
# deterministic from a seeded generator passed in.
add_library(divesim_world STATIC
  random.cpp
  gauss_markov.cpp
  current.cpp
  wave_spectrum.cpp
  wave_field.cpp
  hull_strips.cpp
  environment.cpp
  sensors.cpp
  depth_estimators.cpp
  pitch_estimators.cpp
  state_estimator.cpp
  uncertainty.cpp)
target_include_directories(divesim_world PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(divesim_world PUBLIC divesim_model divesim_control Eigen3::Eigen PRIVATE divesim_warnings)
