# The standard modules (standard_modules.h), one folder each, built into one
# shared library, libvoxflow-processors. Each module is an object library
# of its own so that what it needs is written here beside it: GDCM and
# nifticlib for medical_io, tinygltf for geometry; the engine (voxflow::core)
# links none of them. A module's tests live in its folder (tests/unit,
# tests/gl) and are built by tests/CMakeLists.txt.
add_library(voxflow_processors SHARED standard_modules.cpp)
add_library(voxflow::processors ALIAS voxflow_processors)
set_target_properties(voxflow_processors PROPERTIES OUTPUT_NAME voxflow-processors EXPORT_NAME processors
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(voxflow_processors PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/voxflow/processors>)
target_link_libraries(voxflow_processors PUBLIC voxflow::core voxflow::gl)

# voxflow_standard_module(NAME [LINK libs...] [INCLUDE dirs...])
function(voxflow_standard_module name)
  cmake_parse_arguments(ARG "" "" "LINK;INCLUDE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/${name}/tests/")
  add_library(voxflow_module_${name} OBJECT ${sources})
  set_target_properties(voxflow_module_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(voxflow_module_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(voxflow_module_${name} SYSTEM PRIVATE ${ARG_INCLUDE})
  target_link_libraries(voxflow_module_${name} PRIVATE voxflow::core voxflow::gl)
  target_link_libraries(voxflow_processors PRIVATE voxflow_module_${name} ${ARG_LINK})
endfunction()

# Readers: DICOM through GDCM, NIfTI through nifticlib. Debian 12's NIfTI
# CMake config points at a missing file, so it is found by hand.
find_package(GDCM REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)

voxflow_standard_module(base)
voxflow_standard_module(phantoms)
voxflow_standard_module(volume)
voxflow_standard_module(perception)
voxflow_standard_module(geometry LINK ${TINYGLTF_LIBRARY} INCLUDE ${TINYGLTF_INCLUDE_DIR})
# Label maps; uses the geometry module's surface nets (same library).
voxflow_standard_module(labels)
voxflow_standard_module(medical_io LINK gdcmMSFF ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} ZLIB::ZLIB
                        INCLUDE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})

# The modules' shaders, embedded under their paths below processors/
# ("volume/raycaster/raycaster.frag").
file(GLOB_RECURSE VOXFLOW_PROCESSOR_SHADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
voxflow_embed_shaders(TARGET voxflow_processors FUNCTION standardProcessorShaders
                      BASE ${CMAKE_CURRENT_SOURCE_DIR} FILES ${VOXFLOW_PROCESSOR_SHADERS})

# Sort-last compositing over MPI (processors/distributed/): optional, built
# where Open MPI is found (libopenmpi-dev), so the rest builds without it.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_subdirectory(distributed)
else()
  message(STATUS "MPI not found: no processors/distributed (mpirun compositing)")
endif()
