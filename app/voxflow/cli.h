#pragma once
// The `voxflow` command line: one function per command, each returning the
// process exit code (0 ok, 1 the work failed, 2 usage error).
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {
struct Problem;
}

namespace voxflow::cli {

inline constexpr int kOk = 0;
inline constexpr int kFailed = 1;
inline constexpr int kUsage = 2;

// A command-line mistake: printed with the command's usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Options {
  std::vector<std::string> positional;
  std::vector<std::filesystem::path> plugins;  // --plugin F (repeatable)
  std::optional<std::filesystem::path> out;    // --out DIR
  std::optional<glm::ivec2> size;              // --size WxH
  std::vector<std::string> sets;               // --set PROC.PROP=VALUE (repeatable)
  std::vector<std::filesystem::path> python;   // --python FILE.py (repeatable)
  std::vector<std::filesystem::path> inputsWithin;  // --inputs-within DIR (repeatable)
  std::map<std::string, std::string> values;   // a command's own options (--fps 25), last one wins
  std::set<std::string> flags;                 // a command's own flags without a value (--resume)
  bool help = false;

  // A command's own option (--jobs, --fps, ...) when given.
  std::optional<std::string> value(const std::string& name) const {
    auto it = values.find(name);
    return it == values.end() ? std::nullopt : std::optional<std::string>(it->second);
  }
  bool flag(const std::string& name) const { return flags.count(name) > 0; }
};

// Parses the arguments after the command name; `allowed` lists the options
// the command takes ("--plugin", "--out", ...; others than the common ones
// land in Options::values), `flags` those that take no value. Throws UsageError.
Options parseOptions(const std::vector<std::string>& args, const std::vector<std::string>& allowed,
                     const std::vector<std::string>& flags = {});

// Prints a workspace's problems, one a line, indented; past the first 100
// only how many more there are (a hostile workspace can have 50,000).
void printProblems(std::ostream& out, const std::vector<Problem>& problems);

int processorsCommand(const std::vector<std::string>& args);
int validateCommand(const std::vector<std::string>& args);
int renderCommand(const std::vector<std::string>& args);
int infoCommand(const std::vector<std::string>& args);
int pluginsCommand(const std::vector<std::string>& args);
int versionCommand(const std::vector<std::string>& args);
int newProcessorCommand(const std::vector<std::string>& args);
int newReaderCommand(const std::vector<std::string>& args);
int formatsCommand(const std::vector<std::string>& args);
int batchCommand(const std::vector<std::string>& args);
int animateCommand(const std::vector<std::string>& args);

}  // namespace voxflow::cli
