# tests/print.sh - the print group: the printable unions of the OpenSCAD
# libraries, toric_NAME_print(scale, thickness, ball) (slabs of pieces of
# the surface and balls at its singular points, gen/pieces.h), for the
# surfaces that have no single offset solid, rendered by the real OpenSCAD
# and checked against the exact surface.  Sourced by tests/run.sh after
# tests/lib.sh (pass, fail, skip, $TG, $TMP).
#
# Each surface at scale 20, ball = 0 (the smallest, which the library
# echoes), and two thicknesses: the smaller of 2 % of its bounding-box
# diagonal and 0.6 of the library's limit, and the smaller of 4 % and 0.9
# of the limit (toric_NAME_print_max_thickness):
#   print-NAME-K          OpenSCAD 2021.01 (CGAL) renders toric_NAME_print
#                         to a binary STL, no WARNING or ERROR
#   print-admesh-NAME-K   admesh -e -d: 0 backwards edges, 0 disconnected
#                         facets, nothing reversed or degenerate, as many
#                         parts as shells
#   print-topo-NAME-K     build/solidcheck (own code): every edge once each
#                         way, no facets crossing, and the shells and Euler
#                         characteristic that it counts on a grid of the
#                         exact slab and balls (cells of H/4, and where that
#                         differs also H/6; where the two grids disagree, a
#                         ball nearly tangent to a wall, the count is
#                         reported, not compared)
#   print-volume-NAME-K   within 3 % of a Monte Carlo count of the slab and
#                         the balls: the points within H/2 of the exact
#                         surface whose nearest surface point is not on its
#                         rim, and the points within the ball radius of a
#                         singular point
#   print-dev-NAME-K      the boundary against the exact offset, away from
#                         the rim walls and farther than ball + 2 H from
#                         singular points: the largest deviation within 2 %
#                         of H where H >= 2 % of the diagonal (the print
#                         mesh's chord error, 3e-4 of the diagonal, is then
#                         1.5 % of H), within 3 % below; the walls on open
#                         rims within 3 % of H of the exact wall (the normal
#                         lines along the exact rim; measured up to 1.4 %,
#                         on the pentagon patch, whose normals twist most)
#   print-cgal-NAME       the second STL inside a difference() with a cube
#                         (OpenSCAD 2021.01, CGAL), no warning, admesh clean
#   print-manifold-NAME-K manifold-3d (when installed): NoError, parts =
#                         shells, genus 1 - euler/2, the STL's volume (0.5 %)
# and once:
#   print-module-NAME     toric_NAME(20, H) at the first thickness makes the
#                         same CSG tree as toric_NAME_print(20, H): the
#                         module hands over where its own shell is no solid
#                         (a display surface, and a patch whose singular
#                         corners limit its shell)
#   print-refuse-NAME-K   the module refuses H where its balls would change
#                         the topology (the checks then take merge = true)
#   print-faithful-NAME-K the union has the shells and Euler characteristic
#                         of the points within H/2 of the surface
#                         (build/solidcheck --topology, its own grid count)
#                         where the module takes H, other ones where it
#                         refuses H
#   print-assert-*        the asserts refuse a thickness at the limit, a
#                         ball below toric_NAME_print_min_ball and a thickness
#                         past the thickening limit
#   demo-NAME             the Customizer demos render (OpenSCAD 2021.01)
# Two surfaces run at a time, the slowest first.
SCALE=20
PRINT_SURFACES=${PRINT_SURFACES:-"scenes/cross_cap scenes/horn2_cyclide scenes/horn1_cyclide
    scenes/spindle_cyclide scenes/horn2_biangle scenes/cubic_revolution scenes/horn1_part
    tests/print/trapezoid_patch tests/print/pentagon_patch"}
. tests/solids.sh
if ! command -v admesh >/dev/null || ! command -v openscad >/dev/null; then
    fail print-tools "admesh and openscad are needed (apt-get install admesh openscad)"
    return 0 2>/dev/null || exit 0
fi
make -s build/solidcheck >"$TMP/make.log" 2>&1 || { fail print-build "$(tail -5 "$TMP/make.log")"; return 0 2>/dev/null || exit 0; }
mkdir -p "$TMP/lib"

# shells and Euler characteristic (README.md, "Offset solids", at 4 %)
expect_topology() {
    case $1 in
    cross_cap|horn2_biangle) echo "2 4" ;;
    horn2_cyclide|horn1_cyclide|spindle_cyclide) echo "3 4" ;;
    *) echo "1 2" ;;
    esac
}

