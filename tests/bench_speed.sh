#!/usr/bin/env bash
# tests/bench_speed.sh - the generator's own speed (not pass/fail):
#   formats   the torus at BENCH_SPEED_RES (default "1024 2048x2046": the
#             largest grid under the 4M-node limit) written as OBJ, binary
#             STL (toricgen mesh -o x.stl), OpenSCAD library and POV-Ray
#             include, to files; against the same mesh written as STL to
#             /dev/null (meshing, adjacency and topology alone), which gives
#             the writing time; vertices per second, output MB/s, peak RSS
#             (/usr/bin/time %M) per triangle;
#   linear    time per triangle from about 10k to 4M triangles: uniform
#             grids of the torus and adaptive meshes of the torus and the
#             ring cyclide down to BENCH_SPEED_TOL (default 1e-6), each
#             written as STL to a file;
#   writers   build/bench_write: each writer alone, in one process, to a
#             sink that only counts bytes (no meshing, no kernel writes),
#             against OBJ by snprintf("%.17g") on the same mesh, for the
#             torus at BENCH_SPEED_RES and an adaptive ring cyclide;
#   dtoa      build/bench_dtoa: the number formatter against
#             printf("%.17g") on the same numbers.
# Wall times: the best of two runs (three for small meshes, one for the
# largest adaptive ones).
#   tests/bench_speed.sh [formats|writers|linear|dtoa]...   (default: all four)
set -u
cd "$(dirname "$0")/.."
TG=${TG:-build/toricgen}
RESS=${BENCH_SPEED_RES:-1024 2048x2046}
MIN_TOL=${BENCH_SPEED_TOL:-1e-6}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
# shellcheck source=tests/bench_lib.sh
source tests/bench_lib.sh
ln -s /dev/null "$T/null.stl"
parts=${*:-formats writers linear dtoa}

# stl_triangles FILE: the triangle count of a binary STL
stl_triangles() { echo $((($(wc -c <"$1") - 84) / 50)); }

if [[ " $parts " == *" formats "* ]]; then
    echo "Throughput per format: torus, uniform grid, written to a file"
    printf '%-10s %-6s %9s %8s %8s %8s %8s %11s %11s %11s %9s %7s\n' grid format vertices wall_s user_s \
        sys_s MB "vert/s" "write v/s" "write v/cpu" write_MB/s "B/tri"
    for r in $RESS; do
        n=2
        rows=()
        for f in obj none stl scad pov; do
            case $f in
            obj) cmd=(mesh scenes/torus.toric -o "$T/x.obj") ;;
            none) cmd=(mesh scenes/torus.toric -o "$T/null.stl") ;;
            stl) cmd=(mesh scenes/torus.toric -o "$T/x.stl") ;;
            scad) cmd=(scad scenes/torus.toric -o "$T/x.scad") ;;
            pov) cmd=(pov scenes/torus.toric -o "$T/x.inc") ;;
            esac
            timed "$n" "$TG" "${cmd[@]}" --res "$r" || exit 1
            # the counts from the OBJ's first line
            [ $f = obj ] && read -r nv nf < <(head -1 "$T/x.obj" |
                sed -n 's/^# [^:]*: \([0-9]*\) vertices, \([0-9]*\) faces.*/\1 \2/p')
            [ $f = none ] && base=$T_WALL base_user=$T_USER
            bytes=$(cat "$T"/x.* 2>/dev/null | wc -c)
            rm -f "$T"/x.*
            rows+=("$f $T_WALL $T_USER $T_SYS $bytes $T_RSS")
        done
        for row in "${rows[@]}"; do
            read -r f w u sy bytes rss <<<"$row"
            awk -v g="$r" -v f="$f" -v nv="$nv" -v nf="$nf" -v w="$w" -v u="$u" -v sy="$sy" \
                -v b="$bytes" -v rss="$rss" -v base="$base" -v bu="$base_user" 'BEGIN {
                wr = f != "none" && w > 1.1 * base
                wu = f != "none" && u > 1.1 * bu
                printf "%-10s %-6s %9d %8s %8s %8s %8s %11.0f %11s %11s %9s %7.0f\n", g,
                    f == "none" ? "(none)" : f, nv, w, u, sy, f == "none" ? "-" : sprintf("%.0f", b / 1e6),
                    nv / w, wr ? sprintf("%.0f", nv / (w - base)) : "-",
                    wu ? sprintf("%.0f", nv / (u - bu)) : "-",
                    wr ? sprintf("%.0f", b / 1e6 / (w - base)) : "-", rss * 1024 / nf }'
        done
    done
    echo "(none): the mesh written as STL to /dev/null; write v/s and MB/s are over the wall time beyond it,"
    echo "write v/cpu over the user CPU time beyond it (one core's work, without the kernel's file writes)"
    echo "(-: within 10% of it, below what one run resolves)"
    echo
fi

if [[ " $parts " == *" writers "* ]]; then
    echo "The writers alone (build/bench_write: CPU time, best of 3, to a byte-counting sink)"
    make -s build/bench_write || exit 1
    for r in $RESS; do build/bench_write scenes/torus.toric "$r" 3 || exit 1; echo; done
    build/bench_write scenes/ring_cyclide.toric 1e-5 3 || exit 1
    echo
fi

if [[ " $parts " == *" linear "* ]]; then
    echo "Time against triangle count (toricgen mesh -o x.stl)"
    printf '%-13s %-16s %9s %8s %8s %9s %7s\n' surface mesh triangles wall_s user_s "us/tri" "B/tri"
    # line SURFACE OPTIONS...
    line() {
        local s=$1 runs=$2 nf; shift 2
        timed "$runs" "$TG" mesh "scenes/$s.toric" "$@" -o "$T/x.stl" || return
        nf=$(stl_triangles "$T/x.stl")
        rm -f "$T/x.stl"
        printf '%-13s %-16s %9s %8s %8s %9s %7s\n' "$s" "$*" "$nf" "$T_WALL" "$T_USER" \
            "$(awk -v t="$T_WALL" -v f="$nf" 'BEGIN { printf "%.3f", t * 1e6 / f }')" \
            "$(awk -v k="$T_RSS" -v f="$nf" 'BEGIN { printf "%.0f", k * 1024 / f }')"
    }
    for n in 72 144 288 576 1024 1448; do line torus "$([ $n -le 576 ] && echo 3 || echo 1)" --res "$n"; done
    for s in torus ring_cyclide; do
        for e in 1e-3 3e-4 1e-4 3e-5 1e-5 3e-6 1e-6 3e-7; do
            awk -v e="$e" -v m="$MIN_TOL" 'BEGIN { exit !(e >= m) }' || continue
            line "$s" "$(awk -v e="$e" 'BEGIN { print (e >= 3e-5 ? 3 : 1) }')" --tolerance "$e"
        done
    done
    echo
fi

if [[ " $parts " == *" dtoa "* ]]; then
    echo "Number formatter (build/bench_dtoa)"
    make -s build/bench_dtoa && build/bench_dtoa
fi
