# DV Studio: dynamic visemes from speech video, speech animation for any rig.
cmake_minimum_required(VERSION 3.25)

# C is enabled because Debian's VTK package looks for MPI::MPI_C (DESIGN.md, "Platform facts").
project(DVStudio
  VERSION 0.1.0
  DESCRIPTION "Dynamic visemes from speech video, and speech animation from dynamic visemes"
  HOMEPAGE_URL "https://dvstudio.invalid"
  LANGUAGES C CXX)

option(DV_BUILD_GUI "Build the Qt parts: ui library, dvstudio, dvtool, plugins, translations" ON)
option(DV_BUILD_TESTS "Build the test programs and register them with CTest" ON)
option(DV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DV_USE_CCACHE "Compile through ccache when it is installed" ON)
set(DV_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. 'address;undefined' (empty: none)")
set(DV_FUZZ_ENGINE "replay" CACHE STRING
  "How the fuzz harnesses in tests/fuzz are linked: 'replay' (any compiler; each harness replays its corpus and regressions as a test) or 'libfuzzer' (clang with libFuzzer, for fuzzing)")
set_property(CACHE DV_FUZZ_ENGINE PROPERTY STRINGS replay libfuzzer)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(DvCompilerSettings)

# Where the installed programs look for plugins and translations, relative to the prefix.
set(DV_INSTALL_PLUGINDIR "${CMAKE_INSTALL_LIBDIR}/dvstudio/plugins")
set(DV_INSTALL_TRANSLATIONSDIR "${CMAKE_INSTALL_DATADIR}/dvstudio/translations")
set(DV_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/dvstudio")

# Build-tree layout mirrors the install tree so plugins and translations are found when
# the programs run straight from the build directory.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(DV_BUILD_PLUGINDIR "${PROJECT_BINARY_DIR}/${DV_INSTALL_PLUGINDIR}")
set(DV_BUILD_TRANSLATIONSDIR "${PROJECT_BINARY_DIR}/${DV_INSTALL_TRANSLATIONSDIR}")

add_subdirectory(engine)

if(DV_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Xml Multimedia Concurrent Svg LinguistTools)
  if(DV_BUILD_TESTS)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  endif()
  add_subdirectory(plugins)
  add_subdirectory(ui)
  add_subdirectory(studio)
  add_subdirectory(translations)
endif()

add_subdirectory(packaging)

if(DV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
