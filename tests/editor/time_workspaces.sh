# Time is a concept of the network: in every workspace with time steps, the
# editor's `time` step (the slider's path) changes what the canvas shows,
# and only the processors that depend on the step re-run: those whose step
# is the time (TimeStepSelector, MotionEdges), what their links
# reach, and everything downstream of those.
source "$(dirname "$0")/lib.sh"
shopt -s nullglob
checked=0
for f in "$SRC"/workspaces/*.json; do
  grep -q '"TimeStepSelector"\|"MotionEdges"' "$f" || continue
  missing=""
  for data in $(grep -o '"[^"]*data-cache/[^"]*"' "$f" | tr -d '"'); do
    [ -e "$(dirname "$f")/$data" ] || missing="$missing $data"
  done
  if [ -n "$missing" ]; then
    echo "SKIP: $(basename "$f") needs data that is not fetched ($missing; run scripts/fetch-data.sh)"
    continue
  fi
  # The canvas, and what may re-run when the time changes.
  read -r canvas dependents < <(python3 - "$f" <<'PY'
import json, sys
ws = json.load(open(sys.argv[1]))
procs = {p["id"]: p["type"] for p in ws["processors"]}
canvas = next(i for i, t in procs.items() if t == "Canvas")
if "time" in ws:
    names = ws["time"] if isinstance(ws["time"], list) else [ws["time"]]
    start = {n.split(".")[0] for n in names}
else:
    start = {i for i, t in procs.items() if t in ("TimeStepSelector", "MotionEdges")}
down = {}
for a, b in ws.get("connections", []):
    down.setdefault(a.split(".")[0], set()).add(b.split(".")[0])
links = {}
for l in ws.get("links", []):
    a, b = l["from"].split(".")[0], l["to"].split(".")[0]
    links.setdefault(a, set()).add(b)
    if l.get("both"):
        links.setdefault(b, set()).add(a)
seen, todo = set(), list(start)
while todo:
    p = todo.pop()
    if p in seen:
        continue
    seen.add(p)
    todo += list(down.get(p, ())) + list(links.get(p, ()))
print(canvas, " ".join(sorted(seen)))
PY
)
  name="$(basename "$f" .json)"
  cat >"$TMP/time.txt" <<SCRIPT
open $f
expect-no-errors
time 0
export $canvas $TMP/$name-0.png
remember-runs
time 1
export $canvas $TMP/$name-1.png
expect-ran-within $dependents
quit
SCRIPT
  if session 0 "$name: the time step reruns only what depends on it" "$TMP/time.txt"; then
    if cmp -s "$TMP/$name-0.png" "$TMP/$name-1.png"; then
      echo "FAIL: $name: the canvas at time 0 and time 1 is the same image"
      failures=$((failures + 1))
    else
      echo "ok: $name: the canvas changes with the time"
    fi
  fi
  checked=$((checked + 1))
done
[ "$checked" -gt 0 ] || { echo "FAIL: no workspace with time steps was checked"; failures=$((failures + 1)); }
finish
