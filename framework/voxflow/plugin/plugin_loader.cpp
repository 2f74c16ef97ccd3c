#include "voxflow/plugin/plugin_loader.h"

#include <dlfcn.h>
#include <elf.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>

#include "voxflow/plugin/processor_registry.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

// Why `file` cannot be a plugin for this program, checked before dlopen
// sees it: dlopen opens a FIFO named x.so and waits for a writer forever,
// and for a library of another machine it says only "No such file or
// directory". The descriptor checked is this one; dlopen opens the path
// again, which leaves a window only for someone who can already replace
// files in the plugin folder.
std::optional<std::string> whyNotPlugin(const std::filesystem::path& file) {
  const std::string cannot = "cannot load plugin '" + file.string() + "': ";
  try {
    InputFile in(file, "plugin");
    unsigned char head[EI_NIDENT + 4] = {};
    in.stream().read(reinterpret_cast<char*>(head), sizeof head);
    if (in.stream().gcount() < static_cast<std::streamsize>(sizeof head) || std::memcmp(head, ELFMAG, SELFMAG) != 0)
      return cannot + "not a shared library (no ELF header)";
    const int wantClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
    if (head[EI_CLASS] != wantClass)
      return cannot + "a " + (head[EI_CLASS] == ELFCLASS64 ? "64" : "32") + "-bit library; this Voxflow is " +
             std::to_string(8 * sizeof(void*)) + "-bit";
    const int wantData = std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;
    if (head[EI_DATA] != wantData) return cannot + "a library of the other byte order";
    std::uint16_t machine = 0;
    std::memcpy(&machine, head + EI_NIDENT + 2, 2);  // e_machine, after e_type
#if defined(__x86_64__)
    constexpr std::uint16_t kMachine = EM_X86_64;
    constexpr const char* kMachineName = "x86-64";
#elif defined(__aarch64__)
    constexpr std::uint16_t kMachine = EM_AARCH64;
    constexpr const char* kMachineName = "AArch64";
#else
    constexpr std::uint16_t kMachine = 0;
    constexpr const char* kMachineName = "";
#endif
    if (kMachine != 0 && machine != kMachine)
      return cannot + "built for another processor (ELF machine " + std::to_string(machine) +
             "); this Voxflow runs on " + kMachineName;
  } catch (const FileReadError& e) {
    return cannot + e.reason();
  }
  return std::nullopt;
}

}  // namespace

PluginLoader::~PluginLoader() {
  // Deliberately no dlclose: static ProcessorInfo objects of a plugin are
  // referenced by the registry, and unloading C++ code with live objects is
  // undefined. The OS reclaims the mappings at exit.
}

void PluginLoader::registerModule(const ModuleEntry& entry, ModuleRegistry& modules,
                                  const std::filesystem::path& file, bool builtIn) {
  const std::string where = file.empty() ? std::string("built-in module") : "plugin '" + file.string() + "'";
  if (entry.abiVersion != kPluginAbiVersion)
    throw PluginError(where + " was built for plugin ABI version " + std::to_string(entry.abiVersion) +
                      ", but this Voxflow has version " + std::to_string(kPluginAbiVersion) +
                      "; rebuild the plugin against this Voxflow");
  if (entry.cxxAbiTag != kCxxAbiTag)
    throw PluginError(where + " was built with C++ ABI " + std::to_string(entry.cxxAbiTag) + ", this Voxflow with " +
                      std::to_string(kCxxAbiTag) + "; rebuild it with the same compiler");
  if (!entry.registerModule || !entry.name || !*entry.name)
    throw PluginError(where + " has an incomplete entry (no name or no register function)");
  if (current_) {
    current_->name = entry.name;
    current_->version = entry.version;
  }
  RegisteredModule module{entry.name, entry.description ? entry.description : "", entry.version, {}, file, builtIn};
  for (const char* const* r = entry.requiredModules; r && *r; ++r) module.requiredModules.emplace_back(*r);
  const std::size_t conflictsBefore = modules.processors().conflicts().size();
  const std::size_t readersBefore = modules.volumeReaders().readers().size();
  try {
    modules.beginModule(std::move(module));
  } catch (const std::exception& e) {
    throw PluginError(where + ": " + e.what());
  }
  // The plugin boundary: nothing a plugin throws may escape into the host,
  // and what it registered before failing goes again.
  std::string failure;
  try {
    entry.registerModule(modules);
  } catch (const std::exception& e) {
    failure = e.what();
  } catch (...) {
    failure = "an exception that is not a std::exception";
  }
  if (!failure.empty()) {
    modules.abandonModule();
    throw PluginError(where + " failed to register its module '" + entry.name + "': " + failure);
  }
  modules.endModule();
  if (current_) {
    for (const auto* r : modules.processors().all())
      if (r->origin == entry.name) current_->types.push_back(r->info->type);
    const auto& readers = modules.volumeReaders().readers();
    for (std::size_t i = readersBefore; i < readers.size(); ++i) current_->readers.push_back(readers[i]->info().name);
    for (std::size_t i = conflictsBefore; i < modules.processors().conflicts().size(); ++i)
      current_->conflicts.push_back(modules.processors().conflicts()[i].message());
  }
}

