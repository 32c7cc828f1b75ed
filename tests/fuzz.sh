# tests/fuzz.sh - the fuzzer for a short bounded time, and every crash it
# ever found replayed (sourced by tests/run.sh after tests/lib.sh).
#   fuzz_runtime        clang and its fuzzer runtime are installed
#   fuzz_short_run      build/fuzz/fuzz (tests/fuzz.c) for FUZZ_TIME seconds
#                       (default 10, at most 20) on a scratch corpus seeded from
#                       build/fuzz/corpus: no crash, leak, UB, timeout or
#                       broken promise; the detail is the execution count
#                       and coverage.  Promises already broken by a file in
#                       tests/fuzz_crashes/ (its "# fuzz-id: ID" line) are
#                       skipped here: their replay below fails instead
#   fuzz_regression_NAME  tests/fuzz_crashes/NAME.toric runs through the
#                       harness without a report (expected to fail until the
#                       generator is fixed)
FUZZ=${FUZZ:-build/fuzz/fuzz}
FUZZ_REPLAY=${FUZZ_REPLAY:-build/fuzz/replay}
FUZZ_TIME=${FUZZ_TIME:-10}
[ "$FUZZ_TIME" -le 20 ] || FUZZ_TIME=20
FUZZ_APT="apt-get install clang libclang-rt-14-dev"
# what a sanitizer, libFuzzer or the harness prints when something is wrong
FUZZ_BAD='ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error:|broken promise|==[0-9]+== ?ERROR|ALARM: working on the last Unit|Test unit written|SUMMARY: (Address|Leak|Undefined)'

# have_fuzzer_runtime: clang with libFuzzer's runtime library
have_fuzzer_runtime() {
    command -v clang >/dev/null 2>&1 &&
        ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-*.a >/dev/null 2>&1
}

# known_ids: the fuzz-id of every reproducer, comma-separated
known_ids() {
    sed -n 's/^# fuzz-id: *//p' tests/fuzz_crashes/*.toric 2>/dev/null | tr -d ' ' | sort -u | paste -sd, -
}

# short_run: the bounded fuzzing session; passes with its numbers
short_run() {
    local log=$TMP/fuzz_short.log corpus=$TMP/fuzz_corpus art=$TMP/fuzz_artifacts rc
    mkdir -p "$corpus" "$art"
    # the outer limit only stops a harness that hangs: loading the corpus
    # under the sanitizers takes some 50 s before the FUZZ_TIME seconds
    # start, more on a busy machine (-timeout=10 catches one slow input)
    TG_FUZZ_SKIP=$(known_ids) timeout $((FUZZ_TIME + 120)) "$FUZZ" -dict=tests/fuzz.dict -max_len=65536 \
        -timeout=10 -rss_limit_mb=2048 -max_total_time="$FUZZ_TIME" -artifact_prefix="$art/" \
        -print_final_stats=1 "$corpus" build/fuzz/corpus >"$log" 2>&1
    rc=$?
    local runs cov
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
    if [ $rc != 0 ] || grep -Eq "$FUZZ_BAD" "$log"; then
        fail fuzz_short_run "exit $rc after ${runs:-?} executions: $(grep -E -m 3 "$FUZZ_BAD" "$log" | head -c 600)
$(grep -E -A 12 -m 1 "$FUZZ_BAD" "$log" | grep -E '^ *#[0-9]+ ' | head -8)
  input: $(ls "$art"/* 2>/dev/null | head -3 | tr '\n' ' ')(kept in the run's scratch directory only: copy it before the run ends)"
    elif [ -z "$runs" ] || [ "$runs" = 0 ]; then
        fail fuzz_short_run "no executions: $(tail -3 "$log")"
    else
        pass fuzz_short_run "$runs executions in ${FUZZ_TIME}s, $cov"
    fi
}

# replay FILE: one reproducer through the harness (the libFuzzer build if
# there is one, else the plain one under the project's sanitizers)
replay() {
    local f=$1 name=fuzz_regression_$(basename "$1" .toric) out rc bin=$FUZZ
    want "$name" || return 0
    [ -x "$bin" ] || bin=$FUZZ_REPLAY
    if [ ! -x "$bin" ]; then
        fail "$name" "neither $FUZZ nor $FUZZ_REPLAY is built (make fuzz-tools)"
        return
    fi
    out=$(timeout 120 "$bin" "$f" 2>&1)
    rc=$?
    if [ $rc = 0 ] && ! grep -Eq "$FUZZ_BAD" <<<"$out"; then
        pass "$name"
    else
        fail "$name" "exit $rc: $(grep -E -m 2 "$FUZZ_BAD" <<<"$out" | head -c 400) (see: $bin $f)"
    fi
}

if want fuzz_runtime; then
    if have_fuzzer_runtime; then pass fuzz_runtime; else fail fuzz_runtime "clang's libFuzzer runtime is missing: $FUZZ_APT"; fi
fi
if want fuzz_short_run; then
    if ! have_fuzzer_runtime; then
        fail fuzz_short_run "clang's libFuzzer runtime is missing: $FUZZ_APT"
    elif [ ! -x "$FUZZ" ] || [ ! -d build/fuzz/corpus ]; then
        fail fuzz_short_run "$FUZZ or build/fuzz/corpus is not built (make fuzz-tools)"
    else
        short_run
    fi
fi
for f in tests/fuzz_crashes/*.toric; do
    [ -e "$f" ] && replay "$f"
done
