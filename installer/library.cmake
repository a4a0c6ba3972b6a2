# The CMake package of the libraries: `cmake --install BUILD [--prefix P]` installs the headers of symskel::core
# and symskel::io, their static libraries and SymSkelConfig.cmake, so that a program of one's own reads
#   find_package(SymSkel 0.1 REQUIRED)
#   target_link_libraries(my_program PRIVATE symskel::io)   # symskel::io brings symskel::core
# (examples/ is such a program; scripts/check-library.sh builds it against an installed copy). The libraries are
# static, so the config also finds what they link privately (Spectra, CGAL, OpenMP, nlohmann_json, zlib): the
# Debian packages installer/packages.txt lists.
include(CMakePackageConfigHelpers)
set(SYMSKEL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/SymSkel)

install(TARGETS symskel_core symskel_io EXPORT SymSkelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/ ${PROJECT_SOURCE_DIR}/io/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development)
install(EXPORT SymSkelTargets NAMESPACE symskel:: DESTINATION ${SYMSKEL_CMAKE_DIR} COMPONENT Development)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/SymSkelConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/SymSkelConfig.cmake INSTALL_DESTINATION ${SYMSKEL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SymSkelConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SymSkelConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/SymSkelConfigVersion.cmake
        DESTINATION ${SYMSKEL_CMAKE_DIR} COMPONENT Development)
