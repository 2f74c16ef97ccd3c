# A script that cannot be carried out ends the editor with status 1 and a
# message naming the script line; usage errors are status 2.
source "$(dirname "$0")/lib.sh"

printf 'add Canvas canvas\nfrobnicate the canvas\nquit\n' >"$TMP/unknown.txt"
session 1 "an unknown step fails" "$TMP/unknown.txt"
contains "$TMP/log" "unknown.txt:2: frobnicate the canvas: unknown step 'frobnicate'" "the message names the line and the step"

printf 'add NoSuchProcessor x\n' >"$TMP/type.txt"
session 1 "adding an unregistered type fails" "$TMP/type.txt"
contains "$TMP/log" "unknown processor type 'NoSuchProcessor' (registered:" "the message lists the registered types"

printf 'add Canvas a\nadd Canvas b\nconnect a.image b.image\n' >"$TMP/connect.txt"
session 1 "connecting to a missing outport fails" "$TMP/connect.txt"
contains "$TMP/log" "no outport 'a.image'" "the message names the port"

printf 'add Canvas c\nfail set c.size [64,64]\n' >"$TMP/fail.txt"
session 1 "a 'fail' step whose step succeeds fails" "$TMP/fail.txt"
contains "$TMP/log" "the step succeeded but was expected to fail" "the message says so"

printf 'add Canvas c\nset c.size [0,64]\n' >"$TMP/range.txt"
session 1 "a value out of range is refused" "$TMP/range.txt"
contains "$TMP/log" "outside the range" "with the property's reason"

printf 'add Canvas c\nexport c %s/none.png\n' "$TMP" >"$TMP/export.txt"
session 1 "exporting a canvas without an image fails" "$TMP/export.txt"
contains "$TMP/log" "canvas 'c' has no image: not ready" "with the canvas status"

run_editor --script "$TMP/does-not-exist.txt"
rc=$?
check "a missing script file is an error" test "$rc" -eq 1
contains "$TMP/log" "cannot read the script" "that says so"

run_editor --frobnicate
rc=$?
check "an unknown option is a usage error (2)" test "$rc" -eq 2

printf 'quit 3\n' >"$TMP/quit.txt"
session 3 "quit CODE sets the exit status" "$TMP/quit.txt"

# Every step has its usage line in one table: --help-script lists them
# (no window needed), and a wrong call answers with the step's usage.
"$EDITOR" --help-script >"$TMP/steps.txt" 2>&1
check "--help-script exits 0" test $? -eq 0
contains "$TMP/steps.txt" "expect-status PROC ready|not-ready|error|working [TEXT...]" "--help-script lists a step with its usage"
contains "$TMP/steps.txt" "ui-drop-on-wire TYPE PROC.OUTPORT PROC.INPORT" "... the new steps too"
contains "$TMP/steps.txt" "fail STEP..." "... and fail"
printf 'connect a.image\n' >"$TMP/usage.txt"
session 1 "a wrong call fails" "$TMP/usage.txt"
contains "$TMP/log" "usage: connect PROC.OUTPORT PROC.INPORT" "with the step's usage line"
finish
