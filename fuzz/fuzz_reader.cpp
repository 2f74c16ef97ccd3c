// One libFuzzer target per reader, chosen at compile time by
// VOXFLOW_FUZZ_EXTENSION (the file name the input is written under):
// the registry picks the reader as it would for a user's file, and both the
// header-only description and the full read run on every input.
#include <cstdint>
#include <exception>

#include "fuzz_input_file.h"
#include "medical_io/medical_readers.h"
#include "voxflow/io/volume_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const voxflow::VolumeReaderRegistry readers = voxflow::medicalVolumeReaders();
  const auto path = voxflow::fuzz::writeInput(data, size, "input" VOXFLOW_FUZZ_EXTENSION);
  try {
    voxflow::describeVolumeFile(readers, path, {}, false);
  } catch (const std::exception&) {
  }
  try {
    voxflow::loadVolumeFile(readers, path);
  } catch (const std::exception&) {
  }
  return 0;
}
