# tests/pov.sh - POV-Ray output checked by the real povray (sourced by
# tests/run.sh after tests/lib.sh: check, pass, fail, $TG, $TMP).
#
# References never look at the mesh: POV-Ray renders the same surface
# another way (sphere{}, torus{}, cone{}, quartic{} with docs/math.md's implicit
# equations), with the camera, light and pigment of templates/reference.pov,
# and build/imgcmp compares the two images pixel by pixel.
#
# Tolerances (the issue's, checked at POV-Ray's default quality, no
# antialiasing, 240x180):
#   a pixel is "off" when a channel differs by more than 32/255, and at most
#   0.5% of all pixels may be off.  The mesh2 has exact normals at its
#   vertices but interpolates them across each triangle, and its silhouette
#   is a polygon: at the default resolution the interpolated normal is
#   within a fraction of a degree of the true one (a few grey levels), so
#   pixels beyond 32 levels only occur where the polygonal silhouette or a
#   singular point (apex, horn point, pinch point) moves a pixel edge
#   across a pixel centre.  Those pixels form a thin, broken line along the
#   outline: 0.5% of the image is about a tenth of its outline pixels.
#   Silhouette agreement |mesh and reference| / |mesh or reference| of the
#   object masks (not black background) must be at least 99.5%: with
#   objects of ~8000 pixels and outlines of ~500, that allows about one
#   outline pixel in ten to flip, and no missing or extra piece of surface.
# The image test cannot tell exact normals from face normals at the default
# resolution (both stay within 32 levels), so the normals are also checked
# numerically against the closed forms of the sphere and torus.
IMGCMP=build/imgcmp
W=240 H=180
TOL="-t 32 -p 0.005 -s 0.995"

if ! command -v povray >/dev/null; then
    fail povray-installed "povray is needed (apt-get install povray)"
    return 0 2>/dev/null || exit 0
fi
if ! make -s build/imgcmp build/parts/pear_lower.inc build/parts/pear_upper.inc build/solids/moebius.inc build/solids/cross_cap.inc build/solids/horn2_cyclide.inc >"$TMP/povmake.log" 2>&1; then
    fail pov-build "$(tail -5 "$TMP/povmake.log")"
    return 0 2>/dev/null || exit 0
fi

# warnings LOG: POV-Ray's warnings and errors in a log, one per line
warnings() { grep -E 'Warning|Possible .*Error|Error' "$1" | grep -v 'Stream to console'; }
# render SCENE OUT.png [povray options...]: no antialiasing, WxH; fails
# (with the messages) when povray fails or says anything is wrong
render() {
    local scene=$1 out=$2; shift 2
    povray +I"$scene" +O"$out" +W$W +H$H -A -D -V -GS -GR +FN "$@" >"$out.log" 2>&1
    local rc=$?
    if [ $rc != 0 ]; then
        # the exit status and the log's end too: a crash prints no Error line
        echo "povray failed on $scene (exit $rc): $(grep -m3 -E 'Error' "$out.log" || tail -n 5 "$out.log")"
        return 1
    fi
    if warnings "$out.log" >/dev/null; then
        echo "povray warnings on $scene: $(warnings "$out.log" | head -3)"
        return 1
    fi
}
# wrapper OUT.pov SCENE TEXT: a scene that declares TEXT, then includes SCENE
wrapper() { printf '#version 3.7;\n%s\n#include "%s"\n' "$3" "$2" >"$1"; }

