# Hostile "animation" sections and animate/render options: each is refused
# with what and where, in bounded time and memory, never a crash.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
BASE="$SRC/tests/cli/workspaces/animated-mip.json"
variant() {  # variant NAME PYTHON-EXPRESSION-ON-a: writes $TMP/NAME.json with the animation changed
  python3 - "$BASE" "$TMP/$1.json" "$2" <<'PY'
import json, sys
ws = json.load(open(sys.argv[1]))
a = ws["animation"]
exec(sys.argv[3])
json.dump(ws, open(sys.argv[2], "w"))
PY
}

variant frames 'a["duration"] = 1e300; a["fps"] = 1000'
refused 1 200 20 "1e300 s at 1000 fps" -- "$VOXFLOW" validate "$TMP/frames.json"
contains "$TMP/err" "/animation/duration: duration times fps is more than 1000000 frames" "says the frame limit"

variant keys 'a["tracks"][1]["keys"] = [{"time": i * 1e-5, "value": [i % 2, 0, 0, 1]} for i in range(100000)]'
refused 0 400 30 "a colour track of 100,000 keys" -- "$VOXFLOW" validate "$TMP/keys.json"

variant tf 'a["tracks"].append({"target": "raycaster.transfer_function", "keys": [{"time": t, "value": [{"pos": p / 4000.0, "color": [1, 1, 1, (p % 7) / 7.0]} for p in range(4001)]} for t in (0, 0.5, 1)]})'
refused 0 400 60 "transfer functions of 4,001 keys each, blended" -- "$VOXFLOW" animate "$TMP/tf.json" --out "$TMP/tf" --frames 0:1 --size 16x16

variant shapes 'a["tracks"][0]["keys"][1]["value"] = "not a camera"; a["tracks"][1]["keys"][0]["value"] = [1, 2]; a["time"] = {"frames_per_step": 0}'
refused 1 200 20 "values of the wrong shape and a zero frames_per_step" -- "$VOXFLOW" validate "$TMP/shapes.json"
contains "$TMP/err" "/animation/tracks/0/keys/1/value (track 'raycaster.camera')" "names the camera key"
contains "$TMP/err" "/animation/tracks/1/keys/0/value (track 'background.color'): expected a colour" "names the colour key"
contains "$TMP/err" "/animation/time/frames_per_step" "names frames_per_step"

refused 2 200 20 "render --frame past int" -- "$VOXFLOW" render "$BASE" --frame 99999999999 --out "$TMP/x"
contains "$TMP/err" "--frame expects a frame number" "says what --frame takes"
refused 2 200 20 "animate --fps nan" -- "$VOXFLOW" animate "$BASE" --fps nan --out "$TMP/x"
refused 1 200 20 "animate --fps that leaves no frame" -- "$VOXFLOW" animate "$BASE" --fps 0.001 --out "$TMP/x"
contains "$TMP/err" "the animation has no frames" "says there are no frames"
refused 2 200 20 "animate --resume=1" -- "$VOXFLOW" animate "$BASE" --resume=1 --out "$TMP/x"
printf 'not json' >"$TMP/bad-manifest.json"
mkdir -p "$TMP/m" && cp "$TMP/bad-manifest.json" "$TMP/m/animation.json"
refused 1 200 20 "a malformed manifest with --resume" -- "$VOXFLOW" animate "$BASE" --out "$TMP/m" --resume
contains "$TMP/err" "animation.json is malformed" "names the manifest"
finish
