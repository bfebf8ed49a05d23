# The Python module `retarget2d` (pybind11): bindings only, no logic. Built into build/python/.
# NO_EXTRAS: no link-time optimisation (minutes of serial LTO on two cores for a thin layer of calls).
pybind11_add_module(retarget2d_python NO_EXTRAS module.cpp bind_io.cpp bind_transfer.cpp)
set_target_properties(retarget2d_python PROPERTIES OUTPUT_NAME retarget2d
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(retarget2d_python PRIVATE retarget2d::core retarget2d_warnings)
