# Real X input for the editor tests (sourced after lib.sh): an Xvfb server
# of the test's own, the editor's --ui-map read as a user looks before
# clicking, and xdotool moves, clicks, drags and key chords. Used by the
# tests that must see what a script cannot (real_input.sh, ...).
# The caller starts the editor with `--ui-map "$MAP"`, sets editor_pid to
# its process and WIN=$(window).

# start_x_server: one X server of our own for the editor and xdotool;
# stopped, with the editor, when the test exits.
start_x_server() {
  for attempt in 1 2 3; do
    display=$((100 + RANDOM % 3000))
    Xvfb ":$display" -screen 0 1600x1000x24 -nolisten tcp >"$TMP/xvfb.log" 2>&1 &
    xvfb_pid=$!
    for _ in $(seq 50); do
      [ -e "/tmp/.X11-unix/X$display" ] && break
      sleep 0.1
    done
    kill -0 "$xvfb_pid" 2>/dev/null && [ -e "/tmp/.X11-unix/X$display" ] && break
  done
  export DISPLAY=":$display"
  trap stop_all EXIT
}
editor_pid=""
stop_all() {
  [ -n "$editor_pid" ] && kill "$editor_pid" 2>/dev/null
  kill "$xvfb_pid" 2>/dev/null
  rm -rf "$TMP"
}
MAP="$TMP/map.json"

# map EXPRESSION: a Python expression over the map `m` (waits for the file).
map() {
  python3 -c '
import json, sys, time
for _ in range(100):
    try:
        m = json.load(open(sys.argv[1])); break
    except Exception: time.sleep(0.05)
print(eval(sys.argv[2]))' "$MAP" "$1"
}
# wait_for EXPRESSION [SECONDS]: until the expression over the map is true.
wait_for() {
  local limit=$(( ${2:-30} * 5 ))
  for _ in $(seq "$limit"); do
    [ "$(map "$1" 2>/dev/null)" = True ] && return 0
    kill -0 "$editor_pid" 2>/dev/null || break  # the editor is gone: no use waiting
    sleep 0.1
  done
  echo "FAIL: timed out waiting for: $1 (editor log: $(tail -1 "$TMP/log"))"
  failures=$((failures + 1))
  return 1
}
centre() { map "' '.join(str(int(v)) for v in ((m['targets']['$1'][0]+m['targets']['$1'][2])/2, (m['targets']['$1'][1]+m['targets']['$1'][3])/2))"; }
# steady NAME: waits until the named widget is drawn in the same place twice
# in a row, then prints its centre: a window or panel that just appeared is
# laid out over a frame or two (a dialog is centred once its size is known),
# and a click at where it was first drawn misses.
steady() {
  local last="" now
  for _ in $(seq 50); do
    now=$(centre "$1")
    [ -n "$now" ] && [ "$now" = "$last" ] && { echo "$now"; return 0; }
    last=$now
    sleep 0.2
  done
  echo "$last"
}
point() { map "' '.join(str(int(v)) for v in m['$1']['$2'])"; }
window() { xdotool search --sync --name "Voxflow editor" | head -1; }
move() { xdotool mousemove --window "$WIN" "$1" "$2"; sleep 0.06; }
click() { move "$1" "$2"; xdotool click 1; sleep 0.15; }
# drag X0 Y0 X1 Y1: press, move there in steps (frames see each), release.
drag() {
  move "$1" "$2"
  xdotool mousedown 1
  sleep 0.1
  for i in 1 2 3 4 5 6 7 8 9 10; do
    move $(( $1 + ($3 - $1) * i / 10 )) $(( $2 + ($4 - $2) * i / 10 ))
  done
  sleep 0.1
  xdotool mouseup 1
  sleep 0.2
}
# Keys go to the window under the pointer (no window manager: the X
# server's focus follows the pointer); --window would send synthetic events.
# A chord is held for a moment as a hand holds it: Dear ImGui 1.86 reads
# the keys once a frame, so a press and release within one is not seen.
keys() {
  local chord k
  for chord in "$@"; do
    IFS=+ read -r -a k <<<"$chord"
    xdotool keydown "${k[@]}"
    sleep 0.15
    xdotool keyup $(printf '%s\n' "${k[@]}" | tac)
    sleep 0.2
  done
}
type_text() { xdotool type --delay 15 "$1"; sleep 0.1; }

# export_canvas NAME: exports the canvas "canvas" through its button and the
# Export dialog (into the editor's folder, $TMP) and keeps it as $TMP/NAME.
export_canvas() {
  rm -f "$TMP/canvas.png"
  read -r x y <<<"$(steady canvas-export:canvas)"
  click "$x" "$y"
  wait_for "'dialog:Export' in m['targets']" && { read -r x y <<<"$(steady dialog:Export)"; click "$x" "$y"; }
  for _ in $(seq 600); do [ -s "$TMP/canvas.png" ] && break; sleep 0.1; done  # a loaded machine renders slowly
  cp "$TMP/canvas.png" "$TMP/$1" 2>/dev/null
}

# untick_label_and_save WS NODE BOX READY: opens WS in the editor, exports
# the canvas as before.png, selects NODE with a click, clicks the label row
# target BOX once the panel lists it and READY (a further target that must be
# listed), waits for the new picture, exports it as after.png, saves with
# Ctrl+S and quits with Ctrl+Q (the label panel tests' session).
untick_label_and_save() {
  start_x_server
  (cd "$TMP" && exec "$EDITOR" "$1" --ui-map "$MAP") >"$TMP/log" 2>&1 &
  editor_pid=$!
  WIN=$(window)
  wait_for "'$2' in m['nodes'] and m['status'].get('canvas') == 'ready' and 'canvas-export:canvas' in m['targets']" 120 ||
    { tail "$TMP/log"; finish; }
  export_canvas before.png
  check "the canvas was exported before the change" test -s "$TMP/before.png"
  read -r x y <<<"$(point nodes "$2")"
  click "$x" "$y"
  wait_for "m['selected'] == '$2' and '$3' in m['targets'] and '$4' in m['targets']" &&
    { read -r x y <<<"$(steady "$3")"; click "$x" "$y"; }
  wait_for "m['dirty']"
  sleep 0.5
  wait_for "m['status'].get('$2') == 'ready' and m['status'].get('canvas') == 'ready'" 120
  export_canvas after.png
  check "the canvas was exported after the change" test -s "$TMP/after.png"
  keys ctrl+s
  wait_for "not m['dirty']"
  keys ctrl+q
  for _ in $(seq 50); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.1; done
  check "Ctrl+Q quit the saved workspace" bash -c "! kill -0 $editor_pid 2>/dev/null"
  editor_pid=""
}
