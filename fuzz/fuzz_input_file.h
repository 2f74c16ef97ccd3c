#pragma once
// libFuzzer hands bytes; the readers read files. Each input is written to
// one temporary file (per process) whose name carries the extension the
// reader expects, then read through the reader. Errors the readers throw
// (std::runtime_error and friends) are the expected outcome for most
// inputs; anything else (a crash, a sanitizer report, a leak, a hang,
// unbounded memory) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace voxflow::fuzz {

inline std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("voxflow-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // What a header claims is bounded, so valid-looking huge headers are
    // refused rather than filling the machine.
    setenv("VOXFLOW_MAX_ALLOCATION", "64M", 0);
    return d;
  }();
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace voxflow::fuzz
