# tests/thickening.sh - the thickened surface's topology and the thickness at
# which it changes (gen/thickening.c, `toricgen info --thickening`), against
# references that share no code with it (sourced by tests/run.sh after
# tests/lib.sh: pass, fail, $TG, $TMP):
#
#   thickening-exact-NAME   closed forms: for a sphere of radius r the
#                           cavity fills at h/2 = r; for a ring torus (tube
#                           radius r about a circle of radius R > r) the
#                           hole closes at h/2 = R - r (the axis point's
#                           distance to the tube) and the tube's inside
#                           fills at h/2 = r (the core circle's), whichever
#                           comes first; for a spindle torus (R < r) the
#                           lemon inside fills at h/2 = r - R (the centre's
#                           distance) and the tube's inside at h/2 = R (the
#                           circle of points at r from the axis, equally far
#                           from the outer and the inner sheet), whichever
#                           comes first.  The limit must be within two grid
#                           cells (info's thickening_cell) of 2 min(...), the
#                           change named as it should be; a plane never
#                           changes;
#   thickening-grid-NAME-K  build/solidcheck --topology (its own distance to
#                           a dense mesh of the exact surface, flood fills and
#                           cubical Euler characteristic on cells of h/4 and
#                           h/6) counts the shells and the Euler
#                           characteristic of the points within h/2 of the
#                           surface at K = below, 0.7 of the limit (nearer
#                           to it a closing cavity or hole gets thinner than
#                           those cells): the generator's small-h topology;
#                           and at K = above, the limit plus 4 of the
#                           generator's cells: its state after the change;
#   thickening-refuse-*     toricgen stl --solid offset above the limit fails
#                           with the number and writes nothing; --merge
#                           builds it;
#   thickening-unbounded    info --thickening on a surface that meets infinity
#                           says it has no bounded thickening.
SC=${SOLIDCHECK:-build/solidcheck}
make -s build/solidcheck >"$TMP/make.log" 2>&1 || { fail thickening-build "$(tail -5 "$TMP/make.log")"; return 0 2>/dev/null || exit 0; }

# key NAME < INFO: the value of "NAME: value"
key() { sed -n "s/^$1: //p" | head -1; }
calc() { awk "BEGIN { print $1 }"; }

# exact NAME SPEC LIMIT CHANGE LOW [-D ...]: the closed-form case:
# the limit within two cells above LIMIT and two cells or the share LOW of
# it below (early is the safe side)
exact() {
    local n=$1 spec=$2 ref=$3 change=$4 low=$5 out lim cell got
    shift 5
    want "thickening-exact-$n" || return 0
    if ! out=$("$TG" info "$spec" --thickening "$@" 2>&1); then
        fail "thickening-exact-$n" "$(echo "$out" | tail -2)"
        return
    fi
    lim=$(echo "$out" | key thickening_limit)
    cell=$(echo "$out" | key thickening_cell)
    got=$(echo "$out" | key thickening_change)
    if [ "$ref" = none ]; then
        case $lim in none*) pass "thickening-exact-$n" "never changes" ;;
            *) fail "thickening-exact-$n" "limit $lim, want none" ;; esac
        return
    fi
    if [ "$(calc "($lim - $ref) <= 2 * $cell && ($ref - $lim) <= 2 * $cell + $low * $ref")" = 1 ] &&
        [ "$got" = "$change" ]; then
        pass "thickening-exact-$n" "limit $lim, exact $ref, cell $cell, $got"
    else
        fail "thickening-exact-$n" "limit $lim ($got), exact $ref ($change), cell $cell"
    fi
}
exact sphere scenes/sphere.toric 2 "a cavity fills" 0
exact torus scenes/torus.toric 2 "a hole closes" 0                  # R 4, r 3
exact thin-torus scenes/torus.toric 2 "a cavity fills" 0 -D d=1     # R 4, r 1
exact fat-torus scenes/torus.toric 3 "a hole closes" 0 -D d=2.5     # R 4, r 2.5
exact spindle-torus scenes/spindle_cyclide.toric 2 "a cavity fills" 0 -D a=2 -D b=2 -D d=3
# R 2, r 5: the tube's inside is a long thin crescent turned about the axis;
# in its last cells of thickness the grid punctures it (a sheet thinner than
# a cell) and the change is seen up to 15 % early
exact spindle-torus-tube scenes/spindle_cyclide.toric 4 "a cavity fills" 0.15 -D a=2 -D b=2 -D d=5
exact plane scenes/plane.toric none "" 0

# grid NAME SPEC: solidcheck's counts below and above the generator's limit
grid() {
    local n=$1 spec=$2 out lim cell b a h c k want_s want_e got
    want "thickening-grid-$n-below" || want "thickening-grid-$n-above" || return 0
    if ! out=$("$TG" info "$spec" --thickening 2>&1); then
        fail "thickening-grid-$n-below" "$(echo "$out" | tail -2)"
        return
    fi
    lim=$(echo "$out" | key thickening_limit)
    cell=$(echo "$out" | key thickening_cell)
    b=$(echo "$out" | key thickening_betti)
    a=$(echo "$out" | key thickening_betti_after)
    for k in below above; do
        if [ $k = below ]; then
            h=$(calc "0.7 * $lim")
            set -- $b
        else
            h=$(calc "$lim + 4 * $cell")
            set -- $a
        fi
        want_s=$(($1 + $3)) want_e=$((2 * ($1 - $2 + $3)))
        c=$("$SC" --topology "$spec" "$h" 1 2>&1)
        got="$(echo "$c" | key voxel_shells) $(echo "$c" | key voxel_euler)"
        if [ "$got" = "$want_s $want_e" ]; then
            pass "thickening-grid-$n-$k" "H = $h: $want_s shells, Euler $want_e (limit $lim)"
        else
            fail "thickening-grid-$n-$k" "H = $h: the generator says $want_s shells, Euler $want_e (Betti $*), the grid count: ${c//$'\n'/, }"
        fi
    done
}
grid cross_cap scenes/cross_cap.toric
grid spindle_cyclide scenes/spindle_cyclide.toric
grid horn2_cyclide scenes/horn2_cyclide.toric
grid horn1_cyclide scenes/horn1_cyclide.toric
grid pear_inclined scenes/pear_inclined.toric
grid torus_deformed scenes/torus_deformed.toric

# refusals: the sphere (radius 1) at scale 10, limit 20
if want thickening-refuse-stl; then
    rm -f "$TMP/ball.stl"
    if ! out=$("$TG" stl scenes/sphere.toric --solid offset --scale 10 --thickness 21 -o "$TMP/ball.stl" 2>&1) &&
        [[ $out == *"thickness 21 is not below 19.9"*"a cavity fills"* ]] && [ ! -e "$TMP/ball.stl" ]; then
        pass thickening-refuse-stl
    else
        fail thickening-refuse-stl "$out"
    fi
fi
if want thickening-refuse-merge; then
    if out=$("$TG" stl scenes/sphere.toric --solid offset --scale 10 --thickness 21 --merge -o "$TMP/ball.stl" 2>&1) &&
        [ -s "$TMP/ball.stl" ]; then
        pass thickening-refuse-merge "--merge: $(stat -c %s "$TMP/ball.stl") bytes"
    else
        fail thickening-refuse-merge "$out"
    fi
fi
if want thickening-unbounded; then
    if out=$("$TG" info tests/whole/double_cone.toric --thickening 2>&1) &&
        [[ $out == *"thickening_limit: none (the surface meets infinity"* ]]; then
        pass thickening-unbounded
    else
        fail thickening-unbounded "$(echo "$out" | tail -2)"
    fi
fi