# ---- every lib/*.inc parses with no warning ----
for inc in lib/*.inc; do
    n=$(basename "$inc" .inc)
    cat >"$TMP/parse_$n.pov" <<EOF
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "$inc"
camera { location <0, 0, -30> look_at 0 }
light_source { <10, 20, -30> color rgb 1 }
object { Toric_$n pigment { rgb 1 } }
EOF
    want "inc_parses_$n" && bg check "inc_parses_$n" render "$TMP/parse_$n.pov" "$TMP/parse_$n.png" +W8 +H6
done
bg_wait

# ---- the include file itself ----
# exact normals: at every corner of the sphere the normal is the position;
# on the torus R = 4, r = 3 it is (p - c)/3, c the nearest point of the core
# circle.  Face normals or averaged normals miss by ~1e-3 at this resolution.
# Also: every face turns counter-clockwise around its corner normals in
# POV-Ray's own vcross(B-A, C-A), and the sphere's normals point outward.
normal_check() {
    awk -v kind="$1" '
    /^  [a-z_]+ \{/ { sec = $1; i = -1; next }
    /^  \}/ { sec = ""; next }
    sec != "" && /^    </ {
        gsub(/[<>,]/, " "); i++
        if (sec == "vertex_vectors") { px[i] = $1; py[i] = $2; pz[i] = $3 }
        else if (sec == "normal_vectors") { nx[i] = $1; ny[i] = $2; nz[i] = $3 }
        else if (sec == "face_indices") { fa[i] = $1; fb[i] = $2; fc[i] = $3 }
        else if (sec == "normal_indices") { na[i] = $1; nb[i] = $2; nc[i] = $3; nf = i + 1 }
        next
    }
    function corner(v, k,   qx, qy, qz, r, cx, cz, e, l) {
        l = sqrt(nx[k]^2 + ny[k]^2 + nz[k]^2)
        if ((l - 1)^2 > 1e-20) bad++
        if (kind == "sphere") { qx = px[v]; qy = py[v]; qz = pz[v] }
        else {
            r = sqrt(px[v]^2 + pz[v]^2); cx = 4 * px[v] / r; cz = 4 * pz[v] / r
            qx = (px[v] - cx) / 3; qy = py[v] / 3; qz = (pz[v] - cz) / 3
        }
        e = (nx[k] - qx)^2 + (ny[k] - qy)^2 + (nz[k] - qz)^2
        if (e > maxe) maxe = e
    }
    END {
        for (f = 0; f < nf; f++) {
            corner(fa[f], na[f]); corner(fb[f], nb[f]); corner(fc[f], nc[f])
            ux = px[fb[f]] - px[fa[f]]; uy = py[fb[f]] - py[fa[f]]; uz = pz[fb[f]] - pz[fa[f]]
            vx = px[fc[f]] - px[fa[f]]; vy = py[fc[f]] - py[fa[f]]; vz = pz[fc[f]] - pz[fa[f]]
            gx = uy * vz - uz * vy; gy = uz * vx - ux * vz; gz = ux * vy - uy * vx
            if (gx * nx[na[f]] + gy * ny[na[f]] + gz * nz[na[f]] <= 0) turned++
            if (kind == "sphere" && px[fa[f]] * nx[na[f]] + py[fa[f]] * ny[na[f]] + pz[fa[f]] * nz[na[f]] <= 0) inward++
        }
        printf "%d faces, max normal error %.3g, %d not unit, %d turned, %d inward\n", nf, sqrt(maxe), bad, turned, inward
        exit !(nf > 0 && maxe < 1e-24 && bad == 0 && turned == 0 && inward == 0)
    }' "$2"
}
"$TG" pov scenes/sphere.toric -o "$TMP/sphere.inc" >/dev/null 2>&1
check exact_normals_sphere normal_check sphere "$TMP/sphere.inc"
"$TG" pov scenes/torus.toric -o "$TMP/torus.inc" >/dev/null 2>&1
check exact_normals_torus normal_check torus "$TMP/torus.inc"

# no mirroring: every vertex of lib/moebius.inc read back through
# (x, y, z) = (X, Z, Y) lies on the paper's cubic
# x(1 - x^2 - y^2 - z^2) + 2z(x^2 - y - 1) = 0; the mirror image y -> -y does not
moebius_on_cubic() {
    awk -v sy="$1" '/^  vertex_vectors/ { on = 1; next } on && /^  \}/ { exit }
        on && /^    </ { gsub(/[<>,]/, " "); x = $1; y = sy * $3; z = $2
            f = x * (1 - x*x - y*y - z*z) + 2 * z * (x*x - y - 1); if (f < 0) f = -f
            if (f > m) m = f; n++ }
        END { printf "%d vertices, max |F| %.3g\n", n, m; exit !(n > 0 && m < 1e-12) }' lib/moebius.inc
}
check moebius_inc_on_cubic moebius_on_cubic 1
not() { ! "$@"; }
check moebius_inc_mirror_not_on_cubic not moebius_on_cubic -1

# the writer is deterministic, and clean under AddressSanitizer + UBSan
"$TG" pov scenes/cross_cap.toric -o "$TMP/cc1.inc" >/dev/null 2>&1
"$TG" pov scenes/cross_cap.toric -o "$TMP/cc2.inc" >/dev/null 2>&1
check pov_deterministic cmp "$TMP/cc1.inc" "$TMP/cc2.inc"
if [ -x build/san/toricgen ]; then
    check pov_asan sh -c "build/san/toricgen pov scenes/cross_cap.toric -o $TMP/cc3.inc && cmp $TMP/cc1.inc $TMP/cc3.inc"
    check scene_asan sh -c "build/san/toricgen scene scenes/bezier_quad.toric -o $TMP/bq_asan.pov && $TG scene scenes/bezier_quad.toric -o $TMP/bq.pov && cmp $TMP/bq.pov $TMP/bq_asan.pov"
fi
# --scale multiplies positions, not normals or uv; the box follows
"$TG" pov scenes/sphere.toric --scale 2.5 -o "$TMP/sphere25.inc" >/dev/null 2>&1
check pov_scale grep -qx '#declare Toric_sphere_Max = <2.5, 2.5, 2.5>;' "$TMP/sphere25.inc"
check inside_vector_closed grep -q '^  inside_vector' "$TMP/sphere.inc"
check no_inside_vector_open sh -c "! grep -q inside_vector lib/moebius.inc"
check pov_no_texture sh -c "! grep -vE '^ *//' lib/torus.inc | grep -qE 'texture|pigment|finish'"

