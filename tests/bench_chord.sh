#!/usr/bin/env bash
# tests/bench_chord.sh - triangles needed for a max chord deviation of 1e-3,
# 1e-4, 1e-5 (relative to the bounding-box diagonal): the adaptive mesh
# against the best uniform grid (not pass/fail).
#
# The deviation is measured by build/check_implicit --chord, which shares no
# code with the generator: every triangle of the OBJ that `toricgen mesh`
# writes is sampled at its barycentric lattice of step 1/6 (25 points, the
# corners left out), and each point's distance to the implicit surface of
# docs/math.md is found by Newton projection; pear_inclined, which has no
# polynomial equation there, is measured against a dense uniform reference
# mesh (BENCH_REF_RES, default 256x512) with the reference's own sag
# cancelled to second order.  The run checks that cancellation on the
# symmetric pear, where both measures apply, and prints both.
#
# Adaptive: `--tolerance E`; if the checker finds more than E, the tolerance
# is lowered by the excess until it does not (both counts are printed).
# Uniform: for each node spacing (arc length, the default; even in the
# parameters, --spacing param) the aspect ratio N1/N0 is swept from 1/8 to
# 8 times the spec's in steps of sqrt(2) at about 8k triangles; then, for
# each tolerance from the loosest, the best ratio so far is searched for
# the smallest N0 that meets it (a grid that passes with one 1% smaller, at
# least one segment, that fails), then ratios a factor 2^(1/4) away on
# either side, further while they win, for the spacing that won (and the
# other one if it came within 15%).  The best uniform grid is the smallest
# over both spacings and all ratios tried.
#
# Optimum: the fewest triangles any mesh can have at E, asymptotically
# (build/optbound, tests/optbound.c: the area integral of sqrt|K| divided by
# the largest area a triangle of that curvature may have), so optimum /
# best uniform is the smallest ratio any mesh could reach.
#
# Environment: BENCH_SURFACES, BENCH_TOLS (default "1e-3 1e-4 1e-5"),
# BENCH_JOBS (searches run side by side, default 2), BENCH_OUT (a directory
# that keeps the results and every measurement, for tests/bench_equal.sh;
# default: a temporary one), BENCH_REF_RES.
set -u
cd "$(dirname "$0")/.."
TG=${TG:-build/toricgen}
CI=build/check_implicit
OB=build/optbound
SURFACES=${BENCH_SURFACES:-sphere torus pear pear_inclined ring_cyclide horn1_part moebius cross_cap}
TOLS=$(printf '%s\n' ${BENCH_TOLS:-1e-3 1e-4 1e-5} | sort -g -r | paste -sd' ')
JOBS=${BENCH_JOBS:-2}
REF_RES=${BENCH_REF_RES:-256x512}
[ -x "$TG" ] && [ -x "$CI" ] && [ -x "$OB" ] ||
    { echo "bench_chord: run make build/toricgen build/check_implicit build/optbound"; exit 1; }
if [ -n "${BENCH_OUT:-}" ]; then
    OUT=$BENCH_OUT
    mkdir -p "$OUT"
else
    OUT=$(mktemp -d)
    trap 'rm -rf "$OUT"' EXIT
fi
mkdir -p "$OUT/tmp"

