#include "voxflow/graph/processor_status.h"

#include <string>

namespace voxflow {

std::string ProcessorStatus::toString() const {
  switch (kind_) {
    case Kind::Ready: return "ready";
    case Kind::NotReady: return "not ready: " + reason_;
    case Kind::Error: return "error: " + reason_;
    case Kind::Working:
      return "working: " + std::to_string(static_cast<int>(fraction_ * 100.0f)) + "%" +
             (reason_.empty() ? "" : " " + reason_);
  }
  return {};
}

}  // namespace voxflow
