# voxflow-editor: the GLFW + Dear ImGui graph editor (docs/editor.md).
# Debian's libimgui-dev ships libimgui.a with the GLFW and OpenGL3 backends.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)

file(GLOB VOXFLOW_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The timeline's video export feeds ffmpeg the way voxflow animate does.
add_executable(voxflow-editor ${VOXFLOW_EDITOR_SOURCES} ${PROJECT_SOURCE_DIR}/app/voxflow/ffmpeg_pipe.cpp)
target_include_directories(voxflow-editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(voxflow-editor PRIVATE GLFW_INCLUDE_NONE)
target_link_libraries(voxflow-editor PRIVATE voxflow_app_common PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