# ---- measuring one mesh -------------------------------------------------
# checker_args SURFACE: how check_implicit measures it
checker_args() {
    case $1 in
    pear_inclined) echo "--reference $OUT/ref_pear_inclined.obj" ;;
    *) echo "$1" ;;
    esac
}
# serve_start SURFACE: for pear_inclined, one checker that reads the
# reference once and then measures the meshes named on its input (a
# coprocess of the task); serve_stop ends it
serve_start() {
    [ "$1" = pear_inclined ] || return 0
    coproc CHK { exec "$CI" --chord --reference "$OUT/ref_pear_inclined.obj" - 2>/dev/null; }
}
serve_stop() {
    [ -n "${CHK_PID:-}" ] || return 0
    local pid=$CHK_PID
    eval "exec ${CHK[1]}>&-"
    wait "$pid"
}
# check OBJ: the checker's report on the mesh of the current task
check() {
    if [ -n "${CHK_PID:-}" ]; then
        local l
        echo "$1" >&"${CHK[1]}"
        while IFS= read -r l <&"${CHK[0]}"; do
            [ "$l" = end ] && break
            echo "$l"
        done
    else
        # shellcheck disable=SC2046
        "$CI" --chord $(checker_args "$S") "$1" 2>&1
    fi
}
# measure SURFACE TOGGLE-ARGS...: sets M_TRI, M_ERR (the checker's max
# chord error, "inf" when the mesh or the check failed); every measurement
# is appended to $OUT/log.SURFACE
measure() {
    local s=$1; shift
    local obj="$OUT/tmp/$s.$BASHPID.obj" out
    M_TRI=0 M_ERR=inf
    if "$TG" mesh "scenes/$s.toric" "$@" -o "$obj" >/dev/null 2>"$obj.err"; then
        out=$(S=$s check "$obj")
        M_TRI=$(echo "$out" | awk '/^triangles:/ { print $2 }')
        if echo "$out" | grep -q '^unconverged: 0$'; then
            M_ERR=$(echo "$out" | awk '/^max_chord_error:/ { print $2 }')
        fi
        [ -n "$M_TRI" ] || M_TRI=0
    fi
    rm -f "$obj" "$obj.err"
    echo "$* $M_TRI $M_ERR" >>"$OUT/log.$s"
}
# le A B: A <= B as numbers
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 <= b + 0) }'; }
calc() { awk "BEGIN { print $1 }"; }

# ---- adaptive -------------------------------------------------------------
# adaptive SURFACE: per tolerance "E tri_at_E err_at_E tri err tolerance_used"
adaptive() {
    local s=$1 e t tri0 err0
    for e in $TOLS; do
        t=$e
        measure "$s" --tolerance "$t"
        tri0=$M_TRI err0=$M_ERR
        for _ in 1 2 3 4; do
            le "$M_ERR" "$e" && break
            [ "$M_ERR" = inf ] && break
            t=$(calc "$t * $e / $M_ERR * 0.995")
            measure "$s" --tolerance "$t"
        done
        echo "$e $tri0 $err0 $M_TRI $M_ERR $t"
    done >"$OUT/adaptive.$s"
}

