#!/usr/bin/env bash
# tests/run.sh - the whole suite.  Each group prints "ok NAME" / "FAIL NAME";
# the last line is the summary "N passed, N failed".
set -u
cd "$(dirname "$0")/.."
export TG_COUNTS=$(mktemp)
export TMP=$(mktemp -d)
trap 'rm -rf "$TMP" "$TG_COUNTS"' EXIT

group() {
    echo "== $1"
    # shellcheck disable=SC1090
    ( source tests/lib.sh; source "$2" )
}

echo "== unit (AddressSanitizer + UBSan)"
if build/unit >"$TMP/unit.log" 2>&1; then :; fi
grep -E '^(ok|FAIL) ' "$TMP/unit.log"
grep -c '^ok ' "$TMP/unit.log" | xargs -I{} sh -c 'for i in $(seq {}); do echo pass; done' >>"$TG_COUNTS"
grep -c '^FAIL ' "$TMP/unit.log" | xargs -I{} sh -c 'for i in $(seq {}); do echo fail; done' >>"$TG_COUNTS"
if ! grep -q '^unit: done' "$TMP/unit.log"; then
    tail -20 "$TMP/unit.log"; echo fail >>"$TG_COUNTS"; echo "FAIL unit: did not finish"
fi

group "core" tests/core.sh
TG=build/asan/toricgen ASAN=1 group "core under AddressSanitizer + UBSan" tests/core.sh
[ -f tests/scad.sh ] && group "openscad" tests/scad.sh
[ -f tests/pov.sh ] && group "povray" tests/pov.sh

passed=$(grep -c '^pass$' "$TG_COUNTS")
failed=$(grep -c '^fail$' "$TG_COUNTS")
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
