# Bad plugins in the editor: named on the command line or loaded by a
# script step, each is logged with its path and reason and the editor keeps
# running (the session's other steps work, the good plugin's types are there).
source "$(dirname "$0")/lib.sh"
LIB="$BIN/../lib"
export XDG_DATA_HOME="$TMP/xdg"
unset VOXFLOW_PLUGIN_PATH
printf 'not an ELF file\n' >"$TMP/libtext.so"
cat >"$TMP/plugins.txt" <<SCRIPT
add ImageInvert invert 40 40
fail plugin $LIB/libvoxflow-throwing-non-std-plugin.so
fail plugin $LIB/libvoxflow-bad-compiler-plugin.so
plugin $LIB/libvoxflow-conflicting-plugin.so
add ConflictProbe probe 40 160
add Canvas canvas 40 280
connect invert.image canvas.image
expect invert.amount 1.0
SCRIPT
session 0 "the editor goes on past bad plugins" "$TMP/plugins.txt" \
  --plugin /nonexistent/libmissing.so --plugin "$TMP/libtext.so" --plugin "$LIB/libvoxflow-no-entry-plugin.so" \
  --plugin "$LIB/libvoxflow-bad-abi-plugin.so" --plugin "$LIB/libvoxflow-throwing-plugin.so" --plugin "$PLUGIN"
contains "$TMP/log" "/nonexistent/libmissing.so' does not exist" "logs the missing file"
contains "$TMP/log" "$TMP/libtext.so" "logs the file that is not a library"
contains "$TMP/log" "exports no 'voxflow_module_entry'" "logs the library without an entry point"
contains "$TMP/log" "plugin ABI version" "logs the wrong ABI"
contains "$TMP/log" "failed on purpose" "logs the throwing registration"
contains "$TMP/log" "not a std::exception" "logs the registration that threw an int"
contains "$TMP/log" "C++ ABI" "logs the wrong compiler tag"
contains "$TMP/log" "processor type 'ImageInvert'" "logs the type conflict"
finish
