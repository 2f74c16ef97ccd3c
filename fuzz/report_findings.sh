#!/usr/bin/env bash
# Prints what the fuzz targets found, from the folder they ran in
# (build-fuzz/fuzz): for each finding of the targets named (all when none
# is), the sanitizer's report from log-NAME.txt and the input in base64 with
# the command that replays it, so that a finding seen in CI can be
# reproduced from its log alone:
#   base64 -d > input && build-fuzz/bin/fuzz_NAME input
#   report_findings.sh [NAME...]
set -uo pipefail
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for d in findings-*/; do [ -d "$d" ] && names+=("${d#findings-}"); done
  names=("${names[@]%/}")
fi
for name in "${names[@]}"; do
  for found in "findings-$name"/*; do
    [ -f "$found" ] || continue
    echo "=== fuzz.$name: the report ==="
    grep -m1 -A40 -E '^==[0-9]+==|ERROR: libFuzzer|runtime error' "log-$name.txt" || tail -n 40 "log-$name.txt"
    echo "=== fuzz.$name finding $(basename "$found") ($(stat -c %s "$found") bytes); replay: base64 -d > input && build-fuzz/bin/fuzz_$name input"
    base64 -w 0 "$found"
    echo
  done
done
