#pragma once
// Values of data elements GDCM has read, taken from their bytes by their
// VR: not through gdcm::Attribute, which asserts (aborts) on a VR it does
// not expect, and the elements of enhanced and SEG files sit in sequences
// (functional groups) where nothing checked them before. Shared by the
// multi-frame reader (dicom_multiframe.h) and the SEG reader (dicom_seg.h).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <gdcmDataSet.h>
#include <gdcmSequenceOfItems.h>

namespace voxflow {

// The tags both multi-frame readers (dicom_multiframe.cpp, dicom_seg.cpp)
// read: the image, its geometry and the functional groups (PS3.3 C.7.6.16).
namespace dicom_tags {
inline const gdcm::Tag kFrames(0x0028, 0x0008);
inline const gdcm::Tag kRows(0x0028, 0x0010);
inline const gdcm::Tag kColumns(0x0028, 0x0011);
inline const gdcm::Tag kSamples(0x0028, 0x0002);
inline const gdcm::Tag kBitsAllocated(0x0028, 0x0100);
inline const gdcm::Tag kPosition(0x0020, 0x0032);
inline const gdcm::Tag kOrientation(0x0020, 0x0037);
inline const gdcm::Tag kPixelSpacing(0x0028, 0x0030);
inline const gdcm::Tag kSliceThickness(0x0018, 0x0050);
inline const gdcm::Tag kPerFrame(0x5200, 0x9230);
inline const gdcm::Tag kShared(0x5200, 0x9229);
inline const gdcm::Tag kPlanePosition(0x0020, 0x9113);
inline const gdcm::Tag kPlaneOrientation(0x0020, 0x9116);
inline const gdcm::Tag kPixelMeasures(0x0028, 0x9110);
inline const gdcm::Tag kPixelData(0x7fe0, 0x0010);
}  // namespace dicom_tags


// An element's numbers, decoded by its VR (`expected`, the dictionary's,
// where an implicit VR file gives none): binary ones (FD, FL, US, SS, UL,
// SL, AT as group << 16 | element) and text ones (DS, IS; a part that is no
// number is NaN). Empty when absent or of another VR.
std::vector<double> numbersOf(const gdcm::DataSet& ds, const gdcm::Tag& t, gdcm::VR::VRType expected);
// The element's one finite number, or nullopt.
std::optional<double> numberOf(const gdcm::DataSet& ds, const gdcm::Tag& t, gdcm::VR::VRType expected);
// A text element's value without its padding (spaces, NUL); empty when absent.
std::string textOf(const gdcm::DataSet& ds, const gdcm::Tag& t);

// A sequence's items; holds the sequence alive while they are used.
struct Items {
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq;
  std::size_t size() const { return sq ? sq->GetNumberOfItems() : 0; }
  const gdcm::DataSet& item(std::size_t i) const { return sq->GetItem(i + 1).GetNestedDataSet(); }
};

// The items of sequence `t` (none when absent, empty or not a sequence).
Items itemsOf(const gdcm::DataSet& ds, const gdcm::Tag& t);

// A functional group macro of one frame: its own, else the shared one.
Items macro(const gdcm::DataSet& frame, const gdcm::DataSet* shared, const gdcm::Tag& t);

}  // namespace voxflow
