# tests/lib.sh - shared helpers for the shell test groups (sourced).
# Each check prints "ok NAME" or "FAIL NAME: why"; counts go to $TG_COUNTS.
: "${TG_COUNTS:?run through tests/run.sh}"
TG=${TG:-build/toricgen}
TMP=${TMP:-$(mktemp -d)}

pass() { echo "ok $1"; echo pass >>"$TG_COUNTS"; }
fail() { echo "FAIL $1: $2"; echo fail >>"$TG_COUNTS"; }
# check NAME CMD... : passes when CMD exits 0; shows its output otherwise
check() {
    local name=$1; shift
    local out
    if out=$("$@" 2>&1); then pass "$name"; else fail "$name" "$(echo "$out" | tail -5)"; fi
}
