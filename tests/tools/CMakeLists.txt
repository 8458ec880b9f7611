# reroot_urdf: writes a URDF re-rooted at another link (a test tool, not installed), and the
# re-rooting test that compares chains built from the original and the re-rooted files.
add_executable(reroot_urdf reroot_urdf.cpp)
target_link_libraries(reroot_urdf PRIVATE urdfdom::urdfdom_model)

# reroot_model(OUTPUT_VAR URDF NEW_ROOT OUT_NAME): OUT_NAME in this build directory, regenerated
# whenever the source URDF or the tool changes.
function(reroot_model out_var urdf new_root out_name)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${out_name})
  add_custom_command(
    OUTPUT ${out}
    COMMAND reroot_urdf ${urdf} ${new_root} ${out}
    DEPENDS reroot_urdf ${urdf}
    COMMENT "Re-rooting ${urdf} at ${new_root}"
    VERBATIM)
  set(${out_var} ${out} PARENT_SCOPE)
endfunction()

set(tree_urdf ${PROJECT_SOURCE_DIR}/tests/data/reroot_tree.urdf)
reroot_model(tree_from_a ${tree_urdf} foot_a reroot_tree_from_foot_a.urdf)
reroot_model(tree_from_b ${tree_urdf} foot_b reroot_tree_from_foot_b.urdf)
set(hoap3_urdf ${PROJECT_SOURCE_DIR}/models/hoap3/hoap3.urdf)
reroot_model(hoap3_rerooted ${hoap3_urdf} l_sole hoap3_from_l_sole.urdf)
reroot_model(hoap3_rerooted_r ${hoap3_urdf} r_sole hoap3_from_r_sole.urdf)
add_custom_target(rerooted_models ALL DEPENDS ${tree_from_a} ${tree_from_b} ${hoap3_rerooted}
                                              ${hoap3_rerooted_r})

add_executable(test_reroot ../correctness/test_reroot.cpp)
add_dependencies(test_reroot rerooted_models)
target_link_libraries(test_reroot PRIVATE safemotion_frontend GTest::gtest_main)
target_compile_definitions(test_reroot PRIVATE
  SAFEMOTION_TREE_URDF="${tree_urdf}"
  SAFEMOTION_TREE_FROM_A="${tree_from_a}"
  SAFEMOTION_TREE_FROM_B="${tree_from_b}"
  SAFEMOTION_HOAP3_URDF="${hoap3_urdf}"
  SAFEMOTION_HOAP3_REROOTED="${hoap3_rerooted}")
gtest_discover_tests(test_reroot)