# ---- scene templates ----
check scene_bad_template sh -c "! $TG scene scenes/sphere.toric --template ../x -o $TMP/x.pov 2>/dev/null && [ ! -e $TMP/x.pov ]"
check scene_missing_template sh -c "! $TG scene scenes/sphere.toric --template nosuch -o $TMP/x.pov 2>/dev/null"
mkdir -p "$TMP/tpl"
printf 'ok @NAME@\nline two @NOSUCH@\n' >"$TMP/tpl/bad.pov"
check scene_unknown_placeholder_position sh -c "$TG scene scenes/sphere.toric --templates $TMP/tpl --template bad -o $TMP/x.pov 2>&1 | grep -q 'bad.pov:2:10: unknown placeholder @NOSUCH@'"
printf 'a @@ b @NAME@ @CLOSED@ @ORIENTABLE@ @ISO_U@ @ISO_V@ @NPOINTS@ @NNET@\n' >"$TMP/tpl/keys.pov"
check scene_placeholders sh -c "$TG scene scenes/moebius.toric --templates $TMP/tpl --template keys -o $TMP/keys.pov && grep -qx 'a @ b moebius 0 0 4 24 1 0' $TMP/keys.pov"

# every gallery scene renders without a warning (small), with and without
# the control net, and the figure composites
for spec in scenes/*.toric; do
    n=$(basename "$spec" .toric)
    if "$TG" scene "$spec" -o "$TMP/studio_$n.pov" >"$TMP/studio_$n.log" 2>&1; then
        want "scene_renders_$n" && bg check "scene_renders_$n" render "$TMP/studio_$n.pov" "$TMP/studio_$n.png" +W80 +H60
    else
        fail "scene_renders_$n" "$(cat "$TMP/studio_$n.log")"
    fi
done
for n in bezier_quad hexagon_patch sphere horn2_biangle; do
    want "scene_control_net_$n" && bg check "scene_control_net_$n" render "$TMP/studio_$n.pov" "$TMP/net_$n.png" +W80 +H60 Declare=Toric_Show_Net=1 Declare=Toric_Show_Lines=0
done
for f in scenes/*.pov; do
    want "figure_renders_$(basename "$f" .pov)" && bg check "figure_renders_$(basename "$f" .pov)" render "$f" "$TMP/$(basename "$f" .pov).png" +W80 +H60
done
bg_wait

# ---- mesh2 against POV-Ray's own objects ----
# compare NAME [options for the mesh scene]: mesh render vs reference render
compare() {
    local n=$1; shift
    "$TG" scene scenes/$n.toric --template reference -o "$TMP/ref_$n.pov" "$@" || return 1
    render "$TMP/ref_$n.pov" "$TMP/ref_${n}_mesh.png" || return 1
    render "$TMP/ref_$n.pov" "$TMP/ref_${n}_ref.png" Declare=Toric_Use_Reference=1 || return 1
    $IMGCMP $TOL -d "$TMP/ref_${n}_diff.png" "$TMP/ref_${n}_mesh.png" "$TMP/ref_${n}_ref.png"
}
image_case() { if out=$(compare "$1" 2>&1); then pass "image_$1" "$out"; else fail "image_$1" "$out"; fi; }
for n in sphere torus cone ring_cyclide horn2_cyclide horn1_cyclide cross_cap \
         torus_deformed horn2_biangle spindle_cyclide; do
    { want "image_$n" || [ $n = torus ] || [ $n = ring_cyclide ]; } && bg image_case $n
done
bg_wait
# the comparison has teeth: with the reference's camera, a slightly
# different cyclide (d = 4.1 against 4) and a coarse torus mesh must fail
# frame SCENE: the camera box of a reference scene, as POV-Ray declarations
frame() { sed -n 's/^#ifndef (Toric_Frame_M..) \(#declare .*;\) #end$/\1/p' "$1"; }
# must_differ NAME SPEC-OPTIONS...: the mesh scene with those options, seen
# by the camera of the default reference scene of NAME, fails the comparison
must_differ() {
    local n=$1; shift
    "$TG" scene scenes/$n.toric --template reference -o "$TMP/differ_$n.pov" "$@" || return 1
    wrapper "$TMP/differ_w_$n.pov" "$TMP/differ_$n.pov" "$(frame "$TMP/ref_$n.pov")"
    render "$TMP/differ_w_$n.pov" "$TMP/differ_$n.png" || return 1
    $IMGCMP $TOL "$TMP/differ_$n.png" "$TMP/ref_${n}_ref.png"
    [ $? = 1 ]
}
bg check image_detects_wrong_cyclide must_differ ring_cyclide -D d=4.1
bg check image_detects_coarse_torus must_differ torus --res 8

# inside_vector makes the closed mesh a solid in CSG: the torus cut by a
# plane shows its cut face exactly where torus{} cut by the same plane does
csg_cut() {
    "$TG" scene scenes/torus.toric --template reference -o "$TMP/csg.pov" || return 1
    wrapper "$TMP/csg_mesh.pov" "$TMP/csg.pov" \
        "#include \"lib/torus.inc\"
#declare Toric_Reference = intersection { object { Toric_torus } plane { -z, -0.5 } };"
    wrapper "$TMP/csg_ref.pov" "$TMP/csg.pov" \
        "#declare Toric_Reference = intersection { torus { 4, 3 } plane { -z, -0.5 } };"
    render "$TMP/csg_mesh.pov" "$TMP/csg_mesh.png" || return 1
    render "$TMP/csg_ref.pov" "$TMP/csg_ref.png" || return 1
    $IMGCMP $TOL "$TMP/csg_mesh.png" "$TMP/csg_ref.png"
}
csg_case() { if out=$(csg_cut 2>&1); then pass csg_inside_vector "$out"; else fail csg_inside_vector "$out"; fi; }
want csg_inside_vector && bg csg_case

# ---- chirality: lib/moebius.inc and the OpenSCAD module twist the same way ----
# The OpenSCAD solid (toric_moebius, scale 1, a thin shell) is exported as
# STL by the real openscad and converted to a mesh2 with the same
# (x, y, z) -> <x, z, y>; both are rendered with the reference camera.  The
# silhouettes must agree; the mirror image of the OpenSCAD strip must not
# (so the check could see a wrong handedness).  Shading differs (the STL
# has face normals), so only the silhouettes are compared, at >= 99%
# agreement rather than 99.5%: the solid is a shell 0.004 thick (under half
# a pixel), which widens the outline by a pixel here and there.
stl_to_mesh2() {
    awk -v name="$2" 'BEGIN { n = 0 } $1 == "vertex" { x[n] = $2; y[n] = $3; z[n] = $4; n++ }
        END {
            printf "#declare %s = mesh2 {\n  vertex_vectors { %d", name, n
            for (i = 0; i < n; i++) printf ",\n    <%s, %s, %s>", x[i], z[i], y[i]
            printf "\n  }\n  face_indices { %d", n / 3
            for (i = 0; i < n; i += 3) printf ",\n    <%d, %d, %d>", i, i + 2, i + 1
            printf "\n  }\n}\n"
        }' "$1"
}
chirality() {
    command -v openscad >/dev/null || { echo "openscad missing"; return 1; }
    printf 'use <%s/lib/moebius.scad>\ntoric_moebius(scale = 1, thickness = 0.004);\n' "$PWD" >"$TMP/moebius.scad"
    openscad -o "$TMP/moebius_scad.stl" "$TMP/moebius.scad" >"$TMP/openscad.log" 2>&1 ||
        { tail -3 "$TMP/openscad.log"; return 1; }
    if ! head -c 5 "$TMP/moebius_scad.stl" | grep -q solid; then
        admesh -a "$TMP/moebius_ascii.stl" "$TMP/moebius_scad.stl" >/dev/null &&
            mv "$TMP/moebius_ascii.stl" "$TMP/moebius_scad.stl"
    fi
    stl_to_mesh2 "$TMP/moebius_scad.stl" Scad_Moebius >"$TMP/moebius_scad.inc"
    "$TG" scene scenes/moebius.toric --template reference -o "$TMP/moebius_cam.pov" || return 1
    wrapper "$TMP/mo_inc.pov" "$TMP/moebius_cam.pov" \
        "#include \"lib/moebius.inc\"
#declare Toric_Reference = object { Toric_moebius };"
    wrapper "$TMP/mo_scad.pov" "$TMP/moebius_cam.pov" \
        "#include \"$TMP/moebius_scad.inc\"
#declare Toric_Reference = object { Scad_Moebius };"
    # mirrored in the plane through the middle of the box (paper y), so the
    # mirror image fills the same box
    wrapper "$TMP/mo_mirror.pov" "$TMP/moebius_cam.pov" \
        "#include \"$TMP/moebius_scad.inc\"
#include \"lib/moebius.inc\"
#declare Mid = (Toric_moebius_Min.z + Toric_moebius_Max.z) / 2;
#declare Toric_Reference = object { Scad_Moebius translate -Mid * z scale <1, 1, -1> translate Mid * z };"
    render "$TMP/mo_inc.pov" "$TMP/mo_inc.png" || return 1
    render "$TMP/mo_scad.pov" "$TMP/mo_scad.png" || return 1
    render "$TMP/mo_mirror.pov" "$TMP/mo_mirror.png" || return 1
    echo "same twist: $($IMGCMP -p 1 -s 0.99 "$TMP/mo_inc.png" "$TMP/mo_scad.png")" || return 1
    $IMGCMP -q -p 1 -s 0.99 "$TMP/mo_inc.png" "$TMP/mo_scad.png" || return 1
    echo "mirror image (must differ): $($IMGCMP -p 1 -s 0.99 "$TMP/mo_inc.png" "$TMP/mo_mirror.png" | sed 's/ FAIL$/ differs/')"
    ! $IMGCMP -q -p 1 -s 0.99 "$TMP/mo_inc.png" "$TMP/mo_mirror.png"
}
chirality_case() { if out=$(chirality 2>&1); then pass chirality_moebius "$(echo $out)"; else fail chirality_moebius "$out"; fi; }
want chirality_moebius && bg chirality_case
bg_wait

# ---- the printable solid: pov --thickness H declares Toric_NAME_Solid ----
# The sphere's solid is stl's hollow shell: the outer sheet on the unit
# sphere (centre 0, radius 1: info's bbox), the inner one offset inward
# by H (shell.h), so POV-Ray's reference is difference { sphere 1, sphere
# 1 - H }.  Both are cut open by the same box facing the camera, with the
# same camera, light and pigment; the solid is flat-shaded (like the STL),
# which stays within the image tolerance at the default mesh.
# solid_scene OUT.pov OBJECT: the cut-open OBJECT, camera above the front
# octant, so the cut faces and the inner wall show
solid_scene() {
    cat >"$1" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1.0 }
$3
camera { location <2.2, 1.9, -3.4> look_at <0, 0, 0> angle 38 right x * image_width / image_height }
light_source { <4, 6, -5> color rgb 1 shadowless }
background { rgb 0 }
difference {
  $2
  box { <0, -0.3, -1.5>, <1.5, 1.5, 0.3> }
  pigment { rgb 0.85 } finish { ambient 0.15 diffuse 0.85 }
}
SCENE
}
# solid_compare H_MESH H_REF: the mesh solid of thickness H_MESH against
# POV-Ray's shell of thickness H_REF
solid_compare() {
    "$TG" pov scenes/sphere.toric --thickness "$1" -o "$TMP/sphere_solid_$1.inc" || return 1
    solid_scene "$TMP/solid_mesh_$1.pov" "object { Toric_sphere_Solid }" "#include \"$TMP/sphere_solid_$1.inc\""
    solid_scene "$TMP/solid_ref_$2.pov" "sphere { 0, 1 } sphere { 0, 1 - $2 }" ""
    render "$TMP/solid_mesh_$1.pov" "$TMP/solid_mesh_$1.png" || return 1
    render "$TMP/solid_ref_$2.pov" "$TMP/solid_ref_$1_$2.png" || return 1
    $IMGCMP $TOL -d "$TMP/solid_diff_$1_$2.png" "$TMP/solid_mesh_$1.png" "$TMP/solid_ref_$1_$2.png"
}
solid_case() { if out=$(solid_compare 0.25 0.25 2>&1); then pass solid_sphere_shell "$out"; else fail solid_sphere_shell "$out"; fi; }
# the comparison has teeth: a shell 0.15 thick is not one 0.25 thick
solid_differs() { solid_compare 0.15 0.25; [ $? = 1 ]; }
want solid_sphere_shell && bg solid_case
want solid_detects_wrong_thickness && bg check solid_detects_wrong_thickness solid_differs

# The solid's mesh2 is closed and consistently oriented: every directed
# edge of its face_indices occurs once and its reverse once.  Its volume
# by the divergence theorem, sum det(A, B, C) / 6 over the faces as
# written (the <x, z, y> swap and the (a, c, b) order cancel), is the
# shell's closed form 4/3 pi (1 - (1 - H)^3) for the sphere, to the mesh's
# accuracy (0.1%), and positive: the faces turn outward.  The face count is
# the STL's (its header's facet count), as it is the same solid.
solid_mesh_check() {
    awk -v want="$2" '
    /^#declare [A-Za-z_]*_Solid = mesh2/ { solid = 1; next }
    solid && /^  [a-z_]+ \{/ { sec = $1; i = -1; next }
    solid && /^  \}/ { sec = ""; next }
    solid && sec != "" && /^    </ {
        gsub(/[<>,]/, " "); i++
        if (sec == "vertex_vectors") { px[i] = $1; py[i] = $2; pz[i] = $3 }
        else { a[i] = $1; b[i] = $2; c[i] = $3; nf = i + 1 }
    }
    function edge(u, v) { e[u " " v]++ }
    END {
        for (f = 0; f < nf; f++) {
            edge(a[f], b[f]); edge(b[f], c[f]); edge(c[f], a[f])
            vol += (px[a[f]] * (py[b[f]] * pz[c[f]] - pz[b[f]] * py[c[f]]) \
                  - py[a[f]] * (px[b[f]] * pz[c[f]] - pz[b[f]] * px[c[f]]) \
                  + pz[a[f]] * (px[b[f]] * py[c[f]] - py[b[f]] * px[c[f]])) / 6
        }
        for (k in e) { split(k, uv, " "); if (e[k] != 1 || e[uv[2] " " uv[1]] != 1) bad++ }
        printf "%d faces, %d bad edges, volume %.6g%s\n", nf, bad, vol, want == "" ? "" : " (closed form " want ")"
        exit !(nf > 0 && bad == 0 && vol > 0 && (want == "" || (vol - want) ^ 2 < (1e-3 * want) ^ 2))
    }' "$1"
}
solid_checks() {
    local h=0.25
    "$TG" pov scenes/sphere.toric --thickness $h -o "$TMP/sphere_solid.inc" || return 1
    "$TG" stl scenes/sphere.toric --thickness $h -o "$TMP/sphere_solid.stl" || return 1
    solid_mesh_check "$TMP/sphere_solid.inc" "$(awk -v h=$h 'BEGIN { printf "%.9g", 4 / 3 * atan2(0, -1) * (1 - (1 - h) ^ 3) }')" || return 1
    local stl_n pov_n
    stl_n=$(od -An -tu4 -j80 -N4 "$TMP/sphere_solid.stl" | tr -d ' ')
    pov_n=$(awk '/_Solid = mesh2/ { s = 1 } s && /^  face_indices/ { getline; print $1 + 0; exit }' "$TMP/sphere_solid.inc")
    echo "stl $stl_n facets, pov $pov_n faces"
    [ "$stl_n" = "$pov_n" ] || return 1
    "$TG" pov scenes/moebius.toric --thickness 0.05 -o "$TMP/moebius_solid_m.inc" || return 1
    solid_mesh_check "$TMP/moebius_solid_m.inc" ""
}
solid_checks_case() { if out=$(solid_checks 2>&1); then pass solid_closed_oriented "$(echo $out)"; else fail solid_closed_oriented "$out"; fi; }
want solid_closed_oriented && solid_checks_case

# The Moebius solid (a one-sided slab, thickness H below info's
# max_thickness) parses and renders without a warning, and POV-Ray's own
# inside() agrees with the closed form.  The spec's
# X = (cos 2phi, sin 2phi, 0) + t (0, cos phi + sin phi, sin phi - cos phi)
# has its core circle at t = 0; at phi = 0 the core point (1, 0, 0) has
# tangents (0, 2, 0) and (0, 1, -1), so the normal is the x axis and the
# slab there runs from x = 1 - H/2 to 1 + H/2; no other point of the strip
# has y = z = 0 near it.  Inside: (1, 0, 0) and (1 - 0.2 H, 0, 0); outside:
# (1 - H, 0, 0), the origin.  The same with the solid cut by a sphere of
# radius 0.1 around (1, 0, 0), where the core point (0, 1, 0) (phi =
# pi/4), inside the solid, is no longer inside.  Paper points on the x
# axis are the same in POV-Ray's frame; paper (0, 1, 0) is <0, 0, 1>.
moebius_solid() {
    local h=0.05
    max=$("$TG" info scenes/moebius.toric | sed -n 's/^max_thickness: //p')
    awk -v h=$h -v m="$max" 'BEGIN { exit !(h < m) }' || { echo "$h not below max_thickness $max"; return 1; }
    "$TG" pov scenes/moebius.toric --thickness $h -o "$TMP/moebius_solid.inc" || return 1
    cat >"$TMP/moebius_solid.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "$TMP/moebius_solid.inc"
#declare H = $h;
#if (!inside(Toric_moebius_Solid, <1, 0, 0>)) #error "core point not inside" #end
#if (!inside(Toric_moebius_Solid, <1 - 0.2 * H, 0, 0>)) #error "point in the slab not inside" #end
#if (inside(Toric_moebius_Solid, <1 - H, 0, 0>)) #error "point beyond the slab inside" #end
#if (inside(Toric_moebius_Solid, <0, 0, 0>)) #error "origin inside" #end
#if (!inside(Toric_moebius_Solid, <0, 0, 1>)) #error "core point (0, 1, 0) not inside" #end
#declare Cut = intersection { object { Toric_moebius_Solid } sphere { <1, 0, 0>, 0.1 } }
#if (!inside(Cut, <1 - 0.2 * H, 0, 0>)) #error "CSG intersection lost the slab" #end
#if (inside(Cut, <1 - H, 0, 0>)) #error "CSG intersection: point beyond the slab inside" #end
#if (inside(Cut, <0, 0, 1>)) #error "CSG intersection: point outside the sphere inside" #end
camera { location <1, 2.5, -3.5> look_at <0, 0.3, 0> }
light_source { <4, 6, -5> color rgb 1 }
intersection {
  object { Toric_moebius_Solid }
  plane { z, 0.4 }
  pigment { rgb 0.8 }
}
SCENE
    render "$TMP/moebius_solid.pov" "$TMP/moebius_solid.png"
}
want solid_moebius_csg && bg check solid_moebius_csg moebius_solid
# the cross-cap crosses itself: its solid is the offset solid (as for stl
# --thickness), a closed mesh2 with inside_vector; a thickness too small
# for its size is refused at once, and no file is written
offset_solid() {
    "$TG" pov scenes/cross_cap.toric --thickness 0.3 -o "$TMP/cc_solid.inc" 2>&1 &&
        grep -q '^#declare Toric_cross_cap_Solid = mesh2' "$TMP/cc_solid.inc" &&
        grep -q 'inside_vector' "$TMP/cc_solid.inc" && grep -q 'the offset solid' "$TMP/cc_solid.inc"
}
check solid_offset_for_self_crossing offset_solid
too_thin() {
    rm -f "$TMP/cc_thin.inc"
    timeout 60 "$TG" pov scenes/cross_cap.toric --thickness 0.01 -o "$TMP/cc_thin.inc" 2>"$TMP/cc_thin.err"
    local rc=$?
    cat "$TMP/cc_thin.err"
    [ $rc = 1 ] && [ ! -e "$TMP/cc_thin.inc" ] && grep -q "too small for the surface's size" "$TMP/cc_thin.err"
}
check solid_refused_too_thin too_thin
check solid_refused_too_thick sh -c "! $TG pov scenes/moebius.toric --thickness 1 -o $TMP/mo_thick.inc 2>/dev/null && [ ! -e $TMP/mo_thick.inc ]"

# ---- include hygiene: a guard, the including scene's version restored ----
# lib/sphere.inc included twice is parsed once (a second parse would
# redeclare its mesh: the guard variable must already be set before the
# second #include, and parsing it once takes as long as once); the scene's
# own #version (3.6 here, a value the file does not use) is back after it.
include_twice() {
    cat >"$TMP/twice.pov" <<SCENE
#version 3.6;
#include "lib/sphere.inc"
#if (version != 3.6) #error "version not restored after the first include" #end
#declare Toric_sphere = 0;
#include "lib/sphere.inc"
#if (Toric_sphere != 0) #error "second include parsed the mesh again" #end
#if (version != 3.6) #error "version not restored" #end
#if (Toric_sphere_Inc != 3.6) #error "guard does not hold the including version" #end
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 }
light_source { <10, 20, -30> color rgb 1 }
sphere { 0, 1 pigment { rgb 1 } }
SCENE
    render "$TMP/twice.pov" "$TMP/twice.png" +W8 +H6
}
check inc_include_twice include_twice
# every .inc the generator writes opens the guard, sets the version and
# closes both, and has one #declare per name
inc_hygiene() {
    local f n
    for f in lib/*.inc build/parts/*.inc build/solids/*.inc; do
        n=Toric_$(basename "$f" .inc)
        grep -qx "#ifndef ($n""_Inc)" "$f" && grep -qx "#declare $n""_Inc = version;" "$f" &&
            grep -qx "#version $n""_Inc;" "$f" && tail -1 "$f" | grep -qx "#end // $n""_Inc" ||
            { echo "$f: no guard or version"; return 1; }
        [ -z "$(grep -o '^#declare [A-Za-z_0-9]*' "$f" | sort | uniq -d)" ] || { echo "$f: declared twice"; return 1; }
        grep -o '^#declare [A-Za-z_0-9]*' "$f" | grep -qv "#declare $n" && { echo "$f: unprefixed name"; return 1; }
    done
    return 0
}
check inc_hygiene inc_hygiene
bg_wait
