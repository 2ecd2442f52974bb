# Compiler settings shared by every DV Studio target, as INTERFACE targets so that each
# target states what it wants instead of relying on global flags.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(DV_USE_CCACHE)
  find_program(DV_CCACHE_PROGRAM ccache)
  if(DV_CCACHE_PROGRAM)
    # CCACHE_BASEDIR makes paths relative to the source root, so a fresh clone in another
    # folder still hits the cache.
    set(_dv_ccache "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}"
        "CCACHE_NOHASHDIR=true" "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
        "${DV_CCACHE_PROGRAM}")
    set(CMAKE_C_COMPILER_LAUNCHER ${_dv_ccache})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${_dv_ccache})
    message(STATUS "DV Studio: compiling through ${DV_CCACHE_PROGRAM}")
  endif()
endif()

# dv::warnings: high warning level; the build is kept clean of them.
add_library(dv_warnings INTERFACE)
add_library(dv::warnings ALIAS dv_warnings)
target_compile_options(dv_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor
    -Wcast-align -Wunused -Woverloaded-virtual -Wimplicit-fallthrough
    -Wmissing-declarations -Wformat=2>
  # GCC 12 at -O3 warns inside libstdc++'s own std::string and std::vector code
  # (GCC bugs 105329 and 105651): false positives, so off for that compiler only.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_GREATER_EQUAL:$<CXX_COMPILER_VERSION>,12>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict -Wno-stringop-overread>)

# dv::sanitizers: the sanitizers named in DV_SANITIZE, for the asan preset.
add_library(dv_sanitizers INTERFACE)
add_library(dv::sanitizers ALIAS dv_sanitizers)
if(NOT DV_FUZZ_ENGINE MATCHES "^(replay|libfuzzer)$")
  message(FATAL_ERROR "DV_FUZZ_ENGINE is '${DV_FUZZ_ENGINE}'; it must be 'replay' or 'libfuzzer'")
endif()
if(DV_FUZZ_ENGINE STREQUAL "libfuzzer")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DV_FUZZ_ENGINE=libfuzzer needs clang (CXX=clang++-14, with libfuzzer-14-dev)")
  endif()
  # Fuzzing always runs under ASan and UBSan; every target gets libFuzzer's coverage
  # instrumentation, and a UBSan report aborts so that libFuzzer keeps the input.
  if(NOT DV_SANITIZE)
    set(DV_SANITIZE address undefined)
  endif()
  target_compile_options(dv_sanitizers INTERFACE -fsanitize=fuzzer-no-link -fno-sanitize-recover=undefined)
endif()
if(DV_SANITIZE)
  list(JOIN DV_SANITIZE "," _dv_san)
  target_compile_options(dv_sanitizers INTERFACE -fsanitize=${_dv_san} -fno-omit-frame-pointer)
  target_link_options(dv_sanitizers INTERFACE -fsanitize=${_dv_san})
endif()

# dv::qt_strict: every user-visible string of Qt code goes through tr().
add_library(dv_qt_strict INTERFACE)
add_library(dv::qt_strict ALIAS dv_qt_strict)
target_compile_definitions(dv_qt_strict INTERFACE
  QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII QT_NO_FOREACH QT_NO_URL_CAST_FROM_STRING
  QT_NO_NARROWING_CONVERSIONS_IN_CONNECT QT_DISABLE_DEPRECATED_BEFORE=0x060400)
