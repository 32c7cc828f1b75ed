# tests/scad.sh - OpenSCAD libraries and printable solids (sourced by
# tests/run.sh after tests/lib.sh: check, pass, fail, $TG, $TMP).
#
# For each printable catalogue surface, at two or three thicknesses, the
# solid of lib/NAME.scad is rendered by the real openscad and checked by
# admesh, by the generator's own topology (build/scadcheck), inside a CGAL
# difference(), and its volume against references that never look at the
# mesh: closed forms for the sphere and torus, Steiner's formulas with
# area and curvature integrals by quadrature of the exact parametrization
# for the others.  Also: the bare sheet of an open surface at thickness 0,
# drain holes (one part, the hole's closed-form volume) and the coarse
# level of detail (face count, a quadratic edge check, volume).
SC=build/scadcheck
SOLIDS="moebius pear pear_inclined sphere torus cone horn2_biangle"
SCALE=20

if ! command -v openscad >/dev/null || ! command -v admesh >/dev/null; then
    fail scad-tools "openscad and admesh are needed (apt-get install openscad admesh)"
    return 0 2>/dev/null || exit 0
fi
if ! make -s build/scadcheck >"$TMP/make.log" 2>&1; then
    fail scad-build "$(tail -5 "$TMP/make.log")"
    return 0 2>/dev/null || exit 0
fi

# the shell construction on hand-made meshes (no mesh builder involved)
$SC selftest >"$TMP/selftest.log" 2>&1
while read -r st name rest; do
    case $st in
    ok) pass "${name%:}" ;;
    FAIL) fail "${name%:}" "$rest" ;;
    esac
done <"$TMP/selftest.log"
grep -q '^ok selftest-moebius-band' "$TMP/selftest.log" || fail selftest "$(tail -3 "$TMP/selftest.log")"

# key, rel_ok, calc, reference_volume
# shellcheck source=tests/solids.sh
source tests/solids.sh
# openscad_ok NAME SCAD STL: renders without warning or error
openscad_ok() {
    if ! openscad -o "$3" "$2" >"$3.log" 2>&1; then
        fail "$1" "openscad failed: $(grep -m3 -E 'ERROR|WARNING' "$3.log")"
        return 1
    fi
    if grep -qE 'WARNING|ERROR|not closed' "$3.log"; then
        fail "$1" "openscad: $(grep -m3 -E 'WARNING|ERROR|not closed' "$3.log")"
        return 1
    fi
    return 0
}

# ---- references by quadrature (scale 1) ----------------------------------
for n in $SOLIDS; do
    [ -f "scenes/$n.toric" ] || { fail "scad-$n" "scenes/$n.toric missing"; continue; }
    $SC quad "scenes/$n.toric" >"$TMP/$n.quad" 2>&1 || fail "quad-$n" "$(cat "$TMP/$n.quad")"
    $TG info "scenes/$n.toric" >"$TMP/$n.info" 2>&1 || fail "info-$n" "$(tail -3 "$TMP/$n.info")"
done

# docs/math.md §1/5 conventions: the quadrature itself against the paper's values
rel_ok "$(key area "$TMP/moebius.quad")" 7.73426792071840 1e-10 &&
    rel_ok "$(key int_K "$TMP/moebius.quad")" -1.53767145658317 1e-9 &&
    pass quad-moebius-reference || fail quad-moebius-reference "$(cat "$TMP/moebius.quad")"
rel_ok "$(key volume "$TMP/pear.quad")" 3.73350021158590 1e-10 &&
    rel_ok "$(key int_H "$TMP/pear.quad")" 13.6510255306770 1e-10 &&
    pass quad-pear-reference || fail quad-pear-reference "$(cat "$TMP/pear.quad")"

