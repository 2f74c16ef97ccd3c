# `voxflow batch`: jobs in parallel, a failed job alone, resume, the array
# index, the CSV form, and bad manifests named with what and where.
source "$(dirname "$0")/lib.sh"
WS="$SRC/workspaces/mip.json"
cp "$WS" "$TMP/ws.json"
# Relative workspace paths are relative to the manifest's folder.
cat >"$TMP/m.json" <<JSON
{"format": "voxflow-batch", "version": 1, "jobs": [
  {"name": "a", "workspace": "ws.json", "size": [40, 32]},
  {"name": "b", "workspace": "ws.json", "set": {"raycaster.mode": "dvr"}, "size": [40, 32]},
  {"name": "bad", "workspace": "ws.json", "set": {"raycaster.mode": "fancy"}},
  {"name": "c", "workspace": "ws.json", "set": {"source.phantom": "vessels"}, "size": [24, 24]}]}
JSON
summary() {  # summary DIR EXPR: evaluates EXPR with s = the summary, j = jobs by name
  python3 - "$1/summary.json" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
j = {x["name"]: x for x in s["jobs"]}
ok = eval(sys.argv[2])
print(("ok: " if ok else "FAIL: ") + "summary: " + sys.argv[2])
sys.exit(0 if ok else 1)
PY
}
check() { summary "$@" || failures=$((failures + 1)); }

expect 1 "a batch with one bad job exits 1" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/o" --jobs 2
contains "$TMP/out" "failed bad: --set raycaster.mode=fancy" "reports the failed job and why"
check "$TMP/o" 's["counts"] == {"done": 3, "failed": 1, "skipped": 0, "pending": 0}'
check "$TMP/o" 'j["bad"]["status"] == "failed" and "fancy" in j["bad"]["message"]'
check "$TMP/o" 'j["a"]["outputs"] == ["a/canvas.png"] and j["a"]["seconds"] > 0'
# Each job's picture is what `voxflow render` makes from the same inputs.
expect 0 "render job b alone" -- "$VOXFLOW" render "$WS" --out "$TMP/ref-b" --size 40x32 --set raycaster.mode=dvr
expect 0 "render job c alone" -- "$VOXFLOW" render "$WS" --out "$TMP/ref-c" --size 24x24 --set source.phantom=vessels
for job in b c; do
  if python3 "$SRC/tests/cli/compare_pictures.py" "$TMP/ref-$job/canvas.png" "$TMP/o/$job/canvas.png"; then
    echo "ok: job $job's picture is the render's"
  else
    echo "FAIL: job $job's picture differs from voxflow render's"; failures=$((failures + 1))
  fi
done
if cmp -s "$TMP/o/a/canvas.png" "$TMP/o/b/canvas.png"; then
  echo "FAIL: the override of job b changed nothing"; failures=$((failures + 1))
else
  echo "ok: the override of job b changed its picture"
fi

# Resume: the same inputs are skipped (files untouched), changed ones rendered again.
before=$(stat -c %Y.%N "$TMP/o/a/canvas.png"; stat -c %i "$TMP/o/a/canvas.png")
expect 1 "the second run still has the bad job" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/o"
check "$TMP/o" 's["counts"] == {"done": 0, "failed": 1, "skipped": 3, "pending": 0}'
after=$(stat -c %Y.%N "$TMP/o/a/canvas.png"; stat -c %i "$TMP/o/a/canvas.png")
[ "$before" = "$after" ] && echo "ok: a skipped job's picture is not rewritten" ||
  { echo "FAIL: a skipped job's picture was rewritten"; failures=$((failures + 1)); }
sed -i 's/"size": \[24, 24\]/"size": [20, 20]/' "$TMP/m.json"
rm "$TMP/o/b/canvas.png"
expect 1 "a run after changing job c and deleting b's picture" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/o"
check "$TMP/o" 'j["a"]["status"] == "skipped" and j["b"]["status"] == "done" and j["c"]["status"] == "done"'

