# tests/lib.sh - shared helpers for the shell test groups (sourced by
# tests/run.sh before each group).
#
# Each check prints "ok NAME 0.42s [detail]" or "FAIL NAME: why" and appends
# "pass|fail NAME SECONDS" to $TG_COUNTS; SECONDS is the time since the
# previous result of the same group (or subshell), i.e. what this result
# cost.  $TG_FILTER (a grep -E pattern, from run.sh -k) selects tests:
# others are neither run (where a group asks `want NAME` first) nor counted.
: "${TG_COUNTS:?run through tests/run.sh}"
TG=${TG:-build/toricgen}
TMP=${TMP:-$(mktemp -d)}
TG_FILTER=${TG_FILTER:-}
TG_PREFIX=${TG_PREFIX:-}    # prepended to every test name of the group
T_LAST=${EPOCHREALTIME/[.,]/}    # microseconds

# want NAME: whether NAME is selected by the filter
want() { [ -z "$TG_FILTER" ] || [[ $TG_PREFIX$1 =~ $TG_FILTER ]]; }
# _elapsed: DT = seconds since the previous result; restarts the clock
# (in this shell: no subshell, so the clock carries over)
_elapsed() {
    local now=${EPOCHREALTIME/[.,]/}
    local d=$((now - T_LAST))
    T_LAST=$now
    printf -v DT '%d.%02d' $((d / 1000000)) $((d % 1000000 / 10000))
}
# pass NAME [DETAIL]: DETAIL (measured values) follows the time
pass() {
    want "$1" || return 0
    _elapsed
    echo "ok $TG_PREFIX$1 ${DT}s${2:+ $2}"
    echo "pass $TG_PREFIX$1 $DT" >>"$TG_COUNTS"
}
fail() {
    want "$1" || return 0
    _elapsed
    echo "FAIL $TG_PREFIX$1: $2"
    echo "fail $TG_PREFIX$1 $DT" >>"$TG_COUNTS"
}
# skip REASON: the whole group cannot run here (a tool it needs cannot be
# had on this machine, e.g. the npm registry is out of reach): prints
# "SKIP GROUP: REASON" and records it in $TG_SKIPS, which tests/run.sh
# lists before its summary line.  A skip is neither a pass nor a fail: the
# group's script returns after it, so none of its tests is counted.
skip() {
    echo "SKIP ${TG_GROUP:-?}: $1"
    echo "${TG_GROUP:-?} ($1)" >>"${TG_SKIPS:-/dev/null}"
}
# check NAME CMD... : passes when CMD exits 0; shows its output otherwise
check() {
    local name=$1; shift
    want "$name" || return 0
    local out
    if out=$("$@" 2>&1); then pass "$name"; else fail "$name" "$(echo "$out" | tail -5)"; fi
}

# bg CMD...: runs CMD (a check, or a function that calls pass/fail) in the
# background, at most $TG_BG (default 4) at a time; its output is kept.
# bg_wait: waits for all of them and prints their outputs in the order
# they were started.  For tools that mostly wait (POV-Ray's processes idle
# about 0.7 s each) this turns a sum of waits into one.
BG_N=0
bg() {
    mkdir -p "$TMP/bg"
    BG_N=$((BG_N + 1))
    ( T_LAST=${EPOCHREALTIME/[.,]/}; "$@" ) >"$TMP/bg/$BG_N.out" 2>&1 &
    while [ "$(jobs -rp | wc -l)" -ge "${TG_BG:-4}" ]; do wait -n; done
}
bg_wait() {
    wait
    local i
    for ((i = 1; i <= BG_N; i++)); do cat "$TMP/bg/$i.out"; done
    rm -rf "$TMP/bg"
    BG_N=0
    T_LAST=${EPOCHREALTIME/[.,]/}   # the background checks timed themselves
}