# render NAME OUT CALL...: OpenSCAD 2021.01 renders the CALL lines with the
# library of NAME to OUT (a binary STL, or a CSG tree for OUT.csg); the log,
# with the echo lines, goes to OUT.log
render() {
    local n=$1 out=$2
    shift 2
    { printf 'use <%s/lib/%s.scad>\n' "$TMP" "$n"; printf '%s\n' "$@"; } >"$out.scad"
    case $out in *.csg) set -- ;; *) set -- --export-format binstl ;; esac
    timeout 900 openscad -o "$out" "$@" "$out.scad" >"$out.log" 2>&1 &&
        ! grep -qE 'WARNING|ERROR' "$out.log"
}

# one_thickness NAME SPEC K H DIAG: every check of toric_NAME_print(20, H);
# where the module refuses H because its balls would change the topology,
# of the union it makes with merge = true
one_thickness() {
    local n=$1 spec=$2 k=$3 h=$4 diag=$5 stl=$TMP/print-$1-$3.stl c=$TMP/print-$1-$3.check ball v mc lim amb
    local merge="" t=$TMP/print-$1-$3.exact
    if ! render "$n" "$stl" "toric_${n}_print(scale = $SCALE, thickness = $h);" \
        "echo(ball = toric_${n}_print_min_ball($SCALE, $h));"; then
        if grep -q "change the solid's topology" "$stl.log" && [ ! -s "$stl" ]; then
            merge=", merge = true"
            pass "print-refuse-$n-$k" "H = $h: $(grep -o 'change the solid.s topology from thickness [0-9.]*' "$stl.log")"
        fi
        if [ -z "$merge" ] || ! render "$n" "$stl" "toric_${n}_print(scale = $SCALE, thickness = $h$merge);" \
            "echo(ball = toric_${n}_print_min_ball($SCALE, $h));"; then
            fail "print-$n-$k" "$(grep -m2 -E 'WARNING|ERROR' "$stl.log" || tail -2 "$stl.log")"
            return 1
        fi
    fi
    ball=$(sed -n 's/^ECHO: ball = //p' "$stl.log")
    pass "print-$n-$k" "H = $h${merge:+ (merge)}, ball $ball, $(sed -n 's/^Total rendering time: //p' "$stl.log")"
    build/solidcheck "$spec" "$h" $SCALE "$stl" 2 "$ball" >"$c" 2>&1 || { fail "print-topo-$n-$k" "$(tail -2 "$c")"; return 1; }
    set -- "$(key voxel_shells "$c")" "$(key voxel_euler "$c")"
    amb=$(sed -n 's/^voxel_ambiguous: //p' "$c")
    if [ -n "$amb" ] && [ "$(key bad_edges "$c")" = 0 ] && [ "$(key self_intersections "$c")" = 0 ]; then
        pass "print-topo-$n-$k" "$(key shells "$c") shells, euler $(key euler "$c"), no facets crossing; the sampled count is ambiguous ($amb): a ball nearly tangent to a wall"
    elif [ "$(key bad_edges "$c")" = 0 ] && [ "$(key shells "$c")" = "$1" ] && [ "$(key euler "$c")" = "$2" ] &&
        [ "$(key self_intersections "$c")" = 0 ]; then
        pass "print-topo-$n-$k" "$1 shells, euler $2 (as sampled), no facets crossing"
    else
        fail "print-topo-$n-$k" "bad edges $(key bad_edges "$c"), shells $(key shells "$c"), euler $(key euler "$c"), crossing pairs $(key self_intersections "$c") (sampled: $1 shells, euler $2; want 0 crossing)"
    fi
    # the module's solid is a thickened copy of the surface: the same shells
    # and Euler characteristic as solidcheck's own count of the points within
    # H/2 of the exact surface; a merged one (refused without merge) is not
    build/solidcheck --topology "$spec" "$h" $SCALE "$(key shells "$c")" "$(key euler "$c")" >"$t" 2>&1
    set -- "$(key voxel_shells "$t")" "$(key voxel_euler "$t")"
    if [ -z "$1" ]; then
        pass "print-faithful-$n-$k" "not compared: the exact set's grid count is ambiguous ($(key voxel_ambiguous "$t"))"
    elif [ -z "$merge" ] && [ "$(key shells "$c") $(key euler "$c")" = "$1 $2" ]; then
        pass "print-faithful-$n-$k" "$1 shells, euler $2, as the points within H/2 of the surface"
    elif [ -n "$merge" ] && [ "$(key shells "$c") $(key euler "$c")" != "$1 $2" ]; then
        pass "print-faithful-$n-$k" "refused without merge: the union has $(key shells "$c") shells, euler $(key euler "$c"), the points within H/2 $1, $2"
    else
        fail "print-faithful-$n-$k" "union${merge:+ (merge)}: $(key shells "$c") shells, euler $(key euler "$c"); the points within H/2 of the surface: $1, $2"
    fi
    v=$(admesh_ok "print-admesh-$n-$k" "$stl" "$(key shells "$c")") &&
        pass "print-admesh-$n-$k" "$(key shells "$c") parts, volume $v"
    v=$(key volume "$c") mc=$(key volume_mc "$c")
    if rel_ok "$v" "$mc" 0.03; then
        pass "print-volume-$n-$k" "$v, Monte Carlo $mc +- $(key volume_mc_sigma "$c")"
    else
        fail "print-volume-$n-$k" "$v, Monte Carlo $mc +- $(key volume_mc_sigma "$c") (3 %)"
    fi
    lim=$(awk -v h="$h" -v d="$diag" 'BEGIN { print (h >= 0.02 * d * (1 - 1e-9)) ? 0.02 : 0.03 }')
    if awk -v x="$(key dev_out "$c")" -v y="$(key dev_in "$c")" -v l="$lim" -v r="$(key rim_inset "$c")" \
           'BEGIN { exit !(x <= l && y <= l && r <= 0.03) }'; then
        pass "print-dev-$n-$k" "max $(key dev_out "$c") / $(key dev_in "$c") of H (p99 $(key dev_out_p99 "$c") / $(key dev_in_p99 "$c")), rim walls inset up to $(key rim_inset "$c") of H"
    else
        fail "print-dev-$n-$k" "max $(key dev_out "$c") / $(key dev_in "$c") of H ($lim), p99 $(key dev_out_p99 "$c") / $(key dev_in_p99 "$c"), rim walls inset up to $(key rim_inset "$c") of H (3 %)"
    fi
}


