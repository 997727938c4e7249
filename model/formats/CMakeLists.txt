# decas_formats: the file formats and atomic file output.
decas_library(formats SOURCES
  src/io.cpp
  src/number_format.cpp
  src/path_json.cpp
  src/report.cpp
  src/steps.cpp
  src/text_position.cpp
  src/user_text.cpp
  PUBLIC decas_kernel PRIVATE nlohmann_json::nlohmann_json)
