# The OpenGL viewer (GLFW, Dear ImGui, GLM) comes with its own issue. Nothing in core/ links it.
