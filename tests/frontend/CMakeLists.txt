# The front end's own pieces, one test file each (frontend/): frames added to a URDF, checked
# against the same links written into the URDF by hand.
add_executable(test_frontend test_added_frames.cpp)
target_link_libraries(test_frontend PRIVATE safemotion_codegen GTest::gtest_main)
target_compile_definitions(test_frontend PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_frontend TEST_PREFIX "frontend." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS frontend)
