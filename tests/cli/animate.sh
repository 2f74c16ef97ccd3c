# `voxflow animate`: reproducible frames equal to `voxflow render --frame N`,
# resume after a kill, a changed workspace refused, SIGINT exits 130 with a
# finished video, and (with ffmpeg) frame counts, even sizes and PSNR.
source "$(dirname "$0")/lib.sh"
WS="$SRC/tests/cli/workspaces/animated-mip.json"
A="$VOXFLOW animate"

sums() { (cd "$1" && sha256sum -- *.png); }
check() {  # check DESCRIPTION COMMAND...: a check that is a shell test
  local what="$1"
  shift
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; failures=$((failures + 1)); fi
}

expect 0 "export PNG frames" -- $A "$WS" --out "$TMP/a"
check "8 frames (1 s at 8 fps)" test "$(ls "$TMP/a"/canvas-*.png | wc -l)" -eq 8
expect 0 "export again" -- $A "$WS" --out "$TMP/b"
check "two exports give identical PNGs" test "$(sums "$TMP/a")" = "$(sums "$TMP/b")"
expect 0 "render frame 5" -- "$VOXFLOW" render "$WS" --frame 5 --out "$TMP/r5"
check "frame 5 is the picture 'voxflow render --frame 5' gives" cmp -s "$TMP/r5/canvas.png" "$TMP/a/canvas-00005.png"
check "frames differ over time" test "$(sha256sum <"$TMP/a/canvas-00000.png")" != "$(sha256sum <"$TMP/a/canvas-00004.png")"

# Killed (SIGKILL, nothing to clean up) after a few frames, then resumed.
$A "$WS" --out "$TMP/full" --fps 24 >/dev/null 2>&1
$A "$WS" --out "$TMP/k" --fps 24 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1000); do
  [ -f "$TMP/k/canvas-00003.png" ] && break
  sleep 0.01
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
before=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["done"]))' "$TMP/k/animation.json")
expect 0 "resume the killed export" -- $A "$WS" --out "$TMP/k" --fps 24 --resume
rerendered=$(sed -n 's/.*: \([0-9]*\) frame(s) rendered.*/\1/p' "$TMP/err")
check "resume rendered only the missing frames ($rerendered of 24 after $before done)" test "$rerendered" -eq $((24 - before))
check "killed + resumed == uninterrupted" test "$(sums "$TMP/k")" = "$(sums "$TMP/full")"
check "no temporary files left" test -z "$(ls -A "$TMP/k" | grep -v -E '^(canvas-[0-9]{5}\.png|animation\.json)$')"

# A changed workspace (or other options) refuses --resume.
cp "$WS" "$TMP/ws.json"
expect 0 "export a copy" -- $A "$TMP/ws.json" --out "$TMP/c" --frames 0:2
sed -i 's/"phantom_size": 48/"phantom_size": 40/' "$TMP/ws.json"
expect 1 "resume after the workspace changed" -- $A "$TMP/ws.json" --out "$TMP/c" --frames 0:2 --resume
contains "$TMP/err" "the workspace file changed" "says the workspace changed"
expect 1 "resume with other options" -- $A "$WS" --out "$TMP/a" --size 32x32 --resume
contains "$TMP/err" "other options" "says the options changed"

expect 2 "unknown format" -- $A "$WS" --out "$TMP/x" --format avi
contains "$TMP/err" "choose one of png, mp4, webm, gif" "lists the formats"
expect 2 "frames outside the animation" -- $A "$WS" --out "$TMP/x" --frames 3:99
contains "$TMP/err" "frames 0 to 7" "names the frame range"
expect 2 "no --out" -- $A "$WS"
expect 1 "a workspace without an animation" -- $A "$SRC/workspaces/mip.json" --out "$TMP/x"
contains "$TMP/err" "no \"animation\" section" "says there is no animation"
expect 1 "mp4 without ffmpeg" -- env VOXFLOW_FFMPEG=/nonexistent/ffmpeg $A "$WS" --out "$TMP/noff" --format mp4
contains "$TMP/err" "no ffmpeg program" "says ffmpeg is missing"
check "the PNGs are still written without ffmpeg" test "$(ls "$TMP/noff"/canvas-*.png | wc -l)" -eq 8

if ! command -v ffmpeg >/dev/null || ! command -v ffprobe >/dev/null; then
  echo "skip: no ffmpeg/ffprobe, the video checks are skipped"
  finish
  exit 0
fi
frames_in() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
size_of() { ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0:s=x "$1"; }

expect 0 "mp4 at 95x63" -- $A "$WS" --out "$TMP/v" --format mp4 --size 95x63
check "ffprobe counts as many frames as PNGs" test "$(frames_in "$TMP/v/canvas.mp4")" -eq "$(ls "$TMP/v"/canvas-*.png | wc -l)"
check "95x63 comes out 96x64" test "$(size_of "$TMP/v/canvas.mp4")" = "96x64"
# PSNR in RGB of the decoded video against the PNGs (at 160x120: at 95x63
# the one-pixel vessels lose more than 1 dB to yuv420p's halved chroma alone).
expect 0 "mp4 at 160x120" -- $A "$WS" --out "$TMP/q" --format mp4 --size 160x120
ffmpeg -v error -i "$TMP/q/canvas.mp4" -vf format=rgb24 -f rawvideo -pix_fmt rgb24 "$TMP/video.rgb"
ffmpeg -v error -i "$TMP/q/canvas-%05d.png" -f rawvideo -pix_fmt rgb24 "$TMP/png.rgb"
python3 - "$TMP/video.rgb" "$TMP/png.rgb" <<'PY' || failures=$((failures + 1))
import math, sys
a, b = open(sys.argv[1], "rb").read(), open(sys.argv[2], "rb").read()
assert len(a) == len(b) and a, (len(a), len(b))
mse = sum((x - y) ** 2 for x, y in zip(a, b)) / len(a)
psnr = float("inf") if mse == 0 else 10 * math.log10(255 ** 2 / mse)
assert psnr >= 40, f"PSNR {psnr:.1f} dB < 40"
print(f"ok: decoded MP4 frames are {psnr:.1f} dB PSNR from the PNGs")
PY
expect 0 "webm" -- $A "$WS" --out "$TMP/w" --format webm
check "the WebM has every frame" test "$(frames_in "$TMP/w/canvas.webm")" -eq 8
expect 0 "gif" -- $A "$WS" --out "$TMP/g" --format gif
check "the GIF has every frame" test "$(frames_in "$TMP/g/canvas.gif")" -eq 8

# SIGINT: the current frame is finished, the video closed, exit 130.
$A "$WS" --out "$TMP/i" --format mp4 --fps 48 >"$TMP/out" 2>"$TMP/err" &
pid=$!
for _ in $(seq 1 500); do
  [ -f "$TMP/i/canvas-00002.png" ] && break
  sleep 0.01
done
kill -INT "$pid"
wait "$pid"
rc=$?
check "SIGINT exits 130 (got $rc)" test "$rc" -eq 130
check "the stopped export's MP4 is valid, one frame per PNG" \
  test "$(frames_in "$TMP/i/canvas.mp4")" -eq "$(ls "$TMP/i"/canvas-*.png | wc -l)"
check "it stopped early" test "$(ls "$TMP/i"/canvas-*.png | wc -l)" -lt 48
expect 0 "resume the stopped video" -- $A "$WS" --out "$TMP/i" --format mp4 --fps 48 --resume
check "the resumed MP4 has all 48 frames" test "$(frames_in "$TMP/i/canvas.mp4")" -eq 48
finish
