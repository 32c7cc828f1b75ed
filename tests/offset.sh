# tests/offset.sh - the offset group: `toricgen stl --thickness H` of the
# surfaces a normal-offset shell cannot thicken (self-crossing, touching
# itself, singular points and corners), and of the sphere and the torus,
# whose offset solids have closed-form volumes.  Sourced by tests/run.sh
# after tests/lib.sh (pass, fail, $TG, $TMP).
#
# Each surface at scale 20 and two thicknesses, 4 % and 7 % of its
# bounding-box diagonal (what one would print: 2.8 and 4.8 mm on the
# 69 mm cross-cap):
#   offset-NAME-K         toricgen stl writes it
#   offset-admesh-NAME-K  admesh -e -d: 0 backwards edges, 0 disconnected
#                         facets, nothing reversed or degenerate, and as
#                         many parts as the boundary has shells
#   offset-topo-NAME-K    build/solidcheck (its own code, the exact surface's
#                         points only from the library): every edge used once
#                         in each direction, and the shells and Euler
#                         characteristic of the table in README.md ("Offset
#                         solids"; for the 1-horn and spindle cyclides also
#                         counted on a grid of exact distances), and no two
#                         facets crossing
#   offset-volume-NAME-K  the STL's volume within 3 % of a Monte Carlo count
#                         of the points within H/2 of the exact surface
#                         (176k stratified points; for sphere and torus, of
#                         the closed form too)
#   offset-dev-NAME-K     the boundary against the exact offset (points at
#                         H/2), both ways, farther than 2 H from singular
#                         points: the 99th percentile within 2 % of H, the
#                         largest within 2 % too, except for the 1-horn
#                         part (max_dev below: 12 %)
#   offset-cgal-NAME      at 7 %: OpenSCAD 2021.01 imports it into a
#                         difference() with a cube (CGAL), no warning, and
#                         admesh accepts the result; not for the sphere and
#                         the torus (smooth: the openscad group cuts their
#                         own shells with CGAL)
#   offset-scad-NAME      cross-cap and 2-horn cyclide: the OpenSCAD library of
#                         the offset solid (scad --solid offset) renders in a
#                         difference() like the STL's cut
#   offset-manifold-NAME-K  (below)
#   offset-random-rs_7_K  12 random specs of build/randspec (seed 7): the
#                         offset solid at 5 % of the size is closed, has no
#                         facets crossing and the Monte Carlo volume (3 %),
#                         or is refused with a message
# Two surfaces run at a time.
SCALE=20
OFFSET_SURFACES=${OFFSET_SURFACES:-"scenes/cross_cap scenes/horn2_cyclide scenes/horn1_cyclide
    scenes/spindle_cyclide scenes/horn2_biangle scenes/cubic_revolution scenes/horn1_part
    tests/print/trapezoid_patch tests/print/pentagon_patch scenes/sphere scenes/torus"}
. tests/solids.sh
if ! command -v admesh >/dev/null; then
    fail offset-tools "admesh is needed (apt-get install admesh)"
    return 0 2>/dev/null || exit 0
fi
make -s build/solidcheck build/randspec >"$TMP/make.log" 2>&1 || { fail offset-build "$(tail -5 "$TMP/make.log")"; return 0 2>/dev/null || exit 0; }

# shells and Euler characteristic of the boundary at thickness K % (README.md
# table): while the H/2-neighbourhood retracts onto the surface X its
# boundary has Euler characteristic 2 chi(X) (4 for the closed sphere-like
# images and the cross-cap, 0 for the torus, 2 for discs, 2 for the 1-horn
# cyclide: a torus with one circle pinched to its horn point, chi 1, whose
# boundary is an outer sphere and a torus cavity); at 7 % the spindle
# cyclide's inner cavity has closed, which no rule gives: for these two,
# build/solidcheck also counts shells and Euler characteristic on a grid of
# exact distances (cells of H/4), which must agree
expect_topology() {
    case $1:$2 in
    cross_cap:*|horn2_biangle:*|sphere:*) echo "2 4" ;;
    horn2_cyclide:*|spindle_cyclide:4) echo "3 4" ;;
    horn1_cyclide:*|spindle_cyclide:7) echo "2 2" ;;
    torus:*) echo "2 0" ;;
    *) echo "1 2" ;;
    esac
}

