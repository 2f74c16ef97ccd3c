# Debian 12's NIFTI CMake config points at a library that does not exist
# (/usr/lib/libznz.so.3.0.0), so find the headers and libraries by hand.
find_path(NIFTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI_IO_LIBRARY niftiio REQUIRED)
find_library(NIFTI_ZNZ_LIBRARY znz REQUIRED)
add_library(voxflow_nifti INTERFACE)
target_include_directories(voxflow_nifti SYSTEM INTERFACE ${NIFTI_INCLUDE_DIR})
target_link_libraries(voxflow_nifti INTERFACE ${NIFTI_IO_LIBRARY} ${NIFTI_ZNZ_LIBRARY} ZLIB::ZLIB m)
add_library(voxflow::nifti ALIAS voxflow_nifti)
