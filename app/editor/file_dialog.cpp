#include "file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "ui_targets.h"
#include <sstream>

namespace voxflow::editor {

void FileDialog::open(std::string title, Mode mode, std::string extensions, std::filesystem::path start,
                      Callback done) {
  title_ = std::move(title);
  mode_ = mode;
  extensions_.clear();
  std::istringstream in(extensions);
  for (std::string e; in >> e;) extensions_.push_back(e);
  std::error_code ec;
  if (start.empty()) start = std::filesystem::current_path(ec);
  if (!std::filesystem::is_directory(start, ec)) {
    name_ = start.filename().string();
    start = start.parent_path();
  } else {
    name_.clear();
  }
  if (start.empty() || !std::filesystem::is_directory(start, ec)) start = std::filesystem::current_path(ec);
  dir_ = std::filesystem::absolute(start, ec);
  done_ = std::move(done);
  error_.clear();
  open_ = true;
  justOpened_ = true;
  refresh();
}

bool FileDialog::accepts(const std::filesystem::path& file) const {
  if (extensions_.empty()) return true;
  const std::string name = file.filename().string();
  for (const auto& e : extensions_)
    if (name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) return true;
  return false;
}

void FileDialog::refresh() {
  entries_.clear();
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir_, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec)) {
    const auto& e = *it;
    if (e.path().filename().string().starts_with(".")) continue;
    std::error_code ec2;
    if (e.is_directory(ec2) || (mode_ != Mode::Folder && accepts(e.path()))) entries_.push_back(e);
  }
  std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
    std::error_code ec;
    const bool da = a.is_directory(ec), db = b.is_directory(ec);
    if (da != db) return da;
    return a.path().filename() < b.path().filename();
  });
  if (ec) error_ = "cannot list " + dir_.string() + ": " + ec.message();
}

void FileDialog::draw() {
  if (!open_) return;
  if (justOpened_) {
    ImGui::OpenPopup(title_.c_str());
    justOpened_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(620, 440), ImGuiCond_Appearing);
  bool keepOpen = true;
  if (!ImGui::BeginPopupModal(title_.c_str(), &keepOpen)) {
    open_ = false;
    return;
  }
  std::string dirText = dir_.string();
  ImGui::SetNextItemWidth(-60.0f);
  if (ImGui::InputText("##dir", &dirText, ImGuiInputTextFlags_EnterReturnsTrue)) {
    std::error_code ec;
    if (std::filesystem::is_directory(dirText, ec)) {
      dir_ = dirText;
      refresh();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Up")) {
    dir_ = dir_.parent_path();
    refresh();
  }
  ImGui::BeginChild("entries", ImVec2(0, -60), true);
  std::filesystem::path chosen;
  for (const auto& e : entries_) {
    std::error_code ec;
    const bool isDir = e.is_directory(ec);
    const std::string label = (isDir ? "[dir] " : "      ") + e.path().filename().string();
    const bool picked = ImGui::Selectable(label.c_str(), !isDir && name_ == e.path().filename().string(),
                                          ImGuiSelectableFlags_AllowDoubleClick | ImGuiSelectableFlags_DontClosePopups);
    uiTargets().recordLastItem("file:" + e.path().filename().string());
    if (picked) {
      if (isDir) {
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) || mode_ == Mode::Folder) {
          dir_ = e.path();
          refresh();
          break;
        }
      } else {
        name_ = e.path().filename().string();
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) chosen = e.path();
      }
    }
  }
  ImGui::EndChild();
  if (mode_ != Mode::Folder) {
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::InputTextWithHint("##name", "file name", &name_, ImGuiInputTextFlags_EnterReturnsTrue) &&
        !name_.empty())
      chosen = dir_ / name_;
    uiTargets().recordLastItem("dialog:name");
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
  // A folder mode's button takes the folder shown (go into it first).
  const bool folderButton = mode_ == Mode::Folder || mode_ == Mode::OpenFileOrFolder;
  if (mode_ != Mode::Folder) {
    const bool okClicked = ImGui::Button(mode_ == Mode::Save ? "Save" : "Open");
    uiTargets().recordLastItem(mode_ == Mode::Save ? "dialog:Save" : "dialog:Open");
    if (okClicked && !name_.empty()) chosen = dir_ / name_;
    if (folderButton) ImGui::SameLine();
  }
  if (folderButton) {
    const bool folderClicked = ImGui::Button("Choose this folder");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", dir_.string().c_str());
    uiTargets().recordLastItem("dialog:Choose");
    if (folderClicked) chosen = dir_;
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) keepOpen = false;
  uiTargets().recordLastItem("dialog:Cancel");
  if (!chosen.empty()) {
    if (mode_ == Mode::Save && !extensions_.empty() && !accepts(chosen)) chosen += extensions_.front();
    keepOpen = false;
    auto done = done_;
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    open_ = false;
    if (done) done(chosen);
    return;
  }
  if (!keepOpen) {
    ImGui::CloseCurrentPopup();
    open_ = false;
  }
  ImGui::EndPopup();
}

}  // namespace voxflow::editor