# ---- max_thickness against docs/math.md §5 -------------------------------
# The curvature limit is the exact smallest radius on the offset's side (to
# 1e-8); the reported limit is the smaller of it and the mesh's own flip
# limit (the first thickness at which a sheet face turns over).  A face not
# aligned with the principal directions turns over a little before the
# focal distance, so adaptive meshes are refined until their flip limit is
# at least 95 % of the curvature limit: max_thickness lies in [0.95, 1] of
# the exact value.
for pair in sphere:1 torus:3 pear:0.144927536232 pear_inclined:0.137718070998 \
            torus_deformed:1.235645055636 ring_cyclide:1 moebius:0.1665585788; do
    n=${pair%%:*} want=${pair#*:}
    [ -f "scenes/$n.toric" ] && want "max-thickness-$n" || continue
    $SC shell "scenes/$n.toric" 1 0.01 >"$TMP/$n.lim" 2>&1
    cur=$(key curvature_limit "$TMP/$n.lim") lim=$(key max_thickness "$TMP/$n.lim")
    if rel_ok "$cur" "$want" 1e-8 && awk -v l="$lim" -v w="$want" 'BEGIN { exit !(l >= 0.95 * w && l <= w * (1 + 1e-8)) }'; then
        pass "max-thickness-$n" "curvature limit $cur, max_thickness $lim (exact $want)"
    else
        fail "max-thickness-$n" "curvature limit $cur, max_thickness $lim, docs/math.md $want"
    fi
done

# ---- the solids ------------------------------------------------------------

# solid_case NAME H CGAL: every check of one solid; CGAL=1 also renders it
# inside a CGAL difference(), once per surface: the face list does not
# depend on the thickness, so one thickness shows CGAL every face kind
# (sheets and walls of a slab at 0.3 x the limit; the closed surface of a
# hollow one at 0, whose inner wall is the same faces reversed)
solid_case() {
    local n=$1 H=$2 cgal=$3 S=$SCALE kind parts euler tol want id=$1-$2
    T_LAST=${EPOCHREALTIME/[.,]/}
    local dir="$TMP/solid-$id"
    mkdir -p "$dir"
    kind=$(key shell "$TMP/$n.info")
    case "$kind" in
    hollow) parts=1; [ "$H" != 0 ] && parts=2 ;;
    slab | one-sided) parts=1 ;;
    *) fail "solid-$id" "unexpected shell kind '$kind'"; return ;;
    esac
    # euler of the whole solid: twice the surface's (double cover / two walls)
    euler=$(( 2 * $(key euler "$TMP/$n.info") ))
    [ "$kind" = hollow ] && [ "$H" = 0 ] && euler=$(key euler "$TMP/$n.info")

    printf 'use <%s/lib/%s.scad>\ntoric_%s(scale = %s, thickness = %s);\n' "$PWD" "$n" "$n" "$S" "$H" >"$dir/a.scad"
    openscad_ok "openscad-$id" "$dir/a.scad" "$dir/a.stl" || return
    local vol_scad vol_tg
    admesh_ok "admesh-$id" "$dir/a.stl" "$parts" >/dev/null || return
    pass "openscad-admesh-$id"
    vol_scad=$(stl_volume "$dir/a.stl")

    # the generator's own view of the same solid
    $SC shell "scenes/$n.toric" "$S" "$H" >"$dir/shell" 2>&1
    local ok=1 why=""
    [ "$(key closed "$dir/shell")" = 1 ] && [ "$(key oriented "$dir/shell")" = 1 ] &&
        [ "$(key manifold "$dir/shell")" = 1 ] && [ "$(key degenerate "$dir/shell")" = 0 ] || { ok=0; why="not a closed oriented manifold;"; }
    [ "$(key euler "$dir/shell")" = "$euler" ] || { ok=0; why="$why euler $(key euler "$dir/shell") want $euler;"; }
    [ "$(key parts "$dir/shell")" = "$parts" ] || { ok=0; why="$why parts $(key parts "$dir/shell");"; }
    [ "$(key self_intersections "$dir/shell")" = 0 ] || { ok=0; why="$why $(key self_intersections "$dir/shell") crossing face pairs;"; }
    # every shell closed and orientable, with its share of the euler number
    # (two equal walls of a hollow shell; one shell otherwise)
    if grep '^shell[0-9]' "$dir/shell" | grep -vqE "euler $((euler / parts)) closed 1 orientable 1 oriented 1 manifold 1"; then
        ok=0; why="$why a shell is not closed/orientable with euler $((euler / parts)): $(grep '^shell' "$dir/shell" | tr '\n' ';')"
    fi
    # openscad's ASCII STL keeps 6 digits: thin hollow shells lose up to a
    # few 1e-4 of their volume to the rounding
    rel_ok "$(key volume "$dir/shell")" "$vol_scad" 1e-3 || { ok=0; why="$why own volume $(key volume "$dir/shell") vs openscad $vol_scad;"; }
    [ $ok = 1 ] && pass "topology-$id" || fail "topology-$id" "$why"

    # toricgen stl: the same solid without OpenSCAD
    if $TG stl "scenes/$n.toric" --scale "$S" --thickness "$H" -o "$dir/b.stl" 2>"$dir/b.err" &&
        admesh_ok "stl-$id" "$dir/b.stl" "$parts" >/dev/null && vol_tg=$(stl_volume "$dir/b.stl"); then
        rel_ok "$vol_tg" "$(key volume "$dir/shell")" 1e-3 && pass "stl-$id" ||
            fail "stl-$id" "volume $vol_tg vs $(key volume "$dir/shell")"
    else
        [ -s "$dir/b.err" ] && fail "stl-$id" "$(cat "$dir/b.err")"
    fi

    # volume against the independent reference
    want=$(reference_volume "$n" "$kind" "$S" "$H")
    case "$n" in sphere | torus) tol=0.005 ;; *) tol=0.01 ;; esac
    rel_ok "$vol_scad" "$want" "$tol" && pass "volume-$id" ||
        fail "volume-$id" "openscad $vol_scad, reference $want (tolerance $tol)"
    echo "# $id: kind $kind, euler $(key euler "$dir/shell"), parts $parts, volume $vol_scad," \
        "reference $want, error $(calc "$vol_scad / $want - 1")"

    # CGAL: a difference() with a cube must see a closed mesh.  The library
    # is regenerated at --res 24: the same writer and the same kinds of
    # faces as lib/ (sheets, walls, seams, poles), at a size CGAL cuts in
    # seconds rather than half a minute
    [ "$cgal" = 1 ] || return 0
    $TG scad "scenes/$n.toric" --res 24 -o "$dir/cgal_$n.scad" || { fail "cgal-$id" "toricgen scad failed"; return; }
    printf 'use <%s/cgal_%s.scad>\ndifference() {\n  toric_%s(scale = %s, thickness = %s);\n  translate([0, 0, -1000]) cube(2000);\n}\n' \
        "$dir" "$n" "$n" "$S" "$H" >"$dir/c.scad"
    openscad_ok "cgal-$id" "$dir/c.scad" "$dir/c.stl" && pass "cgal-$id"
}

