# tests/property.sh - properties of the generator on random valid specs
# (sourced by tests/run.sh after tests/lib.sh).  build/randspec writes the
# specs from fixed seeds (so every run checks the same ones; tests/randspec.c
# says how they are made valid and what their surfaces are), and every spec
# must satisfy, with `info` and `mesh`:
#   never_crashes       exit 0, or exit 1 with one line "FILE:LINE:COL: msg"
#                       or "FILE: msg" on stderr (no signal, no exit >= 2);
#                       also for build/san/toricgen on a sample (san_...)
#   valid_specs_accepted  the specs are valid, so exit 0 (a refusal is
#                       reported, and the spec skips the properties below)
#   deterministic       info and the OBJ byte-identical on a second run
#   euler               the Euler characteristic, orientability, closedness
#                       and boundary count are those randspec derives from
#                       the domain's identifications (its "# expect:" line),
#                       the same at --res 6, 8, 16, 32, 64, with
#                       -2 <= chi <= 2, closed and orientable => a volume,
#                       chi = 2 => closed, and equal to `euler_expected:`
#                       where info prints it
#   area_second_order   with A_ref = (4 A64 - A32) / 3 (Richardson from
#                       --res 32 and 64), the errors of --res 8, 16, 32
#                       fall by a factor in [3, 5.5] per doubling (or, as
#                       second order is a limit, from --res 16 or 32 on,
#                       with the reference from 128 or 256); a spec that is
#                       not second order is skipped when it is singular:
#                       singular_mesh_vertices > 0 (cusps converge slower),
#                       or exact normals turning by > 60 degrees across one
#                       edge of the --res 64 mesh (a pinch point, a nearly
#                       singular strip)
#   no_duplicate_vertices  no two OBJ vertices (--res 16) coincide after
#                       rounding to 1e-9 of the bounding box; skipped where
#                       the surface crosses itself (manifold_edges: no,
#                       shell: display); coincidences where the surface
#                       has singular mesh vertices are skipped too (near a
#                       corner with Vol2(Theta) > 1 the patch is flat to
#                       high order: distinct points within 1e-9)
#   covering            where info prints `covering:`, it is 1
#   meets_tolerance     the adaptive mesh at --tolerance 1e-3 is within it:
#                       info's max_chord_error (gen/chord.c, a separate pass
#                       over the finished mesh, 18 points per face, 45 more
#                       on faces near the largest) is at
#                       most its tolerance:.  The refinement stops on its own
#                       samples; where those miss a sharp bend inside a face
#                       this fails (13 of 40 random specs did at 1e-3)
# Every spec in tests/property_failures/ (minimal failing specs found by
# this test, each with its "# expect:" line) is checked the same way as its
# own test, property_regression_NAME.
# A failure names its specs, shows the first ones' text and the command that
# writes them again.
RANDSPEC=${RANDSPEC:-build/randspec}
AREAS=${AREAS:-build/areas}
SAN_TG=${SAN_TG:-build/san/toricgen}
PROP_SEEDS=${PROP_SEEDS:-"1:100 2:100"}     # SEED:COUNT for build/randspec
PROP_SAN_EVERY=${PROP_SAN_EVERY:-7}         # one spec in 7 also under ASan
PROP_DIR=$TMP/property
export TG_BG=${PROP_JOBS:-2}

