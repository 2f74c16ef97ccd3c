# After a crash, the autosave of the unsaved work is offered to the next
# editor and restores the network; a normal exit leaves no autosave.
source "$(dirname "$0")/lib.sh"
printf 'add VolumeSource source 40 40\nadd Canvas canvas 40 200\nset canvas.size [128,96]\nautosave\ncrash\n' >"$TMP/crash.txt"
session 70 "a session that crashes after an autosave" "$TMP/crash.txt"
check "it left an autosave file" bash -c "ls '$VOXFLOW_EDITOR_STATE_DIR'/autosave-*.json"

printf 'restore-autosave\nexpect-processors 2\nexpect canvas.size [128,96]\nexpect-dirty\nquit\n' >"$TMP/restore.txt"
session 0 "the next editor restores it (as unsaved work)" "$TMP/restore.txt"
check "the restored autosave is gone" bash -c "! ls '$VOXFLOW_EDITOR_STATE_DIR'/autosave-*.json"

printf 'add Canvas canvas\nautosave\nquit\n' >"$TMP/normal.txt"
session 0 "a session that exits normally" "$TMP/normal.txt"
check "leaves no autosave behind" bash -c "! ls '$VOXFLOW_EDITOR_STATE_DIR'/autosave-*.json"
printf 'fail restore-autosave\nquit\n' >"$TMP/none.txt"
session 0 "so there is nothing to restore" "$TMP/none.txt"

# A crashed editor's pid may belong to a live process by now (here pid 1):
# its autosave is still found, because the claim is its lock, not its pid.
printf 'add Canvas canvas 40 40\nset canvas.size [80,60]\nautosave\ncrash\n' >"$TMP/crash2.txt"
session 70 "another session that crashes after an autosave" "$TMP/crash2.txt"
for f in "$VOXFLOW_EDITOR_STATE_DIR"/autosave-*.json; do
  mv "$f" "$VOXFLOW_EDITOR_STATE_DIR/autosave-1.json"
done
for f in "$VOXFLOW_EDITOR_STATE_DIR"/autosave-*.origin; do
  [ -e "$f" ] && mv "$f" "$VOXFLOW_EDITOR_STATE_DIR/autosave-1.origin"
done
for f in "$VOXFLOW_EDITOR_STATE_DIR"/autosave-*.lock; do
  [ -e "$f" ] && mv "$f" "$VOXFLOW_EDITOR_STATE_DIR/autosave-1.lock"
done
printf 'restore-autosave\nexpect canvas.size [80,60]\nquit\n' >"$TMP/reused.txt"
session 0 "the autosave of a crashed editor whose pid is reused is restored" "$TMP/reused.txt"

# While an editor runs, its lock keeps its autosave from being offered.
printf 'add Canvas canvas\nautosave\nframes 100000\n' >"$TMP/running.txt"
(cd "$TMP" && xvfb-run -a -n $((3200 + RANDOM % 500)) -f "$TMP/Xauthority2" -s "-screen 0 800x600x24" \
   "$EDITOR" --script "$TMP/running.txt" >"$TMP/running.log" 2>&1) &
runner=$!
for _ in $(seq 1 100); do
  ls "$VOXFLOW_EDITOR_STATE_DIR"/autosave-*.json >/dev/null 2>&1 && break
  sleep 0.2
done
check "the running editor wrote its autosave" bash -c "ls '$VOXFLOW_EDITOR_STATE_DIR'/autosave-*.json"
session 0 "a second editor does not offer it" "$TMP/none.txt"
# Its pid is in the autosave's name (autosave-<pid>-<start>.json).
for f in "$VOXFLOW_EDITOR_STATE_DIR"/autosave-*.json; do
  pid=$(basename "$f" | sed -E 's/^autosave-([0-9]+)-.*/\1/')
  [[ "$pid" =~ ^[0-9]+$ ]] && kill "$pid" 2>/dev/null
done
wait "$runner" 2>/dev/null

# A damaged autosave (a crash while it was written, a bad disk) of the
# user's workspace is not "restored" as an empty network bound to that file,
# and it is not deleted: it may be all that is left of the work. (A state
# folder of its own: the killed editor above left an autosave too.)
export VOXFLOW_EDITOR_STATE_DIR="$TMP/state-damaged"
mkdir -p "$VOXFLOW_EDITOR_STATE_DIR"
printf '{"format": "voxflow-workspace", "version": 1, "processors": [{"id": "canvas", "type": "Canvas"}]}\n' \
  >"$TMP/mine.json"
cp "$TMP/mine.json" "$TMP/mine.before"
printf '{"format": "voxflow-workspace", "version": 1, "processors": [{"id": "a", "ty' \
  >"$VOXFLOW_EDITOR_STATE_DIR/autosave-2-1.json"
printf '%s' "$TMP/mine.json" >"$VOXFLOW_EDITOR_STATE_DIR/autosave-2-1.origin"
printf 'fail restore-autosave\nexpect-processors 0\nfail save\nquit\n' >"$TMP/damaged.txt"
session 0 "a damaged autosave is not restored" "$TMP/damaged.txt"
check "the log says it is damaged and kept" grep -q "the autosave is damaged: it is not valid JSON; nothing was restored, and the file is kept" "$TMP/log"
check "the damaged autosave is still there" test -s "$VOXFLOW_EDITOR_STATE_DIR/autosave-2-1.json"
check "the user's workspace is untouched" cmp -s "$TMP/mine.json" "$TMP/mine.before"
finish
