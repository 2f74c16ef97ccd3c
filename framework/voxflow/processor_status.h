#pragma once
// What a processor can say about itself: ready, not ready (and why), or
// failed (and with what message). The CLI prints it, the editor shows it on
// the node.
#include <string>

namespace voxflow {

class ProcessorStatus {
 public:
  enum class Kind { Ready, NotReady, Error };

  static ProcessorStatus ready() { return {Kind::Ready, {}}; }
  static ProcessorStatus notReady(std::string reason) { return {Kind::NotReady, std::move(reason)}; }
  static ProcessorStatus error(std::string message) { return {Kind::Error, std::move(message)}; }

  Kind kind() const { return kind_; }
  bool isReady() const { return kind_ == Kind::Ready; }
  bool isError() const { return kind_ == Kind::Error; }
  const std::string& reason() const { return reason_; }
  // "ready", "not ready: no volume connected to 'volume'", "error: ..."
  std::string toString() const;

 private:
  ProcessorStatus(Kind k, std::string r) : kind_(k), reason_(std::move(r)) {}
  Kind kind_;
  std::string reason_;
};

}  // namespace voxflow
