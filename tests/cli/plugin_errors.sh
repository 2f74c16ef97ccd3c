# Bad plugins on the command line: each is reported with its path and the
# reason, and the command goes on without it; a render fails (exit 1) only
# when the workspace needs a type that did not load. Also: `voxflow plugins`
# and a type conflict between two plugins (first wins, both files named).
source "$(dirname "$0")/lib.sh"
LIB="$BIN/../lib"
export XDG_DATA_HOME="$TMP/xdg"
unset VOXFLOW_PLUGIN_PATH
printf 'not an ELF file\n' > "$TMP/libtext.so"

check_refused() {  # FILE REASON DESCRIPTION
  expect 0 "processors with $3" -- "$VOXFLOW" processors --plugin "$1"
  contains "$TMP/err" "$1" "$3: names the file"
  contains "$TMP/err" "$2" "$3: says why"
  contains "$TMP/out" '"RayCaster"' "$3: still lists the standard processors"
}
check_refused /nonexistent/libmissing.so "does not exist" "a missing plugin file"
check_refused "$TMP/libtext.so" "cannot load plugin" "a file that is not a shared library"
check_refused "$LIB/libvoxflow-no-entry-plugin.so" "exports no 'voxflow_module_entry'" "a library without the entry point"
check_refused "$LIB/libvoxflow-bad-abi-plugin.so" "plugin ABI version" "a wrong plugin ABI"
check_refused "$LIB/libvoxflow-previous-abi-plugin.so" "built for plugin ABI version 1 (Voxflow 0.2" "a plugin of the previous ABI"
check_refused "$LIB/libvoxflow-bad-compiler-plugin.so" "C++ ABI" "a wrong compiler ABI tag"
check_refused "$LIB/libvoxflow-throwing-plugin.so" "failed on purpose" "a registration that throws"
check_refused "$LIB/libvoxflow-throwing-non-std-plugin.so" "not a std::exception" "a registration that throws an int"

# A bad plugin beside a good one: the workspace renders.
expect 0 "render with a bad and a good plugin" -- "$VOXFLOW" render "$SRC/tests/cli/workspaces/plugin-invert-render.json" \
  --plugin "$LIB/libvoxflow-bad-abi-plugin.so" --plugin "$PLUGIN" --out "$TMP/render" --size 64x64
contains "$TMP/err" "libvoxflow-bad-abi-plugin.so" "the bad one is reported"
# The plugin the workspace needs is the bad one: exit 1, naming the type.
expect 1 "render when the needed plugin is refused" -- "$VOXFLOW" render "$SRC/tests/cli/workspaces/plugin-invert-render.json" \
  --plugin "$TMP/libtext.so" --out "$TMP/render2" --size 64x64
contains "$TMP/err" "$TMP/libtext.so" "the refused plugin is named"
contains "$TMP/err" "ImageInvert" "the missing type is named"
expect 1 "validate when the needed plugin is refused" -- "$VOXFLOW" validate \
  "$SRC/tests/cli/workspaces/plugin-invert.json" --plugin "$LIB/libvoxflow-throwing-plugin.so"

# voxflow plugins: the search path and what became of each file.
expect 0 "voxflow plugins" -- env VOXFLOW_PLUGIN_PATH="$LIB/libvoxflow-bad-abi-plugin.so" \
  "$VOXFLOW" plugins --plugin "$PLUGIN"
contains "$TMP/out" "install  " "lists the install folder"
contains "$TMP/out" "$XDG_DATA_HOME/voxflow/plugins (does not exist)" "lists the user folder"
contains "$TMP/out" "refused  " "lists the refused plugin"
contains "$TMP/out" "(VOXFLOW_PLUGIN_PATH): " "says where the refused one was found"
contains "$TMP/out" "loaded  example  " "lists the loaded plugin by name"
contains "$TMP/out" "(--plugin): ImageInvert" "with its types"

# Two plugins registering one type: the first wins, the run goes on.
expect 0 "two plugins with one type" -- "$VOXFLOW" processors --plugin "$PLUGIN" \
  --plugin "$LIB/libvoxflow-conflicting-plugin.so"
contains "$TMP/err" "processor type 'ImageInvert'" "the conflict names the type"
contains "$TMP/err" "libvoxflow-example-plugin.so" "the conflict names the first file"
contains "$TMP/err" "libvoxflow-conflicting-plugin.so" "the conflict names the second file"
contains "$TMP/out" '"ConflictProbe"' "the second plugin's other type is registered"
python3 - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
types = {p["type"]: p for p in json.load(open(sys.argv[1]))}
assert types["ImageInvert"]["origin"] == "example", types["ImageInvert"]
assert types["ImageInvert"]["file"].endswith("libvoxflow-example-plugin.so")
print("ok: the first registration of ImageInvert won")
PY
finish
