# The bad-input catalogue: each case feeds a hostile input to the real
# binaries and checks the exit code, the message (file and reason) and a
# bound on peak memory and time. Builds on the CLI tests' helpers (expect,
# contains, finish; BIN and SRC as $1 and $2).
source "$(dirname "${BASH_SOURCE[0]}")/../cli/lib.sh"

# refused CODE MAX_MB MAX_S DESCRIPTION -- COMMAND...: COMMAND must exit with
# CODE (not a signal) within MAX_S seconds and peak at most MAX_MB of
# resident memory; stdout/stderr land in $TMP/out and $TMP/err as for expect.
# Under AddressSanitizer (build-asan) the program needs about three times
# the memory (shadow, quarantine) plus some 110 MB resident for the runtime
# itself (measured: `voxflow info` refusing a FIFO peaks at 110-115 MB), and
# twice the time: the bounds scale so that they still catch what they are
# for (gigabytes, hangs).
# (The ldd output is read whole: under pipefail, `ldd | grep -q` fails when
# grep stops early and ldd dies of SIGPIPE, which once made CI take a
# sanitized binary for a plain one.)
ldd_output=$(ldd "$VOXFLOW" 2>/dev/null || true)
if [ -n "${VOXFLOW_SANITIZED:-}" ] || [[ "$ldd_output" == *libasan* ]]; then
  bound_scale_mb=4 bound_base_mb=160 bound_scale_s=3
else
  bound_scale_mb=1 bound_base_mb=0 bound_scale_s=1
fi
refused() {
  local code="$1" max_mb=$(($2 * bound_scale_mb + bound_base_mb)) max_s=$(($3 * bound_scale_s)) what="$4"
  shift 5
  timeout --signal=KILL "$max_s" /usr/bin/time -f '%M' -o "$TMP/peak_kb" "$@" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  local peak_kb
  peak_kb=$(tail -n 1 "$TMP/peak_kb" 2>/dev/null)
  [[ "$peak_kb" =~ ^[0-9]+$ ]] || peak_kb=0
  if [ "$rc" -eq 137 ]; then
    echo "FAIL: $what: still running after ${max_s}s (killed)"
    failures=$((failures + 1))
  elif [ "$rc" -ne "$code" ]; then
    echo "FAIL: $what: exit $rc, expected $code"
    sed 's/^/  stderr: /' "$TMP/err" | head -20
    failures=$((failures + 1))
  elif [ "$peak_kb" -gt $((max_mb * 1024)) ]; then
    echo "FAIL: $what: peak memory $((peak_kb / 1024)) MB, bound $max_mb MB"
    failures=$((failures + 1))
  else
    echo "ok: $what (exit $rc, peak $((peak_kb / 1024)) MB)"
  fi
}
