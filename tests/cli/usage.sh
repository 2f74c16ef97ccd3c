# Usage errors exit 2 with a message; --help exits 0.
source "$(dirname "$0")/lib.sh"
expect 2 "no command" -- "$VOXFLOW"
expect 2 "unknown command" -- "$VOXFLOW" frobnicate
contains "$TMP/err" "unknown command 'frobnicate'" "names the unknown command"
expect 0 "--help" -- "$VOXFLOW" --help
contains "$TMP/out" "render WORKSPACE" "help lists render"
for cmd in render batch validate processors info plugins new-processor; do
  expect 0 "$cmd --help" -- "$VOXFLOW" "$cmd" --help
  contains "$TMP/out" "usage: voxflow $cmd" "$cmd help shows its usage"
done
expect 2 "validate without a workspace" -- "$VOXFLOW" validate
expect 2 "render with an unknown option" -- "$VOXFLOW" render x.json --colour red
contains "$TMP/err" "unknown option '--colour'" "names the unknown option"
expect 2 "render with a bad size" -- "$VOXFLOW" render x.json --size 12by4
contains "$TMP/err" "WIDTHxHEIGHT" "explains the size format"
expect 2 "option without its value" -- "$VOXFLOW" render x.json --out
expect 0 "missing plugin file (reported, not fatal)" -- "$VOXFLOW" processors --plugin /nonexistent/libx.so
contains "$TMP/err" "does not exist" "says the plugin file does not exist"
finish