# one_surface SPEC: the library, both thicknesses, the cut
one_surface() {
    local spec=$1.toric n diag max h1 h2
    n=$(basename "$1")
    # a catalogue surface's library is lib/NAME.scad, which make wrote with
    # the same toricgen from the same spec (TEST_DEPS); others are written
    if [ "$spec" = "scenes/$n.toric" ] && [ -f "lib/$n.scad" ] && [ "$TG" = build/toricgen ]; then
        cp "lib/$n.scad" "$TMP/lib/$n.scad"
    elif ! $TG scad "$spec" -o "$TMP/lib/$n.scad" >"$TMP/lib/$n.log" 2>&1; then
        fail "print-lib-$n" "$(tail -2 "$TMP/lib/$n.log")"
        return
    fi
    if ! grep -q "^module toric_${n}_print(" "$TMP/lib/$n.scad"; then
        fail "print-lib-$n" "no toric_${n}_print in the library"
        return
    fi
    diag=$($TG info "$spec" | awk -v s=$SCALE '$1 == "bbox:" { print sqrt(($5-$2)^2 + ($6-$3)^2 + ($7-$4)^2) * s }')
    max=$(sed -n "s/^toric_${n}_print_max_thickness = \(.*\);/\1/p" "$TMP/lib/$n.scad")
    max=$(calc "$max * $SCALE")
    h1=$(awk -v d="$diag" -v m="$max" 'BEGIN { a = 0.02 * d; b = 0.6 * m; printf "%.4g", a < b ? a : b }')
    h2=$(awk -v d="$diag" -v m="$max" 'BEGIN { a = 0.04 * d; b = 0.9 * m; printf "%.4g", a < b ? a : b }')
    one_thickness "$n" "$spec" 1 "$h1" "$diag"
    one_thickness "$n" "$spec" 2 "$h2" "$diag" && cgal_cut "print-cgal-$n" "$TMP/print-$n-2.stl" "$TMP/print-$n-cut"
}

