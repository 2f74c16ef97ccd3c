// voxflow-editor: the graph editor (docs/editor.md).
#include <iostream>

#include "editor_app.h"
#include "voxflow/gl/errors.h"
#include "voxflow/plugin/plugin_loader.h"

int main(int argc, char** argv) {
  using namespace voxflow::editor;
  EditorOptions options;
  try {
    options = parseEditorOptions(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "voxflow-editor: " << e.what() << "\n\n" << kEditorHelp;
    return 2;
  }
  if (options.help) {
    std::cout << kEditorHelp;
    return 0;
  }
  if (options.helpScript) {
    std::cout << ScriptRunner::stepHelp();
    return 0;
  }
  try {
    EditorApp app(options);
    return app.run();
  } catch (const voxflow::gl::Unavailable& e) {
    std::cerr << "voxflow-editor: " << e.what() << "\n";
    return 3;
  } catch (const voxflow::PluginError& e) {
    std::cerr << "voxflow-editor: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "voxflow-editor: " << e.what() << "\n";
    return 1;
  } catch (...) {  // plugins are foreign code
    std::cerr << "voxflow-editor: stopped by an exception that is not a std::exception\n";
    return 1;
  }
}
