#include "editor_state.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "voxflow/io/atomic_file.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/io/regular_file.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::editor {
namespace {

std::filesystem::path stateFolder() {
  if (const char* dir = std::getenv("VOXFLOW_EDITOR_STATE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "voxflow-editor";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".local" / "state" / "voxflow-editor";
  return std::filesystem::temp_directory_path() / "voxflow-editor";
}

// Empty when it is missing, unreadable, not a regular file or too large
// (regular_file.h): a FIFO planted in the state folder must not hang the editor.
std::string readFile(const std::filesystem::path& file) {
  try {
    return readRegularFile(file, "editor state file");
  } catch (const FileReadError&) {
    return {};
  }
}

std::filesystem::path withExtension(std::filesystem::path file, const char* extension) {
  file.replace_extension(extension);
  return file;
}

// Takes the lock of an autosave without waiting: the descriptor that holds
// it, or -1 when its editor still runs (or the lock cannot be made).
int tryLock(const std::filesystem::path& lockFile) {
  const int fd = ::open(lockFile.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) return -1;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

EditorState::EditorState() : folder_(stateFolder()) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  id_ = std::to_string(::getpid()) + "-" +
        std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
  lock_ = tryLock(withExtension(ownAutosave(), ".lock"));
  const auto parsed = parseJsonOrDiscarded(readFile(folder_ / "recent.json"));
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

EditorState::~EditorState() {
  if (lock_ < 0) return;
  std::error_code ec;
  std::filesystem::remove(withExtension(ownAutosave(), ".lock"), ec);
  ::close(lock_);
}

std::filesystem::path EditorState::ownAutosave() const { return folder_ / ("autosave-" + id_ + ".json"); }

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
    if (it->path() == ownAutosave()) continue;
    const int fd = tryLock(withExtension(it->path(), ".lock"));
    if (fd < 0) continue;  // its editor runs (or another editor claimed it)
    Orphan o;
    o.file = it->path();
    o.claim = std::shared_ptr<const int>(new int(fd), [](const int* p) {
      ::close(*p);
      delete p;
    });
    o.origin = readFile(withExtension(it->path(), ".origin"));
    out.push_back(std::move(o));
  }
  return out;
}

std::string EditorState::readOrphan(const Orphan& orphan) {
  std::string text;
  try {
    text = readRegularFile(orphan.file, "autosave");
  } catch (const FileReadError& e) {
    throw std::runtime_error(std::string(e.what()) + "; nothing was restored");
  }
  const auto parsed = parseJsonOrDiscarded(text);
  std::string why;
  if (parsed.is_discarded()) why = "it is not valid JSON";
  else if (!parsed.is_object() || !parsed.contains("format") || parsed["format"] != kWorkspaceFormat)
    why = std::string("it is not a Voxflow workspace (no \"format\": \"") + kWorkspaceFormat + "\")";
  if (!why.empty())
    throw std::runtime_error(orphan.file.string() + ": the autosave is damaged: " + why +
                             "; nothing was restored, and the file is kept");
  return text;
}

void EditorState::discard(const Orphan& orphan) {
  std::error_code ec;
  std::filesystem::remove(orphan.file, ec);
  std::filesystem::remove(withExtension(orphan.file, ".origin"), ec);
  // Removed while this editor still holds the lock, so no one else claims it.
  std::filesystem::remove(withExtension(orphan.file, ".lock"), ec);
}

}  // namespace voxflow::editor
