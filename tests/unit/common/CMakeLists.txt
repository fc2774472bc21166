# engine/common on its own: "did you mean", JSON values, text files, data and named-file paths, units.
divesim_gtest(test_common
  SOURCES test_suggest.cpp test_json_string.cpp test_text_file.cpp test_paths.cpp test_units.cpp
  LIBS divesim_common
  LABELS unit)
