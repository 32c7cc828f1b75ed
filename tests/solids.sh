# tests/solids.sh - what the OpenSCAD groups (tests/scad.sh for OpenSCAD
# 2021.01, tests/scad2025.sh for 2025 with Manifold) expect of a printable
# solid, sourced by both: its reference volume from closed forms or from
# Steiner's formula with tests/scadcheck.c's quadrature ($TMP/NAME.quad),
# and the small helpers that read the numbers.

# key NAME FILE: the value of "NAME: value" in FILE
key() { awk -v k="$1:" '$1 == k { print $2; exit }' "$2"; }
# rel_ok GOT WANT TOL: |got/want - 1| <= tol
rel_ok() { awk -v g="$1" -v w="$2" -v t="$3" 'BEGIN { e = g / w - 1; if (e < 0) e = -e; exit !(w != 0 && e <= t) }'; }
calc() { awk "BEGIN { printf \"%.12g\", $1 }"; }

# expected volume at scale S and thickness H of surface n, kind k
reference_volume() {
    local n=$1 k=$2 S=$3 H=$4 q="$TMP/$1.quad" h
    h=$(calc "$H / $S")
    case "$n:$k" in
    sphere:hollow)  # R = 1 (docs/math.md §3.2); H = 0 is the solid ball
        if [ "$H" = 0 ]; then calc "4 * atan2(0, -1) / 3 * $S^3"
        else calc "4 * atan2(0, -1) / 3 * ($S^3 - ($S - $H)^3)"; fi ;;
    torus:hollow)  # R = 4, r = 3 (docs/math.md §3.8); inward: tube radius r - h
        if [ "$H" = 0 ]; then calc "2 * atan2(0, -1)^2 * 4 * 9 * $S^3"
        else calc "2 * atan2(0, -1)^2 * 4 * (9 - (3 - $h)^2) * $S^3"; fi ;;
    *:hollow)
        if [ "$H" = 0 ]; then calc "$(key volume "$q") * $S^3"
        else calc "($(key area "$q") * $h - $h^2 * $(key int_H "$q") + $h^3 / 3 * $(key int_K "$q")) * $S^3"; fi ;;
    *) calc "($(key area "$q") * $h + $h^3 / 12 * $(key int_K "$q")) * $S^3" ;;
    esac
}

# stl_volume STL: its signed volume summed in double precision (admesh's
# own sums in float, which loses 1e-3 of a thin hollow shell: two walls of
# volume V and -V + v give v with an error of some 1e-7 V per facet); the
# facets are read from an ASCII copy that admesh writes with 9 digits
stl_volume() {
    admesh -a "$1.txt" "$1" >/dev/null 2>&1 || return 1
    awk 'BEGIN { n = 0 }    # a subscript: unset, it would be "" rather than 0
         $1 == "vertex" { x[n] = $2; y[n] = $3; z[n] = $4; n++ }
         n == 3 { a = x[0] * (y[1] * z[2] - z[1] * y[2]) - y[0] * (x[1] * z[2] - z[1] * x[2])
                  v += a + z[0] * (x[1] * y[2] - y[1] * x[2]); n = 0 }
         END { printf "%.10g\n", v / 6 }' "$1.txt"
    rm -f "$1.txt"
}

