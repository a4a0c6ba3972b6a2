# symskel::core — the algorithm of Jiang et al. 2013. Its only dependencies are Eigen, Spectra, nanoflann and
# OpenMP: no Qt and no VTK include directory is ever on its include path, so it cannot include them
# (tests/core/isolation_test checks the sources as well).
add_library(symskel_core
  src/geometry.cpp
  src/skeleton_refine.cpp
  src/skeleton_graph.cpp
  src/sampling.cpp
  src/point_index.cpp
  src/skeleton_extraction.cpp
  src/skeleton_contraction.cpp
  src/skeleton_choice.cpp
  src/skeleton_levelset.cpp
  src/skeleton_mcf.cpp
  src/skeleton_junctions.cpp
  src/skeleton_edit.cpp
  src/surface_map.cpp
  src/node_features.cpp
  src/electors.cpp
  src/voting.cpp
  src/scm.cpp
  src/point_map.cpp
  src/spectral.cpp
  src/spectral_eigen.cpp
  src/self_tuning.cpp
  src/kmeans.cpp
  src/regions.cpp
  src/params.cpp
  src/memory.cpp
  src/pipeline.cpp
  src/completion.cpp
  src/icp.cpp
  src/hole_finding.cpp
  src/evaluation.cpp
  src/confidence.cpp
  src/evaluated_detection.cpp
  src/virtual_scan.cpp
)
add_library(symskel::core ALIAS symskel_core)
target_include_directories(symskel_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(symskel_core PROPERTIES EXPORT_NAME core)  # symskel::core when installed, as here
target_link_libraries(symskel_core PUBLIC Eigen3::Eigen nanoflann::nanoflann PRIVATE Spectra::Spectra)
# CGAL (header-only; its exact number types bring GMP and MPFR) for the mean curvature skeleton, in one file.
target_link_libraries(symskel_core PRIVATE CGAL::CGAL CGAL::Eigen3_support)
target_compile_options(symskel_core PRIVATE -Wall -Wextra -Wpedantic)
if(SYMSKEL_OPENMP)
  target_link_libraries(symskel_core PRIVATE OpenMP::OpenMP_CXX)
else()
  target_compile_options(symskel_core PRIVATE -Wno-unknown-pragmas)  # the loops run serially
endif()