# ---- uniform --------------------------------------------------------------
# grid R N0: "N0xN1" with N1 = R * N0 rounded to an even count >= 2
grid() { awk -v r="$1" -v n="$2" 'BEGIN { m = 2 * int(r * n / 2 + 0.5); if (m < 2) m = 2; if (m > 2048) m = 2048; printf "%dx%d", n, m }'; }
# search SURFACE SPACING R E C: smallest N0 of ratio R meeting E, starting
# from the estimate err * triangles = C; sets S_TRI S_ERR S_GRID
# (S_TRI = 0: none up to 2048).  Done when a pass P and a failure F are
# within 1% (at least 1); each next N0 comes from the local model
# err ~ N0^-2: from a failure, where the model puts the boundary; from a
# pass, there too, or 1% below the pass when the model puts the boundary
# within that 1%.  With LIMIT (triangles) > 0 the search gives up (S_TRI
# 0) once it cannot beat LIMIT: a failure with at least LIMIT triangles,
# or, before any pass, a next grid of over 1.25 LIMIT (from N0 = 20 on:
# below, a step of N0 is too coarse for the estimate).
search() {
    local s=$1 sp=$2 r=$3 e=$4 c=$5 limit=${6:-0} n p=0 f=1 g
    S_TRI=0 S_ERR=inf S_GRID=-
    n=$(awk -v c="$c" -v e="$e" -v r="$r" 'BEGIN { n = int(sqrt(c / (e * 2 * r)) * 1.002 + 0.999); print (n < 2 ? 2 : n > 2048 ? 2048 : n) }')
    for _ in $(seq 12); do
        g=$(grid "$r" "$n")
        if [ "$limit" -gt 0 ] && [ "$p" = 0 ] && [ "$n" -ge 20 ] &&
           [ "$((2 * ${g%x*} * ${g#*x}))" -gt "$((limit * 5 / 4))" ]; then
            break
        fi
        measure "$s" --res "$g" --spacing "$sp"
        if [ "$M_ERR" != inf ] && le "$M_ERR" "$e"; then
            p=$n S_TRI=$M_TRI S_ERR=$M_ERR S_GRID=$g
        else
            f=$n
            [ "$n" = 2048 ] && break
            [ "$limit" -gt 0 ] && [ "$M_TRI" -ge "$limit" ] && { S_TRI=0; break; }
        fi
        n=$(awk -v n="$n" -v err="$M_ERR" -v e="$e" -v p="$p" -v f="$f" 'BEGIN {
            d = int(p / 100); if (d < 1) d = 1
            if (p > 0 && p - f <= d) { print 0; exit }
            if (err == "inf") m = p > 0 ? int((p + f) / 2) : 2 * n
            else {
                b = n * sqrt(err / e)
                m = int(b * 1.002 + 0.999)
                if (p == n && b >= p - d) m = p - d
            }
            if (p > 0 && m >= p) m = p - 1
            if (m <= f) m = f + 1
            if (m > 2048) m = 2048
            print (p > 0 && m >= p) ? 0 : m }')
        [ "$n" = 0 ] && break
    done
}
# sweep SURFACE SPACING: ratios r0 * 2^(k/2) at about 8000 triangles into
# $OUT/sweep.SURFACE.SPACING ("ratio err*triangles"); prints the best ratio
sweep() {
    local s=$1 sp=$2 r0 k r n c best_r="" best_c=""
    r0=$(awk '/^resolution/ { print $3 / $2; exit }' "scenes/$s.toric")
    : >"$OUT/sweep.$s.$sp"
    for k in -6 -5 -4 -3 -2 -1 0 1 2 3 4 5 6; do
        r=$(calc "$r0 * 2 ^ ($k / 2)")
        n=$(awk -v r="$r" 'BEGIN { n = int(sqrt(8000 / (2 * r)) + 0.5); print (n < 2 ? 2 : n) }')
        measure "$s" --res "$(grid "$r" "$n")" --spacing "$sp"
        [ "$M_ERR" = inf ] && continue
        c=$(calc "$M_ERR * $M_TRI")
        echo "$r $c" >>"$OUT/sweep.$s.$sp"
        if [ -z "$best_c" ] || le "$c" "$best_c"; then best_c=$c best_r=$r; fi
    done
    echo "$best_r"
}
# try SURFACE SPACING R E [LIMIT]: searches ratio R from the estimate of
# the nearest ratio measured (the latest of equals), records the result as
# that ratio's estimate; sets S_TRI S_ERR S_GRID
try() {
    local s=$1 sp=$2 r=$3 e=$4 c
    c=$(awk -v r="$r" 'BEGIN { b = -1 } { d = log($1 / r); if (d < 0) d = -d; if (b < 0 || d <= b) { b = d; c = $2 } } END { print c }' "$OUT/sweep.$s.$sp")
    search "$s" "$sp" "$r" "$e" "$c" "${5:-0}"
    [ "$S_TRI" -gt 0 ] && echo "$r $(calc "$S_ERR * $S_TRI")" >>"$OUT/sweep.$s.$sp"
}
# uniform SURFACE: both spacings; per spacing and tolerance a line
# "E tri err grid ratio" in $OUT/uniform.SURFACE.SPACING.  At each
# tolerance both spacings try their best ratio so far; then, for the
# winning spacing (and the other one if it came within 15%), ratios a step
# of 2^(1/4) away on either side, further while they win (3 steps at most;
# a search stops as soon as it cannot win).
uniform() {
    local s=$1 sp e j rr r0 w o
    declare -A br tri err grd
    for sp in arc param; do br[$sp]=$(sweep "$s" $sp); : >"$OUT/uniform.$s.$sp"; done
    for e in $TOLS; do
        for sp in arc param; do
            try "$s" $sp "${br[$sp]}" "$e"
            tri[$sp]=$S_TRI err[$sp]=$S_ERR grd[$sp]=$S_GRID
        done
        for sp in arc param; do
            w=${tri[$sp]} o=${tri[$([ $sp = arc ] && echo param || echo arc)]}
            [ "$w" -gt 0 ] || continue
            [ "$o" -gt 0 ] && [ "$w" -gt "$((o + o * 15 / 100))" ] && continue
            # from the best ratio a step of 2^(1/4) each way, on while it wins
            r0=${br[$sp]}
            for j in -1 1; do
                rr=$r0
                for _ in 1 2 3; do
                    rr=$(calc "$rr * 2 ^ ($j / 4)")
                    try "$s" $sp "$rr" "$e" "${tri[$sp]}"
                    [ "$S_TRI" -gt 0 ] && [ "$S_TRI" -lt "${tri[$sp]}" ] || break
                    tri[$sp]=$S_TRI err[$sp]=$S_ERR grd[$sp]=$S_GRID br[$sp]=$rr
                done
            done
        done
        for sp in arc param; do
            echo "$e ${tri[$sp]} ${err[$sp]} ${grd[$sp]} ${br[$sp]}" >>"$OUT/uniform.$s.$sp"
        done
    done
}

