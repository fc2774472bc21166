// Debian's ImGui OpenGL3 backend compiled against glad. The prebuilt backend in libimgui.a carries its own
// loader that dlopens libGL and cannot see an OSMesa context (platform.md §5); defining this object makes
// the linker take ours instead.
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include <glad/gl.h>

#include "imgui_impl_opengl3.cpp"  // NOLINT(bugprone-suspicious-include): copied into the build tree by CMake
