#!/usr/bin/env bash
# The RayCaster benchmark against its floor (the bare R8 loop) and its peer
# (VTK's vtkGPUVolumeRayCastMapper), in one run, as one table
# (docs/performance.md, "The VTK peer"). Not part of CI or ctest.
#
#   scripts/bench.sh [--rounds N]        (default 5; or ROUNDS=N)
#
# 1. Installs what is missing with apt-get (libvtk9-dev, xvfb, xauth and
#    Mesa's GLX driver; as root or through sudo) and says so. VTK is a
#    benchmark dependency only: scripts/install-deps.sh does not install it.
# 2. Configures build/ with -DVOXFLOW_BUILD_BENCH=ON -DVOXFLOW_BUILD_VTK_PEER=ON
#    (both off by default) and builds bench_raycaster, bench_vtk_peer and the
#    EXTRA_BENCHES.
# 3. Prints the date and load average (warns when it is above 0.5: the
#    figures of docs/performance.md must come from an idle machine), runs
#    ROUNDS rounds, each one `bench_raycaster --rounds 1` and one
#    `bench_vtk_peer --rounds 1` (under xvfb-run: VTK needs an X display),
#    both appending to one TSV, then the EXTRA_BENCHES once each, then prints
#    one markdown table, best of rounds per case, and the date and load
#    average again. Images of both renderers land in build/bench-images/
#    (raycaster-<case>.png, vtk-<case>.png), logs in build/bench-logs/.
#
# Below the cases the table has rows of ratios with their targets: empty-space
# skipping frame against frame (vessels against the bare loop, the heart
# against itself without skipping), then the EXTRA_BENCHES' rows.
#
# TSV lines (build/bench-logs/bench.tsv):
#   <case>\t<wall ms>\t<cpu ms>\t<samples>    bench_raycaster (bare loops and RayCaster cases)
#   vtk <case>\t<wall ms>\t<cpu ms>           bench_vtk_peer
#   extra <case>\t<value>\t<target>           any bench: a row of its own, value and target as text
set -euo pipefail
cd "$(dirname "$0")/.."

# Other benchmarks to run after the rounds, each printing its own table. An
# entry is a ninja target (also the binary's name in build/bin, built here)
# or a script's path (with a /, run with bash from the repository root), and
# its arguments; @TSV@ in the arguments becomes the TSV's path (also given
# as $BENCH_TSV), where `extra` lines join the table. EXTRA_TARGETS: more
# ninja targets to build (what the scripts need), e.g.
#   EXTRA_BENCHES=("bench_cheap_paths --tsv @TSV@" "bench/editor_drag.sh --tsv @TSV@")
#   EXTRA_TARGETS=(voxflow-editor)
EXTRA_BENCHES=(
  "bench_cheap_paths --tsv @TSV@"
  "bench/editor_drag.sh build/bin --tsv @TSV@"
  "bench/python_render.sh --tsv @TSV@"
  "bench_geometry --rounds 3"
  "bench_multichannel --rounds 3 --tsv @TSV@"
  "bench_labels --rounds 3 --tsv @TSV@"
  "bench/reader_load.sh"
  "bench_reader_load --rounds 5"
  "bench/reader_peers.sh --tsv @TSV@"
)
EXTRA_TARGETS=(
  voxflow voxflow-editor bench_render_path voxflow_python_module bench_dicom_peer
)

ROUNDS="${ROUNDS:-5}"
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) [ $# -ge 2 ] || { echo "usage: $0 [--rounds N]" >&2; exit 2; }; ROUNDS="$2"; shift 2 ;;
    -h|--help) sed -n '2,26p' "$0"; exit 0 ;;
    *) echo "usage: $0 [--rounds N]" >&2; exit 2 ;;
  esac
done
case "$ROUNDS" in ''|*[!0-9]*|0) echo "$0: --rounds wants a positive number, not '$ROUNDS'" >&2; exit 2 ;; esac

# --- 1. what the VTK peer needs --------------------------------------------
needed=(libvtk9-dev xvfb xauth libglx-mesa0 libgl1-mesa-dri)
missing=()
for p in "${needed[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bench.sh: installing ${missing[*]} with apt-get (benchmark only; VTK is large, several hundred MB)"
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null ||
      { echo "$0: not root and no sudo: install ${missing[*]} (apt-get) and run again" >&2; exit 1; }
    sudo=(sudo)
  fi
  if ! "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"; then
    "${sudo[@]}" apt-get update
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
  fi
fi

