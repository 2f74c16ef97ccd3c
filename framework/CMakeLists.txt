# The core library: graph, evaluator, properties, workspace I/O, registry,
# plugin loading, data types, readers, phantoms and the GL layer. It is a
# shared library so that plugins and the executables share one copy of it.
file(GLOB_RECURSE VOXFLOW_FRAMEWORK_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/*.cpp)
add_library(voxflow_framework SHARED ${VOXFLOW_FRAMEWORK_SOURCES})
add_library(voxflow::framework ALIAS voxflow_framework)
set_target_properties(voxflow_framework PROPERTIES OUTPUT_NAME voxflow-framework)
target_include_directories(voxflow_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(voxflow_framework PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(voxflow_framework
  PUBLIC nlohmann_json::nlohmann_json glm::glm OpenGL::OpenGL OpenGL::EGL
  PRIVATE PNG::PNG ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS})

# Readers: DICOM through GDCM, NIfTI orientation maths through nifticlib.
# Debian 12's NIfTI CMake config points at a missing file, so it is found by hand.
find_package(GDCM REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
target_include_directories(voxflow_framework PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_link_libraries(voxflow_framework PRIVATE gdcmMSFF ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY})
