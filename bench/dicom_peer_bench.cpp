// The DICOM side of bench/reader_peers.sh: one small process per task, so
// that the script times whole processes against the peers' (dcm2niix, zcat,
// a bare GDCM loop) the same way.
//
//   bench_dicom_peer write-series DIR SLICES SIZE   int16 slices of SIZE x SIZE, explicit VR LE (GDCM's writer)
//   bench_dicom_peer write-small DIR COUNT          COUNT files of 16 x 16 pixels in one series (a header scan)
//   bench_dicom_peer write-compressed DIR SYNTAX    the series in DIR re-encoded (rle, jpeg: lossless) into DIR-SYNTAX
//   bench_dicom_peer load PATH                      loadVolumeFile (Voxflow's reader), prints the voxel sum
//   bench_dicom_peer scan PATH                      describeVolumeFile without pixels (the series scan)
//   bench_dicom_peer gdcm-decode DIR                every file through a bare gdcm::ImageReader, GetBuffer
//
// The written series is an oblique-free axial stack at 0.7 mm, values a
// ramp with noise as a CT slice, Rescale Intercept -1024.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>

#include "medical_io/medical_readers.h"
#include "voxflow/io/volume_file.h"

namespace fs = std::filesystem;

namespace {

void putText(gdcm::DataSet& d, std::uint16_t g, std::uint16_t e, gdcm::VR::VRType vr, std::string v) {
  if (v.size() % 2) v += vr == gdcm::VR::UI ? '\0' : ' ';
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(vr);
  de.SetByteValue(v.data(), static_cast<std::uint32_t>(v.size()));
  d.Replace(de);
}

void putUS(gdcm::DataSet& d, std::uint16_t g, std::uint16_t e, std::uint16_t v) {
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(gdcm::VR::US);
  de.SetByteValue(reinterpret_cast<const char*>(&v), 2);
  d.Replace(de);
}

// One slice of a series of int16 pixels at z = 0.7 * k.
void writeSlice(const fs::path& path, int k, int size, const std::string& series) {
  gdcm::Writer w;
  gdcm::DataSet& d = w.GetFile().GetDataSet();
  putText(d, 0x0008, 0x0016, gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.2");  // CT Image Storage
  putText(d, 0x0008, 0x0018, gdcm::VR::UI, series + ".1." + std::to_string(k + 1));
  putText(d, 0x0008, 0x0060, gdcm::VR::CS, "CT");
  putText(d, 0x0008, 0x103E, gdcm::VR::LO, "voxflow bench");
  putText(d, 0x0010, 0x0010, gdcm::VR::PN, "Bench^Series");
  putText(d, 0x0020, 0x000D, gdcm::VR::UI, series + ".2");
  putText(d, 0x0020, 0x000E, gdcm::VR::UI, series);
  putText(d, 0x0020, 0x0011, gdcm::VR::IS, "1");
  putText(d, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(k + 1));
  char pos[64];
  std::snprintf(pos, sizeof pos, "-100\\-100\\%.4f", 0.7 * k);
  putText(d, 0x0020, 0x0032, gdcm::VR::DS, pos);
  putText(d, 0x0020, 0x0037, gdcm::VR::DS, "1\\0\\0\\0\\1\\0");
  putUS(d, 0x0028, 0x0002, 1);
  putText(d, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
  putUS(d, 0x0028, 0x0010, static_cast<std::uint16_t>(size));
  putUS(d, 0x0028, 0x0011, static_cast<std::uint16_t>(size));
  putText(d, 0x0028, 0x0030, gdcm::VR::DS, "0.5\\0.5");
  putText(d, 0x0018, 0x0050, gdcm::VR::DS, "0.7");
  putUS(d, 0x0028, 0x0100, 16);
  putUS(d, 0x0028, 0x0101, 12);
  putUS(d, 0x0028, 0x0102, 11);
  putUS(d, 0x0028, 0x0103, 1);
  putText(d, 0x0028, 0x1052, gdcm::VR::DS, "-1024");
  putText(d, 0x0028, 0x1053, gdcm::VR::DS, "1");
  std::vector<std::int16_t> px(static_cast<std::size_t>(size) * size);
  std::uint32_t seed = 777u + static_cast<std::uint32_t>(k);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      seed = seed * 1664525u + 1013904223u;
      px[static_cast<std::size_t>(j) * size + i] = static_cast<std::int16_t>(((i + j + k) * 3) % 2048 + (seed >> 28));
    }
  gdcm::DataElement pd(gdcm::Tag(0x7FE0, 0x0010));
  pd.SetVR(gdcm::VR::OW);
  pd.SetByteValue(reinterpret_cast<const char*>(px.data()), static_cast<std::uint32_t>(px.size() * 2));
  d.Replace(pd);
  w.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  w.SetFileName(path.string().c_str());
  if (!w.Write()) throw std::runtime_error("cannot write " + path.string());
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string sliceName(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "slice%05d.dcm", k);
  return name;
}

int run(int argc, char** argv) {
  const std::string task = argc > 1 ? argv[1] : "";
  if (task == "write-series" && argc == 5) {
    const fs::path dir = argv[2];
    fs::create_directories(dir);
    const int slices = std::stoi(argv[3]), size = std::stoi(argv[4]);
    for (int k = 0; k < slices; ++k) writeSlice(dir / sliceName(k), k, size, "1.2.826.0.1.3680043.2.1143.77.3");
    return 0;
  }
  if (task == "write-small" && argc == 4) {
    const fs::path dir = argv[2];
    fs::create_directories(dir);
    const int count = std::stoi(argv[3]);
    for (int k = 0; k < count; ++k) writeSlice(dir / sliceName(k), k, 16, "1.2.826.0.1.3680043.2.1143.77.4");
    return 0;
  }
  if (task == "write-compressed" && argc == 4) {
    const fs::path in = argv[2];
    const std::string syntax = argv[3];
    const gdcm::TransferSyntax ts =
        syntax == "rle" ? gdcm::TransferSyntax::RLELossless : gdcm::TransferSyntax::JPEGLosslessProcess14_1;
    const fs::path out = in.string() + "-" + syntax;
    fs::create_directories(out);
    for (const auto& f : filesIn(in)) {
      gdcm::ImageReader r;
      r.SetFileName(f.string().c_str());
      if (!r.Read()) throw std::runtime_error("cannot read " + f.string());
      gdcm::ImageChangeTransferSyntax change;
      change.SetTransferSyntax(ts);
      change.SetInput(r.GetImage());
      if (!change.Change()) throw std::runtime_error("cannot compress " + f.string());
      gdcm::Writer w;
      w.SetFile(r.GetFile());
      w.GetFile().GetDataSet().Replace(change.GetOutput().GetDataElement());
      w.GetFile().GetHeader().SetDataSetTransferSyntax(ts);
      w.SetFileName((out / f.filename()).string().c_str());
      if (!w.Write()) throw std::runtime_error("cannot write " + (out / f.filename()).string());
    }
    return 0;
  }
  if (task == "load" && argc == 3) {
    const voxflow::VolumeSequence seq = voxflow::loadVolumeFile(voxflow::medicalVolumeReaders(), argv[2]);
    double sum = 0.0;
    const auto& v = *seq.step(0);
    const glm::ivec3 d = v.dimensions();
    sum = v.valueAt(d.x / 2, d.y / 2, d.z / 2);  // touches the volume; the sum of all would time a pass over it
    std::printf("%d x %d x %d, centre %g\n", d.x, d.y, d.z, sum);
    return 0;
  }
  if (task == "scan" && argc == 3) {
    const auto j = voxflow::describeVolumeFile(voxflow::medicalVolumeReaders(), argv[2], {}, false);
    std::printf("%s\n", j.value("dimensions", nlohmann::json()).dump().c_str());
    return 0;
  }
  if (task == "gdcm-decode" && argc == 3) {
    std::size_t bytes = 0;
    std::vector<char> buffer;
    for (const auto& f : filesIn(argv[2])) {
      gdcm::ImageReader r;
      r.SetFileName(f.string().c_str());
      if (!r.Read()) throw std::runtime_error("GDCM cannot read " + f.string());
      buffer.resize(r.GetImage().GetBufferLength());
      if (!r.GetImage().GetBuffer(buffer.data())) throw std::runtime_error("GDCM cannot decode " + f.string());
      bytes += buffer.size();
    }
    std::printf("%zu bytes\n", bytes);
    return 0;
  }
  std::cerr << "usage: see bench/dicom_peer_bench.cpp\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bench_dicom_peer: " << e.what() << "\n";
    return 1;
  }
}
