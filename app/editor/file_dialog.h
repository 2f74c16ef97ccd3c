#pragma once
// A small file chooser drawn with ImGui (no native dialogs under Xvfb):
// a folder listing filtered by extension, a name field, OK / Cancel.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace voxflow::editor {

class FileDialog {
 public:
  // Open: a file; Save: a file name; Folder: a folder; OpenFileOrFolder: a
  // file (Open) or the folder shown (Choose this folder), for a property
  // that takes either (FilePathProperty::takesFolders).
  enum class Mode { Open, Save, Folder, OpenFileOrFolder };
  using Callback = std::function<void(const std::filesystem::path&)>;

  // `extensions`: ".json .nii" (space separated; empty: every file).
  void open(std::string title, Mode mode, std::string extensions, std::filesystem::path start, Callback done);
  bool isOpen() const { return open_; }
  // Call once per frame.
  void draw();

 private:
  bool accepts(const std::filesystem::path& file) const;
  void refresh();

  bool open_ = false;
  bool justOpened_ = false;
  std::string title_;
  Mode mode_ = Mode::Open;
  std::vector<std::string> extensions_;
  std::filesystem::path dir_;
  std::string name_;
  std::string error_;
  std::vector<std::filesystem::directory_entry> entries_;
  Callback done_;
};

}  // namespace voxflow::editor
