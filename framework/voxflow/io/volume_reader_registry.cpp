#include "voxflow/io/volume_reader_registry.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>

#include "voxflow/io/input_file.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void VolumeReaderRegistry::add(std::unique_ptr<VolumeReader> reader, std::string module) {
  readers_.push_back(std::move(reader));
  modules_.push_back(std::move(module));
}

const std::string& VolumeReaderRegistry::moduleOf(const VolumeReader& reader) const {
  static const std::string kNone;  // immutable, not state
  for (std::size_t i = 0; i < readers_.size(); ++i)
    if (readers_[i].get() == &reader) return modules_[i];
  return kNone;
}

void VolumeReaderRegistry::removeOrigin(std::string_view module) {
  for (std::size_t i = readers_.size(); i-- > 0;)
    if (modules_[i] == module) {
      readers_.erase(readers_.begin() + static_cast<std::ptrdiff_t>(i));
      modules_.erase(modules_.begin() + static_cast<std::ptrdiff_t>(i));
    }
}

const VolumeReader* VolumeReaderRegistry::readerForExtension(const std::filesystem::path& path) const {
  const std::string name = lower(path.filename().string());
  const VolumeReader* best = nullptr;
  std::size_t bestLength = 0;
  for (const auto& r : readers_) {
    for (const auto& ext : r->info().extensions) {
      if (ext.size() > bestLength && endsWith(name, ext)) {
        best = r.get();
        bestLength = ext.size();
      }
    }
  }
  return best;
}

const VolumeReader& VolumeReaderRegistry::readerFor(const std::filesystem::path& path) const {
  if (io::isFolder(path)) {
    for (const auto& r : readers_)
      if (r->info().readsFolders) return *r;
    throw std::runtime_error(path.string() + ": is a folder, and no reader scans folders");
  }
  InputFile file(path, "volume file");  // regular, or a message saying what it is
  if (const VolumeReader* r = readerForExtension(path)) return *r;
  unsigned char head[1024];
  std::istream& in = file.stream();
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::span<const unsigned char> got(head, static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  for (const auto& r : readers_)
    if (r->recognizes(got)) return *r;
  const std::string ext = path.has_extension() ? "'" + path.extension().string() + "'" : "(none)";
  throw std::runtime_error(path.string() + ": unknown volume file (extension " + ext +
                           ", and its content is no format Voxflow recognises); supported: " + supportedText());
}

std::string VolumeReaderRegistry::supportedText() const {
  std::string text;
  for (const auto& r : readers_) {
    std::string exts;
    for (const auto& e : r->info().extensions) exts += (exts.empty() ? "" : ", ") + e;
    if (r->info().readsFolders) exts += (exts.empty() ? "" : ", ") + std::string("a folder");
    text += (text.empty() ? "" : "; ") + exts + " (" + r->info().name + ")";
  }
  return text;
}

std::string VolumeReaderRegistry::extensionFilter() const {
  std::string text;
  for (const auto& r : readers_)
    for (const auto& e : r->info().extensions) text += (text.empty() ? "" : " ") + e;
  return text;
}

}  // namespace voxflow