# ---- the reference of pear_inclined, and its check on the pear ---------------
reference_check() {
    "$TG" mesh scenes/pear.toric --res "$REF_RES" -o "$OUT/ref_pear.obj" >/dev/null &&
    "$TG" mesh scenes/pear.toric --tolerance 1e-5 -o "$OUT/tmp/pear5.obj" >/dev/null || return 1
    local a b
    a=$("$CI" --chord pear "$OUT/tmp/pear5.obj" | awk '/^max_chord_error:/ { print $2 }')
    b=$("$CI" --chord --reference "$OUT/ref_pear.obj" "$OUT/tmp/pear5.obj" | awk '/^max_chord_error:/ { print $2 }')
    echo "$a $b" >"$OUT/refcheck"
    rm -f "$OUT/ref_pear.obj" "$OUT/tmp/pear5.obj"
}
if [[ " $SURFACES " == *" pear_inclined "* ]]; then
    "$TG" mesh scenes/pear_inclined.toric --res "$REF_RES" -o "$OUT/ref_pear_inclined.obj" >/dev/null || exit 1
fi

# ---- run every search, JOBS at a time ------------------------------------------
t0=$EPOCHREALTIME
rm -f "$OUT"/log.* "$OUT"/adaptive.* "$OUT"/uniform.* "$OUT"/sweep.*
tasks=()
[[ " $SURFACES " == *" pear_inclined "* ]] && tasks+=("reference_check")
for s in $SURFACES; do tasks+=("uniform $s" "adaptive $s"); done
# task FUNCTION SURFACE...: one search with its own checker where it has one
task() {
    [ "$1" = reference_check ] && { reference_check; return; }
    serve_start "$2"
    "$@"
    serve_stop
}
for t in "${tasks[@]}"; do
    # shellcheck disable=SC2086
    task $t &
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
done
wait
secs=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.0f", b - a }')

# ---- the table ------------------------------------------------------------------
echo "Triangles for a max chord deviation <= E (relative to the bbox diagonal), measured by"
echo "check_implicit --chord (25 points per triangle; pear_inclined against a $REF_RES reference)"
printf '%-14s %-6s %9s %10s | %9s %-10s %9s %-10s | %9s %6s | %8s %6s %6s\n' surface E adaptive err \
    arc grid param grid best_unif ratio optimum a/opt opt/u
