# Bad-input catalogue, NRRD: headers that lie about their data, claims of
# terabytes, and headers without an end must be refused with the file and
# the reason, quickly and in little memory.
source "$(dirname "$0")/lib.sh"

# Truncated raw data: 64^3 uint16 claimed, 1000 bytes there.
{ printf 'NRRD0004\ntype: uint16\ndimension: 3\nsizes: 64 64 64\nendian: little\nencoding: raw\n\n'
  head -c 1000 /dev/zero; } >"$TMP/cut.nrrd"
refused 1 100 20 "truncated raw NRRD data" -- "$VOXFLOW" info "$TMP/cut.nrrd"
contains "$TMP/err" "cut.nrrd: header says 64x64x64 uint16 (524.3 kB of voxels from byte" "the message gives the claim"
contains "$TMP/err" "but the file holds only 1.0 kB of voxels" "the message gives what the file holds"

# A terabyte of uint8 claimed by a small gzip file: refused before inflating.
{ printf 'NRRD0004\ntype: uint8\ndimension: 3\nsizes: 10000 10000 10000\nencoding: gzip\n\n'
  head -c 100000 /dev/zero | gzip -c; } >"$TMP/tera.nrrd"
refused 1 100 20 "a gzip NRRD claiming a terabyte" -- "$VOXFLOW" info "$TMP/tera.nrrd"
contains "$TMP/err" "cannot hold that much (lying header)" "the message says the header lies"

# An honest claim of 256 MiB of zeros under a 64 MiB limit: refused by the limit.
{ printf 'NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1024 1024 256\nencoding: gzip\n\n'
  head -c 268435456 /dev/zero | gzip -1 -c; } >"$TMP/honest.nrrd"
refused 1 100 20 "256 MiB under a 64 MiB allocation limit" -- \
  env VOXFLOW_MAX_ALLOCATION=64M "$VOXFLOW" info "$TMP/honest.nrrd"
contains "$TMP/err" "more than the allocation limit" "the message names the limit"

# Sizes whose product wraps 64 bits.
printf 'NRRD0004\ntype: double\ndimension: 3\nsizes: 2147483647 2147483647 2147483647\nencoding: raw\nendian: little\n\nxx' \
  >"$TMP/wrap.nrrd"
refused 1 100 20 "NRRD sizes beyond 2^62 voxels" -- "$VOXFLOW" info "$TMP/wrap.nrrd"
contains "$TMP/err" "make more than 2^62 voxels" "the message says the sizes overflow"

# A "header" of 1 MB without a newline: one bounded line, then refused.
{ printf 'NRRD0004\n'; head -c 1000000 /dev/zero | tr '\0' 'a'; } >"$TMP/endless.nrrd"
refused 1 100 20 "an NRRD header line without end" -- "$VOXFLOW" info "$TMP/endless.nrrd"
contains "$TMP/err" "line 2 of the header is longer than 65536 bytes" "the message says which line"
finish