# load_info FILE: the "key: value" lines of an info report into INFO[key]
# (plain bash: a spec's checks read some 40 values)
declare -A INFO
load_info() {
    local k v
    INFO=()
    [ -f "$1" ] || return 0
    while IFS= read -r k; do
        v=${k#*: }
        k=${k%%: *}
        [ -n "${INFO[$k]+x}" ] || INFO[$k]=$v
    done <"$1"
}
# load_expect SPEC: the spec's "# expect: KEY VALUE ..." line into EXPECT[key]
declare -A EXPECT
load_expect() {
    local line w i
    EXPECT=()
    while IFS= read -r line; do
        [[ $line == "# expect: "* ]] || continue
        read -ra w <<<"${line#\# expect: }"
        for ((i = 0; i + 1 < ${#w[@]}; i += 2)); do EXPECT[${w[i]}]=${w[i + 1]}; done
        break
    done <"$1"
}
# note RESULT PROP STATUS DETAIL: one result line of a spec
note() { printf '%s %s %s\n' "$2" "$3" "${*:4}" >>"$1"; }

# clean_exit RC ERR: whether a run ended as toricgen promises (0, or 1 with
# one message line on stderr)
clean_exit() {
    local lines re='^[^: ][^:]*(:[0-9]+:[0-9]+)?: .+'
    [ "$1" = 0 ] && return 0
    mapfile -t lines <"$2"
    [ "$1" = 1 ] && [ ${#lines[@]} = 1 ] && [[ ${lines[0]} =~ $re ]]
}

# run_tg OUT ERR TG ARGS...: runs the generator; RC gets its exit status
run_tg() {
    local out=$1 err=$2; shift 2
    "$@" >"$out" 2>"$err"
    RC=$?
}

# check_runs RESULT DIR TG SPEC PREFIX: property never_crashes for one
# generator; leaves DIR/PREFIXinfo8.txt and DIR/PREFIXmesh16.obj
check_runs() {
    local res=$1 d=$2 tg=$3 spec=$4 p=$5 why=""
    run_tg "$d/${p}info8.txt" "$d/${p}info8.err" "$tg" info "$spec" --res 8
    clean_exit $RC "$d/${p}info8.err" || why="info exit $RC: $(head -c 300 "$d/${p}info8.err")"
    local irc=$RC
    run_tg "$d/${p}mesh16.out" "$d/${p}mesh16.err" "$tg" mesh "$spec" --res 16 -o "$d/${p}mesh16.obj"
    clean_exit $RC "$d/${p}mesh16.err" || why="$why mesh exit $RC: $(head -c 300 "$d/${p}mesh16.err")"
    if [ -n "$why" ]; then note "$res" "${p}never_crashes" fail "$why"; else note "$res" "${p}never_crashes" ok; fi
    ACCEPTED=$([ $irc = 0 ] && [ $RC = 0 ] && echo 1)
    [ -n "$ACCEPTED" ] || REFUSAL="$(cat "$d/${p}info8.err" "$d/${p}mesh16.err" | head -1)"
}

# check_deterministic RESULT DIR SPEC: a second info and mesh, byte for byte
check_deterministic() {
    local res=$1 d=$2 spec=$3
    "$TG" info "$spec" --res 8 >"$d/info8b.txt" 2>/dev/null
    "$TG" mesh "$spec" --res 16 -o "$d/mesh16b.obj" >/dev/null 2>&1
    if cmp -s "$d/info8.txt" "$d/info8b.txt" && cmp -s "$d/mesh16.obj" "$d/mesh16b.obj"; then
        note "$res" deterministic ok
    else
        note "$res" deterministic fail "info or OBJ differs between two runs"
    fi
}

# check_euler RESULT DIR SPEC: the topology against the spec's expectation
check_euler() {
    local res=$1 d=$2 spec=$3 why="" r f e want got
    load_expect "$spec"
    want="${EXPECT[euler]-} ${EXPECT[orientable]-} ${EXPECT[closed]-} ${EXPECT[boundary]-}"
    for r in 6 8 16 32 64; do
        f=$d/info$r.txt
        [ -s "$f" ] || "$TG" info "$spec" --res $r >"$f" 2>/dev/null
        load_info "$f"
        e=${INFO[euler]-}
        got="$e ${INFO[orientable]-} ${INFO[closed]-} ${INFO[boundary_components]-}"
        [ "$got" = "$want" ] || why="$why --res $r: got '$got' want '$want';"
        [[ $e =~ ^-?[0-9]+$ ]] && [ "$e" -ge -2 ] && [ "$e" -le 2 ] || why="$why --res $r: euler '$e' outside -2..2;"
        [ -z "${INFO[euler_expected]-}" ] || [ "${INFO[euler_expected]}" = "$e" ] ||
            why="$why --res $r: euler $e but euler_expected ${INFO[euler_expected]};"
        if [ "${INFO[closed]-}" = yes ] && [ "${INFO[orientable]-}" = yes ] && [ -z "${INFO[volume]-}" ]; then
            why="$why --res $r: closed and orientable without a volume;"
        fi
        [ "$e" != 2 ] || [ "${INFO[closed]-}" = yes ] || why="$why --res $r: euler 2 but not closed;"
    done
    if [ -n "$why" ]; then note "$res" euler fail "$why"; else note "$res" euler ok; fi
}

# area_at DIR SPEC RES: the area at --res RES (info, run once per DIR;
# above --res 64, where only the area is needed, build/areas: the same
# mesh and area through the library, without info's chord error and
# thickness limits, which are most of info's time there)
area_at() {
    local f=$1/info$3.txt
    if [ ! -s "$f" ] && [ "$3" -gt 64 ]; then
        "$AREAS" "$2" "$3" | awk '$2 != "-" { print "area: " $2 }' >"$f"
    fi
    [ -s "$f" ] || "$TG" info "$2" --res "$3" >"$f" 2>/dev/null
    load_info "$f"
    AREA=${INFO[area]-}
}

# area_ratios A B C D: "ok|fail ..." for the areas at --res r, 2r, 4r, 8r:
# the error ratios of r, 2r, 4r against A_ref = (4 D - C) / 3 in [3, 5.5]
area_ratios() {
    awk -v a="$1" -v b="$2" -v c="$3" -v r="$4" 'BEGIN {
        ref = (4 * r - c) / 3; e1 = a - ref; e2 = b - ref; e3 = c - ref
        if (e1 < 0) e1 = -e1; if (e2 < 0) e2 = -e2; if (e3 < 0) e3 = -e3
        # errors at rounding level: converged, nothing to measure
        if (e1 <= 1e-12 * (ref < 0 ? -ref : ref)) { print "ok converged"; exit }
        q1 = e2 > 0 ? e1 / e2 : 1e9; q2 = e3 > 0 ? e2 / e3 : 1e9
        ok = q1 >= 3 && q1 <= 5.5 && q2 >= 3 && q2 <= 5.5
        printf "%s areas %s %s %s %s, error ratios %.3f %.3f\n", ok ? "ok" : "fail", a, b, c, r, q1, q2 }'
}

# normal_turn OBJ: the largest angle (degrees, sign-agnostic) between the
# exact normals at the two ends of a mesh edge; near a point where
# p_u x p_v vanishes (a pinch point, a nearly singular strip) the exact
# normal turns fast, so a fine mesh still shows a large turn there
normal_turn() {
    awk '$1 == "vn" { n++; X[n] = $2; Y[n] = $3; Z[n] = $4 }
         $1 == "f" { for (k = 2; k <= 4; k++) { split($k, p, "/"); c[k - 1] = p[3] }
             for (k = 1; k <= 3; k++) { a = c[k]; b = c[k % 3 + 1]
                 d = X[a] * X[b] + Y[a] * Y[b] + Z[a] * Z[b]; if (d < 0) d = -d; if (d > 1) d = 1
                 t = atan2(sqrt(1 - d * d), d); if (t > w) w = t } }
         END { printf "%.0f\n", w * 57.29577951308232 }' "$1"
}

# adaptive_area DIR SPEC: "ok|fail ..." for the areas of the adaptive
# meshes at tolerances 1e-3, 1e-4, 1e-5: the chord error is second order
# in the edge length, so the area error falls with the tolerance, by a
# factor in [4, 25] per decade against A_ref = (10 A5 - A4) / 9
adaptive_area() {
    local t a=()
    for t in 1e-3 1e-4 1e-5; do
        a+=("$("$TG" info "$2" --tolerance $t 2>/dev/null | sed -n 's/^area: //p')")
    done
    awk -v a="${a[0]}" -v b="${a[1]}" -v c="${a[2]}" 'BEGIN {
        if (a == "" || b == "" || c == "") { print "fail no area"; exit }
        ref = (10 * c - b) / 9; e1 = a - ref; e2 = b - ref
        if (e1 < 0) e1 = -e1; if (e2 < 0) e2 = -e2
        if (e1 <= 1e-12 * (ref < 0 ? -ref : ref)) { print "ok converged"; exit }
        q = e2 > 0 ? e1 / e2 : 1e9
        printf "%s adaptive areas %s %s %s, error ratio %.3f\n", (q >= 4 && q <= 25) ? "ok" : "fail", a, b, c, q }'
}

# check_area RESULT DIR SPEC: second-order convergence of the area, from
# --res 8; second order is a limit, so a spec that is not there yet (a
# crumpled random surface at 8 x 16) is tried again from --res 16 and 32.
# Not second order by then is a failure, unless the surface is singular:
# singular mesh vertices, or a point off the vertices where the exact
# normals of the --res 64 mesh turn by more than 60 degrees across an edge
# (a pinch point, a nearly singular strip along an edge): skipped then.
# A standard patch whose lattice parametrization crowds most of the polygon
# into a thin strip (a long edge facing a short one, unit weights) is not
# second order on the uniform lattice rings (the faces in the strip are
# slivers along a curve); its adaptive meshes must still converge.
check_area() {
    local res=$1 d=$2 spec=$3 r out="" a1 a2 a3 a4 first="" singular="" structure
    area_at "$d" "$spec" 64
    [ "${INFO[singular_mesh_vertices]-}" = 0 ] || singular=1
    structure=${INFO[structure]-}
    for r in 8 16 32; do
        area_at "$d" "$spec" $r; a1=$AREA
        area_at "$d" "$spec" $((2 * r)); a2=$AREA
        area_at "$d" "$spec" $((4 * r)); a3=$AREA
        area_at "$d" "$spec" $((8 * r)); a4=$AREA
        out=$(area_ratios "$a1" "$a2" "$a3" "$a4")
        [ -n "$first" ] || first=$out
        [ "${out%% *}" = ok ] && break
    done
    if [ "${out%% *}" = ok ]; then
        note "$res" area_second_order ok "from --res $r"
    elif [ -n "$singular" ]; then
        note "$res" area_second_order skip "singular mesh vertices"
    elif "$TG" mesh "$spec" --res 64 -o "$d/mesh64.obj" >/dev/null 2>&1 &&
        [ "$(normal_turn "$d/mesh64.obj")" -gt 60 ]; then
        note "$res" area_second_order skip "singular point off the vertices"
    elif [ "$structure" = standard ] && out=$(adaptive_area "$d" "$spec") &&
        [ "${out%% *}" = ok ]; then
        note "$res" area_second_order ok "${out#* } (uniform rings: ${first#* })"
    else
        note "$res" area_second_order fail "from --res 8: ${first#* }; from --res 32: ${out#* }"
    fi
}

# check_duplicates RESULT DIR SPEC: no two OBJ vertices at one place
check_duplicates() {
    local res=$1 d=$2
    load_info "$d/info16.txt"
    if [ "${INFO[manifold_edges]-}" = no ] || [ "${INFO[shell]-}" = display ]; then
        note "$res" no_duplicate_vertices skip "crosses itself"
        return
    fi
    local n
    n=$(awk 'NR == FNR { if ($1 == "v") for (k = 2; k <= 4; k++) {
                 if (!(k in lo) || $k + 0 < lo[k]) lo[k] = $k + 0
                 if (!(k in hi) || $k + 0 > hi[k]) hi[k] = $k + 0 }
             next }
         FNR == 1 { s = 0; for (k = 2; k <= 4; k++) s += (hi[k] - lo[k])^2; s = sqrt(s); if (s == 0) s = 1 }
         $1 == "v" { key = sprintf("%.0f %.0f %.0f", ($2 - lo[2]) / s * 1e9, ($3 - lo[3]) / s * 1e9,
                                   ($4 - lo[4]) / s * 1e9)
                     if (key in seen) dup++; seen[key] = 1 }
         END { print dup + 0 }' "$d/mesh16.obj" "$d/mesh16.obj")
    if [ "$n" = 0 ]; then
        note "$res" no_duplicate_vertices ok
    elif [ "${INFO[singular_mesh_vertices]-}" != 0 ]; then
        # next to a singular point (a corner with Vol2(Theta) > 1) the patch
        # is flat to high order: distinct vertices there land within 1e-9
        note "$res" no_duplicate_vertices skip "singular mesh vertices"
    else
        note "$res" no_duplicate_vertices fail "$n vertices coincide with another (--res 16)"
    fi
}

# check_covering RESULT DIR: covering: 1 where info prints it
check_covering() {
    local res=$1 c
    load_info "$2/info16.txt"
    c=${INFO[covering]-}
    if [ -z "$c" ]; then note "$res" covering skip "not printed"
    elif [ "$c" = 1 ]; then note "$res" covering ok
    else note "$res" covering fail "covering: $c"
    fi
}

# check_tolerance RESULT DIR SPEC: the adaptive mesh within its tolerance
check_tolerance() {
    local res=$1 d=$2 spec=$3
    "$TG" info "$spec" --tolerance 1e-3 >"$d/infotol.txt" 2>"$d/infotol.err"
    load_info "$d/infotol.txt"
    local t=${INFO[tolerance]-} e=${INFO[max_chord_error]-}
    if [ -z "$t" ] || [ -z "$e" ]; then
        note "$res" meets_tolerance skip "no adaptive mesh: $(head -c 100 "$d/infotol.err")"
    elif awk -v t="$t" -v e="$e" 'BEGIN { exit !(e <= t * (1 + 1e-12)) }'; then
        note "$res" meets_tolerance ok
    else
        note "$res" meets_tolerance fail "max_chord_error $e over tolerance $t"
    fi
}

# check_spec SPEC RESULT SAN: every property of one spec into RESULT
check_spec() {
    local spec=$1 res=$2 san=$3 d
    d=$(mktemp -d "$PROP_DIR/work.XXXXXX")
    : >"$res"
    ACCEPTED="" REFUSAL=""
    [ -z "$san" ] || check_runs "$res" "$d" "$SAN_TG" "$spec" san_
    check_runs "$res" "$d" "$TG" "$spec" ""
    if [ -z "$ACCEPTED" ]; then
        note "$res" valid_specs_accepted fail "refused: $REFUSAL"
        rm -rf "$d"
        return
    fi
    note "$res" valid_specs_accepted ok
    check_deterministic "$res" "$d" "$spec"
    check_euler "$res" "$d" "$spec"
    check_area "$res" "$d" "$spec"
    check_duplicates "$res" "$d"
    check_covering "$res" "$d"
    check_tolerance "$res" "$d" "$spec"
    rm -rf "$d"
}

# spec_text SPEC: the spec and how to write it again
spec_text() {
    local seed
    seed=$(sed -n 's/^# randspec seed \([0-9]*\):.*/\1/p' "$1")
    [ -n "$seed" ] && echo "    (again: $RANDSPEC $seed COUNT DIR, with COUNT from PROP_SEEDS=\"$PROP_SEEDS\"; file $(basename "$1"))"
    sed 's/^/    | /' "$1" | head -40
}

# tally PROP STATUS: "N reason, N reason" over the result lines of PROP
# with STATUS that give a reason
tally() {
    cat "$PROP_DIR"/res/*.res | awk -v p="$1" -v s="$2" '$1 == p && $2 == s && NF > 2 { $1 = $2 = ""; print }' |
        sed 's/^ *//' | sort | uniq -c | awk '{ c = $1; $1 = ""; printf "%s%d%s", n++ ? ", " : "", c, $0 }'
}

# report PROP LABEL: one test line for property PROP over every result file
report() {
    local prop=$1 name=property_$1 ok skip fail
    want "$name" || return 0
    ok=$(cat "$PROP_DIR"/res/*.res | awk -v p="$prop" '$1 == p && $2 == "ok"' | wc -l)
    skip=$(cat "$PROP_DIR"/res/*.res | awk -v p="$prop" '$1 == p && $2 == "skip"' | wc -l)
    fail=$(grep -l "^$prop fail" "$PROP_DIR"/res/*.res 2>/dev/null | wc -l)
    local why how
    why=$(tally "$prop" skip)
    how=$(tally "$prop" ok)
    local detail="$ok specs${how:+ ($how)}"
    [ "$skip" = 0 ] || detail="$detail, $skip skipped${why:+ ($why)}"
    if [ "$fail" = 0 ]; then
        pass "$name" "$detail"
        return
    fi
    local msg="$fail of $((ok + skip + fail)) specs fail ($detail pass or skip):" f shown=0
    for f in $(grep -l "^$prop fail" "$PROP_DIR"/res/*.res); do
        local spec
        spec=$(cat "${f%.res}.spec")
        msg="$msg
  $(basename "$spec"): $(grep "^$prop fail" "$f" | head -1 | cut -d' ' -f3- | head -c 600)"
        if [ $shown -lt 3 ]; then
            msg="$msg
$(spec_text "$spec")"
            shown=$((shown + 1))
        fi
    done
    fail "$name" "$msg"
}

# run_all SPEC...: check_spec on each (in the background, TG_BG at a time)
run_all() {
    local i=0 spec
    mkdir -p "$PROP_DIR/res"
    for spec in "$@"; do
        i=$((i + 1))
        local san=""
        [ $((i % PROP_SAN_EVERY)) = 1 ] && san=1
        echo "$spec" >"$PROP_DIR/res/$i.spec"
        bg check_spec "$spec" "$PROP_DIR/res/$i.res" "$san"
    done
    bg_wait
}

props="never_crashes san_never_crashes valid_specs_accepted deterministic euler area_second_order no_duplicate_vertices covering meets_tolerance"
wanted=""
for p in randspec $props; do want "property_$p" && wanted=1; done
mkdir -p "$PROP_DIR/specs"
if [ -n "$wanted" ]; then
    : >"$PROP_DIR/list"
    gen_ok=1
    for sc in $PROP_SEEDS; do
        "$RANDSPEC" "${sc%%:*}" "${sc#*:}" "$PROP_DIR/specs" >>"$PROP_DIR/list" 2>>"$PROP_DIR/randspec.log" || gen_ok=""
    done
    nspecs=$(wc -l <"$PROP_DIR/list")
    if [ -n "$gen_ok" ] && [ "$nspecs" -ge 200 ]; then
        pass property_randspec "$nspecs specs from seeds $PROP_SEEDS"
    else
        fail property_randspec "$nspecs specs: $(tail -3 "$PROP_DIR/randspec.log")"
    fi
    # shellcheck disable=SC2046
    run_all $(cat "$PROP_DIR/list")
    for p in $props; do report "$p"; done
fi

# ---- regressions: the minimal failing specs found so far ----
for spec in tests/property_failures/*.toric; do
    [ -e "$spec" ] || continue
    name=property_regression_$(basename "$spec" .toric)
    want "$name" || continue
    rm -rf "$PROP_DIR/res"
    mkdir -p "$PROP_DIR/res"
    echo "$spec" >"$PROP_DIR/res/1.spec"
    check_spec "$spec" "$PROP_DIR/res/1.res" 1
    bad=$(grep -v '^[a-z_]* \(ok\|skip\)' "$PROP_DIR/res/1.res")
    if [ -z "$bad" ]; then pass "$name"; else fail "$name" "$bad"; fi
done