# admesh_val LABEL FILE: the number after "LABEL :" in admesh output
admesh_val() { sed -n "s/^$1 *: *\([-0-9.]*\).*/\1/p" "$2" | head -1 | awk '{print $1}'; }
# admesh_ok NAME STL PARTS: admesh finds a clean closed solid of PARTS parts
# and positive volume (-d only counts the parts: nothing may be reversed)
admesh_ok() {
    admesh -e -d "$2" >"$2.admesh" 2>&1
    local back disc rev parts vol deg
    back=$(admesh_val "Backwards edges" "$2.admesh")
    disc=$(sed -n 's/^Total disconnected facets *: *\([0-9]*\).*/\1/p' "$2.admesh")
    rev=$(admesh_val "Facets reversed" "$2.admesh")
    deg=$(admesh_val "Degenerate facets" "$2.admesh")
    parts=$(admesh_val "Number of parts" "$2.admesh")
    vol=$(sed -n 's/.*Volume *: *\([-0-9.e+]*\).*/\1/p' "$2.admesh")
    if [ "$back" = 0 ] && [ "$disc" = 0 ] && [ "$rev" = 0 ] && [ "$deg" = 0 ] &&
        [ "$parts" = "$3" ] && awk -v v="$vol" 'BEGIN { exit !(v > 0) }'; then
        echo "$vol"
        return 0
    fi
    # to stderr: callers take stdout (the volume) by command substitution
    fail "$1" "admesh: backwards $back, disconnected $disc, reversed $rev, degenerate $deg, parts $parts (want $3), volume $vol" >&2
    return 1
}

# manifold_checks PREFIX STRIP FILE.stl...: each FILE (build/solidcheck's
# report beside it as FILE.check) through manifold-3d: status NoError, as
# many parts as shells, genus 1 - euler/2, the volume within 0.5 %; test
# PREFIX-ID, ID the file's name less .stl and a leading STRIP
manifold_checks() {
    local prefix=$1 strip=$2 f id c line st parts genus vol want_g
    shift 2
    TG_NPM=$NPM node tests/manifold_check.mjs "$@" >"$TMP/$prefix.out" 2>&1
    for f in "$@"; do
        id=$(basename "$f" .stl) c=${f%.stl}.check
        id=${id#"$strip"}
        line=$(grep -F "$f " "$TMP/$prefix.out" | head -1)
        st=$(tr ' ' '\n' <<<"$line" | sed -n 's/^status=//p')
        parts=$(tr ' ' '\n' <<<"$line" | sed -n 's/^parts=//p')
        genus=$(tr ' ' '\n' <<<"$line" | sed -n 's/^genus=//p')
        vol=$(tr ' ' '\n' <<<"$line" | sed -n 's/^volume=//p')
        want_g=$(calc "1 - $(key euler "$c") / 2")
        if [ "$st" = NoError ] && [ "$parts" = "$(key shells "$c")" ] && [ "$genus" = "$want_g" ] &&
            rel_ok "$vol" "$(key volume "$c")" 0.005; then
            pass "$prefix-$id" "parts $parts, genus $genus, volume $vol"
        else
            fail "$prefix-$id" "${line:-no line} (want parts $(key shells "$c"), genus $want_g, volume $(key volume "$c"))"
        fi
    done
}

# cgal_cut TEST STL OUT: OpenSCAD 2021.01 (CGAL) cuts the solid STL with a
# cube (x, y > 0 away), without a warning or error, into a solid admesh
# finds clean (no backwards edge, no disconnected facet); OUT.scad, OUT.stl,
# OUT.log and OUT.admesh are its files
cgal_cut() {
    local t=$1 stl=$2 c=$3 back disc
    printf 'difference() { import("%s"); translate([0, 0, -1000]) cube(2000); }\n' "$stl" >"$c.scad"
    if ! timeout 900 openscad -o "$c.stl" "$c.scad" >"$c.log" 2>&1 || grep -qE 'WARNING|ERROR' "$c.log"; then
        fail "$t" "$(grep -m2 -E 'WARNING|ERROR' "$c.log" || tail -2 "$c.log")"
        return
    fi
    admesh -e "$c.stl" >"$c.admesh" 2>&1
    back=$(admesh_val "Backwards edges" "$c.admesh")
    disc=$(sed -n 's/^Total disconnected facets *: *\([0-9]*\).*/\1/p' "$c.admesh")
    if [ "$back" = 0 ] && [ "$disc" = 0 ]; then
        pass "$t" "$(sed -n 's/.*Volume *: *\([-0-9.e+]*\).*/volume \1/p' "$c.admesh")"
    else
        fail "$t" "admesh: backwards $back, disconnected $disc"
    fi
}
