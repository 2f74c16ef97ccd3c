#include "medical_io/dicom/dicom_gdcm.h"

#include <mutex>

#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmTrace.h>

namespace voxflow::io {
namespace {

std::once_flag gPrepared;

}  // namespace

void prepareGdcm() {
  std::call_once(gPrepared, [] {
    // GDCM reports through global switches; they only ever go off here.
    gdcm::Trace::WarningOff();
    gdcm::Trace::ErrorOff();
    gdcm::Trace::DebugOff();
    // The dictionaries: built with gdcm::Global, read-only from here on.
    (void)gdcm::Global::GetInstance().GetDicts().GetPublicDict();
  });
}

}  // namespace voxflow::io