for s in $PRINT_SURFACES; do
    one_surface "$s" >"$TMP/print-$(basename "$s").out" 2>&1 &
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
done
wait
for s in $PRINT_SURFACES; do cat "$TMP/print-$(basename "$s").out"; done

# ---- the module hands over; the asserts --------------------------------------
# (the CSG trees, which OpenSCAD writes without rendering, must be the same
# from their union() on, less indentation and the closing braces of the
# groups around it)
csg_union() { sed -n '/union() {/,$p' "$1" | sed 's/^[[:space:]]*//' | grep -v '^}$'; }
for n in horn2_biangle trapezoid_patch; do
    h=$(sed -n "s/^ok print-$n-1 [^ ]* H = \([^,]*\),.*/\1/p" "$TMP/print-$n.out")
    [ -n "$h" ] || continue
    if render "$n" "$TMP/module-$n.csg" "toric_$n(scale = $SCALE, thickness = $h);" &&
        render "$n" "$TMP/print-$n.csg" "toric_${n}_print(scale = $SCALE, thickness = $h);" &&
        cmp -s <(csg_union "$TMP/module-$n.csg") <(csg_union "$TMP/print-$n.csg") &&
        [ -n "$(csg_union "$TMP/print-$n.csg")" ]; then
        pass "print-module-$n" "toric_$n(20, $h) is toric_${n}_print(20, $h)"
    else
        fail "print-module-$n" "$(grep -m2 -E 'WARNING|ERROR' "$TMP/module-$n.csg.log" || echo "the CSG trees differ")"
    fi
done
if [ -f "$TMP/lib/horn2_biangle.scad" ]; then
    n=horn2_biangle
    max=$(sed -n "s/^toric_${n}_print_max_thickness = \(.*\);/\1/p" "$TMP/lib/$n.scad")
    printf 'use <%s/lib/%s.scad>\ntoric_%s_print(scale = %s, thickness = %s * %s);\n' "$TMP" $n $n $SCALE $SCALE "$max" >"$TMP/a1.scad"
    if ! openscad -o "$TMP/a1.stl" "$TMP/a1.scad" >"$TMP/a1.log" 2>&1 && grep -q "outside the range" "$TMP/a1.log" && [ ! -e "$TMP/a1.stl" ]; then
        pass print-assert-beyond-limit
    else
        fail print-assert-beyond-limit "$(tail -2 "$TMP/a1.log")"
    fi
    printf 'use <%s/lib/%s.scad>\ntoric_%s_print(scale = %s, thickness = 0.5, ball = toric_%s_print_min_ball(%s, 0.5) * 0.99);\n' \
        "$TMP" $n $n $SCALE $n $SCALE >"$TMP/a2.scad"
    if ! openscad -o "$TMP/a2.stl" "$TMP/a2.scad" >"$TMP/a2.log" 2>&1 && grep -q "to hold the faces cut" "$TMP/a2.log" && [ ! -e "$TMP/a2.stl" ]; then
        pass print-assert-ball-too-small
    else
        fail print-assert-ball-too-small "$(tail -2 "$TMP/a2.log")"
    fi
