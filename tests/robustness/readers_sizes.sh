# Bad-input catalogue, issue 14 class 1: sizes from a raw description that
# overflow. Each must be refused with a message naming the file and the
# reason, exit 1, small memory, no time.
source "$(dirname "$0")/lib.sh"
printf 'tiny' >"$TMP/tiny.raw"

# 2^22 * 2^21 * 2^21 voxels of uint8 is 2^64 bytes: wraps to 0 in unchecked
# 64-bit arithmetic, which "matched" the 4-byte file.
cat >"$TMP/wrap.json" <<JSON
{"format": "voxflow-raw", "file": "tiny.raw", "dimensions": [4194304, 2097152, 2097152], "voxel_type": "uint8"}
JSON
refused 1 100 20 "raw dimensions whose byte count wraps 64 bits" -- "$VOXFLOW" info "$TMP/wrap.json"
contains "$TMP/err" "tiny.raw: raw description 4194304x2097152x2097152 uint8" "the message names the file and the claim"
contains "$TMP/err" "more than 2^64 bytes" "the message says the size overflows"

# A dimension beyond int: once read as int it became -2147483648 or 16.
cat >"$TMP/bigdim.json" <<JSON
{"format": "voxflow-raw", "file": "tiny.raw", "dimensions": [4294967312, 1, 1], "voxel_type": "uint8"}
JSON
refused 1 100 20 "a raw dimension beyond int" -- "$VOXFLOW" info "$TMP/bigdim.json"
contains "$TMP/err" "bigdim.json" "the message names the description"
contains "$TMP/err" "up to 2147483647, not [4294967312,1,1]" "the message gives the limit and the value"

# A header_offset near 2^64 wrapped the needed size to 2 bytes, which the
# 4-byte file "had" (it ended in "the file changed while reading?").
cat >"$TMP/offset.json" <<JSON
{"format": "voxflow-raw", "file": "tiny.raw", "dimensions": [2, 2, 1], "voxel_type": "uint8",
 "header_offset": 18446744073709551614}
JSON
refused 1 100 20 "a header_offset that wraps the size" -- "$VOXFLOW" info "$TMP/offset.json"
contains "$TMP/err" "from byte 18446744073709551614 describes more than 2^64 bytes" \
  "the message gives the offset and says the size overflows"
finish
