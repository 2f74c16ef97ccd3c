#!/usr/bin/env bash
# The plugin SDK as a new user meets it (issue 10), from an existing build:
#   install into a temporary prefix (and move it: RUNPATHs are relative),
#   scaffold a processor of each kind outside the tree, build it against the
#   prefix and run its test, list it with `voxflow processors --plugin`, find
#   it through the install and user plugin folders, build the out-of-tree
#   example (examples/depth_darkening), run its test and render its
#   workspace, then build the .deb, unpack it into a scratch root (dpkg -x)
#   and run `voxflow --version` and a render from there.
# Arguments: BIN (build/bin) SRC (the repository) BUILD (the build folder).
# Prints the seconds each stage took.
source "$(dirname "$0")/../cli/lib.sh"
BUILD="$3"
GEN=()
command -v ninja >/dev/null && GEN=(-G Ninja)
stage_start=$SECONDS
stage() {
  echo "time: $1 took $((SECONDS - stage_start)) s"
  stage_start=$SECONDS
}
# A project built by the test must not pick up the user's plugins.
export XDG_DATA_HOME="$TMP/xdg"
unset VOXFLOW_PLUGIN_PATH

# --- install, then move the tree
expect 0 "cmake --install into a prefix" -- cmake --install "$BUILD" --prefix "$TMP/installed"
mv "$TMP/installed" "$TMP/prefix"
P="$TMP/prefix"
V="$P/bin/voxflow"
for f in bin/voxflow lib/cmake/voxflow/voxflowConfig.cmake lib/cmake/voxflow/voxflowConfigVersion.cmake \
         lib/cmake/voxflow/VoxflowPlugin.cmake lib/cmake/voxflow/EmbedShadersScript.cmake \
         include/voxflow/graph/processor.h include/voxflow/plugin/module.h include/voxflow/ports/image_port.h \
         include/voxflow/processors/standard_modules.h share/voxflow/shaders/volume/raycaster/raycaster.frag; do
  if [ -e "$P/$f" ]; then echo "ok: installed $f"; else echo "FAIL: $f not installed"; failures=$((failures + 1)); fi
done
expect 0 "voxflow --version from the moved prefix" -- "$V" --version
contains "$TMP/out" "voxflow 0.3.0" "prints the version"
contains "$TMP/out" "plugin ABI " "prints the plugin ABI number"
contains "$TMP/out" "compiler ABI tag " "prints the compiler ABI tag"
contains "$TMP/out" "renderer " "prints the renderer line"
if readelf -d "$P/bin/voxflow" | grep 'RUNPATH.*\$ORIGIN/\.\./lib' >/dev/null; then echo "ok: relative RUNPATH"
else echo "FAIL: voxflow has no relative RUNPATH"; failures=$((failures + 1)); fi
stage install

# --- scaffold each kind, build against the prefix, run its test
for kind in volume image render; do
  name="Sdk${kind^}Probe"
  snake="sdk_${kind}_probe"
  dir="$TMP/scaffold-$kind"
  expect 0 "new-processor --kind $kind" -- "$V" new-processor "$name" --kind "$kind" --dir "$dir"
  expect 0 "configure the $kind scaffold against the prefix" -- \
    cmake -S "$dir" -B "$dir/build" "${GEN[@]}" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_BUILD_TYPE=Release
  expect 0 "build the $kind scaffold" -- cmake --build "$dir/build" -j2
  expect 0 "the $kind scaffold's test passes" -- ctest --test-dir "$dir/build" --output-on-failure
  grep -q "Skipped\|SKIPPED" "$TMP/out" && echo "note: the $kind scaffold's test was skipped (no GL)"
  expect 0 "voxflow processors --plugin lists the $kind scaffold" -- \
    "$V" processors --plugin "$dir/build/lib$snake.so"
  contains "$TMP/out" "\"$name\"" "$name is listed"
  stage "scaffold $kind"
done
# --- scaffold a reader module, build it against the prefix, run its test
RD="$TMP/scaffold-reader"
expect 0 "new-reader" -- "$V" new-reader SdkProbeReader --extension .sdkvol --dir "$RD"
expect 0 "configure the reader scaffold against the prefix" -- \
  cmake -S "$RD" -B "$RD/build" "${GEN[@]}" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_BUILD_TYPE=Release
expect 0 "build the reader scaffold" -- cmake --build "$RD/build" -j2
expect 0 "the reader scaffold's test passes" -- ctest --test-dir "$RD/build" --output-on-failure
expect 0 "voxflow formats --plugin lists the scaffolded reader" -- "$V" formats --plugin "$RD/build/libsdk_probe_reader.so"
contains "$TMP/out" '".sdkvol"' "its extension is listed"
contains "$TMP/out" '"module": "sdk_probe_reader"' "under its module"
expect 2 "new-reader without --extension" -- "$V" new-reader NoExt --dir "$TMP/noext"
stage "scaffold reader"
expect 1 "new-processor into a folder that is not empty" -- "$V" new-processor Again --dir "$TMP/scaffold-volume"
expect 2 "new-processor with a bad name" -- "$V" new-processor "not-a-class" --dir "$TMP/bad"