running=0
for n in $SOLIDS; do
    [ -f "$TMP/$n.info" ] || continue
    L=$(calc "$SCALE * $(key max_thickness "$TMP/$n.info")")
    case "$(key shell "$TMP/$n.info")" in
    hollow) hs="0 $(calc "0.3 * $L") $(calc "0.9 * $L")" ;;
    *) hs="$(calc "0.3 * $L") $(calc "0.9 * $L")" ;;
    esac
    mid=$(printf '%.4g' "$(calc "0.3 * $L")")
    [ "$(key shell "$TMP/$n.info")" = hollow ] && mid=0
    for H in $hs; do
        H=$(printf '%.4g' "$H")
        solid_case "$n" "$H" "$([ "$H" = "$mid" ] && echo 1 || echo 0)" >"$TMP/case-$n-$H.out" 2>&1 &
        # two at a time: openscad and CGAL are single-threaded
        running=$((running + 1))
        if [ $running -ge 2 ]; then wait -n; running=$((running - 1)); fi
    done
done
wait
T_LAST=${EPOCHREALTIME/[.,]/}   # the cases timed themselves
# the counts were written by the subshells; show their lines in order
for f in "$TMP"/case-*.out; do cat "$f"; done

# ---- limits and refusals --------------------------------------------------
L=$(calc "$SCALE * $(key max_thickness "$TMP/moebius.info")")
printf 'use <%s/lib/moebius.scad>\ntoric_moebius(scale = %s, thickness = %s);\n' "$PWD" "$SCALE" "$(calc "1.01 * $L")" >"$TMP/over.scad"
if openscad -o "$TMP/over.stl" "$TMP/over.scad" >"$TMP/over.log" 2>&1 || ! grep -q "outside the safe range" "$TMP/over.log"; then
    fail scad-assert-beyond-limit "$(tail -3 "$TMP/over.log")"
else
    pass scad-assert-beyond-limit
