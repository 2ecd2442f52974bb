# Builds the Debian package with CPack and checks that it holds both programs, the plugins,
# the translations, the desktop file, the AppStream metainfo, the MIME type and the icon.
execute_process(COMMAND cpack -G DEB WORKING_DIRECTORY ${BUILD_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack failed:\n${out}\n${err}")
endif()
file(GLOB debs "${BUILD_DIR}/dvstudio_${VERSION}_*.deb")
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one dvstudio_${VERSION}_*.deb in ${BUILD_DIR}, found: ${debs}")
endif()
execute_process(COMMAND dpkg-deb -c ${debs} OUTPUT_VARIABLE contents RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpkg-deb -c failed on ${debs}")
endif()
foreach(expected
    "./usr/bin/dvstudio"
    "./usr/bin/dvtool"
    "./usr/lib/dvstudio/plugins/dvplugin_elan.so"
    "./usr/share/dvstudio/translations/dvstudio_de.qm"
    "./usr/share/applications/org.dvstudio.DVStudio.desktop"
    "./usr/share/metainfo/org.dvstudio.DVStudio.metainfo.xml"
    "./usr/share/mime/packages/org.dvstudio.DVStudio.xml"
    "./usr/share/icons/hicolor/scalable/apps/org.dvstudio.DVStudio.svg")
  string(FIND "${contents}" "${expected}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "the package lacks ${expected}; it holds:\n${contents}")
  endif()
endforeach()
execute_process(COMMAND dpkg-deb -f ${debs} Depends OUTPUT_VARIABLE depends)
foreach(lib libqt6widgets6 libopencv-videoio libsqlite3)
  string(FIND "${depends}" "${lib}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "the package's Depends lacks ${lib}: ${depends}")
  endif()
endforeach()
message(STATUS "${debs}: contents and dependencies as expected")