# --- the plugin folders: install, then user
PLUGIN_SO="$TMP/scaffold-volume/build/libsdk_volume_probe.so"
cp "$PLUGIN_SO" "$P/lib/voxflow/plugins/"
expect 0 "voxflow plugins finds it in <prefix>/lib/voxflow/plugins" -- "$V" plugins
contains "$TMP/out" "(install): SdkVolumeProbe" "loaded from the install folder"
rm "$P/lib/voxflow/plugins/libsdk_volume_probe.so"
mkdir -p "$XDG_DATA_HOME/voxflow/plugins"
cp "$PLUGIN_SO" "$XDG_DATA_HOME/voxflow/plugins/"
expect 0 "voxflow plugins finds it in \$XDG_DATA_HOME/voxflow/plugins" -- "$V" plugins
contains "$TMP/out" "(user): SdkVolumeProbe" "loaded from the user folder"
expect 0 "processors says which file a type came from" -- "$V" processors
contains "$TMP/out" "\"file\": \"$XDG_DATA_HOME/voxflow/plugins/libsdk_volume_probe.so\"" "the type's file is recorded"
# Development mode: with the old copy still in the user folder, a fresh
# build named by --plugin wins (and the skipped copy is named).
sed -i 's/"Volume Operation",/"Volume Operation FRESH",/' "$TMP/scaffold-volume/sdk_volume_probe.cpp"
expect 0 "rebuild the volume scaffold after an edit" -- cmake --build "$TMP/scaffold-volume/build" -j2
expect 0 "processors --plugin with an installed copy in the user folder" -- "$V" processors --plugin "$PLUGIN_SO"
contains "$TMP/out" '"Volume Operation FRESH"' "the fresh build's type is the one registered"
contains "$TMP/err" "using $PLUGIN_SO (--plugin), not the copy $XDG_DATA_HOME/voxflow/plugins/libsdk_volume_probe.so" \
  "the warning names the build used and the copy skipped"
rm -r "$XDG_DATA_HOME/voxflow"
stage "plugin folders"

# --- the out-of-tree example
DD="$TMP/depth_darkening"
expect 0 "configure examples/depth_darkening against the prefix" -- \
  cmake -S "$SRC/examples/depth_darkening" -B "$DD" "${GEN[@]}" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_BUILD_TYPE=Release
expect 0 "build the example" -- cmake --build "$DD" -j2
expect 0 "the example's test passes" -- ctest --test-dir "$DD" --output-on-failure
DDSO="$DD/libvoxflow_depth_darkening.so"
expect 0 "voxflow processors --plugin lists DepthDarkening" -- "$V" processors --plugin "$DDSO"
contains "$TMP/out" '"DepthDarkening"' "DepthDarkening is listed"
WS="$SRC/examples/depth_darkening/vessels-depth-darkening.json"
expect 0 "render the example's workspace" -- "$V" render "$WS" --plugin "$DDSO" --out "$TMP/dd-out" --size 192x192
expect 0 "render it without darkening" -- \
  "$V" render "$WS" --plugin "$DDSO" --out "$TMP/dd-plain" --size 192x192 --set darkening.strength=0
if [ -s "$TMP/dd-out/canvas.png" ] && ! cmp -s "$TMP/dd-out/canvas.png" "$TMP/dd-plain/canvas.png"; then
  echo "ok: the darkened rendering differs from the plain one"
else
  echo "FAIL: no darkened rendering, or it equals the plain one"; failures=$((failures + 1))
fi
expect 1 "the example's workspace without its plugin" -- "$V" render "$WS" --out "$TMP/dd-none"
contains "$TMP/err" "DepthDarkening" "names the missing type"
stage "example"

# --- a module from outside the tree: a reader of a made-up format and a
# migration of its processor (examples/voxtext_module)
VX="$TMP/voxtext"
expect 0 "configure examples/voxtext_module against the prefix" -- \
  cmake -S "$SRC/examples/voxtext_module" -B "$VX" "${GEN[@]}" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_BUILD_TYPE=Release
expect 0 "build the voxtext module" -- cmake --build "$VX" -j2
expect 0 "the voxtext module's test passes (reader, VolumeSource, migration)" -- ctest --test-dir "$VX" --output-on-failure
VXSO="$VX/libvoxflow_voxtext.so"
expect 0 "voxflow formats --plugin lists the made-up format" -- "$V" formats --plugin "$VXSO"
contains "$TMP/out" '"name": "voxtext"' "the voxtext reader is listed"
contains "$TMP/out" '"module": "voxtext"' "with its module"
contains "$TMP/out" '"module": "medical_io"' "beside the standard readers and theirs"
expect 0 "voxflow info reads the made-up format through the module" -- \
  "$V" info "$SRC/examples/voxtext_module/scan.vxt" --plugin "$VXSO" --quiet
