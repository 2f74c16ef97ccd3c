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
finish