for s in $SURFACES; do
    "$OB" "scenes/$s.toric" >"$OUT/optimum.$s" 2>&1
    for e in $TOLS; do
        opt=$(awk -v e="$e" '$1 == "optimum" { sub(":", "", $2); if ($2 + 0 == e + 0) print $3 }' "$OUT/optimum.$s")
        read -r _ a0 ae0 a ae at < <(awk -v e="$e" '$1 == e' "$OUT/adaptive.$s")
        read -r _ ua uae uag _ < <(awk -v e="$e" '$1 == e' "$OUT/uniform.$s.arc")
        read -r _ up upe upg _ < <(awk -v e="$e" '$1 == e' "$OUT/uniform.$s.param")
        best=$(awk -v a="$ua" -v b="$up" 'BEGIN { if (a == 0) print b; else if (b == 0) print a; else print (a < b ? a : b) }')
        ratio=$(awk -v a="$a" -v b="$best" 'BEGIN { if (a > 0 && b > 0) printf "%.2f", a / b; else print "-" }')
        printf '%-14s %-6s %9s %10s | %9s %-10s %9s %-10s | %9s %6s | %8s %6s %6s\n' "$s" "$e" "$a" \
            "$(printf '%.3e' "$ae")" "$ua" "$uag" "$up" "$upg" "$best" "$ratio" "${opt:--}" \
            "$(awk -v a="$a" -v o="$opt" 'BEGIN { if (a > 0 && o > 0) printf "%.2f", a / o; else print "-" }')" \
            "$(awk -v u="$best" -v o="$opt" 'BEGIN { if (u > 0 && o > 0) printf "%.2f", o / u; else print "-" }')"
        if [ "$a0" != "$a" ]; then
            printf '%-14s %-6s   (--tolerance %s gave %s triangles at %s; %s meets E)\n' "" "" "$e" \
                "$a0" "$(printf '%.4e' "$ae0")" "$(printf '%.4g' "$at")"
        fi
    done
done
echo "ratio = adaptive / best uniform (goal <= 0.33 where the curvature varies, <= 1 on the sphere)"
echo "optimum = the fewest triangles any mesh can have at E as E -> 0 (build/optbound: the area"
echo "integral of sqrt|K| over the largest triangle a quadratic allows); opt/u = optimum / best"
echo "uniform, the smallest ratio any mesh could reach"

# ---- where the triangles go: per triangle at one tolerance ----------------------
# stats SURFACE OPTIONS...: "p10 p50 p90 shape50" of the mesh
stats() {
    local s=$1; shift
    local obj="$OUT/tmp/stats.obj"
    "$TG" mesh "scenes/$s.toric" "$@" -o "$obj" >/dev/null 2>&1 || { echo "- - - -"; return; }
    # shellcheck disable=SC2046
    "$CI" --chord --stats $(checker_args "$s") "$obj" |
        awk '/^triangle_deviation/ { d = $2 " " $3 " " $4 } /^triangle_shape/ { h = $3 } END { print d, h }'
    rm -f "$obj"
}
em=$(printf '%s\n' $TOLS | awk '$1 == 1e-4 { f = $1 } END { print f }')
[ -n "$em" ] || em=${TOLS%% *}
echo
echo "Per triangle at E = $em: its largest deviation as a share of the mesh's largest"
echo "(10th, 50th, 90th percentile: how much of the tolerance the triangles use) and its"
echo "shape (longest edge / its altitude, median: 1.15 equilateral, 2 half a square)"
printf '%-14s | %-23s %5s | %-15s %17s %7s\n' surface "adaptive: p10   p50   p90" shape "best uniform" "p10   p50   p90" shape
for s in $SURFACES; do
    at=$(awk -v e="$em" '$1 == e { print $6 }' "$OUT/adaptive.$s")
    read -r ua ug < <(awk -v e="$em" '$1 == e { print $2, $4 }' "$OUT/uniform.$s.arc")
    read -r up pg < <(awk -v e="$em" '$1 == e { print $2, $4 }' "$OUT/uniform.$s.param")
    if [ "$ua" -gt 0 ] && { [ "$up" = 0 ] || [ "$ua" -le "$up" ]; }; then g=$ug sp=arc; else g=$pg sp=param; fi
    read -r a1 a2 a3 ash < <(stats "$s" --tolerance "$at")
    read -r u1 u2 u3 ush < <(stats "$s" --res "$g" --spacing $sp)
    printf '%-14s | %11s %5s %5s %5s | %-15s %5s %5s %5s %7s\n' "$s" "$a1" "$a2" "$a3" "$ash" \
        "$g $sp" "$u1" "$u2" "$u3" "$ush"
done
if [ -s "$OUT/refcheck" ]; then
    read -r a b <"$OUT/refcheck"
    echo "reference check: pear --tolerance 1e-5 measured $a against the equation, $b against a $REF_RES reference"
fi
rm -f "$OUT/ref_pear_inclined.obj"
echo "($(cat "$OUT"/log.* | wc -l) meshes measured in ${secs} s, $JOBS at a time)"