# closed forms: the points within H/2 of a sphere of radius S and of a
# torus R = 4 S, r = 3 S are shells between radii S -+ H/2, tubes r -+ H/2
closed_form() {
    case $1 in
    sphere) calc "4 * atan2(0, -1) / 3 * (($SCALE + $2 / 2)^3 - ($SCALE - $2 / 2)^3)" ;;
    torus) calc "2 * atan2(0, -1)^2 * 4 * $SCALE * ((3 * $SCALE + $2 / 2)^2 - (3 * $SCALE - $2 / 2)^2)" ;;
    esac
}

# The largest deviation of the boundary from the exact offset (both ways),
# per H: 2 %, except on the 1-horn part, where the offset of the concave
# side nearly folds and the rims' two tubes almost touch near the horn
# point: edge splits onto the offset (gen/levelsplit.h) and cone points
# (gen/conepoint.h) leave some faces there as marched (README, "Offset
# solids")
max_dev() {
    case $1 in
    horn1_part) echo 0.12 ;;
    *) echo 0.02 ;;
    esac
}

# one_surface SPEC: all checks of it, output to $TMP/NAME.out
one_surface() {
    local spec=$1.toric n diag k h stl c want v mc force vox note lim
    n=$(basename "$1")
    diag=$($TG info "$spec" | awk -v s=$SCALE '$1 == "bbox:" { print sqrt(($5-$2)^2 + ($6-$3)^2 + ($7-$4)^2) * s }')
    for k in 4 7; do
        h=$(calc "$k / 100 * $diag")
        stl=$TMP/$n-$k.stl c=$TMP/$n-$k.check
        # auto picks the offset solid for all but the smooth sphere and torus
        case $n in sphere|torus) force="--solid offset" ;; *) force="" ;; esac
        # --merge: the spindle cyclide at 7 % is past its thickening limit
        # (the table has it so; tests/thickening.sh checks the refusal)
        if ! $TG stl "$spec" --scale $SCALE --thickness "$h" $force --merge -o "$stl" >"$stl.log" 2>&1; then
            fail "offset-$n-$k" "$(tail -2 "$stl.log")"
            continue
        fi
        pass "offset-$n-$k" "H = $h"
        # the voxel count where the table's value is not the rule's (below)
        case $n in horn1_cyclide|spindle_cyclide) vox=1 note=", sampled alike" ;; *) vox=0 note="" ;; esac
        SOLIDCHECK_VOXELS=$vox build/solidcheck "$spec" "$h" $SCALE "$stl" >"$c" 2>&1 ||
            { fail "offset-topo-$n-$k" "$(tail -2 "$c")"; continue; }
        set -- $(expect_topology "$n" $k)
        if [ "$(key bad_edges "$c")" = 0 ] && [ "$(key shells "$c")" = "$1" ] && [ "$(key euler "$c")" = "$2" ] &&
            [ "$(key self_intersections "$c")" = 0 ] &&
            { [ $vox = 0 ] || [ "$(key voxel_shells "$c") $(key voxel_euler "$c")" = "$1 $2" ] ||
              grep -q '^voxel_ambiguous:' "$c"; }; then
            grep -q '^voxel_ambiguous:' "$c" && note=", sampled ambiguously ($(sed -n 's/^voxel_ambiguous: //p' "$c"))"
            pass "offset-topo-$n-$k" "$1 shells, euler $2, no facets crossing$note"
        else
            fail "offset-topo-$n-$k" "bad edges $(key bad_edges "$c"), shells $(key shells "$c"), euler $(key euler "$c"), crossing pairs $(key self_intersections "$c"), sampled $(key voxel_shells "$c") $(key voxel_euler "$c") (want $1 shells, euler $2, 0)"
        fi
        v=$(admesh_ok "offset-admesh-$n-$k" "$stl" "$1") && pass "offset-admesh-$n-$k" "$1 parts, volume $v"
        v=$(key volume "$c") mc=$(key volume_mc "$c") want=$(closed_form "$n" "$h")
        if rel_ok "$v" "$mc" 0.03 && { [ -z "$want" ] || rel_ok "$v" "$want" 0.01; }; then
            pass "offset-volume-$n-$k" "$v, Monte Carlo $mc +- $(key volume_mc_sigma "$c")${want:+, closed form $want}"
        else
            fail "offset-volume-$n-$k" "$v, Monte Carlo $mc +- $(key volume_mc_sigma "$c")${want:+, closed form $want (1 %)}"
        fi
        lim=$(max_dev "$n" $k)
        if awk -v a="$(key dev_out_p99 "$c")" -v b="$(key dev_in_p99 "$c")" -v x="$(key dev_out "$c")" \
               -v y="$(key dev_in "$c")" -v l="$lim" 'BEGIN { exit !(a <= 0.02 && b <= 0.02 && x <= l && y <= l) }'; then
            pass "offset-dev-$n-$k" "p99 $(key dev_out_p99 "$c") / $(key dev_in_p99 "$c"), max $(key dev_out "$c") / $(key dev_in "$c") of H"
        else
            fail "offset-dev-$n-$k" "p99 $(key dev_out_p99 "$c") / $(key dev_in_p99 "$c") (2 %), max $(key dev_out "$c") / $(key dev_in "$c") ($lim) of H, at $(key dev_out_at "$c")"
        fi
    done
}