void PluginLoader::load(const std::filesystem::path& file, ModuleRegistry& modules, std::string foundIn) {
  const auto& record = tryLoad(file, modules, std::move(foundIn));
  if (record.state == PluginRecord::State::Refused) throw PluginError(record.reason);
}

const PluginRecord& PluginLoader::tryLoad(const std::filesystem::path& file, ModuleRegistry& modules,
                                          std::string foundIn) {
  PluginRecord& record = records_.emplace_back();
  record.file = file;
  record.foundIn = std::move(foundIn);
  current_ = &record;
  try {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) throw PluginError("plugin '" + file.string() + "' does not exist");
    const auto absolute = std::filesystem::absolute(file);
    record.file = absolute;
    if (auto why = whyNotPlugin(absolute)) throw PluginError(*why);
    void* handle = ::dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw PluginError("cannot load plugin '" + file.string() + "': " + ::dlerror());
    ::dlerror();
    void* symbol = ::dlsym(handle, kModuleEntrySymbol);
    if (!symbol) {
      // A plugin of ABI version 1 (Voxflow 0.2) exported another entry
      // whose first field is its ABI version: name it, and say how to rebuild.
      if (void* legacy = ::dlsym(handle, kLegacyPluginEntrySymbol)) {
        using LegacyEntryFunction = const std::uint32_t* (*)();
        const std::uint32_t* legacyEntry = reinterpret_cast<LegacyEntryFunction>(legacy)();
        const std::string version = legacyEntry ? std::to_string(*legacyEntry) : std::string("1");
        handles_.push_back(handle);
        throw PluginError("plugin '" + file.string() + "' was built for plugin ABI version " + version +
                          " (Voxflow 0.2, processors only), but this Voxflow has plugin ABI version " +
                          std::to_string(kPluginAbiVersion) +
                          " (modules); rebuild it against this Voxflow's SDK: replace VOXFLOW_PLUGIN(name, "
                          "description, registerFunction) with VOXFLOW_MODULE(name, 1, description, "
                          "registerFunction), let registerFunction take a ModuleRegistry& and call "
                          "addProcessor<T>() on it, then configure with find_package(voxflow " VOXFLOW_SDK_VERSION
                          ") and build (docs/plugins.md)");
      }
      ::dlclose(handle);
      throw PluginError("'" + file.string() + "' is not a Voxflow plugin: it exports no '" +
                        std::string(kModuleEntrySymbol) + "' function (define one with VOXFLOW_MODULE)");
    }
    using EntryFunction = const ModuleEntry* (*)();
    const ModuleEntry* entry = reinterpret_cast<EntryFunction>(symbol)();
    if (!entry) {
      ::dlclose(handle);
      throw PluginError("plugin '" + file.string() + "' returned no entry");
    }
    // Kept loaded even when refused below: a failed registration may have
    // left static objects of the library referenced (e.g. in an exception).
    handles_.push_back(handle);
    if (entry->name) record.name = entry->name;  // known even when refused below
    registerModule(*entry, modules, absolute);
    record.state = PluginRecord::State::Loaded;
  } catch (const PluginError& e) {
    record.state = PluginRecord::State::Refused;
    record.reason = e.what();
  }
  current_ = nullptr;
  return record;
}

std::vector<std::string> PluginLoader::loadDirectory(const std::filesystem::path& dir, ModuleRegistry& modules,
                                                     std::string foundIn) {
  std::vector<std::string> errors;
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".so") files.push_back(e.path());
  if (ec) errors.push_back("cannot read plugin folder '" + dir.string() + "': " + ec.message());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const auto& record = tryLoad(f, modules, foundIn);
    if (record.state == PluginRecord::State::Refused) errors.push_back(record.reason);
  }
  return errors;
}

std::vector<std::filesystem::path> PluginLoader::pathFromEnvironment() {
  std::vector<std::filesystem::path> out;
  const char* env = std::getenv("VOXFLOW_PLUGIN_PATH");
  if (!env) return out;
  std::stringstream s(env);
  std::string item;
  while (std::getline(s, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

}  // namespace voxflow
