#!/usr/bin/env bash
# Runs one fuzz target on a copy of its seed corpus (the ctest fuzz.NAME):
#   run_target.sh FUZZER CORPUS_DIR NAME SECONDS
# A finding fails the test; its report and input are printed last
# (report_findings.sh). The whole libFuzzer log stays in log-NAME.txt;
# scripts/run-fuzz.sh prints every finding again after ctest, at the very
# end of the output, since CI keeps only its start and its end.
set -uo pipefail
fuzzer="$1" seeds="$2" name="$3" seconds="$4"
rm -rf "corpus-$name" "findings-$name" && cp -r "$seeds" "corpus-$name" && mkdir "findings-$name"
# The readers' allocation limit is set by the target itself (fuzz_input_file.h).
UBSAN_OPTIONS=halt_on_error=1 "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 \
  -print_final_stats=1 -artifact_prefix="findings-$name/" "corpus-$name" > "log-$name.txt" 2>&1
status=$?
tail -n 200 "log-$name.txt"
bash "$(dirname "$0")/report_findings.sh" "$name"
exit "$status"