fi

# the thickening limit (tests/thickening.sh checks its value): the spindle
# cyclide's lemon cavity fills at 5 % of its size, below its print limit
if [ -f "$TMP/lib/spindle_cyclide.scad" ]; then
    n=spindle_cyclide
    lim=$(sed -n "s/^toric_${n}_thickening_limit = \(.*\);/\1/p" "$TMP/lib/$n.scad")
    printf 'use <%s/lib/%s.scad>\ntoric_%s_print(scale = %s, thickness = 1.01 * %s * %s);\n' "$TMP" $n $n $SCALE $SCALE "$lim" >"$TMP/a3.scad"
    if [ -n "$lim" ] && ! openscad -o "$TMP/a3.stl" "$TMP/a3.scad" >"$TMP/a3.log" 2>&1 &&
        grep -q "change topology" "$TMP/a3.log" && [ ! -e "$TMP/a3.stl" ]; then
        pass print-assert-thickening-limit "limit $lim x scale"
    else
        fail print-assert-thickening-limit "limit '$lim': $(tail -2 "$TMP/a3.log")"
    fi
fi

# a ball larger than the smallest (the spindle cyclide's, at its first
# thickness): between toric_NAME_print_min_ball and _max_ball the union is
# still a thickened copy of the surface (build/solidcheck's counts of the
# STL and of the points within H/2 of the exact surface agree); 1.25 times
# the largest is refused, and made with merge = true it fills the lemon's
# cavity: the counts differ
n=spindle_cyclide
h=$(sed -n "s/^ok print-$n-1 [^ ]* H = \([^,]*\),.*/\1/p" "$TMP/print-$n.out" 2>/dev/null)
printf 'use <%s/lib/%s.scad>\necho(b = [toric_%s_print_min_ball(%s, %s), toric_%s_print_max_ball(%s, %s)]);\n' \
    "$TMP" $n $n $SCALE "$h" $n $SCALE "$h" >"$TMP/balls.scad"
