// The readers' own cost, in one process (issue 11: "loading an uncompressed
// volume costs at most 2x `cat FILE > /dev/null`, peak memory within 1.5x
// the decoded data"): for each file, the best of N plain reads of its bytes
// (what `cat` does: read() into a 128 KiB buffer, discarded) against the
// best of N loadVolumeFile() calls, page cache warm for both; the floor of
// any reader (fresh memory for the bytes and one read() into it); and the
// peak memory the load added (VmHWM after clearing it, minus VmRSS before).
// bench/reader_load.sh times the whole `voxflow info` process instead, whose
// start (about 60 ms) dominates small files.
//
// It writes its own uncompressed test files (NIfTI-1, MetaImage, Voreen
// .dat, voxflow-raw; int16, N^3, default 256) into a temporary folder, and
// takes further files or folders on the command line (the data-cache ones).
//   bench_reader_load [--size N] [--rounds R] [FILE_OR_FOLDER...]
#include <fcntl.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nifti/nifti1.h>

#include "medical_io/medical_readers.h"
#include "voxflow/io/volume_file.h"
#include "voxflow/io/voxel_buffer.h"

namespace fs = std::filesystem;
using namespace voxflow;

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<fs::path> filesOf(const fs::path& p) {
  std::vector<fs::path> out;
  if (fs::is_directory(p)) {
    for (const auto& e : fs::directory_iterator(p))
      if (e.is_regular_file()) out.push_back(e.path());
  } else {
    out.push_back(p);
  }
  return out;
}

// What `cat` does with the bytes: read them, 128 KiB at a time, and drop them.
std::size_t catBytes(const std::vector<fs::path>& files) {
  static std::vector<char> buffer(128 * 1024);
  std::size_t total = 0;
  for (const auto& f : files) {
    const int fd = ::open(f.c_str(), O_RDONLY);
    if (fd < 0) throw std::runtime_error("cannot open " + f.string());
    ssize_t n;
    while ((n = ::read(fd, buffer.data(), buffer.size())) > 0) total += static_cast<std::size_t>(n);
    ::close(fd);
  }
  return total;
}

long statusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::strlen(key)));
  return -1;
}

void resetPeak() { std::ofstream("/proc/self/clear_refs") << "5"; }  // VmHWM := VmRSS (Linux >= 4.0)

void writeFile(const fs::path& p, const void* data, std::size_t n, const std::string& prefix = {}) {
  std::ofstream out(p, std::ios::binary);
  out.write(prefix.data(), static_cast<std::streamsize>(prefix.size()));
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

struct Input {
  fs::path path;                // what is loaded
  std::vector<fs::path> bytes;  // the files whose bytes it reads (a header's data file too)
};

// N^3 int16 voxels (a ramp with noise, as a CT) in four formats.
std::vector<Input> writeTestFiles(const fs::path& dir, int n) {
  const std::size_t count = static_cast<std::size_t>(n) * n * n;
  std::vector<std::int16_t> v(count);
  std::uint32_t seed = 12345;
  for (std::size_t i = 0; i < count; ++i) {
    seed = seed * 1664525u + 1013904223u;
    v[i] = static_cast<std::int16_t>((i % 4096) - 1024 + static_cast<int>(seed >> 28));
  }
  const std::size_t bytes = count * sizeof(std::int16_t);
  const std::string side = std::to_string(n);

  nifti_1_header h{};
  h.sizeof_hdr = 348;
  h.dim[0] = 3;
  h.dim[1] = h.dim[2] = h.dim[3] = static_cast<short>(n);
  for (int i = 4; i < 8; ++i) h.dim[i] = 1;
  h.datatype = DT_INT16;
  h.bitpix = 16;
  h.pixdim[0] = 1.0f;
  h.pixdim[1] = h.pixdim[2] = h.pixdim[3] = 0.8f;
  h.vox_offset = 352.0f;
  h.scl_slope = 1.0f;
  h.xyzt_units = NIFTI_UNITS_MM;
  h.sform_code = 1;
  h.srow_x[0] = h.srow_y[1] = h.srow_z[2] = 0.8f;
  std::memcpy(h.magic, "n+1", 4);
  std::string header(reinterpret_cast<const char*>(&h), sizeof h);
  header.append(4, '\0');  // the extension flag: none
  writeFile(dir / "volume.nii", v.data(), bytes, header);

  writeFile(dir / "volume.raw", v.data(), bytes);
  std::ofstream(dir / "volume.mhd") << "ObjectType = Image\nNDims = 3\nDimSize = " << side << " " << side << " "
                                    << side << "\nElementSpacing = 0.8 0.8 0.8\nElementType = MET_SHORT\n"
                                    << "ElementByteOrderMSB = False\nElementDataFile = volume.raw\n";
  std::ofstream(dir / "volume.dat") << "ObjectFileName: volume.raw\nResolution: " << side << " " << side << " " << side
                                    << "\nSliceThickness: 0.8 0.8 0.8\nFormat: SHORT\n";
  std::ofstream(dir / "volume.json") << R"({"format": "voxflow-raw", "file": "volume.raw", "dimensions": [)" << side
                                     << ", " << side << ", " << side
                                     << R"(], "voxel_type": "int16", "spacing": [0.8, 0.8, 0.8]})";
  const fs::path raw = dir / "volume.raw";
  return {{dir / "volume.nii", {dir / "volume.nii"}},
          {dir / "volume.mhd", {dir / "volume.mhd", raw}},
          {dir / "volume.dat", {dir / "volume.dat", raw}},
          {dir / "volume.json", {dir / "volume.json", raw}}};
}

}  // namespace

