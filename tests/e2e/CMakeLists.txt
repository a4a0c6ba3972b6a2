# End-to-end: the whole detection on seeded synthetic shapes, scored against their known symmetry.
symskel_add_test(e2e_tests e2e
  detection_test.cpp
  kinect_test.cpp
  LIBS symskel::test_support symskel::io symskel::core)
