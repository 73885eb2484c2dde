#!/usr/bin/env bash
# ctest-sanitized.sh BUILD_DIR [CTEST_ARGS...]: runs the sanitizer build's tests; when the only
# failures are LeakSanitizer's own crash at exit, reruns just those tests, once.
#
# Why: LeakSanitizer stops every thread of the process at exit with a ptrace "tracer" to scan
# their stacks, and that tracer now and then dies of a segfault of its own under load ("Tracer
# caught signal 11 ... LeakSanitizer has encountered a fatal error", after the test itself has
# passed; upstream: google/sanitizers#1353, open, with no fix or option that avoids it). It is
# not a leak and not a failure of phong. A test that fails for any other reason — an
# assertion, a leak report, a sanitizer error, a timeout — is never rerun: the run fails.
set -uo pipefail
dir=$1
shift
ctest --test-dir "$dir" "$@" && exit 0
log=$dir/Testing/Temporary/LastTest.log
# Exit 0 when at least one test failed and every failed test's output holds the tracer's crash.
awk '/^[0-9]+\/[0-9]+ Testing: / { tracer = 0 }
     /LeakSanitizer has encountered a fatal error/ { tracer = 1 }
     /^Test Failed\./ { failed++; if (!tracer) other++ }
     END { exit !(failed > 0 && other == 0) }' "$log" || exit 1
echo "ctest-sanitized: only LeakSanitizer's tracer crashed (google/sanitizers#1353); rerunning those tests once:" \
    $(cat "$dir/Testing/Temporary/LastTestsFailed.log" | cut -d: -f2)
ctest --test-dir "$dir" --rerun-failed "$@"
