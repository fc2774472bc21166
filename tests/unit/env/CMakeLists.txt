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
  LIBS divesim_env
  LABELS env)
