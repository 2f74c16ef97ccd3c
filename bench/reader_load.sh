#!/usr/bin/env bash
# Loading speed and peak memory of the volume readers, against reading the
# same bytes with `cat FILE > /dev/null` (page cache warm for both: each is
# run once before it is timed).
#
#   bash bench/reader_load.sh [FILE_OR_FOLDER...]   default: the data-cache volumes
#
# `voxflow info` reads every voxel (for min/max), so its time is a load plus
# one pass over the data; peak RSS includes the process's ~20 MB baseline.
# Prints one line per input: bytes, cat ms, load ms, ratio, decoded MB, peak MB.
# Record figures in docs/performance.md only from an idle machine, with its
# load average (uptime) next to them.
set -euo pipefail
cd "$(dirname "$0")/.."
VOXFLOW="${VOXFLOW:-build/bin/voxflow}"
[ -x "$VOXFLOW" ] || { echo "reader_load: build voxflow first (scripts/build.sh voxflow)" >&2; exit 1; }
data="${VOXFLOW_DATA_DIR:-data-cache}"
inputs=("$@")
[ ${#inputs[@]} -gt 0 ] || inputs=("$data/ct-head/matrix.dat" "$data/mri/ch2.nii.gz" "$data/fmri/example4d.nii.gz" "$data/dicom")
ms() { local t0 t1; t0=$(date +%s%N); "$@" >/dev/null 2>&1; t1=$(date +%s%N); echo $(((t1 - t0) / 1000000)); }
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-40s %12s %8s %8s %6s %10s %8s\n' input bytes cat_ms load_ms ratio decoded_MB peak_MB
for f in "${inputs[@]}"; do
  [ -e "$f" ] || { echo "reader_load: $f missing (scripts/fetch-data.sh)"; continue; }
  if [ -d "$f" ]; then files=("$f"/*); else files=("$f"); fi
  bytes=$(cat "${files[@]}" | wc -c)
  ms cat "${files[@]}" >/dev/null
  cat_ms=$(ms cat "${files[@]}")
  ms "$VOXFLOW" info --quiet "$f" >/dev/null
  load_ms=$(ms "$VOXFLOW" info --quiet "$f")
  /usr/bin/time -f '%M' -o /tmp/reader_load_peak.$$ "$VOXFLOW" info --quiet "$f" >/tmp/reader_load_info.$$
  peak_mb=$(( $(tail -n 1 /tmp/reader_load_peak.$$) / 1024 ))
  decoded_mb=$(python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
size = {"uint8": 1, "int16": 2, "uint16": 2, "float32": 4}[j["voxel_type"]]
d = j["dimensions"]
print(round(d[0] * d[1] * d[2] * j["timesteps"] * size / 1e6, 1))' /tmp/reader_load_info.$$)
  ratio=$(python3 -c "print(round($load_ms / max($cat_ms, 1), 1))")
  printf '%-40s %12s %8s %8s %6s %10s %8s\n' "$(basename "$f")" "$bytes" "$cat_ms" "$load_ms" "$ratio" "$decoded_mb" "$peak_mb"
done
rm -f /tmp/reader_load_peak.$$ /tmp/reader_load_info.$$
