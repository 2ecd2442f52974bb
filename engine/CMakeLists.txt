# dv::engine, the Qt-free core: data model, file formats, project store, media, and later
# the AAM, gestures, HMMs, clustering, synthesis and rig mapping. Never links Qt.

find_package(SQLite3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswresample)

# Text data built into the engine: the sample corpus's sentences and Festival's labels of
# them. They live in tests/data/sample/ because they are also what the tests read.
set(DV_SAMPLE_DATA ${PROJECT_SOURCE_DIR}/tests/data/sample/sentences.txt
                   ${PROJECT_SOURCE_DIR}/tests/data/sample/festival-phones.txt)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sampledata.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/sampledata.cpp -DNAMESPACE=dv::sample
          "-DNAMES=kSentencesText|kFestivalPhonesText"
          "-DFILES=${PROJECT_SOURCE_DIR}/tests/data/sample/sentences.txt|${PROJECT_SOURCE_DIR}/tests/data/sample/festival-phones.txt"
          -P ${PROJECT_SOURCE_DIR}/cmake/DvEmbedText.cmake
  DEPENDS ${DV_SAMPLE_DATA} ${PROJECT_SOURCE_DIR}/cmake/DvEmbedText.cmake
  COMMENT "Embedding the sample corpus's text data"
  VERBATIM)

add_library(dv_engine STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/sampledata.cpp
  src/aam/aammodel.cpp
  src/aam/fitter.cpp
  src/aam/landmarkscheme.cpp
  src/aam/modeldata.h
  src/aam/modepictures.cpp
  src/aam/pca.cpp
  src/aam/procrustes.cpp
  src/aam/pts.cpp
  src/aam/tracker.cpp
  src/aam/triangulation.cpp
  src/aam/warp.cpp
  src/aam/workflow.cpp
  src/core/error.cpp
  src/core/parallel.cpp
  src/core/phoneset.cpp
  src/core/tier.cpp
  src/core/timebase.cpp
  src/io/labelfile.cpp
  src/io/segmentlabels.cpp
  src/io/textcodec.cpp
  src/io/textcodec.h
  src/io/textgrid.cpp
  src/media/audio.cpp
  src/media/video.cpp
  src/media/videowriter.cpp
  src/store/importer.cpp
  src/store/project.cpp
  src/store/schema.cpp
  src/store/schema.h
  src/store/sqlite.cpp
  src/store/sqlite.h
  src/sample/articulation.cpp
  src/sample/mouthmodel.cpp
  src/sample/phonetics.cpp
  src/sample/random.h
  src/sample/renderer.cpp
  src/sample/samplecorpus.cpp
  src/sample/sampledata.h
)
add_library(dv::engine ALIAS dv_engine)

target_include_directories(dv_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(dv_engine PUBLIC cxx_std_20)
target_link_libraries(dv_engine
  PUBLIC Threads::Threads
  PRIVATE dv::warnings dv::sanitizers SQLite::SQLite3 ${OpenCV_LIBS} Eigen3::Eigen PkgConfig::LIBAV)
target_include_directories(dv_engine SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(dv_engine PRIVATE DV_VERSION="${PROJECT_VERSION}")
