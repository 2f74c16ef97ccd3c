# Bad-input catalogue, issue 14 class 3 (reader side): what a header claims
# is checked against one allocation limit before anything is allocated
# (VOXFLOW_MAX_ALLOCATION, default half the physical memory), conversions
# never hold two copies, and only regular files are opened as volumes.
source "$(dirname "$0")/lib.sh"

# NIfTI-1 header (348 bytes + 4 of extension flag) for DIMS with DATATYPE/BITPIX.
nifti_header() {  # nx ny nz datatype bitpix
  python3 - "$@" <<'PY'
import struct, sys
nx, ny, nz, dt, bp = map(int, sys.argv[1:])
h = bytearray(348)
struct.pack_into('<i', h, 0, 348)
struct.pack_into('<8h', h, 40, 3, nx, ny, nz, 1, 1, 1, 1)
struct.pack_into('<hh', h, 70, dt, bp)
struct.pack_into('<8f', h, 76, 1, 1, 1, 1, 1, 0, 0, 0)
struct.pack_into('<f', h, 108, 352.0)
h[344:348] = b'n+1\0'
sys.stdout.buffer.write(bytes(h) + b'\0' * 4)
PY
}

# A .nii.gz of 0.3 MB whose header honestly claims 256 MiB of uint8 (zeros
# compress that well): refused under a 64 MiB limit before inflating.
python3 - "$TMP/honest.nii.gz" <<'PY'
import struct, sys, zlib
h = bytearray(348)
struct.pack_into('<i', h, 0, 348)
struct.pack_into('<8h', h, 40, 3, 1024, 1024, 256, 1, 1, 1, 1)
struct.pack_into('<hh', h, 70, 2, 8)
struct.pack_into('<8f', h, 76, 1, 1, 1, 1, 1, 0, 0, 0)
struct.pack_into('<f', h, 108, 352.0)
h[344:348] = b'n+1\0'
c = zlib.compressobj(9, zlib.DEFLATED, 31)
out = [c.compress(bytes(h) + b'\0' * 4)]
zero = bytes(1 << 24)
for _ in range(16):
    out.append(c.compress(zero))
out.append(c.flush())
open(sys.argv[1], 'wb').write(b''.join(out))
PY
VOXFLOW_MAX_ALLOCATION=64M refused 1 60 60 "a .nii.gz claiming more than the allocation limit" -- "$VOXFLOW" info "$TMP/honest.nii.gz"
contains "$TMP/err" "honest.nii.gz" "the message names the file"
contains "$TMP/err" "268.4 MB" "the message gives the size claimed"
contains "$TMP/err" "allocation limit of 67.1 MB" "the message gives the limit"

# A float64 volume of 256 MiB (sparse file): the float32 result (128 MiB)
# is all that may be held, not both copies at once.
nifti_header 512 512 128 64 64 >"$TMP/f64.nii"
truncate -s $((352 + 512 * 512 * 128 * 8)) "$TMP/f64.nii"
refused 0 220 120 "a float64 NIfTI is converted without a second full copy" -- "$VOXFLOW" info "$TMP/f64.nii"
contains "$TMP/out" '"voxel_type": "float32"' "it is read as float32"

# A sparse 275 GB raw file whose description honestly matches it: refused
# by the limit (half the physical memory), naming the file, not bad_alloc.
if truncate -s 275G "$TMP/huge.raw" 2>/dev/null; then
  cat >"$TMP/huge.json" <<JSON
{"format": "voxflow-raw", "file": "huge.raw", "dimensions": [8192, 8192, 4096], "voxel_type": "uint8"}
JSON
  VOXFLOW_MAX_ALLOCATION= refused 1 60 30 "a sparse 275 GB raw file" -- "$VOXFLOW" info "$TMP/huge.json"
  contains "$TMP/err" "huge.raw" "the message names the data file"
  contains "$TMP/err" "274.9 GB" "the message gives the size claimed"
  contains "$TMP/err" "allocation limit" "the message names the limit"
else
  echo "SKIP: cannot make a sparse 275 GB file in $TMP"
fi

# FIFOs are never opened as volumes (they would block forever).
mkfifo "$TMP/pipe.nii.gz" "$TMP/pipe.json"
refused 1 60 10 "a FIFO named like a NIfTI file" -- "$VOXFLOW" info "$TMP/pipe.nii.gz"
contains "$TMP/err" "pipe.nii.gz: cannot open the volume file: not a regular file (a FIFO)" "the message says what it is"
refused 1 60 10 "a FIFO as a raw description" -- "$VOXFLOW" info "$TMP/pipe.json"
contains "$TMP/err" "not a regular file" "the message says what it is"
mkfifo "$TMP/data.raw"
cat >"$TMP/fifo-data.json" <<JSON
{"format": "voxflow-raw", "file": "data.raw", "dimensions": [2, 2, 2], "voxel_type": "uint8"}
JSON
refused 1 60 10 "a raw description pointing at a FIFO" -- "$VOXFLOW" info "$TMP/fifo-data.json"
contains "$TMP/err" "data.raw: cannot open the raw data file: not a regular file (a FIFO)" "the message names the data file"

# An invalid limit is an error, not silently the default.
VOXFLOW_MAX_ALLOCATION=lots refused 1 60 10 "a VOXFLOW_MAX_ALLOCATION that is not a size" -- "$VOXFLOW" info "$TMP/f64.nii"
contains "$TMP/err" "VOXFLOW_MAX_ALLOCATION='lots' is not a size" "the message says which setting"
# DICOM: GDCM allocates what an element's length claims before reading it,
# so lengths are checked against the file first (io/dicom_prescan.h). The
# fuzzer's finding (a mutated element, then GDCM read near 1 GB), and an
# element whose length claims 2 GB of a 1 kB file.
refused 1 100 10 "info on the fuzzer's DICOM element-length finding" -- \
  "$VOXFLOW" info "$SRC/fuzz/corpus/dicom/regression-element-length.dcm"
contains "$TMP/err" "byte 524 is no DICOM data element" "names where the file is damaged"
python3 - "$SRC/fuzz/corpus/dicom/mr8x8.dcm" "$TMP/lying.dcm" <<'PY'
import struct, sys
d = bytearray(open(sys.argv[1], 'rb').read())
pos = 132
while pos + 8 <= len(d):
    group, element = struct.unpack_from('<HH', d, pos)
    vr = bytes(d[pos + 4:pos + 6])
    if vr in (b'OB', b'OW', b'OF', b'SQ', b'UT', b'UN'):
        n, header = struct.unpack_from('<I', d, pos + 8)[0], 12
    else:
        n, header = struct.unpack_from('<H', d, pos + 6)[0], 8
    if group == 0x0028 and element == 0x0010:  # Rows: make it a long-length VR claiming 2 GB
        d[pos + 4:pos + 6] = b'UN'
        d[pos + 6:pos + 8] = b'\0\0'
        d[pos + 8:pos + 8] = struct.pack('<I', 0x7FFFFFF0)
        break
    pos += header + n
open(sys.argv[2], 'wb').write(d)
PY
refused 1 100 10 "info on a DICOM element claiming 2 GB" -- "$VOXFLOW" info "$TMP/lying.dcm"
contains "$TMP/err" "claims 2147483632 bytes, but only" "names the element, its claim and what is left"
finish
