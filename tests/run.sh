#!/usr/bin/env bash
# tests/run.sh - the whole suite.
#
#   tests/run.sh [-k PATTERN] [-g GROUP]... [-j JOBS]
#     -k PATTERN  only tests whose names match the grep -E pattern
#     -g GROUP    only these groups (repeatable): openscad openscad2025 povray offset print
#                 core core-san unit thickening degree polygons dtoa output property fuzz
#                 install runner
#     -j JOBS     groups run side by side (default 2: this machine's cores;
#                 POV-Ray's processes spend most of their time waiting)
#
# Every test prints "ok NAME 0.42s" or "FAIL NAME: why".  Groups run in
# parallel; each group's lines are shown together when it ends.  The end is
# the ten slowest tests and the summary line "N passed, N failed"; a group
# that cannot run on this machine says "SKIP GROUP: why" and is listed on a
# line "skipped groups: GROUP (why)" just before the summary (a skip counts
# neither as passed nor as failed).
set -u
cd "$(dirname "$0")/.."
filter="" jobs=2 groups=()
while [ $# -gt 0 ]; do
    case $1 in
    -k) filter=$2; shift 2 ;;
    -g) groups+=("$2"); shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    *) echo "usage: tests/run.sh [-k PATTERN] [-g GROUP]... [-j JOBS]" >&2; exit 2 ;;
    esac
done
# group NAME SCRIPT [VAR=VALUE...]: the slowest first, so parallel lanes
# finish together
all_groups=(
    "print tests/print.sh"
    "offset tests/offset.sh"
    "openscad2025 tests/scad2025.sh"
    "openscad tests/scad.sh"
    "povray tests/pov.sh"
    "property tests/property.sh"
    "core tests/core.sh"
    "fuzz tests/fuzz.sh"
    "core-san tests/core.sh TG=build/san/toricgen SAMPLE=1 TG_PREFIX=san_"
    "unit tests/unit.sh"
    "thickening tests/thickening.sh"
    "degree tests/degree.sh"
    "polygons tests/polygons.sh"
    "dtoa tests/dtoa.sh"
    "output tests/output.sh"
    "install tests/install.sh"
    "runner tests/runner.sh"
)
[ ${#groups[@]} = 0 ] && for g in "${all_groups[@]}"; do groups+=("${g%% *}"); done

export TG_FILTER=$filter
RUN=$(mktemp -d)
trap 'rm -rf "$RUN"' EXIT
start=$EPOCHREALTIME

run_group() { # run_group NAME SCRIPT VARS...
    local name=$1 script=$2; shift 2
    mkdir -p "$RUN/$name/tmp"
    local t0=$EPOCHREALTIME
    (
        export TG_COUNTS="$RUN/$name/counts" TMP="$RUN/$name/tmp" TG_GROUP=$name \
            TG_SKIPS="$RUN/$name/skipped"
        : >"$TG_COUNTS"
        for v in "$@"; do export "${v?}"; done
        echo "== $name"
        # shellcheck disable=SC1090
        source tests/lib.sh
        # the processor time of the group's commands (user + system), which
        # the other lane's load does not change as it changes the wall time,
        # when the subshell ends, also by an exit in the script (not through
        # a pipe, whose subshell would count only its own children; in a
        # variable of its own, as the scripts use name and the like)
        _run_times=$RUN/$name/times
        trap 'wait; times >"$_run_times"' EXIT
        # shellcheck disable=SC1090
        source "$script"
    ) >"$RUN/$name/log" 2>&1
    local cpu
    cpu=$(awk 'NR == 2 { for (i = 1; i <= 2; i++) { split($i, p, "m"); t += p[1] * 60 + p[2] } }
               END { printf "%.0f", t }' "$RUN/$name/times" 2>/dev/null)
    awk -v n="$name" -v a="$t0" -v b="$EPOCHREALTIME" -v c="$cpu" \
        'BEGIN { printf "== %s: %.0f s (processor %s s)\n", n, b - a, c }' >>"$RUN/$name/log"
    echo "$name" >>"$RUN/done"
}

running=0
shown=()
show_done() {
    [ -f "$RUN/done" ] || return 0
    while read -r g; do
        [[ " ${shown[*]} " == *" $g "* ]] && continue
        cat "$RUN/$g/log"
        shown+=("$g")
    done <"$RUN/done"
}
for g in "${all_groups[@]}"; do
    read -r name script vars <<<"$g"
    [[ " ${groups[*]} " == *" $name "* ]] || continue
    # shellcheck disable=SC2086
    run_group "$name" "$script" $vars &
    running=$((running + 1))
    if [ $running -ge "$jobs" ]; then
        wait -n
        running=$((running - 1))
        show_done
    fi
done
wait
show_done

cat "$RUN"/*/counts >"$RUN/all" 2>/dev/null
echo "== slowest"
sort -k3 -rn "$RUN/all" | head -10 | awk '{ printf "  %6.2fs %s\n", $3, $2 }'
passed=$(grep -c '^pass ' "$RUN/all")
failed=$(grep -c '^fail ' "$RUN/all")
awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "== %.0f s wall\n", b - a }'
# a skipped group (tests/lib.sh, skip) is named again next to the summary,
# so that nobody takes its silence for a pass
skipped=$(cat "$RUN"/*/skipped 2>/dev/null | awk '{ printf "%s%s", (NR > 1 ? "; " : ""), $0 }')
[ -n "$skipped" ] && echo "skipped groups: $skipped"
echo "$passed passed, $failed failed"
[ "$failed" = 0 ] && [ "$passed" -gt 0 ]