if [ -n "$h" ] && openscad -o "$TMP/balls.echo" "$TMP/balls.scad" >"$TMP/balls.log" 2>&1; then
    read -r lo hi < <(sed -n 's/^ECHO: b = \[\(.*\), \(.*\)\]/\1 \2/p' "$TMP/balls.echo")
    spec=scenes/$n.toric
    t=$TMP/print-$n-1.exact
    inside=$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.4g", a + 0.8 * (b - a) }')
    beyond=$(awk -v b="$hi" 'BEGIN { printf "%.4g", 1.25 * b }')
    # ball_check TEST BALL MERGE: the union's counts against the exact set's
    ball_check() {
        local stl=$TMP/$1.stl c=$TMP/$1.check
        if ! render "$n" "$stl" "toric_${n}_print(scale = $SCALE, thickness = $h, ball = $2$3);"; then
            fail "$1" "$(grep -m2 -E 'WARNING|ERROR' "$stl.log" || tail -2 "$stl.log")"
            return
        fi
        build/solidcheck "$spec" "$h" $SCALE "$stl" 2 "$2" >"$c" 2>&1
        local got="$(key shells "$c") $(key euler "$c")" want="$(key voxel_shells "$t") $(key voxel_euler "$t")"
        if [ "$(key bad_edges "$c")" != 0 ] || [ "$(key self_intersections "$c")" != 0 ]; then
            fail "$1" "bad edges $(key bad_edges "$c"), crossing pairs $(key self_intersections "$c")"
        elif [ -z "$3" ] && [ "$got" = "$want" ]; then
            pass "$1" "ball $2 (from $lo to $hi): shells, euler $got, as the points within H/2 of the surface"
        elif [ -n "$3" ] && [ "$got" != "$want" ]; then
            pass "$1" "ball $2 (merge): shells, euler $got, the points within H/2 of the surface $want"
        else
            fail "$1" "ball $2$3: shells, euler $got; the points within H/2 of the surface $want"
        fi
    }
    if [ -z "$lo" ] || [ -z "$hi" ] || ! awk -v a="$lo" -v b="$hi" 'BEGIN { exit !(b > a) }' || [ ! -s "$t" ]; then
        fail print-ball-larger "no range of balls at H = $h: '$lo' to '$hi'"
    else
        ball_check print-ball-larger "$inside" ""
        if ! render "$n" "$TMP/ball-beyond.stl" "toric_${n}_print(scale = $SCALE, thickness = $h, ball = $beyond);" &&
            grep -q "toric_${n}_print_max_ball" "$TMP/ball-beyond.stl.log" && [ ! -s "$TMP/ball-beyond.stl" ]; then
            pass print-assert-ball-too-large "ball $beyond refused (largest $hi)"
        else
            fail print-assert-ball-too-large "ball $beyond: $(tail -2 "$TMP/ball-beyond.stl.log")"
        fi
        ball_check print-ball-beyond-merged "$beyond" ", merge = true"
    fi
fi

# ---- the Customizer demos ------------------------------------------------------
for d in cross_cap_print horn_cyclide_print; do
    f=scenes/$d.scad
    [ -f "$f" ] || { fail "demo-$d" "$f missing"; continue; }
    if ! grep -qE '^thickness = [0-9.]+; *// *\[[0-9.]+:[0-9.]+:[0-9.]+\]' "$f" ||
        ! grep -qE '^ball = [0-9.]+; *// *\[[0-9.]+:[0-9.]+:[0-9.]+\]' "$f" ||
        ! grep -qE '^scale = [0-9.]+; *// *\[[0-9.]+:[0-9.]+:[0-9.]+\]' "$f"; then
        fail "demo-$d-customizer" "no Customizer-annotated scale, thickness and ball"
    fi
    lib=$(sed -n 's|^use <\.\./lib/\(.*\)\.scad>|\1|p' "$f")
    sed "s|<\.\./lib/|<$TMP/lib/|" "$f" >"$TMP/$d.scad"
    if [ -f "$TMP/lib/$lib.scad" ] && timeout 900 openscad -o "$TMP/$d.stl" --export-format binstl "$TMP/$d.scad" >"$TMP/$d.log" 2>&1 &&
        ! grep -qE 'WARNING|ERROR' "$TMP/$d.log" && admesh_ok "demo-$d" "$TMP/$d.stl" "$(expect_topology "$lib" | cut -d' ' -f1)" >/dev/null; then
        pass "demo-$d" "$(sed -n 's/^ECHO: "\(.*\)"/\1/p' "$TMP/$d.log")"
    else
        fail "demo-$d" "$(grep -m2 -E 'WARNING|ERROR' "$TMP/$d.log" || tail -2 "$TMP/$d.log")"
    fi
done

# ---- the Manifold library (npm manifold-3d, tests/scad2025.sh) -----------------
NPM=${TG_NPM:-build/npm}
if ! command -v node >/dev/null || [ ! -d "$NPM/node_modules/manifold-3d" ]; then
    skip "the Manifold checks of the printable unions need manifold-3d (make npm-tools)"
else
    files=()
    for s in $PRINT_SURFACES; do for k in 1 2; do
        [ -f "$TMP/print-$(basename "$s")-$k.check" ] && files+=("$TMP/print-$(basename "$s")-$k.stl")
    done; done
    manifold_checks print-manifold print- "${files[@]}"
fi
