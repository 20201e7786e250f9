#!/bin/sh
# The test suite under sanitizers (docs/fuzzing.md, "Sanitizers"), as .ci/run runs it:
#
#   sh tests/sanitizers/run.sh address   # AddressSanitizer + UBSan, every test but the browser's
#   sh tests/sanitizers/run.sh thread    # ThreadSanitizer, the threaded and multi-process commands
#
# Each builds its own tree (build-asan/, build-tsan/) with GCC at -O1, assertions on and
# line tables (the build type Sanitize adds no flags of its own),
# and exits non-zero when a test fails or a sanitizer reports anything: a report ends
# the process that made it (halt_on_error), so the test that ran it fails and ctest
# prints the report. The address build leaves allocation to malloc
# (PUSHCERT_FREE_LISTS=OFF), so that every block is one the sanitizer watches; the
# thread build keeps the free lists, the allocators the programs ship with.
set -eu
cd "$(dirname "$0")/../.."
kind=${1:-}
case $kind in
  address)
    dir=build-asan
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
    lists=OFF
    # Every test but the one that drives a real browser over the reports, and the three
    # that rerun the reproduction's experiments whole (the currency check of
    # docs/reproduction/, the line-contact items and the others), which this tree does
    # not build (PUSHCERT_WHOLE_REPRODUCTION_TESTS=OFF): about 90 s in Release, fifteen
    # times that here, for code that the subsystems' own tests cover under the
    # sanitizers; reproduce_cli_test still runs four items here. And the adversary's
    # attack on the bundled cases' certified directions (14 s in Release, minutes here):
    # envelope_test and enlarge_cli_test cover the same code under the sanitizers.
    targets=all
    tests_exclude="report_browser_test|certified_region_campaign_test"
    whole=OFF
    tests_only=
    ;;
  thread)
    dir=build-tsan
    flags="-fsanitize=thread"
    lists=ON
    # The programs with threads (map's workers, the certified region's certifiers and
    # their shared set-up, the free lists' cross-thread frees) or processes (batch's
    # workers and checkers), and their tests.
    targets="pushcert pushcert-check conservatism_map_test region_boundary_test adversary_cli_test batch_parallel_test
      batch_cli_test gmp_pool_test new_delete_test"
    tests_exclude=
    tests_only="conservatism_map_test|region_boundary_test|adversary_cli_test|batch_parallel_test|batch_cli_test|gmp_pool_test|new_delete_test"
    whole=ON
    ;;
  *)
    echo "usage: sh tests/sanitizers/run.sh address|thread" >&2
    exit 2
    ;;
esac

cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Sanitize -DPUSHCERT_FREE_LISTS=$lists -DPUSHCERT_BENCHMARKS=OFF -DPUSHCERT_PYTHON=OFF \
  -DPUSHCERT_WHOLE_REPRODUCTION_TESTS=$whole \
  -DCMAKE_CXX_FLAGS="-O1 -g1 -fno-omit-frame-pointer $flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" > "$dir.configure.log" 2>&1 ||
  { cat "$dir.configure.log"; exit 1; }
start=$(date +%s)
if [ "$targets" = all ]; then
  cmake --build "$dir" -j2
else
  # shellcheck disable=SC2086
  cmake --build "$dir" -j2 --target $targets
fi
echo "sanitizers ($kind): built in $(( $(date +%s) - start )) s"

# A report stops the process at once with a nonzero exit code; leaks are reported at exit.
# An allocation too large to satisfy returns null, as malloc does without a sanitizer:
# the tests check that it becomes std::bad_alloc (and a clear message) in the programs.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:allocator_may_return_null=1
start=$(date +%s)
if [ -n "$tests_only" ]; then
  ctest --test-dir "$dir" -j2 --output-on-failure -R "^($tests_only)\$"
else
  ctest --test-dir "$dir" -j2 --output-on-failure -E "^($tests_exclude)\$"
fi
echo "sanitizers ($kind): tests in $(( $(date +%s) - start )) s"