fi
# the module of an open surface at thickness 0 says the sheet is no solid
# and names the _vnf function that returns it
for n in moebius plane; do
    printf 'use <%s/lib/%s.scad>\ntoric_%s(scale = %s, thickness = 0);\n' "$PWD" "$n" "$n" "$SCALE" >"$TMP/zero.scad"
    if openscad -o "$TMP/zero.stl" "$TMP/zero.scad" >"$TMP/zero.log" 2>&1 ||
        ! grep -q "thickness = 0 is the bare sheet, which is not a solid: toric_${n}_vnf(scale, 0) returns its VNF" "$TMP/zero.log"; then
        fail "scad-assert-open-zero-$n" "$(tail -3 "$TMP/zero.log")"
    else
        pass "scad-assert-open-zero-$n"
    fi
done

# ---- bare sheets: thickness 0 of an open surface's _vnf --------------------
# the VNF of the surface itself: the mesh's own points and triangles (counts
# from `toricgen info`), every index in range, on the plane z = 0
for n in plane moebius; do
    [ -f "$TMP/$n.info" ] || $TG info "scenes/$n.toric" >"$TMP/$n.info" 2>&1
    printf 'use <%s/lib/%s.scad>\nv = toric_%s_vnf(20, 0);\necho(str("sheet ", len(v[0]), " ", len(v[1]), " ", max([for (f = v[1]) max(f)]), " ", min([for (f = v[1]) min(f)]), " ", max([for (p = v[0]) abs(p[2])])));\n' \
        "$PWD" "$n" "$n" >"$TMP/sheet-$n.scad"
    openscad -o "$TMP/sheet-$n.csg" "$TMP/sheet-$n.scad" >"$TMP/sheet-$n.log" 2>&1
    read -r np nf hi lo z < <(sed -n 's/^ECHO: "sheet \(.*\)"$/\1/p' "$TMP/sheet-$n.log")
    nv=$(key vertices "$TMP/$n.info") nt=$(key faces "$TMP/$n.info")
    if [ "$np" = "$nv" ] && [ "$nf" = "$nt" ] && [ "$hi" = $((nv - 1)) ] && [ "$lo" = 0 ] &&
        { [ "$n" != plane ] || [ "$z" = 0 ]; }; then
        pass "scad-bare-sheet-$n" "$np points, $nf faces"
    else
        fail "scad-bare-sheet-$n" "points $np (mesh $nv), faces $nf (mesh $nt), indices $lo..$hi, max |z| $z; $(grep -m2 -E 'ERROR|WARNING' "$TMP/sheet-$n.log")"
    fi
done

