#pragma once
// Every change the editor makes to a network, in one place: the network
// view, the processor list, the property panel's context menus and the
// script runner all call these, and these call the Network API (the same the
// CLI and the workspace loader use). A refused change throws ActionError
// with the framework's reason (Network::whyNotConnectable, a property's
// fromJson message); a successful one marks the document changed.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/app_setup.h"
#include "document.h"
#include "log.h"

namespace voxflow::editor {

class ActionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EditorActions {
 public:
  EditorActions(Document& document, AppSetup& setup, Log& log) : doc_(document), setup_(setup), log_(log) {}

  // Adds a processor of a registered type, at `position` (graph
  // coordinates) or below the others.
  Processor& addProcessor(const std::string& type, const std::string& id = {},
                          std::optional<glm::vec2> position = std::nullopt);
  void removeProcessors(const std::vector<std::string>& ids);

  void connect(Outport& from, Inport& to);
  void connect(const std::string& fromPath, const std::string& toPath);
  void disconnect(Outport& from, Inport& to);
  void disconnect(const std::string& fromPath, const std::string& toPath);
  // Puts processor `id` into the connection from -> to (a node dropped on
  // its wire): from feeds id's first inport that takes its data, id's first
  // outport that `to` takes feeds to. Throws ActionError, changing nothing,
  // when it fits no way.
  void insertIntoConnection(const std::string& id, const std::string& fromPath, const std::string& toPath);

  void addLink(const std::string& fromPath, const std::string& toPath, bool bidirectional);
  void removeLink(const PropertyLink& link);

  // TEXT as on the command line (`voxflow render --set`): JSON, a comma list, or plain text.
  void setProperty(const std::string& path, const std::string& text);
  void setPropertyJson(const std::string& path, const nlohmann::json& value);
  void resetProperty(const std::string& path);

  void moveProcessor(const std::string& id, glm::vec2 position);
  static glm::vec2 positionOf(const Processor& p);

  // Loads a plugin library; its processors appear in the processor list.
  void loadPlugin(const std::filesystem::path& file);
  // Loads every lib*.so of a folder; returns how many plugins were added.
  int loadPluginFolder(const std::filesystem::path& dir);

  // Groups processors into one Composite (voxflow/grouping.h); returns its id.
  std::string group(const std::vector<std::string>& ids, const std::string& compositeId = {});
  // Takes a Composite apart again; returns the ids of what was inside.
  std::vector<std::string> ungroup(const std::string& id);
  // Saves a Composite as a composite file and registers its type, so that it
  // appears in the processor list as a processor made without C++.
  void saveComposite(const std::string& id, const std::string& type, const std::filesystem::path& file);

  // What drives the time: the time slider's target, saved with the workspace.
  // Empty: the properties that offer themselves (TimeStepSelector.current).
  void setTimeTarget(const std::string& path);
  // Sets every property that drives the time to `step` (Network::setTime).
  void setTime(int step);

  Processor& processor(const std::string& id);
  Property& property(const std::string& path);

 private:
  // After a plugin loads: placeholders of its types become real processors.
  void replacePlaceholders();

  Document& doc_;
  AppSetup& setup_;
  Log& log_;
};

}  // namespace voxflow::editor
