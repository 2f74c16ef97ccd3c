# libFuzzer targets: one per reader (fuzz_reader.cpp), glTF (fuzz_gltf.cpp),
# workspaces (fuzz_workspace.cpp) and composite files (fuzz_composite.cpp),
# built only with clang (-DVOXFLOW_BUILD_FUZZ=ON in a build folder
# configured with CXX=clang++; scripts/run-fuzz.sh does that). They share one
# static library of the engine's non-GL sources and the readers, compiled
# with -fsanitize=fuzzer-no-link,address,undefined, rather than the whole
# framework with its GL, which keeps the CI cost small. ctest label `fuzz`:
# each target runs for a few seconds on a copy of its seed corpus
# (fuzz/corpus/<name>/).
find_package(GDCM REQUIRED)
set(VOXFLOW_FUZZ_SECONDS 4 CACHE STRING "seconds each fuzz target runs under ctest")
# The engine (voxflow::core's sources: workspaces, composites, properties,
# bounded file reading, the data types) and the medical_io module's readers,
# instrumented once for every target.
file(GLOB_RECURSE VOXFLOW_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/framework/voxflow/*.cpp)
list(FILTER VOXFLOW_FUZZ_CORE_SOURCES EXCLUDE REGEX "/voxflow/gl/")
file(GLOB_RECURSE VOXFLOW_FUZZ_MODULE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/processors/medical_io/*.cpp)
list(FILTER VOXFLOW_FUZZ_MODULE_SOURCES EXCLUDE REGEX "/tests/|/module\\.cpp$")
add_library(voxflow_fuzz_readers STATIC ${VOXFLOW_FUZZ_CORE_SOURCES} ${VOXFLOW_FUZZ_MODULE_SOURCES}
            ${PROJECT_SOURCE_DIR}/processors/geometry/mesh_source/gltf_reader.cpp)
target_include_directories(voxflow_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/framework ${PROJECT_SOURCE_DIR}/ports
                           ${PROJECT_SOURCE_DIR}/processors ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(voxflow_fuzz_readers PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_compile_definitions(voxflow_fuzz_readers PRIVATE VOXFLOW_SDK_VERSION="${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
target_compile_options(voxflow_fuzz_readers PUBLIC -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(voxflow_fuzz_readers PUBLIC nlohmann_json::nlohmann_json glm::glm ZLIB::ZLIB PNG::PNG
                      Threads::Threads ${CMAKE_DL_LIBS} gdcmMSFF ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} ${TINYGLTF_LIBRARY})

# name:extension:source (- for none). The readers are chosen by the file name the input is
# written under; glTF, workspaces and composites have targets of their own.
set(VOXFLOW_FUZZ_TARGETS "nifti:.nii:fuzz_reader" "niftigz:.nii.gz:fuzz_reader" "dicom:.dcm:fuzz_reader"
    "metaimage:.mha:fuzz_reader" "nrrd:.nrrd:fuzz_reader" "voreen:.dat:fuzz_reader" "raw:.json:fuzz_reader"
    "gltf:-:fuzz_gltf" "workspace:-:fuzz_workspace" "composite:-:fuzz_composite")
add_custom_target(fuzz_targets)  # all of them: scripts/run-fuzz.sh builds this
foreach(entry IN LISTS VOXFLOW_FUZZ_TARGETS)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 ext)
  list(GET parts 2 source)
  add_executable(fuzz_${name} ${source}.cpp)
  if(NOT ext STREQUAL "-")
    target_compile_definitions(fuzz_${name} PRIVATE VOXFLOW_FUZZ_EXTENSION="${ext}")
  endif()
  target_link_libraries(fuzz_${name} PRIVATE voxflow_fuzz_readers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(fuzz_targets fuzz_${name})
  add_test(NAME fuzz.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:fuzz_${name}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${name} ${VOXFLOW_FUZZ_SECONDS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