int main(int argc, char** argv) {
  const VolumeReaderRegistry readers = medicalVolumeReaders();  // what the application's medical_io module adds
  int size = 256, rounds = 5;
  std::vector<Input> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size" && i + 1 < argc) size = std::stoi(argv[++i]);
    else if (a == "--rounds" && i + 1 < argc) rounds = std::stoi(argv[++i]);
    else if (a == "--help") {
      std::cout << "bench_reader_load [--size N] [--rounds R] [FILE_OR_FOLDER...]\n";
      return 0;
    } else inputs.push_back({a, filesOf(a)});
  }
  const fs::path dir = fs::temp_directory_path() / ("voxflow-reader-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto written = writeTestFiles(dir, size);
  inputs.insert(inputs.begin(), written.begin(), written.end());

  std::ifstream loadavg("/proc/loadavg");
  std::string l1, l5, l15;
  loadavg >> l1 >> l5 >> l15;
  std::printf("load average: %s %s %s; best of %d rounds, page cache warm\n", l1.c_str(), l5.c_str(), l15.c_str(),
              rounds);
  std::printf("%-12s %8s %8s %10s %8s %7s %7s %9s %8s %7s\n", "input", "file MB", "read ms", "floor ms", "load ms",
              "ratio", "/floor", "decoded", "peak +MB", "peak/d");
  int status = 0;
  for (const auto& input : inputs) {
    try {
      const double fileMb = static_cast<double>(catBytes(input.bytes)) / 1e6;  // also warms the page cache
      double catMs = 1e30, floorMs = 1e30, loadMs = 1e30;
      for (int r = 0; r < rounds; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        catBytes(input.bytes);
        catMs = std::min(catMs, msSince(t0));
      }
      // The floor of any reader: fresh memory for the bytes, and read() into it.
      for (int r = 0; r < rounds; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        std::size_t total = 0;
        for (const auto& f : input.bytes) total += fs::file_size(f);
        std::vector<std::byte> buffer = io::voxelBuffer(total);
        std::size_t at = 0;
        for (const auto& f : input.bytes) {
          const int fd = ::open(f.c_str(), O_RDONLY);
          ssize_t n;
          while (fd >= 0 && at < total && (n = ::read(fd, buffer.data() + at, total - at)) > 0) at += n;
          if (fd >= 0) ::close(fd);
        }
        floorMs = std::min(floorMs, msSince(t0));
      }
      // The first load measures the peak; every load is timed.
      malloc_trim(0);  // what earlier loads freed goes back, or RSS before would hide the peak
      const long rssBefore = statusKb("VmRSS:");
      resetPeak();
      double decodedMb = 0.0;
      long peakKb = 0;
      for (int r = 0; r < rounds + 1; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const VolumeSequence seq = loadVolumeFile(readers, input.path);
        const double ms = msSince(t0);
        if (r == 0) {
          peakKb = statusKb("VmHWM:") - rssBefore;
          for (std::size_t s = 0; s < seq.size(); ++s) decodedMb += static_cast<double>(seq.step(s)->bytes().size()) / 1e6;
        }
        loadMs = std::min(loadMs, ms);
      }
      const double peakMb = static_cast<double>(peakKb) * 1024.0 / 1e6;
      const std::string name = fs::is_directory(input.path) ? input.path.filename().string() + "/" : input.path.filename().string();
      std::printf("%-12s %8.1f %8.1f %10.1f %8.1f %6.1fx %6.2fx %9.1f %8.1f %6.2fx\n", name.substr(0, 12).c_str(),
                  fileMb, catMs, floorMs, loadMs, loadMs / catMs, loadMs / floorMs, decodedMb, peakMb, peakMb / decodedMb);
    } catch (const std::exception& e) {
      std::printf("%-12s failed: %s\n", input.path.filename().string().c_str(), e.what());
      status = 1;
    }
  }
  fs::remove_all(dir);
  return status;
}
