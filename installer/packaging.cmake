# The Debian package, made with CPack from the install() rules: the two executables, the studio's translations, the
# bundled samples, the desktop entry, its icon and the session MIME type (cli/, gui/), the libraries' headers, static
# libraries and CMake package (installer/library.cmake) and the Python module (python/), under /usr.
#   cmake --build build --target symskel symskel-studio && (cd build && cpack -G DEB)   -> build/symskel_VERSION_ARCH.deb
# scripts/package-check.sh does that, unpacks the package and runs what it installed. The runtime dependencies
# (Qt6, VTK 9, OpenMP, zlib) are found by dpkg-shlibdeps (package dpkg-dev) from the libraries the executables
# link; SymSkel's own libraries are static, so the executables need no library of the package.
set(CPACK_GENERATOR DEB)
set(CPACK_VERBATIM_VARIABLES ON)  # the description has quotes
set(CPACK_PACKAGE_NAME symskel)
set(CPACK_PACKAGE_VENDOR SymSkel)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY symskel)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(SYMSKEL_PACKAGE_MAINTAINER "SymSkel maintainers <maintainers@users.noreply.symskel.example>"
    CACHE STRING "The Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT "${SYMSKEL_PACKAGE_MAINTAINER}")

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # symskel_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
# The Simplified Chinese interface needs CJK glyphs; without them it still works, with boxes for characters.
# The Python module (python/) needs Debian's python3 with NumPy; the tools do not.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-noto-cjk, python3 (>= 3.11), python3-numpy")
# The long description (CPack prepends the summary and indents the lines as Debian wants).
set(CPACK_PACKAGE_DESCRIPTION "SymSkel detects intrinsic (articulation-invariant) symmetry on 3D point clouds
through their curve skeletons, as in Jiang, Xu, Cheng and Zhang, \"Skeleton-based
intrinsic symmetry detection on point clouds\", Graphical Models 75(4), 2013.

The package contains the command-line tool symskel (detect, skeletonize, eval,
complete, sweep, bench, params) and the desktop workstation symskel-studio
(Qt6 + VTK 9, English and Simplified Chinese), with two sample shapes in
/usr/share/symskel/samples; the C++ libraries for programs of one's own
(find_package(SymSkel), /usr/include/symskel) and the Python module
symskel (NumPy arrays in and out).")

include(CPack)
