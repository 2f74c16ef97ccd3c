# libFuzzer targets, one per reader (fuzz_reader.cpp), built only with
# clang (-DVOXFLOW_BUILD_FUZZ=ON in a build folder configured with
# CXX=clang++; scripts/run-fuzz.sh does that). Each compiles the reader
# sources it needs with -fsanitize=fuzzer,address,undefined rather than the
# whole framework, which keeps the CI cost small. ctest label `fuzz`: each
# target runs for a few seconds on a copy of its seed corpus (fuzz/corpus/).
find_package(GDCM REQUIRED)
set(VOXFLOW_FUZZ_SECONDS 4 CACHE STRING "seconds each fuzz target runs under ctest")
# The engine's bounded file reading and the medical_io module's readers.
file(GLOB VOXFLOW_FUZZ_READER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/framework/voxflow/io/*.cpp)
file(GLOB_RECURSE VOXFLOW_FUZZ_MODULE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/processors/medical_io/*.cpp)
list(FILTER VOXFLOW_FUZZ_MODULE_SOURCES EXCLUDE REGEX "/tests/|/module\\.cpp$")
list(APPEND VOXFLOW_FUZZ_READER_SOURCES ${VOXFLOW_FUZZ_MODULE_SOURCES})
# What the readers use from outside io/: the volume and its checks.
set(VOXFLOW_FUZZ_DATA_SOURCES
    ${PROJECT_SOURCE_DIR}/framework/voxflow/data/volume_checks.cpp
    ${PROJECT_SOURCE_DIR}/framework/voxflow/data/value_histogram.cpp
    ${PROJECT_SOURCE_DIR}/framework/voxflow/data/volume.cpp
    ${PROJECT_SOURCE_DIR}/framework/voxflow/data/volume_sequence.cpp
    ${PROJECT_SOURCE_DIR}/framework/voxflow/data/voxel_type.cpp)
add_library(voxflow_fuzz_readers STATIC ${VOXFLOW_FUZZ_READER_SOURCES} ${VOXFLOW_FUZZ_DATA_SOURCES})
target_include_directories(voxflow_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/framework ${PROJECT_SOURCE_DIR}/processors)
target_include_directories(voxflow_fuzz_readers PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_compile_options(voxflow_fuzz_readers PUBLIC -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(voxflow_fuzz_readers PUBLIC nlohmann_json::nlohmann_json glm::glm ZLIB::ZLIB gdcmMSFF
                      ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY})

foreach(entry "nifti:.nii" "niftigz:.nii.gz" "dicom:.dcm" "metaimage:.mha" "voreen:.dat" "raw:.json")
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 ext)
  add_executable(fuzz_${name} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE VOXFLOW_FUZZ_EXTENSION="${ext}")
  target_link_libraries(fuzz_${name} PRIVATE voxflow_fuzz_readers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_test(NAME fuzz.${name}
           COMMAND bash -c "rm -rf corpus-${name} && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}' corpus-${name} && \
                    UBSAN_OPTIONS=halt_on_error=1 '$<TARGET_FILE:fuzz_${name}>' -max_total_time=${VOXFLOW_FUZZ_SECONDS} \
                    -timeout=10 -rss_limit_mb=1024 -print_final_stats=1 corpus-${name}"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
