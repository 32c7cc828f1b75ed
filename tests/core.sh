# tests/core.sh - the generator against independent references (sourced by
# tests/run.sh).  References: the implicit equations and reference values of
# docs/math.md, de Casteljau evaluation, the topology of the known surfaces.
# With SAMPLE set (the core-san group: the generator under AddressSanitizer
# and UBSan) only a sample of the catalogue runs, chosen to reach every
# code path: a grid with poles (sphere), a fold (moebius), pinch points and
# crossing sheets (cross_cap), a cusp (cone), horn points (horn1_cyclide),
# the standard structure (hexagon_patch), the inclined pear; every bad spec.
CI=build/check_implicit
SAMPLE_SPECS=" sphere moebius cross_cap cone horn1_cyclide hexagon_patch pear_inclined "
# in_sample NAME: whether this run covers spec NAME
in_sample() { [ -z "${SAMPLE:-}" ] || [[ $SAMPLE_SPECS == *" $1 "* ]]; }
info() { "$TG" info "$@" 2>&1; }
# near_dups OBJ: vertices that coincide once rounded to 1e-9
near_dups() { awk '/^v / { printf "%.9f %.9f %.9f\n", $2 + 0, $3 + 0, $4 + 0 }' "$1" | sed 's/-0.000000000/0.000000000/g' | sort | uniq -d | wc -l; }
val() { grep "^$1: " | head -1 | cut -d' ' -f2-; }
# approx A B RELTOL
approx() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d; exit !(d <= t) }'; }

