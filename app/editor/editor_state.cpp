#include "editor_state.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "voxflow/atomic_file.h"

namespace voxflow::editor {
namespace {

std::filesystem::path stateFolder() {
  if (const char* dir = std::getenv("VOXFLOW_EDITOR_STATE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "voxflow-editor";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".local" / "state" / "voxflow-editor";
  return std::filesystem::temp_directory_path() / "voxflow-editor";
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool processAlive(long pid) {
  if (pid <= 0) return false;
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

EditorState::EditorState() : folder_(stateFolder()) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  const auto parsed = nlohmann::json::parse(readFile(folder_ / "recent.json"), nullptr, false);
  if (parsed.is_array())
    for (const auto& e : parsed)
      if (e.is_string()) recent_.emplace_back(e.get<std::string>());
}

void EditorState::saveRecent() const {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& f : recent_) j.push_back(f.string());
  try {
    writeFileAtomically(folder_ / "recent.json", j.dump(2) + "\n");
  } catch (const std::exception&) {
    // Not being able to remember recent files is not worth an error.
  }
}

void EditorState::addRecent(const std::filesystem::path& file) {
  const auto abs = std::filesystem::absolute(file).lexically_normal();
  std::erase(recent_, abs);
  recent_.insert(recent_.begin(), abs);
  if (recent_.size() > 10) recent_.resize(10);
  saveRecent();
}

std::filesystem::path EditorState::ownAutosave() const {
  return folder_ / ("autosave-" + std::to_string(getpid()) + ".json");
}

std::optional<std::string> EditorState::autosave(const std::string& text, const std::filesystem::path& origin) {
  try {
    writeFileAtomically(ownAutosave(), text);
    auto originFile = ownAutosave();
    originFile.replace_extension(".origin");
    writeFileAtomically(originFile, origin.string());
  } catch (const std::exception& e) {
    return e.what();
  }
  return std::nullopt;
}

void EditorState::removeAutosave() {
  std::error_code ec;
  std::filesystem::remove(ownAutosave(), ec);
  auto originFile = ownAutosave();
  originFile.replace_extension(".origin");
  std::filesystem::remove(originFile, ec);
}

std::vector<EditorState::Orphan> EditorState::orphanedAutosaves() const {
  std::vector<Orphan> out;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(folder_, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with("autosave-") || it->path().extension() != ".json") continue;
    const long pid = std::strtol(name.c_str() + 9, nullptr, 10);
    if (pid == getpid() || processAlive(pid)) continue;
    Orphan o;
    o.file = it->path();
    auto originFile = it->path();
    originFile.replace_extension(".origin");
    o.origin = readFile(originFile);
    o.text = readFile(it->path());
    out.push_back(std::move(o));
  }
  return out;
}

void EditorState::discard(const Orphan& orphan) {
  std::error_code ec;
  std::filesystem::remove(orphan.file, ec);
  auto originFile = orphan.file;
  originFile.replace_extension(".origin");
  std::filesystem::remove(originFile, ec);
}

}  // namespace voxflow::editor
