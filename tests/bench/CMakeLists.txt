# Benchmarks print figures; they are built with the tests but not run by CTest (this machine is shared
# and noisy: speed goals live here, not in timed tests).
add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE retarget2d_test_support retarget2d_warnings)

add_executable(bench_skeleton bench_skeleton.cpp)
target_link_libraries(bench_skeleton PRIVATE retarget2d_test_support retarget2d_warnings)
target_compile_definitions(bench_skeleton PRIVATE RETARGET2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE retarget2d_test_support retarget2d_warnings)

# Not a benchmark: the matching accuracy table (README), scored as ../shared/tools/match_accuracy.py does.
add_executable(match_table match_table.cpp)
target_link_libraries(match_table PRIVATE retarget2d_test_support retarget2d_warnings)

add_executable(bench_transfer bench_transfer.cpp)
target_link_libraries(bench_transfer PRIVATE retarget2d_test_support retarget2d_warnings)
target_compile_definitions(bench_transfer PRIVATE RETARGET2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Not a benchmark: the transfer table (README), each pair against the target's own ground-truth motion.
add_executable(transfer_table transfer_table.cpp)
target_link_libraries(transfer_table PRIVATE retarget2d_test_support retarget2d_warnings)
