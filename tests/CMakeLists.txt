find_package(GTest REQUIRED)
include(GoogleTest)

# Where the real public data lives: ../shared/data beside the checkout unless RETARGET2D_SHARED_DATA says
# otherwise at run time. Tests that need it skip themselves when it is absent.
set(RETARGET2D_SHARED_DATA_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data")

add_library(retarget2d_test_support STATIC support/test_support.cpp support/transfer_eval.cpp support/match_score.cpp)
target_include_directories(retarget2d_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(retarget2d_test_support PUBLIC retarget2d::core GTest::gtest
  PRIVATE PkgConfig::GIF nlohmann_json::nlohmann_json retarget2d_warnings)
target_compile_definitions(retarget2d_test_support PRIVATE
  RETARGET2D_SHARED_DATA_DEFAULT="${RETARGET2D_SHARED_DATA_DEFAULT}"
  RETARGET2D_CLI="$<TARGET_FILE:retarget2d>")

# One executable per pipeline folder, mirroring core/.
function(retarget2d_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE retarget2d_test_support GTest::gtest_main retarget2d_warnings)
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

retarget2d_test(test_image image/read_image_test.cpp image/foreground_mask_test.cpp)
retarget2d_test(test_mesh mesh/outline_test.cpp mesh/triangulate_outline_test.cpp mesh/mesh_from_image_test.cpp
  mesh/face_locator_test.cpp mesh/real_data_test.cpp mesh/cotan_laplacian_test.cpp mesh/untangle_test.cpp mesh/mesh_mask_test.cpp)
retarget2d_test(test_io io/mesh_io_test.cpp io/sequence_io_test.cpp io/skeleton_json_test.cpp)
retarget2d_test(test_render render/mesh_overlay_test.cpp render/render_textured_test.cpp)
retarget2d_test(test_skeleton skeleton/skeleton_test.cpp skeleton/curve_evolution_test.cpp skeleton/node_labels_test.cpp
  skeleton/skeleton_from_mask_test.cpp)
target_link_libraries(test_skeleton PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_skeleton PRIVATE RETARGET2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
retarget2d_test(test_synth synth/character_test.cpp synth/motion_test.cpp)
target_link_libraries(test_synth PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_synth retarget2d)
target_compile_definitions(test_synth PRIVATE RETARGET2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
retarget2d_test(test_motion motion/motion_distance_test.cpp motion/motion_joints_test.cpp motion/corrected_skeleton_test.cpp)
target_link_libraries(test_motion PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_motion PRIVATE RETARGET2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
retarget2d_test(test_matching matching/match_skeletons_test.cpp)
retarget2d_test(test_transfer transfer/deformation_solver_test.cpp transfer/bone_changes_test.cpp
  transfer/retargeter_test.cpp transfer/target_from_image_test.cpp transfer/reference_joints_test.cpp
  transfer/leg_slits_test.cpp)
add_dependencies(test_transfer retarget2d)
retarget2d_test(test_cli cli/match_command_test.cpp cli/joints_command_test.cpp cli/mesh_command_test.cpp cli/skeleton_command_test.cpp
  cli/run_command_test.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE RETARGET2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli retarget2d)

# The viewer: its session, overlay, panels and console headless, the program under Xvfb.
retarget2d_test(test_viewer viewer/session_test.cpp viewer/panels_test.cpp viewer/console_test.cpp
  viewer/viewer_test.cpp)
target_link_libraries(test_viewer PRIVATE retarget2d_viewer_ui retarget2d_viewer_console)
target_compile_definitions(test_viewer PRIVATE RETARGET2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RETARGET2D_VIEWER="$<TARGET_FILE:retarget2d-viewer>")
add_dependencies(test_viewer retarget2d-viewer)

# The Python module, and every example script, on Debian's interpreter.
set(RETARGET2D_PYTHON_ENV "PYTHONPATH=$<TARGET_FILE_DIR:retarget2d_python>" "RETARGET2D_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME Python.Module COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py)
set_tests_properties(Python.Module PROPERTIES ENVIRONMENT "${RETARGET2D_PYTHON_ENV}")
add_test(NAME Python.Examples COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_examples.py)
set_tests_properties(Python.Examples PROPERTIES ENVIRONMENT "${RETARGET2D_PYTHON_ENV}")

add_subdirectory(bench)