contains "$TMP/out" '"format": "voxtext"' "info names the format"
contains "$TMP/out" '"max": 11' "info reads the values"
expect 0 "voxflow plugins lists the module with its version" -- "$V" plugins --plugin "$VXSO"
contains "$TMP/out" "voxtext  2  (" "the module and its version"
expect 0 "render the version-1 workspace: VolumeSource reads .vxt, the old 'gain' is migrated" -- \
  "$V" render "$SRC/examples/voxtext_module/scaled-v1.json" --plugin "$VXSO" --out "$TMP/vx-out"
[ -s "$TMP/vx-out/canvas.png" ] && echo "ok: rendered" || { echo "FAIL: no image"; failures=$((failures + 1)); }
expect 0 "validate the version-1 workspace" -- "$V" validate "$SRC/examples/voxtext_module/scaled-v1.json" --plugin "$VXSO"
stage "module"

# --- the Debian package
if command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null; then
  expect 0 "cpack builds the .deb" -- cpack -G DEB --config "$BUILD/CPackConfig.cmake" -B "$TMP/deb"
  DEB="$TMP/deb/voxflow_0.3.0_amd64.deb"
  if [ -f "$DEB" ]; then echo "ok: $(basename "$DEB") built"; else echo "FAIL: no $DEB"; ls "$TMP/deb"; failures=$((failures + 1)); fi
  expect 0 "read the package's Depends" -- dpkg-deb -f "$DEB" Depends
  contains "$TMP/out" "libpng" "Depends come from shlibdeps (libpng)"
  contains "$TMP/out" "libc6" "Depends come from shlibdeps (libc6)"
  expect 0 "dpkg -x into a scratch root" -- dpkg -x "$DEB" "$TMP/debroot"
  expect 0 "voxflow --version from the scratch root" -- "$TMP/debroot/usr/bin/voxflow" --version
  contains "$TMP/out" "voxflow 0.3.0" "the packaged voxflow runs"
  expect 0 "render from the scratch root" -- \
    "$TMP/debroot/usr/bin/voxflow" render "$SRC/workspaces/isosurface.json" --size 96x96 --out "$TMP/deb-out"
  [ -s "$TMP/deb-out/canvas.png" ] && echo "ok: rendered from the package" || { echo "FAIL: no image"; failures=$((failures + 1)); }
  abi=$("$V" --version | sed -n 's/.*plugin ABI \([0-9]*\).*/\1/p')
  expect 0 "read the package's Provides" -- dpkg-deb -f "$DEB" Provides
  contains "$TMP/out" "voxflow-plugin-abi-$abi" "Voxflow's package provides its plugin ABI"
  # The scaffold's packaging recipe: a stripped plugin .deb that depends on that ABI.
  SV="$TMP/scaffold-volume"
  expect 0 "cpack builds the scaffold's plugin .deb" -- cpack -G DEB --config "$SV/build/CPackConfig.cmake" -B "$TMP/plugin-deb"
  PDEB=$(ls "$TMP"/plugin-deb/voxflow-plugin-sdk-volume-probe_*.deb 2>/dev/null | head -1)
  if [ -n "$PDEB" ]; then echo "ok: $(basename "$PDEB") built"; else echo "FAIL: no plugin .deb"; ls "$TMP/plugin-deb"; failures=$((failures + 1)); fi
  expect 0 "read the plugin package's Depends" -- dpkg-deb -f "$PDEB" Depends
  contains "$TMP/out" "voxflow-plugin-abi-$abi" "the plugin depends on the ABI it was built for"
  expect 0 "dpkg -x the plugin into the same scratch root" -- dpkg -x "$PDEB" "$TMP/debroot"
  PINST="$TMP/debroot/usr/lib/voxflow/plugins/libsdk_volume_probe.so"
  sections=$(readelf -S "$PINST" 2>&1 || true)
  if [ -f "$PINST" ] && [[ "$sections" != *.symtab* && "$sections" != *.debug_info* ]]; then echo "ok: the packaged plugin is stripped ($(stat -c %s "$PINST") bytes)"
  else echo "FAIL: no stripped plugin at $PINST"; failures=$((failures + 1)); fi
  expect 0 "the packaged voxflow finds the packaged plugin" -- "$TMP/debroot/usr/bin/voxflow" plugins
  contains "$TMP/out" "(install): SdkVolumeProbe" "loaded from /usr/lib/voxflow/plugins"
  stage "deb"
else
  echo "FAIL: dpkg-deb/dpkg-shlibdeps missing (install dpkg-dev)"; failures=$((failures + 1))
fi
finish
