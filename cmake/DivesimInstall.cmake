# `cmake --install BUILD --prefix P` and `cpack -G DEB`: the divesim executable in P/bin, its data
# (assets/, shaders/) in P/share/divesim, where common::data_path finds them relative to the
# executable (bin/../share/divesim), the docs in P/share/doc/divesim and the man page, made from
# the program's own --help, in P/share/man/man1. scripts/test-install.sh checks an install from a
# copy of the prefix alone.
include(GNUInstallDirs)
install(TARGETS divesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets shaders DESTINATION ${CMAKE_INSTALL_DATADIR}/divesim)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/divesim)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/divesim)
install(PROGRAMS scripts/slurm/submit.sh scripts/slurm/sweep.sbatch scripts/slurm/merge.sbatch
        DESTINATION ${CMAKE_INSTALL_DATADIR}/divesim/slurm)

# The man page: help2man over `divesim --help`, with every command's --help as its own section.
find_program(HELP2MAN_EXECUTABLE help2man REQUIRED)
set(_man ${CMAKE_CURRENT_BINARY_DIR}/divesim.1)
add_custom_command(
  OUTPUT ${_man}
  COMMAND ${CMAKE_COMMAND} -E env DIVESIM_DATA_DIR=${PROJECT_SOURCE_DIR}
          bash ${PROJECT_SOURCE_DIR}/scripts/make-man-page.sh ${HELP2MAN_EXECUTABLE} $<TARGET_FILE:divesim> ${_man}
  DEPENDS divesim ${PROJECT_SOURCE_DIR}/scripts/make-man-page.sh
  COMMENT "Writing the divesim(1) man page from --help"
  VERBATIM)
add_custom_target(divesim_man_page ALL DEPENDS ${_man})
install(FILES ${_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The Debian package: divesim_<version>_<arch>.deb, its library dependencies found by dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME divesim)
set(CPACK_PACKAGE_VENDOR "DiveSim")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Adaptive depth control simulator for autonomous underwater vehicles")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Simulates the 6-DOF dynamics of the INFANTE and REMUS 100 AUVs on a Bullet rigid body with the\n\
thesis' MRAC, fuzzy and backstepping depth controllers and a cascade PID; renders dive videos\n\
offscreen with OSMesa; runs seeded Monte Carlo sweeps (also as Slurm job arrays).")
set(CPACK_PACKAGE_CONTACT "DiveSim developers <divesim@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not seen by shlibdeps: the fonts the renderer opens by path, and the ffmpeg program it pipes the
# frames to for dive.mp4.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "slurm-client, xvfb")
# The Python module (/usr/lib/python3/dist-packages/divesim) runs in Debian's python3 with NumPy.
if(DIVESIM_PYTHON)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)
