symskel_add_test(core_tests core
  isolation_test.cpp
  skeleton_graph_test.cpp
  skeleton_refine_test.cpp
  sampling_test.cpp
  point_index_test.cpp
  skeleton_extraction_test.cpp
  skeleton_choice_test.cpp
  skeleton_junctions_test.cpp
  skeleton_edit_test.cpp
  node_features_test.cpp
  surface_map_test.cpp
  electors_test.cpp
  voting_test.cpp
  scm_test.cpp
  point_map_test.cpp
  regions_test.cpp
  params_test.cpp
  pipeline_test.cpp
  completion_test.cpp
  spectral_test.cpp
  dense_reference_test.cpp
  evaluation_test.cpp
  confidence_test.cpp
  skeleton_levelset_test.cpp
  skeleton_mcf_test.cpp
  virtual_scan_test.cpp
  memory_test.cpp
  parallel_test.cpp
  LIBS symskel::core symskel::test_support)
target_compile_definitions(core_tests PRIVATE SYMSKEL_CORE_DIR="${CMAKE_SOURCE_DIR}/core")
if(SYMSKEL_OPENMP)
  target_link_libraries(core_tests PRIVATE OpenMP::OpenMP_CXX)  # the thread-independence test sets the threads
endif()
