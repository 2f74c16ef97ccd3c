#include "voxflow/animation/property_target.h"

#include "voxflow/graph/network.h"
#include "voxflow/graph/processor.h"
#include "voxflow/properties/property.h"

namespace voxflow {

PropertyTarget findPropertyTarget(const Network& net, std::string_view path) {
  auto parts = splitPath(path);
  if (!parts) return {nullptr, "'" + std::string(path) + "' is not of the form PROC.PROP"};
  Processor* proc = net.find(parts->first);
  if (!proc) {
    std::string ids;
    for (auto& p : net.processors()) ids += (ids.empty() ? "" : ", ") + p->id();
    return {nullptr, "no processor '" + parts->first + "' (the workspace has: " + ids + ")"};
  }
  Property* prop = proc->property(parts->second);
  if (!prop) {
    std::string known;
    for (auto* q : proc->properties()) known += (known.empty() ? "" : ", ") + q->id();
    return {nullptr, proc->info().type + " '" + proc->id() + "' has no property '" + parts->second +
                         "' (it has: " + known + ")"};
  }
  return {prop, ""};
}

}  // namespace voxflow
