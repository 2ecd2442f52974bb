# Desktop integration files and the Debian package (cpack -G DEB).

set(DV_APP_ID org.dvstudio.DVStudio)

install(FILES ${DV_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES ${DV_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)
install(FILES dvstudio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${DV_APP_ID}.xml COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/ui/resources/icons/dvstudio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${DV_APP_ID}.svg COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/ui/resources/icons/dvstudio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/mimetypes
        RENAME application-x-dvstudio-project.svg COMPONENT runtime)

set(CPACK_PACKAGE_NAME "dvstudio")
set(CPACK_PACKAGE_VENDOR "DV Studio developers")
set(CPACK_PACKAGE_CONTACT "DV Studio developers <dev@dvstudio.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Dynamic visemes from speech video, and speech animation for any character")
set(CPACK_PACKAGE_DESCRIPTION
    "DV Studio learns a speaker's dynamic visemes from phonetically labelled speech video
(Taylor et al., Dynamic Units of Visual Speech, SCA 2012) and turns new speech into
animation curves for any character rig. It includes the dvstudio application, the dvtool
command line, label-format plugins and translations.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGE_INSTALL_DIRECTORY "dvstudio")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Festival makes the sample corpus's speech; the studio runs without it.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "festival, festvox-kallpc16k, festlex-cmu")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_STRIP_FILES ON)
include(CPack)