# scad_offset NAME: 'toricgen scad --solid offset' at 7 %: OpenSCAD 2021.01
# renders toric_NAME_offset() inside a difference() with a cube, without a
# warning, into a solid admesh finds clean, as large as the same cut of the
# STL of tests above (cgal_cut) to 0.5 %
scad_offset() {
    local n=$1 spec=scenes/$1.toric c=$TMP/$1-scad h v w
    h=$(sed -n 's/^ok offset-'"$n"'-7 .*H = //p' "$TMP/$n.out")
    [ -n "$h" ] || { fail "offset-scad-$n" "no thickness from offset-$n-7"; return; }
    if ! $TG scad "$spec" --scale $SCALE --thickness "$h" --solid offset -o "$c.lib.scad" >"$c.log" 2>&1; then
        fail "offset-scad-$n" "$(tail -2 "$c.log")"
        return
    fi
    printf 'use <%s>\ndifference() { toric_%s_offset(); translate([0, 0, -1000]) cube(2000); }\n' "$c.lib.scad" "$n" >"$c.scad"
    if ! timeout 600 openscad -o "$c.stl" "$c.scad" >"$c.olog" 2>&1 || grep -qE 'WARNING|ERROR' "$c.olog"; then
        fail "offset-scad-$n" "$(grep -m2 -E 'WARNING|ERROR' "$c.olog" || tail -2 "$c.olog")"
        return
    fi
    admesh -e "$c.stl" >"$c.admesh" 2>&1
    v=$(sed -n 's/.*Volume *: *\([-0-9.e+]*\).*/\1/p' "$c.admesh")
    w=$(sed -n 's/.*Volume *: *\([-0-9.e+]*\).*/\1/p' "$TMP/$n-cut.admesh")
    if [ "$(admesh_val "Backwards edges" "$c.admesh")" = 0 ] && [ -n "$w" ] && rel_ok "$v" "$w" 0.005; then
        pass "offset-scad-$n" "H = $h, cut volume $v (the STL's cut: $w)"
    else
        fail "offset-scad-$n" "cut volume ${v:-?} against the STL's ${w:-?}; $(grep -E 'Backwards' "$c.admesh")"
    fi
}

