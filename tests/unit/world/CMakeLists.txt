divesim_gtest(test_env
  SOURCES
    test_random.cpp
    test_gauss_markov.cpp
    test_current.cpp
    test_airy.cpp
    test_spectrum.cpp
    test_strip.cpp
    test_environment.cpp
    test_sensors.cpp
    test_estimators.cpp
    test_uncertainty.cpp
  LIBS divesim_world divesim_scenario
  LABELS env)

# The environment in the simulation loop: scenario sections, sensors and estimator to the controller,
# speed through the water, the perturbed plant, independent random streams, held wave loads.
divesim_gtest(test_env_loop
  SOURCES test_env_loop.cpp
  LIBS divesim_sim
  LABELS env sim)
