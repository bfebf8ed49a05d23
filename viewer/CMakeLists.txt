# The OpenGL viewer (GLFW, Dear ImGui, GLM). It links core; core links nothing here.
find_package(OpenGL REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The state, its session and what a frame draws, in screen pixels (no GL, no ImGui): the tests drive it
# headless.
add_library(retarget2d_viewer_state STATIC session.cpp scene.cpp)
target_include_directories(retarget2d_viewer_state PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(retarget2d_viewer_state PUBLIC retarget2d::core glm::glm PRIVATE retarget2d_warnings)

# The panels (ImGui, no backend): the tests feed them input without a window.
add_library(retarget2d_viewer_ui STATIC panels.cpp)
target_link_libraries(retarget2d_viewer_ui PUBLIC retarget2d_viewer_state PkgConfig::IMGUI PRIVATE retarget2d_warnings)

# The Python console (an embedded interpreter, which imports the retarget2d module from the build).
add_library(retarget2d_viewer_console STATIC console.cpp)
target_link_libraries(retarget2d_viewer_console PUBLIC retarget2d_viewer_state PRIVATE pybind11::embed
  retarget2d_warnings)
target_compile_definitions(retarget2d_viewer_console PUBLIC
  RETARGET2D_PYTHON_DIR="$<TARGET_FILE_DIR:retarget2d_python>")

add_executable(retarget2d-viewer main.cpp renderer.cpp)
target_link_libraries(retarget2d-viewer PRIVATE retarget2d_viewer_ui retarget2d_viewer_console glfw OpenGL::GL
  CLI11::CLI11 retarget2d_warnings)
add_dependencies(retarget2d-viewer retarget2d_python)
# The shaders are read from the source tree at run time: editing one needs no rebuild.
target_compile_definitions(retarget2d-viewer PRIVATE RETARGET2D_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
