# Install layout, the build tree's data marker, the man page, bash completion
# and the Debian package (cpack -G DEB). Included from the top CMakeLists.txt
# after the targets exist.
#
#   <prefix>/bin/facsrig
#   <prefix>/share/facsrig/          the whole assets/ tree (default head, profiles)
#   <prefix>/share/facsrig/mappings/ the shipped device mappings
#   <prefix>/share/doc/facsrig/      README, LICENSE, docs/*.md, images, examples/
#   <prefix>/share/man/man1/facsrig.1
#   <prefix>/share/bash-completion/completions/facsrig
#
# The binary finds share/facsrig relative to itself (src/app/assets.cpp), so
# the prefix can be moved; it has no source-tree path compiled in.
include(GNUInstallDirs)
# cpack (and `make install`) install what is built; they do not build everything
# first (tests, tools): that keeps `cpack -G DEB` quick and runnable from a test.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

# Build-tree runs find the source tree's data through this file (searched
# upwards from the executable); it is never installed.
file(WRITE ${CMAKE_BINARY_DIR}/facsrig-build-data.txt "${PROJECT_SOURCE_DIR}/assets\n${PROJECT_SOURCE_DIR}/mappings\n")

set(FACSRIG_DATADIR ${CMAKE_INSTALL_DATADIR}/facsrig)
set(FACSRIG_DOCDIR ${CMAKE_INSTALL_DATADIR}/doc/facsrig)

install(TARGETS facsrig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The whole tree: the head's files change names with the head, not this list.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${FACSRIG_DATADIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/mappings/ DESTINATION ${FACSRIG_DATADIR}/mappings)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${FACSRIG_DOCDIR}/examples)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${FACSRIG_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${FACSRIG_DOCDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/clients/facsrig.sh ${PROJECT_SOURCE_DIR}/clients/facsrig_client.py
        DESTINATION ${FACSRIG_DOCDIR}/clients)
install(FILES ${PROJECT_SOURCE_DIR}/tools/completion/facsrig.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME facsrig)

# The man page, from the binary's own --help (so it never goes stale) plus the
# sections in tools/man/facsrig.h2m.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(FACSRIG_MAN ${CMAKE_BINARY_DIR}/man/facsrig.1)
  # help2man's view of facsrig (named so, for the page's name): --help without
  # the footer, whose examples and docs page are in facsrig.h2m already.
  set(FACSRIG_MAN_WRAPPER ${CMAKE_BINARY_DIR}/man/bin/facsrig)
  file(GENERATE OUTPUT ${FACSRIG_MAN_WRAPPER}
       CONTENT "#!/bin/sh\nASAN_OPTIONS=detect_leaks=0 '$<TARGET_FILE:facsrig>' \"$@\" | sed '/^Examples:$/,$d'\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  add_custom_command(
    OUTPUT ${FACSRIG_MAN}
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1 --source=facsrig
            "--name=FACS-based 3D face animation and puppeteering rig"
            --include=${PROJECT_SOURCE_DIR}/tools/man/facsrig.h2m
            --version-string=${PROJECT_VERSION} --output=${FACSRIG_MAN} ${FACSRIG_MAN_WRAPPER}
    DEPENDS facsrig ${FACSRIG_MAN_WRAPPER} ${PROJECT_SOURCE_DIR}/tools/man/facsrig.h2m
    COMMENT "Generating the facsrig(1) man page with help2man"
    VERBATIM)
  add_custom_target(facsrig_man ALL DEPENDS ${FACSRIG_MAN})
  install(FILES ${FACSRIG_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found (tools/install-deps installs it): no man page")
endif()

# Debian package: cpack -G DEB in the build directory.
set(CPACK_PACKAGE_NAME facsrig)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "facsrig maintainers <facsrig@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "FACS-based 3D face animation and puppeteering rig")
set(CPACK_PACKAGE_DESCRIPTION
    "facsrig animates a 3D face by FACS Action Units: an OpenFACS-compatible UDP JSON API, gamepads and HID devices through mapping files, timelines and OpenFace CSVs, headless OSMesa rendering to PNG and video.")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/facsrig/facsrig")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the RelWithDebInfo binary is mostly debug info
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # facsrig_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends from the libraries the binary links (dpkg-shlibdeps)
# Mesa's OSMesa is loaded at run time for headless rendering; ffmpeg only for --video.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, bash-completion")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
include(CPack)
