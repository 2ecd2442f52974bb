# Tests. Engine tests use GoogleTest so that they build with no Qt on their include path;
# ui and studio tests are QtTest programs. One helper per kind registers them with CTest.

find_package(GTest REQUIRED)

set(DV_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(DV_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# dv_add_engine_test(<name> SOURCES ... [LABELS ...] [OWN_ENTRY <gtest filter>...])
# A program whose tests skip (GTEST_SKIP) and none fail exits 77, which ctest reports as
# skipped, not passed (gtestmain.cpp). OWN_ENTRY gives the tests a filter matches their own
# ctest entry, <name>:<filter>, so that one of them skipping does not mark the whole
# program skipped.
function(dv_add_engine_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;OWN_ENTRY" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${DV_TESTS_DIR}/engine/gtestmain.cpp)
  target_link_libraries(${name} PRIVATE dv::engine dv::warnings dv::sanitizers GTest::gtest)
  target_compile_definitions(${name} PRIVATE DV_TEST_DATA_DIR="${DV_TEST_DATA_DIR}")
  # White-box tests may include a module's internal headers ("aam/pca.h").
  target_include_directories(${name} PRIVATE ${DV_TESTS_DIR}/engine ${PROJECT_SOURCE_DIR}/engine/src)
  if(ARG_OWN_ENTRY)
    list(JOIN ARG_OWN_ENTRY ":" excluded)
    add_test(NAME ${name} COMMAND ${name} --gtest_filter=-${excluded})
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set(entries ${name})
  foreach(filter IN LISTS ARG_OWN_ENTRY)
    add_test(NAME ${name}:${filter} COMMAND ${name} --gtest_filter=${filter})
    list(APPEND entries ${name}:${filter})
  endforeach()
  set_tests_properties(${entries} PROPERTIES LABELS "engine;${ARG_LABELS}" SKIP_RETURN_CODE 77)
endfunction()

add_subdirectory(engine)
add_subdirectory(fuzz)

if(DV_BUILD_GUI)
  add_subdirectory(ui)
  add_subdirectory(studio)
endif()

if(DV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# The engine never sees Qt: no engine source may include a Qt header.
add_test(NAME engine_has_no_qt
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_engine_has_no_qt.cmake)
set_tests_properties(engine_has_no_qt PROPERTIES LABELS "engine")

# Each engine module includes only the modules it uses (engine/CMakeLists.txt), and no
# other module's internals; the fixture proves the check catches each kind of breach.
add_test(NAME engine_module_boundaries
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
          -DMODULES_FILE=${PROJECT_BINARY_DIR}/engine_modules.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_module_includes.cmake)
add_test(NAME engine_module_boundaries_catch_breaches
  COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${DV_TEST_DATA_DIR}/module-check/engine
          -DMODULES_FILE=${DV_TEST_DATA_DIR}/module-check/modules.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_module_includes.cmake)
set_tests_properties(engine_module_boundaries engine_module_boundaries_catch_breaches PROPERTIES LABELS "engine")
# All three breaches must be named, and the allowed include must not be.
set_tests_properties(engine_module_boundaries_catch_breaches PROPERTIES
  PASS_REGULAR_EXPRESSION "public header includes Eigen/Dense.*module io includes aam/modeldata.h, an internal header.*module io includes dv/aam/aammodel.h"
  FAIL_REGULAR_EXPRESSION "src/aam/fine.cpp")
