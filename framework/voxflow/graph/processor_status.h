#pragma once
// What a processor can say about itself: ready, not ready (and why), failed
// (and with what message), or working on something it splits across
// evaluations (how far, and on what: Processor::continueLater). The CLI
// prints it, the editor shows it on the node (working: a progress bar).
#include <string>

namespace voxflow {

class ProcessorStatus {
 public:
  enum class Kind { Ready, NotReady, Error, Working };

  static ProcessorStatus ready() { return {Kind::Ready, {}}; }
  static ProcessorStatus notReady(std::string reason) { return {Kind::NotReady, std::move(reason)}; }
  static ProcessorStatus error(std::string message) { return {Kind::Error, std::move(message)}; }
  static ProcessorStatus working(float fraction, std::string what) {
    ProcessorStatus s{Kind::Working, std::move(what)};
    s.fraction_ = fraction;
    return s;
  }

  Kind kind() const { return kind_; }
  bool isReady() const { return kind_ == Kind::Ready; }
  bool isError() const { return kind_ == Kind::Error; }
  bool isWorking() const { return kind_ == Kind::Working; }
  const std::string& reason() const { return reason_; }
  // Working: the share of the work done, in [0,1].
  float fraction() const { return fraction_; }
  // "ready", "not ready: no volume connected to 'volume'", "error: ...",
  // "working: 40% reading heart.nii"
  std::string toString() const;

 private:
  ProcessorStatus(Kind k, std::string r) : kind_(k), reason_(std::move(r)) {}
  Kind kind_;
  std::string reason_;
  float fraction_ = 0.0f;
};

}  // namespace voxflow
