# Translations of every user-visible string in ui/, studio/ and plugins/.
#   cmake --build <dir> --target update_translations   refresh the .ts files from the sources
#   (the .qm files are built with everything else and installed)

# dvstudio_en.ts carries only the English plural forms of "%n" strings.
set(DV_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/dvstudio_de.ts ${CMAKE_CURRENT_SOURCE_DIR}/dvstudio_en.ts)

file(GLOB_RECURSE DV_TRANSLATED_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
  ${PROJECT_SOURCE_DIR}/studio/*.cpp ${PROJECT_SOURCE_DIR}/studio/*.h
  ${PROJECT_SOURCE_DIR}/plugins/*.cpp ${PROJECT_SOURCE_DIR}/plugins/*.h)

add_custom_target(dv_translations ALL)
set_source_files_properties(${DV_TS_FILES} PROPERTIES OUTPUT_LOCATION "${DV_BUILD_TRANSLATIONSDIR}")
qt_add_lupdate(dv_translations
  TS_FILES ${DV_TS_FILES}
  SOURCES ${DV_TRANSLATED_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/plugins/api/include ${PROJECT_SOURCE_DIR}/engine/include
  OPTIONS -no-obsolete -locations none)
qt_add_lrelease(dv_translations TS_FILES ${DV_TS_FILES} QM_FILES_OUTPUT_VARIABLE DV_QM_FILES)
install(FILES ${DV_QM_FILES} DESTINATION ${DV_INSTALL_TRANSLATIONSDIR} COMPONENT runtime)