# ---- drain holes ------------------------------------------------------------
# stl_volume STL: the enclosed volume of an ASCII STL in double precision
# (admesh sums in float, too coarse for the small volume of a hole)
stl_volume() {
    awk '$1 == "vertex" { p[n++] = $2; p[n++] = $3; p[n++] = $4 }
         $1 == "endfacet" { v += p[0] * (p[4] * p[8] - p[5] * p[7]) - p[1] * (p[3] * p[8] - p[5] * p[6])
                            v += p[2] * (p[3] * p[7] - p[4] * p[6]); n = 0 }
         END { printf "%.10g", v / 6 }' "$1"
}
# drain_case NAME H D WANT: toric_NAME(20, H, drain = D) is one clean part
# (two without the drain) and lacks WANT of the volume without it.  At
# --res 24 (CGAL cuts it in seconds); the hole is a 48-gon.
drain_case() {
    local n=$1 H=$2 D=$3 want=$4 dir="$TMP/drain-$1" v0 v1 drop
    mkdir -p "$dir"
    $TG scad "scenes/$n.toric" --res 24 -o "$dir/$n.scad" || { fail "drain-$n" "toricgen scad failed"; return; }
    printf 'use <%s/%s.scad>\ntoric_%s(scale = 20, thickness = %s);\n' "$dir" "$n" "$n" "$H" >"$dir/a.scad"
    printf 'use <%s/%s.scad>\ntoric_%s(scale = 20, thickness = %s, drain = %s);\n' "$dir" "$n" "$n" "$H" "$D" >"$dir/b.scad"
    openscad_ok "drain-$n" "$dir/a.scad" "$dir/a.stl" && admesh_ok "drain-$n-without" "$dir/a.stl" 2 >/dev/null &&
        openscad_ok "drain-$n" "$dir/b.scad" "$dir/b.stl" && admesh_ok "drain-$n-parts" "$dir/b.stl" 1 >/dev/null || return
    v0=$(stl_volume "$dir/a.stl") v1=$(stl_volume "$dir/b.stl")
    drop=$(calc "$v0 - $v1")
    rel_ok "$drop" "$want" 0.03 && pass "drain-$n" "one part; volume $v0 -> $v1, drop $drop, closed form $want" ||
        fail "drain-$n" "volume $v0 -> $v1: drop $drop, closed form $want"
}
pi=$(calc "atan2(0, -1)")
poly=$(calc "24 * sin(2 * $pi / 48) / $pi")    # area of the 48-gon / the circle's
# sphere R = 20, inner Ri = 14, hole r = 4: the shell inside the cylinder
drain_case sphere 6 8 "$(calc "$poly * 2 * $pi / 3 * ((8000 - (400 - 16)^1.5) - (2744 - (196 - 16)^1.5))")"
# pear: a wall of 0.87 mm at its bottom (radius of curvature 16 mm there),
# hole r = 1.5: a cylinder of height H (curvature adds < 0.5 %)
drain_case pear 0.87 3 "$(calc "$poly * $pi * 1.5^2 * 0.87")"
printf 'use <%s/lib/sphere.scad>\ntoric_sphere(scale = 20, thickness = 0, drain = 2);\n' "$PWD" >"$TMP/drain0.scad"
if openscad -o "$TMP/drain0.stl" "$TMP/drain0.scad" >"$TMP/drain0.log" 2>&1 || ! grep -q "through a hollow shell" "$TMP/drain0.log"; then
    fail scad-drain-needs-shell "$(tail -3 "$TMP/drain0.log")"
else
    pass scad-drain-needs-shell
fi
# ---- the coarse level of detail ---------------------------------------------
# toric_NAME_coarse_vnf: the face count the header announces and few of them
# (<= 400); closed and consistently oriented by a quadratic check in
# OpenSCAD itself (every directed edge has one reverse, the kind of work
# BOSL2's vnf_validate does: the time is reported); the coarse module
# renders to a clean solid whose volume is the reference's within 12 % (at
# most 400 faces, TG_SCAD_COARSE_FACES: a 7 x 14 grid for the sphere, and
# both walls of a hollow shell lie inside theirs: 8 % less for the sphere,
# 10 % for the pear)
for n in sphere pear moebius; do
    [ -f "$TMP/$n.info" ] || continue
    H=$(printf '%.4g' "$(calc "0.3 * $SCALE * $(key max_thickness "$TMP/$n.info")")")
    parts=1; [ "$(key shell "$TMP/$n.info")" = hollow ] && parts=2
    announced=$(sed -n "s|^//   vnf = toric_${n}_coarse_vnf(scale, thickness);  // \([0-9]*\) triangles.*|\1|p" "lib/$n.scad")
    printf 'use <%s/lib/%s.scad>\nv = toric_%s_coarse_vnf(%s, %s);\nf = v[1];\n%s\necho(str("coarse ", len(f), " ", len(bad)));\n' \
        "$PWD" "$n" "$n" "$SCALE" "$H" \
        'bad = [for (g = f) for (j = [0 : 2]) let (a = g[j], b = g[(j + 1) % 3]) if (len([for (h = f) for (k = [0 : 2]) if (h[k] == b && h[(k + 1) % 3] == a) 1]) != 1) 1];' \
        >"$TMP/coarse-$n.scad"
    t0=${EPOCHREALTIME/[.,]/}
    openscad -o "$TMP/coarse-$n.csg" "$TMP/coarse-$n.scad" >"$TMP/coarse-$n.log" 2>&1
    t1=${EPOCHREALTIME/[.,]/}
    read -r nf nbad < <(sed -n 's/^ECHO: "coarse \(.*\)"$/\1/p' "$TMP/coarse-$n.log")
    if [ -n "$nf" ] && [ "$nf" = "$announced" ] && [ "$nf" -le 400 ] && [ "$nbad" = 0 ]; then
        pass "scad-coarse-edges-$n" "$nf faces, quadratic edge check $(calc "($t1 - $t0) / 1e6") s"
    else
        fail "scad-coarse-edges-$n" "faces $nf (header $announced), edges without one reverse $nbad; $(grep -m2 -E 'ERROR|WARNING' "$TMP/coarse-$n.log")"
    fi
    printf 'use <%s/lib/%s.scad>\ntoric_%s_coarse(scale = %s, thickness = %s);\n' "$PWD" "$n" "$n" "$SCALE" "$H" >"$TMP/coarse-$n-solid.scad"
    openscad_ok "scad-coarse-solid-$n" "$TMP/coarse-$n-solid.scad" "$TMP/coarse-$n.stl" &&
        vol=$(admesh_ok "scad-coarse-solid-$n" "$TMP/coarse-$n.stl" "$parts") || continue
    want=$(reference_volume "$n" "$(key shell "$TMP/$n.info")" "$SCALE" "$H")
    rel_ok "$vol" "$want" 0.12 && pass "scad-coarse-solid-$n" "volume $vol, reference $want, error $(calc "$vol / $want - 1")" ||
        fail "scad-coarse-solid-$n" "volume $vol, reference $want (tolerance 12 %)"
