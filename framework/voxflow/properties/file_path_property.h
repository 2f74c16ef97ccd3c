#pragma once
// A path to a file (a file picker in the editor). Stored in workspaces
// relative to the workspace file so a workspace and its data can move
// together; held as an absolute path once loaded.
#include <filesystem>
#include <vector>

#include "voxflow/properties/value_property.h"

namespace voxflow {

class OptionProperty;

class FilePathProperty : public ValueProperty<std::filesystem::path> {
 public:
  // `filter`: the extensions offered in the editor's picker, e.g. ".nii .nii.gz .raw".
  FilePathProperty(std::string id, std::string displayName, std::filesystem::path defaultValue = {},
                   std::string filter = {}, InvalidationLevel level = InvalidationLevel::InvalidOutput)
      : ValueProperty(std::move(id), std::move(displayName), std::move(defaultValue), level),
        filter_(std::move(filter)) {}
  const std::string& filter() const { return filter_; }
  // The offered extensions can depend on what the application knows (the
  // volume readers its modules added): set by the owner's constructor.
  void setFilter(std::string filter) { filter_ = std::move(filter); }
  // Whether a folder is a value too (a DICOM series is a folder): the
  // editor's picker then offers "Choose this folder" beside "Open".
  bool takesFolders() const { return takesFolders_; }
  void setTakesFolders(bool folders) { takesFolders_ = folders; }

  // A file property that selects its source: choosing a file makes
  // `option` (a source: phantom | file | raw) the first of `readers` unless
  // it is one of them already, so what is picked is what is read. Only a
  // choice does this (choose(): the editor's field and picker); a workspace
  // loading its values (fromJson) keeps the option it saved.
  void selects(OptionProperty& option, std::vector<std::string> readers);
  // A user's choice of file: sets the path and selects its reader. Returns
  // the option it changed (null when none changed).
  OptionProperty* choose(std::filesystem::path file);
  std::string_view typeName() const override { return "path"; }
  void accept(PropertyVisitor& v) override;

 protected:
  nlohmann::json valueToJson(const std::filesystem::path& v, const SerializeContext& ctx) const override;
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext& ctx,
                                           std::filesystem::path& out) const override;

 private:
  std::string filter_;
  bool takesFolders_ = false;
  OptionProperty* selects_ = nullptr;
  std::vector<std::string> readers_;
};

}  // namespace voxflow