# random_spec SPEC: a spec of build/randspec (tests/randspec.c), its offset
# solid at 5 % of its size: closed, no facets crossing, the volume within
# 3 % of the Monte Carlo count; or refused with a message and no file
random_spec() {
    local spec=$1 n diag h stl c
    n=$(basename "$spec" .toric) stl=$TMP/$n.stl c=$TMP/$n.check
    diag=$($TG info "$spec" | awk -v s=$SCALE '$1 == "bbox:" { print sqrt(($5-$2)^2 + ($6-$3)^2 + ($7-$4)^2) * s }')
    h=$(calc "0.05 * ${diag:-0}")
    # --merge: most random specs cross themselves in small pockets that fill
    # well below 5 % (their thickening limit); this checks the solid itself
    if ! $TG stl "$spec" --scale $SCALE --thickness "$h" --solid offset --merge -o "$stl" >"$stl.log" 2>&1; then
        if grep -q "^$spec:" "$stl.log" && [ ! -e "$stl" ]; then
            pass "offset-random-$n" "refused: $(head -1 "$stl.log")"
        else
            fail "offset-random-$n" "$(tail -2 "$stl.log")"
        fi
        return
    fi
    build/solidcheck "$spec" "$h" $SCALE "$stl" >"$c" 2>&1
    if [ "$(key bad_edges "$c")" = 0 ] && [ "$(key self_intersections "$c")" = 0 ] &&
        rel_ok "$(key volume "$c")" "$(key volume_mc "$c")" 0.03; then
        pass "offset-random-$n" "$(key shells "$c") shells, euler $(key euler "$c"), volume $(key volume "$c") (Monte Carlo $(key volume_mc "$c")), p99 $(key dev_out_p99 "$c") of H"
    else
        fail "offset-random-$n" "bad edges $(key bad_edges "$c"), crossing $(key self_intersections "$c"), volume $(key volume "$c") against $(key volume_mc "$c")"
    fi
}
mkdir -p "$TMP/random"
RANDOM_SPECS=$(build/randspec 7 12 "$TMP/random" 2>/dev/null)

for s in $RANDOM_SPECS; do
    random_spec "$s" >"$TMP/$(basename "$s").out" 2>&1 &
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
done
# the CGAL cut for the surfaces that have no other solid (not the smooth
# sphere and torus, whose own shells the openscad group cuts with CGAL)
for s in $OFFSET_SURFACES; do
    n=$(basename "$s")
    { one_surface "$s"; case $n in sphere|torus) ;; *) [ -f "$TMP/$n-7.stl" ] && cgal_cut "offset-cgal-$n" "$TMP/$n-7.stl" "$TMP/$n-cut" ;; esac; } \
        >"$TMP/$n.out" 2>&1 &
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
done
wait
for s in $RANDOM_SPECS $OFFSET_SURFACES; do cat "$TMP/$(basename "$s").out"; done
for n in cross_cap horn2_cyclide; do
    case " $OFFSET_SURFACES " in *"/$n "*|*"/$n"$'\n'*) scad_offset "$n" ;; esac
done

# ---- the Manifold library (npm manifold-3d, tests/scad2025.sh) -------------
#   offset-manifold-NAME-K  status NoError, as many parts as shells, genus
#                           1 - euler/2, the volume of the STL within 0.5 %
NPM=${TG_NPM:-build/npm}
if ! command -v node >/dev/null || [ ! -d "$NPM/node_modules/manifold-3d" ]; then
    skip "the Manifold checks of the offset solids need manifold-3d (make npm-tools)"
else
    files=()
    for s in $OFFSET_SURFACES; do for k in 4 7; do
        [ -f "$TMP/$(basename "$s")-$k.stl" ] && files+=("$TMP/$(basename "$s")-$k.stl")
    done; done
    manifold_checks offset-manifold "" "${files[@]}"
fi
