add_library(retarget2d_core
  src/image/read_image.cpp
  src/image/foreground_mask.cpp
  src/mesh/outline.cpp
  src/mesh/triangulate_outline.cpp
  src/mesh/mesh.cpp
  src/mesh/face_locator.cpp
  src/mesh/mesh_quality.cpp
  src/mesh/mesh_from_image.cpp
  src/mesh/cotan_laplacian.cpp
  src/mesh/mesh_mask.cpp
  src/mesh/untangle.cpp
  src/io/atomic_file.cpp
  src/io/mesh_io.cpp
  src/io/image_io.cpp
  src/io/video_io.cpp
  src/io/run_export.cpp
  src/io/text_file.cpp
  src/io/skeleton_json.cpp
  src/io/sequence_io.cpp
  src/io/joints_json.cpp
  src/io/match_json.cpp
  src/render/checkerboard.cpp
  src/render/mesh_overlay.cpp
  src/render/skeleton_overlay.cpp
  src/render/render_textured.cpp
  src/skeleton/skeleton.cpp
  src/skeleton/curve_evolution.cpp
  src/skeleton/medial_axis.cpp
  src/skeleton/node_labels.cpp
  src/skeleton/skeleton_from_mask.cpp
  src/skeleton/skeleton_from_file.cpp
  src/synth/anatomy.cpp
  src/synth/animals.cpp
  src/synth/gait.cpp
  src/synth/character.cpp
  src/synth/skinning.cpp
  src/synth/motion.cpp
  src/synth/sheets.cpp
  src/render/contact_sheet.cpp
  src/render/parts_overlay.cpp
  src/render/match_overlay.cpp
  src/motion/deformation_gradients.cpp
  src/motion/motion_distance.cpp
  src/motion/rigid_parts.cpp
  src/motion/hinged_parts.cpp
  src/motion/node_bends.cpp
  src/motion/bending_connections.cpp
  src/motion/part_motions.cpp
  src/motion/part_borders.cpp
  src/motion/corrected_skeleton.cpp
  src/motion/skeleton_tracks.cpp
  src/motion/motion_joints.cpp
  src/matching/skeleton_graph.cpp
  src/matching/body_plan.cpp
  src/matching/match_skeletons.cpp
  src/matching/paper_matcher.cpp
  src/transfer/deformation_solver.cpp
  src/transfer/bone_changes.cpp
  src/transfer/triangle_bones.cpp
  src/transfer/retargeter.cpp
  src/transfer/leg_slits.cpp
  src/transfer/reference_joints.cpp
  src/transfer/target_from_image.cpp
  src/transfer/character_retargeter.cpp
)
add_library(retarget2d::core ALIAS retarget2d_core)
target_include_directories(retarget2d_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(retarget2d_core
  PUBLIC Eigen3::Eigen ${OpenCV_LIBS} OpenMeshCore
  PRIVATE PkgConfig::GIF PNG::PNG nlohmann_json::nlohmann_json retarget2d_warnings)
target_include_directories(retarget2d_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# M_PI and friends; OpenMesh's own headers expect them too.
target_compile_definitions(retarget2d_core PUBLIC _USE_MATH_DEFINES)
# CGAL only where the mesher lives: it is the slowest header set to compile.
set_source_files_properties(src/mesh/triangulate_outline.cpp PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
target_link_libraries(retarget2d_core PRIVATE CGAL::CGAL)
# CHOLMOD (SuiteSparse) for the cached deformation solve; Debian's SuiteSparse ships no CMake config.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(retarget2d_core SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(retarget2d_core PUBLIC ${CHOLMOD_LIBRARY})

add_executable(retarget2d cli/main.cpp cli/mesh_command.cpp cli/skeleton_command.cpp cli/draw_command.cpp
  cli/joints_command.cpp cli/match_command.cpp cli/run_command.cpp)
target_link_libraries(retarget2d PRIVATE retarget2d::core CLI11::CLI11 nlohmann_json::nlohmann_json retarget2d_warnings)

# The Python module links the core into a shared object.
set_target_properties(retarget2d_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_subdirectory(python)
