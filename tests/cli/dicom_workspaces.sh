# The DICOM MR workspaces load and wire up (their rendering is looked at in
# docs/figures/dicom-mr-*.png; the geometry they rely on is tested against
# dcm2niix in tests/unit/test_dicom_reader.cpp).
source "$(dirname "$0")/lib.sh"
for ws in dicom-mr-mip dicom-mr-crosshair; do
  expect 0 "validate $ws.json" -- "$VOXFLOW" validate "$SRC/workspaces/$ws.json"
done
finish