# --- 2. build --------------------------------------------------------------
# The options stay in build/'s cache for scripts/build.sh, which is called
# with the same build type and interpreter so that it does not reconfigure.
python=()
[ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" "${python[@]}" \
  -DVOXFLOW_BUILD_BENCH=ON -DVOXFLOW_BUILD_VTK_PEER=ON >/dev/null
extra_targets=("${EXTRA_TARGETS[@]}")
for entry in "${EXTRA_BENCHES[@]}"; do
  read -r target _ <<<"$entry"
  [[ "$target" == */* ]] || extra_targets+=("$target")
done
bash scripts/build.sh bench_raycaster bench_vtk_peer "${extra_targets[@]}"
[ -x build/bin/bench_vtk_peer ] || { echo "$0: build/bin/bench_vtk_peer was not built (is VTK 9 found?)" >&2; exit 1; }

images="$PWD/build/bench-images"
logs="$PWD/build/bench-logs"
tsv="$logs/bench.tsv"
mkdir -p "$images" "$logs"
: >"$tsv"
export BENCH_TSV="$tsv"

load() { cut -d' ' -f1-3 /proc/loadavg; }
stamp() { echo "$1: $(date -u '+%Y-%m-%d %H:%M:%S UTC'), load average $(load) ($(nproc) cores)"; }

# --- 3. run ----------------------------------------------------------------
stamp "start"
if awk -v l="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN { exit !(l > 0.5) }'; then
  cat >&2 <<EOF

  ###########################################################################
  ##  WARNING: the load average is $(load), above 0.5: the machine is not idle.
  ##  These figures are NOT the idle figures docs/performance.md needs; note
  ##  the load average next to any of them you keep.
  ###########################################################################

EOF
fi

for ((r = 1; r <= ROUNDS; ++r)); do
  build/bin/bench_raycaster --rounds 1 --tsv "$tsv" --images "$images" >"$logs/raycaster-$r.txt" 2>&1 ||
    { cat "$logs/raycaster-$r.txt" >&2; echo "$0: bench_raycaster failed (log above)" >&2; exit 1; }
  xvfb-run -a -s "-screen 0 1024x768x24" build/bin/bench_vtk_peer --rounds 1 --tsv "$tsv" --images "$images" \
    >"$logs/vtk-$r.txt" 2>&1 ||
    { cat "$logs/vtk-$r.txt" >&2; echo "$0: bench_vtk_peer failed (log above)" >&2; exit 1; }
  if [ "$r" -eq 1 ]; then  # which GL each renderer got (both must be llvmpipe on the target machine)
    { grep -h '^GL:' "$logs/raycaster-1.txt" || true; } | sed 's/^/bench_raycaster /'
    { grep -h '^GL:\|^mapper:' "$logs/vtk-1.txt" || true; } | sed 's/^/bench_vtk_peer  /'
  fi
  echo "round $r/$ROUNDS done, load average $(load)"
done

for entry in "${EXTRA_BENCHES[@]}"; do
  read -r target args <<<"$entry"
  echo
  echo "== $target"
  # shellcheck disable=SC2086  # the arguments are words on purpose
  if [[ "$target" == */* ]]; then bash "$target" ${args//@TSV@/$tsv}
  else "build/bin/$target" ${args//@TSV@/$tsv}
  fi
done

# --- the table -------------------------------------------------------------
echo
echo "Best of $ROUNDS rounds, 256^3 heart phantom, 512 x 512 (vs bare: time per sample / the bare R8 loop's;"
echo "vs VTK: frame time / VTK's frame time of the same picture; each by wall and by process CPU time):"
echo
awk -F'\t' '
  function x(v) { return sprintf("%.2fx", v) }
  function ms(v) { return sprintf("%.1f ms", v) }
  function verdict(limit, a, b) { return sprintf("<= %.2fx, %s", limit, (a <= limit && b <= limit) ? "met" : "missed") }
  {
    if ($1 ~ /^extra /) { name = substr($1, 7); if (!(name in extraValue)) extraOrder[++extras] = name
                          extraValue[name] = $2; extraTarget[name] = $3; next }
    name = $1
    if (!(name in wall)) order[++n] = name
    if (!(name in wall) || $2 + 0 < wall[name]) { wall[name] = $2 + 0; cpu[name] = $3 + 0; samples[name] = $4 + 0 }
  }
  END {
    bare = "bare loop, R8 (the volume'"'"'s texture)"
    # Targets of issue 13: the floor (per sample vs the bare R8 loop) and the peer (frame vs VTK).
    floorLimit["RayCaster DVR phong, every sample"] = 1.2; floorLimit["RayCaster DVR phong, preset phantom"] = 1.2
    floorLimit["RayCaster MIP"] = 1.1; floorLimit["RayCaster DVR none, every sample"] = 1.1; floorLimit["RayCaster ISO phong"] = 1.1
    peer["RayCaster MIP"] = "vtk MIP"; peerLimit["RayCaster MIP"] = 0.6
    peer["RayCaster DVR none, every sample"] = "vtk DVR unshaded, every sample"
    peerLimit["RayCaster DVR none, every sample"] = 0.4
    peer["RayCaster DVR phong, every sample"] = "vtk DVR shaded, every sample"
    peerLimit["RayCaster DVR phong, every sample"] = 0.4
    # The same pictures as the RayCaster renders them by default (empty-space
    # skipping on; VTK 9.1 renders every sample either way).
    peer["heart MIP, skipping"] = "vtk MIP"; peerLimit["heart MIP, skipping"] = 0.6
    peer["heart DVR none every sample, skipping"] = "vtk DVR unshaded, every sample"
    peerLimit["heart DVR none every sample, skipping"] = 0.4
    peer["heart DVR phong every sample, skipping"] = "vtk DVR shaded, every sample"
    peerLimit["heart DVR phong every sample, skipping"] = 0.4
    print "| case | wall | cpu | vs bare (wall) | vs bare (cpu) | target | vs VTK (wall) | vs VTK (cpu) | target |"
    print "|---|---:|---:|---:|---:|---|---:|---:|---|"
    haveBare = (bare in wall) && samples[bare] > 0
    for (i = 1; i <= n; ++i) {
      c = order[i]
      label = c; sub(/^vtk /, "VTK ", label)
      vb = vbc = t1 = vv = vvc = t2 = ""
      if (haveBare && samples[c] > 0) {
        rw = (wall[c] / samples[c]) / (wall[bare] / samples[bare])
        rc = (cpu[c] / samples[c]) / (cpu[bare] / samples[bare])
        vb = x(rw); vbc = x(rc)
        if (c in floorLimit) t1 = verdict(floorLimit[c], rw, rc)
      }
      if ((c in peer) && (peer[c] in wall)) {
        p = peer[c]; vw = wall[c] / wall[p]; vc = cpu[c] / cpu[p]
        vv = x(vw); vvc = x(vc); t2 = verdict(peerLimit[c], vw, vc)
      }
      printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", label, ms(wall[c]), ms(cpu[c]), vb, vbc, t1, vv, vvc, t2
    }
    # Empty-space skipping (issue 13, point 2): frame against frame, wall and CPU.
    nr = 0
    ratio[++nr] = "vessels DVR phong, skipping|" bare "|0.5|vessels DVR phong, skipping / bare R8 loop (frame)"
    ratio[++nr] = "vessels MIP, skipping|" bare "|0.5|vessels MIP, skipping / bare R8 loop (frame)"
    ratio[++nr] = "heart DVR phong every sample, skipping|RayCaster DVR phong, every sample|1.05|heart DVR phong every sample, skipping / without"
    ratio[++nr] = "heart DVR phong, skipping|RayCaster DVR phong, preset phantom|1.05|heart DVR phong, skipping / without"
    ratio[++nr] = "heart MIP, skipping|heart MIP, no skipping|1.05|heart MIP, skipping / without"
    for (i = 1; i <= nr; ++i) {
      split(ratio[i], r, "|")
      if (!(r[1] in wall) || !(r[2] in wall)) continue
      rw = wall[r[1]] / wall[r[2]]; rc = cpu[r[1]] / cpu[r[2]]
      printf "| %s | %s | %s |  |  | %s |  |  |  |\n", r[4], x(rw), x(rc), verdict(r[3] + 0, rw, rc)
    }
    for (i = 1; i <= extras; ++i) {
      c = extraOrder[i]
      printf "| %s | %s |  |  |  | %s |  |  |  |\n", c, extraValue[c], extraTarget[c]
    }
    if (!haveBare) print "\n(no bare-loop row in the TSV: no vs bare column)"
  }' "$tsv"
echo
echo "pictures, VTK's against the RayCaster's (last round; what differs by design: docs/performance.md):"
grep -h '^picture ' "$logs/vtk-$ROUNDS.txt" || echo "  (none compared)"
echo
stamp "end"
echo
echo "images (same names for both renderers, prefixed raycaster- and vtk-):"
ls -1 "$images"/*.png
echo "TSV: $tsv; logs: $logs"
