find_package(ZLIB REQUIRED) # the archive tests re-checksum hand-damaged archives
dv_add_engine_test(test_core SOURCES core/test_timebase.cpp core/test_phoneset.cpp core/test_tier.cpp core/test_parallel.cpp
                             core/test_archive.cpp)
target_link_libraries(test_core PRIVATE ZLIB::ZLIB)
dv_add_engine_test(test_textgrid SOURCES io/test_textgrid.cpp)
dv_add_engine_test(test_segmentlabels SOURCES io/test_segmentlabels.cpp io/test_buckeye.cpp)
dv_add_engine_test(test_project SOURCES store/test_project.cpp)
dv_add_engine_test(test_importer SOURCES store/test_importer.cpp)
dv_add_engine_test(test_media SOURCES media/test_media.cpp)
dv_add_engine_test(test_samplecorpus SOURCES sample/test_samplecorpus.cpp LABELS sample
                   OWN_ENTRY SampleCorpus.FestivalSpeaksWithAudio)
dv_add_engine_test(test_aam SOURCES aam/test_aam.cpp LABELS aam)
dv_add_engine_test(test_modelarchive SOURCES aam/test_modelarchive.cpp LABELS aam)
target_link_libraries(test_modelarchive PRIVATE ZLIB::ZLIB)
dv_add_engine_test(test_tracking SOURCES aam/test_tracking.cpp LABELS aam)
# Tracking under head motion (issue 12): the sample corpus with 0-4x realistic head motion.
dv_add_engine_test(test_headmotion SOURCES aam/test_headmotion.cpp LABELS aam sample)
dv_add_engine_test(test_ibug SOURCES aam/test_ibug.cpp LABELS aam)
dv_add_engine_test(test_trackfile SOURCES aam/test_trackfile.cpp LABELS aam)
dv_add_engine_test(test_gridtracking SOURCES aam/test_gridtracking.cpp LABELS aam)
# Image sets (issue 12): folders with .pts and dlib XML in and out, face boxes, AAMs from
# photos and frames; the real iBUG photos are in tests/data/real/landmarks.
dv_add_engine_test(test_imagesets SOURCES aam/test_imagesets.cpp LABELS aam imagesets)
dv_add_engine_test(test_aamworkflow SOURCES pipeline/test_aamworkflow.cpp LABELS aam)
dv_add_engine_test(test_discovery SOURCES pipeline/test_discovery.cpp LABELS gestures visemes)
# The tracking test compares with OpenCV's Lucas-Kanade tracker.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs video)
target_link_libraries(test_tracking PRIVATE ${OpenCV_LIBS})
target_link_libraries(test_gridtracking PRIVATE ${OpenCV_LIBS})
target_include_directories(test_gridtracking SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_include_directories(test_tracking SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_aam PRIVATE ${OpenCV_LIBS})
target_include_directories(test_aam SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_ibug PRIVATE ${OpenCV_LIBS})
target_include_directories(test_ibug SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The iBUG photos are third-party: read from the workspace's shared data, not copied here.
target_compile_definitions(test_ibug PRIVATE DV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")
dv_add_engine_test(test_gestures SOURCES gestures/test_segmentation.cpp gestures/test_features.cpp gestures/test_hmm.cpp
                                 gestures/test_ubmarchive.cpp gestures/test_gesturestore.cpp LABELS gestures)

dv_add_engine_test(test_visemes SOURCES visemes/test_clustering.cpp visemes/test_knee.cpp visemes/test_visememodel.cpp visemes/test_visemestore.cpp
                   visemes/test_curation.cpp
                   LABELS visemes)
target_link_libraries(test_visemes PRIVATE ZLIB::ZLIB) # re-checksums a hand-damaged archive
target_include_directories(test_visemes PRIVATE ${PROJECT_SOURCE_DIR}/engine/src/visemes) # white-box: metisprocess.h
dv_add_engine_test(test_synthesis SOURCES synthesis/test_synthesis.cpp synthesis/test_searchrandom.cpp LABELS synthesis
                   OWN_ENTRY SynthesisFixture.*)
dv_add_engine_test(test_rig SOURCES rig/test_curve.cpp rig/test_concatenation.cpp LABELS rig)
dv_add_engine_test(test_samplerig SOURCES sample/test_samplerig.cpp LABELS sample rig)
dv_add_engine_test(test_rigmapping SOURCES rig/test_mapping.cpp LABELS rig)
# Rig loading against the real rigs (third-party: read from the workspace's shared data,
# not copied here), refusals of files the tests write, and the rig store.
find_package(nlohmann_json 3 REQUIRED) # the tests write their own glTF files
dv_add_engine_test(test_rigio SOURCES rig/test_rigio.cpp rig/test_rigstore.cpp rig/gltftestfile.h LABELS rig)
target_link_libraries(test_rigio PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_rigio PRIVATE DV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")
# Curve export (issue 11): Maya .anim written and read, glTF morph-weight animations, JSON and
# CSV tables. The shared real rigs are read from the workspace, not copied.
dv_add_engine_test(test_rigexport SOURCES rig/test_mayaanim.cpp rig/test_gltfexport.cpp rig/test_curvetable.cpp
                   rig/exportfixture.h LABELS rig export)
target_link_libraries(test_rigexport PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_rigexport PRIVATE DV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")
# The same files through Blender's glTF importer, headless (label blender: one Blender launch,
# a few seconds; skipped where Blender is absent).
dv_add_engine_test(test_gltfblender SOURCES rig/test_gltfblender.cpp rig/exportfixture.h LABELS rig export blender)
target_link_libraries(test_gltfblender PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_gltfblender PRIVATE
  DV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real"
  DV_READBACK_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/rig/blender/readback.py")