# ---- every vertex on the implicit surface of docs/math.md ----
for pair in sphere:sphere cone:cone torus:torus torus_deformed:torus_deformed \
            ring_cyclide:ring_cyclide horn2_cyclide:horn2_cyclide spindle_cyclide:spindle_cyclide \
            horn1_cyclide:horn1_cyclide horn2_biangle:horn2_cyclide horn1_part:horn1_cyclide \
            cross_cap:cross_cap moebius:moebius cubic_revolution:cubic_revolution plane:plane pear:pear \
            pillow:pillow projective_plane:projective_plane hirzebruch:moebius \
            horn1a_cyclide:horn1a_cyclide revolution_two_points:revolution_two_points \
            revolution_touching:revolution_touching; do
    s=${pair%%:*} eq=${pair#*:}
    in_sample "$s" && want "implicit_$s" || continue
    if "$TG" mesh scenes/$s.toric -o "$TMP/$s.obj" >/dev/null 2>&1; then
        check "implicit_$s" $CI "$eq" "$TMP/$s.obj"
    else
        fail "implicit_$s" "mesh failed"
    fi
done
if [ -z "${SAMPLE:-}" ]; then
    [ -s "$TMP/pear.obj" ] || "$TG" mesh scenes/pear.toric -o "$TMP/pear.obj" >/dev/null 2>&1
    "$TG" mesh scenes/pear_inclined.toric -o "$TMP/pear_inclined.obj" >/dev/null 2>&1
    check revolution_pear $CI revolution "$TMP/pear.obj"
    check not_revolution_pear_inclined $CI not-revolution "$TMP/pear_inclined.obj"
    # a -D override must still land on the (other) cyclide
    "$TG" mesh scenes/ring_cyclide.toric -D a=6 -D d=4.7 --res 48 -o "$TMP/ring2.obj" >/dev/null 2>&1
    check implicit_ring_cyclide_override $CI ring_cyclide "$TMP/ring2.obj" a=6 d=4.7
    check implicit_ring_wrong_params_fail sh -c "! $CI ring_cyclide $TMP/ring2.obj >/dev/null 2>&1"
fi

# ---- the adaptive mesh within its tolerance, as an independent checker ----
# ---- measures it ----
# build/check_implicit --chord shares no code with the generator: 25 points
# per triangle (the lattice of step 1/6), each projected onto the implicit
# surface by Newton steps.  Before the refinement also measured at steps
# towards the foot point and on the finer lattice (gen/chord.c), it found
# the cross-cap 5 % over at 1e-3 and 2.6 % at 1e-4, the 1-horn part 1 %.
for s in sphere torus pear ring_cyclide horn1_part moebius cross_cap; do
    for tol in 1e-3 1e-4; do
        in_sample "$s" && want "chord_within_tolerance_${s}_$tol" || continue
        if ! "$TG" mesh scenes/$s.toric --tolerance $tol -o "$TMP/chord_$s.obj" >/dev/null 2>&1; then
            fail "chord_within_tolerance_${s}_$tol" "mesh failed"
            continue
        fi
        e=$($CI --chord "$s" "$TMP/chord_$s.obj" 2>&1 | val max_chord_error)
        if [ -n "$e" ] && awk -v e="$e" -v t="$tol" 'BEGIN { exit !(e <= t) }'; then
            pass "chord_within_tolerance_${s}_$tol" "$e"
        else
            fail "chord_within_tolerance_${s}_$tol" "check_implicit --chord: ${e:-no result} over $tol"
        fi
    done
done

# ---- Bezier patches against de Casteljau ----
for s in bezier_triangle:triangle bezier_quad:quad; do
    [ -z "${SAMPLE:-}" ] && want "decasteljau_${s%%:*}" || continue
    "$TG" mesh scenes/${s%%:*}.toric -o "$TMP/${s%%:*}.obj" >/dev/null 2>&1
    check "decasteljau_${s%%:*}" build/decasteljau "${s#*:}" "$TMP/${s%%:*}.obj"
done

# ---- topology of the known surfaces ----
# name euler orientable closed boundary_components
while read -r s e o c b; do
    in_sample "$s" && { want "topology_$s" || want "no_degenerate_faces_$s"; } || continue
    out=$(info scenes/$s.toric)
    got="$(echo "$out" | val euler) $(echo "$out" | val orientable) $(echo "$out" | val closed) $(echo "$out" | val boundary_components)"
    if [ "$got" = "$e $o $c $b" ]; then pass "topology_$s"; else fail "topology_$s" "got '$got', want '$e $o $c $b'"; fi
    dz="$(echo "$out" | val degenerate_faces) $(echo "$out" | val manifold_edges)"
    if [ "$dz" = "0 yes" ]; then pass "no_degenerate_faces_$s"; else fail "no_degenerate_faces_$s" "$dz"; fi
done <<'T'
sphere 2 yes yes 0
torus 0 yes yes 0
torus_deformed 0 yes yes 0
ring_cyclide 0 yes yes 0
pear 2 yes yes 0
pear_inclined 2 yes yes 0
moebius 0 no no 1
cross_cap 1 no yes 0
cone 1 yes no 1
plane 1 yes no 1
cubic_revolution 1 yes no 1
horn1_part 1 yes no 1
bezier_triangle 1 yes no 1
bezier_quad 1 yes no 1
hexagon_patch 1 yes no 1
pillow 2 yes yes 0
projective_plane 1 no yes 0
hirzebruch 0 no no 1
horn1a_cyclide 1 yes yes 0
revolution_two_points 2 yes yes 0
revolution_touching 1 yes yes 0
T

# ---- whole real toric surfaces: the topology theory gives them ----
# tests/whole/*.toric: the "# expect:" line holds the known values (RP^2,
# the torus of the ruled quadric, the Klein bottle of H, ...); a surface
# through infinity must say so in info and be refused by every writer.
for f in tests/whole/*.toric; do
    n=$(basename "$f" .toric)
    want "whole_$n" || continue
    read -r _ _ _ e _ o _ c _ b _ bd < <(head -1 "$f")
    out=$(info "$f")
    got="$(echo "$out" | val euler) $(echo "$out" | val orientable) $(echo "$out" | val closed) $(echo "$out" | val boundary_components) $(echo "$out" | val bounded | cut -d' ' -f1)"
    if [ "$got" != "$e $o $c $b $bd" ]; then
        fail "whole_$n" "got '$got', want '$e $o $c $b $bd'"
        continue
    fi
    if [ "$bd" = no ]; then
        err=$("$TG" scad "$f" -o "$TMP/whole.scad" 2>&1); rc=$?
        if [ $rc = 1 ] && [ ! -e "$TMP/whole.scad" ] && [[ "$err" == *"meets the plane at infinity"* ]]; then
            pass "whole_$n"
        else
            fail "whole_$n" "scad: rc=$rc '$err'"
        fi
    else
        pass "whole_$n"
    fi
done
# ---- variants of catalogue surfaces: the same topology, the same area ----
for f in tests/variants/*.toric; do
    n=$(basename "$f" .toric)
    want "variant_$n" || continue
    read -r _ _ _ e _ o _ c _ b < <(head -1 "$f")
    ref=$(sed -n 's/^# area_of: //p' "$f")
    out=$(info "$f")
    got="$(echo "$out" | val euler) $(echo "$out" | val orientable) $(echo "$out" | val closed) $(echo "$out" | val boundary_components)"
    a=$(echo "$out" | val area) ra=$(info "$ref" | val area)
    if [ "$got" = "$e $o $c $b" ] && approx "$a" "$ra" 2e-4; then
        pass "variant_$n" "area $a against $ra"
    else
        fail "variant_$n" "got '$got' (want '$e $o $c $b'), area $a against $ra of $ref"
    fi
done

# ---- regressions: user specs once silently wrong ----
# tests/regress/*.toric: "# expect: KEY=VALUE ..." (numbers to 1e-3 against
# closed forms, words exactly; max_duplicates bounds the coincident OBJ
# vertices of the --res 16 mesh) or "# refuse: TEXT" (exit 1 with that
# message, no file)
for f in tests/regress/*.toric; do
    n=$(basename "$f" .toric)
    want "regress_$n" || continue
    line=$(head -1 "$f")
    if [[ "$line" == "# refuse: "* ]]; then
        err=$("$TG" stl "$f" --thickness 0.1 -o "$TMP/regress.stl" 2>&1); rc=$?
        if [ $rc = 1 ] && [ ! -e "$TMP/regress.stl" ] && [[ "$err" == *"${line#\# refuse: }"* ]]; then
            pass "regress_$n"
        else
            fail "regress_$n" "rc=$rc '$err'"
        fi
        continue
    fi
    out=$(info "$f") bad=""
    for kv in ${line#\# expect: }; do
        k=${kv%%=*} v=${kv#*=}
        if [ "$k" = max_duplicates ]; then
            "$TG" mesh "$f" --res 16 -o "$TMP/regress.obj" >/dev/null 2>&1
            got=$(near_dups "$TMP/regress.obj")
            [ "$got" -le "$v" ] || bad="$bad duplicates=$got (want <= $v)"
            continue
        else
            got=$(echo "$out" | val "$k")
        fi
        if [[ "$v" =~ ^[0-9.e+-]+$ && "$v" == *[.e]* ]]; then
            approx "$got" "$v" 1e-3 || bad="$bad $k=$got (want $v)"
        else
            [ "$got" = "$v" ] || bad="$bad $k=$got (want $v)"
        fi
    done
    if [ -z "$bad" ]; then pass "regress_$n"; else fail "regress_$n" "$bad"; fi
done

# ---- scale-free decisions: control points scaled by 10^-12 and 10^12 ----
# the same mesh (face count within 0.5%, the same topology), areas scaled
# by 10^2k and thickness limits by 10^k, to within rounding (release build
# only: the code paths are the catalogue's)
for s in sphere pear moebius cross_cap pillow; do
    for k in -12 12; do
        [ -z "${SAMPLE:-}" ] && want "scale_invariance_${s}_$k" || continue
        sed -E "s/\bE([123])\b/(1e$k*E\1)/g" scenes/$s.toric >"$TMP/scaled.toric"
        a=$(info scenes/$s.toric) b=$(info "$TMP/scaled.toric")
        fa=$(echo "$a" | val faces) fb=$(echo "$b" | val faces)
        ok=1
        [ "$(echo "$a" | val euler) $(echo "$a" | val orientable)" = "$(echo "$b" | val euler) $(echo "$b" | val orientable)" ] || ok=0
        awk -v x="$fa" -v y="$fb" 'BEGIN { d = (x - y) / x; if (d < 0) d = -d; exit !(d <= 0.005) }' || ok=0
        approx "$(echo "$b" | val area)" "$(awk -v x="$(echo "$a" | val area)" -v k=$k 'BEGIN { printf "%.17g", x * 10 ^ (2 * k) }')" 1e-5 || ok=0
        approx "$(echo "$b" | val max_thickness)" "$(awk -v x="$(echo "$a" | val max_thickness)" -v k=$k 'BEGIN { printf "%.17g", x * 10 ^ k }')" 1e-5 || ok=0
        if [ $ok = 1 ]; then
            pass "scale_invariance_${s}_$k" "faces $fa / $fb"
        else
            fail "scale_invariance_${s}_$k" "unscaled: $(echo "$a" | grep -E '^(faces|euler|area|max_thickness):' | tr '\n' ' '); scaled: $(echo "$b" | grep -E '^(faces|euler|area|max_thickness):|rror' | tr '\n' ' ')"
        fi
    done
done
# a value next to a degenerate case: a warning naming the parameters
err=$("$TG" info scenes/ring_cyclide.toric -D d=3.0000000001 2>&1 >/dev/null)
if [[ "$err" == "scenes/ring_cyclide.toric:"*": warning: "*"near a degenerate case (it reads d, c)"* ]]; then
    pass near_degenerate_warning
else
    fail near_degenerate_warning "got '$err'"
fi
warned=$(for f in scenes/*.toric; do "$TG" info "$f" --res 4 2>&1 >/dev/null | grep -l warning >/dev/null && echo "$f"; done)
if [ -z "$warned" ]; then pass catalogue_without_warnings; else fail catalogue_without_warnings "$warned"; fi

# an odd grid must not bridge a zero line of x0 between its nodes
err=$("$TG" mesh tests/bad/weights_change_sign.toric --res 7 -o "$TMP/odd.obj" 2>&1); rc=$?
if [ $rc = 1 ] && [[ "$err" == *"goes through infinity"* ]] && [ ! -e "$TMP/odd.obj" ]; then
    pass infinity_between_nodes_refused
else
    fail infinity_between_nodes_refused "rc=$rc '$err'"
fi

# no duplicate vertices: distinct positions, except where the surface
# really crosses itself (cross-cap double segment, horn sheets meet)
# positions rounded to 1e-9, so "the same point" is not a matter of rounding
for s in plane sphere cone moebius cubic_revolution ring_cyclide horn2_cyclide spindle_cyclide \
         horn1_cyclide horn2_biangle horn1_part torus torus_deformed pear pear_inclined \
         bezier_triangle bezier_quad hexagon_patch; do
    in_sample "$s" && want "no_duplicate_vertex_$s" || continue
    [ -s "$TMP/$s.obj" ] || "$TG" mesh scenes/$s.toric -o "$TMP/$s.obj" >/dev/null 2>&1
    dup=$(near_dups "$TMP/$s.obj" 2>/dev/null)
    if [ -s "$TMP/$s.obj" ] && [ "$dup" = 0 ]; then pass "no_duplicate_vertex_$s"; else fail "no_duplicate_vertex_$s" "$dup duplicates"; fi
done
# the cross-cap keeps its crossing sheets: (t,0) and (t,pi) are different
# vertices at the same place, so there are duplicates in position only
[ -s "$TMP/cross_cap.obj" ] || "$TG" mesh scenes/cross_cap.toric -o "$TMP/cross_cap.obj" >/dev/null 2>&1
dup=$(near_dups "$TMP/cross_cap.obj")
if [ "$dup" -gt 10 ]; then pass cross_cap_sheets_kept_apart; else fail cross_cap_sheets_kept_apart "$dup"; fi

# singular points known from the geometry (docs/math.md): cone apex, cusp, horn
# points, and the cross-cap's two pinch points (0,0,0) and (0,0,1)
while read -r s n; do
    in_sample "$s" && want "singular_points_$s" || continue
    got=$(info scenes/$s.toric | val singular_mesh_vertices)
    if [ "$got" = "$n" ]; then pass "singular_points_$s"; else fail "singular_points_$s" "got $got want $n"; fi
done <<'T'
sphere 0
pear 0
pear_inclined 0
torus 0
moebius 0
cone 1
cubic_revolution 1
horn2_biangle 2
horn1_cyclide 1
cross_cap 2
T

# ---- Vol2 and singular vertices: the table of docs/math.md §2 ----
while read -r s v sv; do
    in_sample "$s" && want "vol2_$s" || continue
    out=$(info scenes/$s.toric)
    got="$(echo "$out" | val vol2)|$(echo "$out" | val singular_vertices)"
    if [ "$got" = "$v|$sv" ]; then pass "vol2_$s"; else fail "vol2_$s" "got '$got' want '$v|$sv'"; fi
done <<'T'
plane 1 none
sphere 2 none
cone 2 (0,1):2
moebius 3 none
cubic_revolution 3 (0,0):3 (2,1):3 (1,2):3
cross_cap 4 none
ring_cyclide 4 (1,0):2 (0,1):2 (-1,0):2 (0,-1):2
horn2_cyclide 4 (1,0):2 (0,1):2 (-1,0):2 (0,-1):2
horn1_cyclide 4 (0,0):4 (1,2):2 (-1,2):2
pear 6 none
T

# ---- area and volume against docs/math.md (reference values) ----
# at the default resolution volumes within 0.2 %
while read -r s key ref tol; do
    in_sample "$s" && want "${key}_${s}_default" || continue
    got=$(info scenes/$s.toric | val "$key")
    if approx "$got" "$ref" "$tol"; then pass "${key}_${s}_default"; else fail "${key}_${s}_default" "got $got, reference $ref"; fi
done <<'T'
sphere volume 4.18879020478639 0.002
torus volume 710.611516878434 0.002
torus_deformed volume 710.611516878434 0.002
ring_cyclide volume 2147.91995803518 0.002
pear volume 3.73350021158590 0.002
pear_inclined volume 3.73350021158590 0.002
sphere area 12.5663706143592 0.002
torus area 473.741011252289 0.002
ring_cyclide area 862.397018503280 0.002
pear area 12.5370491693372 0.002
moebius area 7.73426792071840 0.002
cone area 4.44288293815837 0.002
plane area 3.14159265358979 0.002
cross_cap area 12.4922957696384 0.003
T

# second-order convergence: doubling --res divides the error by ~4
while read -r s key ref; do
    in_sample "$s" && want "second_order_${key}_$s" || continue
    e1=$(info scenes/$s.toric --res 16 | val "$key"); e2=$(info scenes/$s.toric --res 32 | val "$key")
    e3=$(info scenes/$s.toric --res 64 | val "$key")
    ratio=$(awk -v a="$e1" -v b="$e2" -v c="$e3" -v r="$ref" 'BEGIN { x = (a - r) / (b - r); y = (b - r) / (c - r); printf "%.2f %.2f", x, y }')
    if awk -v s="$ratio" 'BEGIN { split(s, q, " "); exit !(q[1] > 3.2 && q[1] < 4.8 && q[2] > 3.4 && q[2] < 4.6) }'; then
        pass "second_order_${key}_$s"
    else
        fail "second_order_${key}_$s" "error ratios $ratio"
    fi
done <<'T'
sphere volume 4.18879020478639
torus volume 710.611516878434
ring_cyclide volume 2147.91995803518
pear volume 3.73350021158590
sphere area 12.5663706143592
moebius area 7.73426792071840
T

# ---- bad specs: own message, right place, non-zero exit, no file ----
for f in tests/bad/*.toric; do
    n=$(basename "$f" .toric)
    want "bad_$n" || continue
    exp=$(head -1 "$f" | sed -n 's/^# expect \([0-9]*\):\([0-9]*\): \(.*\)$/\1 \2 \3/p')
    line=${exp%% *}; rest=${exp#* }; col=${rest%% *}; text=${rest#* }
    rm -f "$TMP/bad.obj"
    err=$("$TG" mesh "$f" -o "$TMP/bad.obj" 2>&1 >/dev/null); rc=$?
    if [ "$line" = 0 ]; then where="$f: "; else where="$f:$line:$col: "; fi
    if [ $rc = 1 ] && [ ! -e "$TMP/bad.obj" ] && ! ls "$TMP"/.bad.obj.* >/dev/null 2>&1 &&
       [[ "$err" == "$where"*"$text"* ]] && [ "$(echo "$err" | wc -l)" = 1 ]; then
        pass "bad_$n"
    else
        fail "bad_$n" "rc=$rc, got '$err', want '$where...$text...'"
    fi
done
# each bad case has its own message
msgs=$(for f in tests/bad/*.toric; do head -1 "$f" | sed 's/^# expect [0-9]*:[0-9]*: //'; done | sort | uniq -d)
if [ -z "$msgs" ]; then pass bad_messages_distinct; else fail bad_messages_distinct "$msgs"; fi

err=$("$TG" info scenes/sphere.toric -D nosuch=1 2>&1); rc=$?
if [ $rc = 1 ] && [[ "$err" == *"no parameter of that name"* ]]; then pass define_unknown_param; else fail define_unknown_param "$err"; fi
err=$("$TG" info scenes/ring_cyclide.toric -D c=1 2>&1); rc=$?
if [ $rc = 1 ] && [[ "$err" == "scenes/ring_cyclide.toric:17:5: 'c' is derived"* ]]; then pass define_refuses_derived; else fail define_refuses_derived "$err"; fi
err=$("$TG" info scenes/ring_cyclide.toric -D d=9 2>&1); rc=$?
if [ $rc = 1 ] && [[ "$err" == *"sqrt of a negative number"* ]]; then pass define_out_of_range; else fail define_out_of_range "$err"; fi
err=$("$TG" info scenes/ring_cyclide.toric -D 'a=5/0' 2>&1); rc=$?
if [ $rc = 1 ] && [[ "$err" == "-D a=5/0:1:2: division by zero"* ]]; then pass define_bad_value; else fail define_bad_value "$err"; fi
# a value that breaks the spec's own formulas: the message names the -D
err=$("$TG" info scenes/ring_cyclide.toric -D d=5 2>&1 >/dev/null); rc=$?
if [ $rc = 1 ] && [[ "$err" == "scenes/ring_cyclide.toric:"*": division by zero (with -D d=5)" ]]; then
    pass define_breaks_formula_named
else
    fail define_breaks_formula_named "$err"
fi
err=$("$TG" frobnicate scenes/sphere.toric 2>&1); rc=$?
if [ $rc = 2 ]; then pass usage_unknown_command; else fail usage_unknown_command "rc=$rc"; fi
err=$("$TG" info /nonexistent.toric 2>&1); rc=$?
if [ $rc = 1 ] && [[ "$err" == "/nonexistent.toric: cannot open"* ]]; then pass missing_file; else fail missing_file "$err"; fi
# --spacing param: the rows and columns of a uniform grid evenly in the
# parameters (vt = k/N exactly, up to rounding); the default (arc length)
# is not even on the pear; refused without --res and on a polygon domain
if want spacing_param; then
    "$TG" mesh scenes/pear.toric --res 8x12 --spacing param -o "$TMP/even.obj" 2>&1 &&
    "$TG" mesh scenes/pear.toric --res 8x12 -o "$TMP/arc.obj" 2>&1
    # largest distance of the vt coordinates from the nearest k/N (2N for
    # the angle: a pole's corners sit halfway between columns)
    off() { awk -v c="$2" -v n="$3" '/^vt / { x = $(c + 1) * n; d = x - int(x + 0.5); if (d < 0) d = -d; if (d > m) m = d }
        END { printf "%.3g", m + 0 }' "$1"; }
    e="$(off "$TMP/even.obj" 1 8) $(off "$TMP/even.obj" 2 24)" a=$(off "$TMP/arc.obj" 1 8)
    r1=$("$TG" info scenes/pear.toric --spacing param 2>&1); rc1=$?
    r2=$("$TG" info scenes/bezier_quad.toric --res 8 --spacing param 2>&1); rc2=$?
    if awk -v e="$e" -v a="$a" 'BEGIN { split(e, q, " "); exit !(q[1] < 1e-9 && q[2] < 1e-9 && a > 0.01) }' &&
       [ $rc1 = 2 ] && [[ $r1 == *"needs --res"* ]] && [ $rc2 = 1 ] && [[ $r2 == *"standard structure"* ]]; then
        pass spacing_param "even $e, arc $a"
    else
        fail spacing_param "even $e, arc $a; '$r1' rc $rc1; '$r2' rc $rc2"
    fi
fi
check help "$TG" --help
check version "$TG" --version

# ---- the library: the README example, one pass per command ----
if [ -z "${SAMPLE:-}" ]; then
    out=$(build/example scenes/torus.toric "$TMP/example.scad" 2>&1)
    if [ "$out" = "torus: euler 0, closed, area $(info scenes/torus.toric | val area | awk '{ printf "%.6f", $1 }')" ] &&
       grep -q '^module toric_torus(' "$TMP/example.scad"; then
        pass readme_example
    else
        fail readme_example "$out"
    fi
    # every command runs each stage at most once (toricgen --stage-counts);
    # scad measures twice (the fine and the coarse level of detail) and
    # meshes the coarse level once, or up to three times when it must fall
    # back to a uniform grid of at most 400 faces (job.c, coarse_build)
    for c in "info|info" "obj|mesh -o $TMP/s.obj" "mesh_stl|mesh -o $TMP/s.stl" \
             "scad|scad -o $TMP/s.scad" "stl|stl -o $TMP/s.stl" \
             "stl_solid|stl --thickness 0.05 -o $TMP/s.stl" "pov|pov -o $TMP/s.inc" \
             "scene|scene -o $TMP/s.pov"; do
        for s in moebius pear; do
            read -r cmd args <<<"${c#*|}"
            name="one_pass_${c%%|*}_$s"
            # shellcheck disable=SC2086
            counts=$("$TG" $cmd scenes/$s.toric $args --stage-counts 2>&1 >/dev/null | grep '^stages:')
            if [ "$cmd" = scad ]; then
                [[ $counts =~ ^stages:\ parse\ 1\ surface\ 1\ mesh\ ([2-4])\ adjacency\ ([2-4])\ topology\ ([2-4])\ shell\ ([2-4])\ thickness\ 2\ solid\ 0$ ]] &&
                    [ "${BASH_REMATCH[1]}" = "${BASH_REMATCH[4]}" ] && [ "${BASH_REMATCH[2]}" = "${BASH_REMATCH[3]}" ] &&
                    [ "${BASH_REMATCH[1]}" = "${BASH_REMATCH[2]}" ]
            else
                [[ $counts == *" mesh 1 "* ]] && ! [[ $counts =~ \ [2-9]|\ [1-9][0-9] ]]
            fi && pass "$name" || fail "$name" "'$counts'"
        done
    done
fi

# ---- determinism: byte-identical output on every run ----
for s in pear moebius hexagon_patch; do
    in_sample "$s" || continue
    "$TG" mesh scenes/$s.toric -o "$TMP/d1.obj" && "$TG" mesh scenes/$s.toric -o "$TMP/d2.obj"
    check "deterministic_$s" cmp "$TMP/d1.obj" "$TMP/d2.obj"
done
# numbers round-trip: 17 significant digits where needed, never a comma
[ -s "$TMP/pear.obj" ] || "$TG" mesh scenes/pear.toric -o "$TMP/pear.obj" 2>/dev/null
if grep -q '^v .*,' "$TMP/pear.obj"; then fail obj_locale "comma in numbers"; else pass obj_locale; fi
LC_ALL=de_DE.UTF-8 "$TG" mesh scenes/pear.toric -o "$TMP/d3.obj" 2>/dev/null
check deterministic_under_other_locale cmp "$TMP/pear.obj" "$TMP/d3.obj"