# The array index: one job, a stride, SLURM_ARRAY_TASK_ID; the rest pending.
expect 0 "--index 1" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/i" --index 1
check "$TMP/i" 'j["b"]["status"] == "done" and [j[n]["status"] for n in "a bad c".split()] == ["pending"] * 3'
expect 1 "--index 0:2 runs jobs 0 and 2" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/s" --index 0:2
check "$TMP/s" 'j["a"]["status"] == "done" and j["bad"]["status"] == "failed" and j["c"]["status"] == "pending"'
expect 0 "SLURM_ARRAY_TASK_ID=3" -- env SLURM_ARRAY_TASK_ID=3 "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/i"
# The second task's summary keeps what the first left.
check "$TMP/i" 'j["b"]["status"] == "done" and j["c"]["status"] == "done" and j["a"]["status"] == "pending"'
# Two array tasks at once into one folder: the summary keeps both tasks' jobs.
"$VOXFLOW" batch "$TMP/m.json" --out "$TMP/par" --index 0:2 >"$TMP/par0.out" 2>&1 &
task0=$!
"$VOXFLOW" batch "$TMP/m.json" --out "$TMP/par" --index 1:2 >"$TMP/par1.out" 2>&1
wait "$task0"
check "$TMP/par" 's["counts"] == {"done": 3, "failed": 1, "skipped": 0, "pending": 0}'
expect 0 "an array task past the end runs nothing" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/e" --index 7:8
expect 2 "--index past the end" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/x" --index 4
contains "$TMP/err" "the manifest has 4 jobs (0 to 3)" "says how many jobs there are"
expect 2 "--index text" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/x" --index one
contains "$TMP/err" "--index expects I or I:STRIDE" "names the --index form"
expect 2 "--jobs 0" -- "$VOXFLOW" batch "$TMP/m.json" --out "$TMP/x" --jobs 0
expect 2 "no --out" -- "$VOXFLOW" batch "$TMP/m.json"

# The CSV form: quoted fields, an empty cell overrides nothing, CRLF rows.
printf 'name,workspace,size,raycaster.mode,source.phantom\r\nm1,ws.json,16x16,mip,\r\n"m,2",ws.json,,dvr,vessels\r\n' >"$TMP/bad-name.csv"
expect 2 "a CSV job name with a comma" -- "$VOXFLOW" batch "$TMP/bad-name.csv" --out "$TMP/x"
contains "$TMP/err" "bad-name.csv: line 3: the name 'm,2' has a character" "names the CSV line of a bad name"
printf 'name,workspace,size,raycaster.mode,source.phantom\r\nm1,ws.json,16x16,mip,\r\nm2,"ws.json",20x12,"dvr",vessels\r\n' >"$TMP/m.csv"
expect 0 "a CSV manifest" -- "$VOXFLOW" batch "$TMP/m.csv" --out "$TMP/csv" --jobs 2
check "$TMP/csv" 's["counts"]["done"] == 2 and j["m2"]["outputs"] == ["m2/canvas.png"]'
python3 - "$TMP/csv/m2/canvas.png" <<'PY' || failures=$((failures + 1))
import struct, sys
w, h = struct.unpack(">II", open(sys.argv[1], "rb").read()[16:24])
assert (w, h) == (20, 12), (w, h)
print("ok: the CSV size column sizes the picture")
PY

# Bad manifests: exit 2, the file and the place named.
bad() {  # bad FILE CONTENT EXPECTED-TEXT
  printf '%s' "$2" >"$TMP/$1"
  expect 2 "bad manifest $1" -- "$VOXFLOW" batch "$TMP/$1" --out "$TMP/x"
  contains "$TMP/err" "$3" "names what and where in $1"
}
bad notjson.json '{"format": ' "notjson.json: byte"
bad format.json '{"format": "other", "version": 1, "jobs": []}' "format.json: format: expects \"voxflow-batch\""
bad size.json '{"format": "voxflow-batch", "version": 1, "jobs": [{"name": "a", "workspace": "w"}, {"name": "b", "workspace": "w", "size": [0, 5]}]}' "jobs[1].size: each side must be between 1"
bad dup.json '{"format": "voxflow-batch", "version": 1, "jobs": [{"name": "a", "workspace": "w"}, {"name": "a", "workspace": "w"}]}' "jobs[1].name: a second job named 'a'"
bad climb.json '{"format": "voxflow-batch", "version": 1, "jobs": [{"name": "../up", "workspace": "w"}]}' "jobs[0].name: the name '../up' starts with '.'"
bad field.json '{"format": "voxflow-batch", "version": 1, "jobs": [{"name": "a", "workspace": "w", "sets": {}}]}' "jobs[0].sets: unknown field"
bad rows.csv $'name,workspace\na,w\nb,w,extra\n' "rows.csv: line 3: 3 fields, the header has 2"
bad header.csv $'name,file\na,w\n' "header.csv: line 1, column 2: 'file' is neither"
expect 2 "a manifest that does not exist" -- "$VOXFLOW" batch "$TMP/none.json" --out "$TMP/x"
contains "$TMP/err" "none.json: not a file" "names the missing manifest"
finish
