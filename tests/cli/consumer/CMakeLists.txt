# A project outside decas that uses the installed package: find_package(decas), link the
# kernel, the formats and the planner, run and plan a segment. tests/cli builds it against a
# fresh `cmake --install`.
cmake_minimum_required(VERSION 3.20)
project(decas_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(decas 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE decas::kernel decas::formats decas::planner)
if(NOT EXISTS "${decas_RTL_DIR}/decas_core.v")
  message(FATAL_ERROR "decas_RTL_DIR does not hold the RTL: ${decas_RTL_DIR}")
endif()
