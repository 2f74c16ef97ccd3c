#include "voxflow/processor_status.h"

namespace voxflow {

std::string ProcessorStatus::toString() const {
  switch (kind_) {
    case Kind::Ready: return "ready";
    case Kind::NotReady: return "not ready: " + reason_;
    case Kind::Error: return "error: " + reason_;
  }
  return {};
}

}  // namespace voxflow
