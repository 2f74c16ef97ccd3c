# Class 8: saves are durable and change nothing but the content. Writing
# over a symbolic link updates its target and keeps the link; the replaced
# file's mode is kept; the file and its folder are flushed to the disk
# (fsync) before the save counts as done. (The editor's autosave claim by
# flock is tests/editor/autosave.sh.)
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

cat >"$TMP/bg.json" <<'JSON'
{"format": "voxflow-workspace", "version": 1,
 "processors": [{"id": "background", "type": "Background"},
                {"id": "canvas", "type": "Canvas", "properties": {"size": [16, 16]}}],
 "connections": [["background.image", "canvas.image"]]}
JSON
mkdir -p "$TMP/renders" "$TMP/figures"
echo "old" >"$TMP/figures/final.png"
ln -s ../figures/final.png "$TMP/renders/canvas.png"
chmod 640 "$TMP/figures/final.png"

refused 0 500 60 "render over a symbolic link" -- "$VOXFLOW" render "$TMP/bg.json" --out "$TMP/renders"
if [ -L "$TMP/renders/canvas.png" ]; then echo "ok: the link is still a link"; else
  echo "FAIL: the link was replaced by a regular file"; failures=$((failures + 1)); fi
if head -c 8 "$TMP/figures/final.png" | grep -q PNG; then echo "ok: its target holds the new image"; else
  echo "FAIL: the target was not updated"; failures=$((failures + 1)); fi
mode=$(stat -c %a "$TMP/figures/final.png")
if [ "$mode" = 640 ]; then echo "ok: the target kept mode 640"; else
  echo "FAIL: the target's mode became $mode, not 640"; failures=$((failures + 1)); fi
left=$(find "$TMP/renders" "$TMP/figures" -name '.*tmp*' | wc -l)
if [ "$left" -eq 0 ]; then echo "ok: no temporary file left"; else
  echo "FAIL: $left temporary file(s) left"; failures=$((failures + 1)); fi

# Durability, seen from the system calls: the new file is flushed before the
# rename and its folder after it.
if command -v strace >/dev/null && strace -f -o /dev/null true 2>/dev/null; then
  strace -f -e trace=fsync,fdatasync,rename,renameat,renameat2 -o "$TMP/trace" \
    "$VOXFLOW" render "$TMP/bg.json" --out "$TMP/traced" >/dev/null 2>&1
  if grep -E 'fsync|fdatasync' "$TMP/trace" >/dev/null &&
     awk '/fsync|fdatasync/ {f++} /rename/ {if (f == 0) bad = 1; r = NR} /fsync|fdatasync/ {last = NR}
          END {exit !(f >= 2 && !bad && last > r)}' "$TMP/trace"; then
    echo "ok: the file is flushed before the rename and the folder after it"
  else
    echo "FAIL: no fsync of the file before and of the folder after the rename:"
    sed 's/^/  | /' "$TMP/trace" | head -10
    failures=$((failures + 1))
  fi
else
  echo "skip: strace cannot trace here; durability not observed"
fi
finish