done

if $TG stl scenes/pear.toric --scale 20 --thickness 3 -o "$TMP/bad.stl" 2>"$TMP/bad.err" || [ -e "$TMP/bad.stl" ] ||
    ! grep -q "safe range" "$TMP/bad.err"; then
    fail stl-rejects-beyond-limit "$(cat "$TMP/bad.err")"
else
    pass stl-rejects-beyond-limit
fi
if [ -f scenes/cross_cap.toric ]; then
    grep -q "^// PRINTABLE AS A UNION: no single offset of this surface is a solid" lib/cross_cap.scad &&
        grep -q "^        toric_cross_cap_print(scale, thickness);" lib/cross_cap.scad &&
        pass scad-cross-cap-note || fail scad-cross-cap-note "no note or hand-over in lib/cross_cap.scad"
    if $TG stl scenes/cross_cap.toric --scale 20 --thickness 0.01 -o "$TMP/cc.stl" 2>"$TMP/cc.err"; then
        fail stl-cross-cap-refused "wrote a solid of a self-crossing surface"
    else
        pass stl-cross-cap-refused
    fi
fi

# ---- file format ------------------------------------------------------------
f=lib/moebius.scad
if grep -q '^module toric_moebius(scale = [0-9.]*, thickness = [0-9.]*) {' $f &&
    grep -q '^function toric_moebius_vnf(scale = [0-9.]*, thickness = [0-9.]*) =' $f &&
    grep -q '^function toric_moebius_max_thickness(' $f &&
    ! awk '/^function _toric_moebius_faces/ { f = 1; next } f && /^\]/ { f = 0 } f && !/^\[[0-9]+, [0-9]+, [0-9]+\],?$/ { bad = 1 } END { exit !bad }' $f; then
    pass scad-format
else
    fail scad-format "module/function signatures or one-face-per-line layout"
fi

# regenerating gives byte-identical files: lib/ was written by make in
# another process, so this compares two runs (and lib/ is up to date), on
# a sample that reaches every kind of module (open sheet, slab, closed and
# hollow solid, the Moebius gluing, display only, the standard structure)
mkdir -p "$TMP/r1"
same=1
for n in plane moebius pear sphere torus cross_cap hexagon_patch bezier_triangle; do
    s=scenes/$n.toric
    $TG scad "$s" -o "$TMP/r1/$n.scad" || { same=0; continue; }
    cmp -s "$TMP/r1/$n.scad" "lib/$n.scad" || { same=0; echo "differs: $n"; }
done
[ $same = 1 ] && pass scad-deterministic || fail scad-deterministic "regenerated files differ"

# the demo files open and render cleanly
for d in moebius_print pear_hollow; do
    [ -f "scenes/$d.scad" ] || { fail "demo-$d" "scenes/$d.scad missing"; continue; }
    grep -qE '^thickness = [0-9.]+; *// *\[[0-9.]+:[0-9.]+:[0-9.]+\]' "scenes/$d.scad" ||
        fail "demo-$d-customizer" "no Customizer-annotated thickness"
    openscad_ok "demo-$d" "scenes/$d.scad" "$TMP/$d.stl" && pass "demo-$d"
done
