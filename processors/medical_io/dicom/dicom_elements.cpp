#include "medical_io/dicom/dicom_elements.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

namespace voxflow {
namespace {

std::vector<double> textNumbers(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, '\\')) {
    try {
      v.push_back(std::stod(part));
    } catch (const std::exception&) {
      v.push_back(std::numeric_limits<double>::quiet_NaN());
    }
  }
  return v;
}

template <typename T>
std::vector<double> binaryNumbers(const char* p, std::size_t n) {
  std::vector<double> v;
  for (std::size_t i = 0; i + sizeof(T) <= n; i += sizeof(T)) {
    T x;
    std::memcpy(&x, p + i, sizeof x);
    v.push_back(static_cast<double>(x));
  }
  return v;
}

}  // namespace

// An element's numbers, decoded by its VR (the dictionary's, `expected`,
// where an implicit VR file gives none). Not through gdcm::Attribute: it
// asserts on a VR it does not expect, and these elements sit in sequences.
// GDCM holds the binary values of a big endian file in the machine's
// order once read, so these are the same for both.
std::vector<double> numbersOf(const gdcm::DataSet& ds, const gdcm::Tag& t, gdcm::VR::VRType expected) {
  if (!ds.FindDataElement(t)) return {};
  const gdcm::DataElement& de = ds.GetDataElement(t);
  const gdcm::ByteValue* bv = de.GetByteValue();
  if (!bv || bv->GetLength() == 0 || !bv->GetPointer()) return {};
  gdcm::VR::VRType vr = de.GetVR();
  if (vr == gdcm::VR::INVALID || vr == gdcm::VR::UN) vr = expected;
  const char* p = bv->GetPointer();
  const std::size_t n = bv->GetLength();
  switch (vr) {
    case gdcm::VR::FD: return binaryNumbers<double>(p, n);
    case gdcm::VR::FL: return binaryNumbers<float>(p, n);
    case gdcm::VR::US: return binaryNumbers<std::uint16_t>(p, n);
    case gdcm::VR::SS: return binaryNumbers<std::int16_t>(p, n);
    case gdcm::VR::UL: return binaryNumbers<std::uint32_t>(p, n);
    case gdcm::VR::SL: return binaryNumbers<std::int32_t>(p, n);
    case gdcm::VR::AT: {  // (group, element) pairs as group << 16 | element
      std::vector<double> v;
      for (std::size_t i = 0; i + 4 <= n; i += 4) {
        std::uint16_t g, e;
        std::memcpy(&g, p + i, 2);
        std::memcpy(&e, p + i + 2, 2);
        v.push_back(static_cast<double>((std::uint32_t{g} << 16) | e));
      }
      return v;
    }
    case gdcm::VR::DS:
    case gdcm::VR::IS: return textNumbers(std::string(p, n));
    default: return {};
  }
}

// A text element's value without its padding; empty when absent.
std::string textOf(const gdcm::DataSet& ds, const gdcm::Tag& t) {
  if (!ds.FindDataElement(t)) return {};
  const gdcm::ByteValue* bv = ds.GetDataElement(t).GetByteValue();
  if (!bv || !bv->GetPointer()) return {};
  std::string v(bv->GetPointer(), bv->GetLength());
  while (!v.empty() && (v.back() == ' ' || v.back() == '\0')) v.pop_back();
  while (!v.empty() && v.front() == ' ') v.erase(v.begin());
  return v;
}

std::optional<double> numberOf(const gdcm::DataSet& ds, const gdcm::Tag& t, gdcm::VR::VRType expected) {
  const auto v = numbersOf(ds, t, expected);
  if (v.size() == 1 && std::isfinite(v[0])) return v[0];
  return std::nullopt;
}

Items itemsOf(const gdcm::DataSet& ds, const gdcm::Tag& t) {
  if (!ds.FindDataElement(t)) return {};
  const gdcm::DataElement& de = ds.GetDataElement(t);
  if (de.IsEmpty()) return {};
  const gdcm::VR::VRType vr = de.GetVR();
  if (vr != gdcm::VR::SQ && vr != gdcm::VR::INVALID && vr != gdcm::VR::UN) return {};
  return Items{de.GetValueAsSQ()};
}

// A functional group macro of one frame: its own, else the shared one.
Items macro(const gdcm::DataSet& frame, const gdcm::DataSet* shared, const gdcm::Tag& t) {
  Items own = itemsOf(frame, t);
  if (own.size() > 0 || !shared) return own;
  return itemsOf(*shared, t);
}


}  // namespace voxflow
