# tests/output.sh - output files are written safely (sourced by
# tests/run.sh): the temporary is unpredictable and never follows a link,
# links are written through, devices and FIFOs are written in place, write
# errors are reported and leave the old file, -o cannot name the spec, a
# signal removes the temporary, permissions are kept.  Everything happens
# in $TMP/out; device nodes are made there with mknod, and only as root.
O=$TMP/out
SPEC=scenes/sphere.toric
rm -rf "$O"
mkdir -p "$O"
# gen ARGS...: the small sphere library, to -o ARGS
gen() { "$TG" scad "$SPEC" --res 16 "$@"; }
sum() { cksum <"$1"; }
# temps DIR: the temporaries (".NAME.XXXXXX", old "NAME.tmp.PID") left in DIR
temps() { find "$1" \( -name '.*.??????' -o -name '*.tmp.*' \) ! -type l 2>/dev/null; }
# same_as_ref FILE: FILE holds exactly what gen writes to standard output
same_as_ref() { cmp -s "$1" "$O/ref.scad"; }
# fails TEXT CMD...: whether CMD exits 1 saying TEXT (on stderr); if not,
# WHY says what happened
fails() {
    local text=$1 err rc; shift
    err=$("$@" 2>&1 >/dev/null); rc=$?
    [ $rc = 1 ] && [[ $err == *"$text"* ]] && return 0
    WHY="rc=$rc, got '$err', want '...$text...'"
    return 1
}
gen -o - >"$O/ref.scad"
echo "victim: must never change" >"$O/victim.txt"
VICTIM=$(sum "$O/victim.txt")

# ---- links planted at the names a temporary could have ----
t_planted() {
    local d=$O/planted
    mkdir -p "$d"
    for n in out.scad.tmp .out.scad.tmp .out.scad.XXXXXX out.scad.XXXXXX .out.scad; do
        ln -s ../victim.txt "$d/$n"
    done
    # the old scheme's name: PATH.tmp.PID, with the PID toricgen gets by exec
    bash -c 'ln -s ../victim.txt "$1/out.scad.tmp.$$"; exec "$2" scad "$3" --res 16 -o "$1/out.scad"' \
        _ "$d" "$TG" "$SPEC" || { fail output_planted_links_untouched "generator failed"; return; }
    local links
    links=$(find "$d" -type l | wc -l)
    if [ "$(sum "$O/victim.txt")" = "$VICTIM" ] && [ "$links" = 6 ] && same_as_ref "$d/out.scad" &&
        [ ! -L "$d/out.scad" ]; then
        pass output_planted_links_untouched
    else
        fail output_planted_links_untouched "victim changed, links $links/6, or wrong output"
    fi
}
want output_planted_links_untouched && t_planted

# ---- -o through a symbolic link: the target changes, the link stays ----
t_symlink() {
    local d=$O/link
    mkdir -p "$d/real" "$d/links"
    echo old >"$d/real/lib.scad"
    ln -s ../real/lib.scad "$d/links/lib.scad"         # relative, other directory
    ln -s "$d/links/lib.scad" "$d/chain.scad"           # absolute, a chain of two
    gen -o "$d/links/lib.scad" 2>&1 || { fail output_symlink_written_through "generator failed"; return; }
    if [ -L "$d/links/lib.scad" ] && same_as_ref "$d/real/lib.scad" && [ -z "$(temps "$d")" ]; then
        pass output_symlink_written_through
    else
        fail output_symlink_written_through "link replaced or target not written"
    fi
    echo old >"$d/real/lib.scad"
    gen -o "$d/chain.scad" 2>&1
    if [ -L "$d/chain.scad" ] && [ -L "$d/links/lib.scad" ] && same_as_ref "$d/real/lib.scad"; then
        pass output_symlink_chain_written_through
    else
        fail output_symlink_chain_written_through "a link replaced or target not written"
    fi
    # a dangling link: its target is created, as a shell's '>' would
    ln -s ../real/new.scad "$d/links/new.scad"
    gen -o "$d/links/new.scad" 2>&1
    if [ -L "$d/links/new.scad" ] && same_as_ref "$d/real/new.scad"; then
        pass output_dangling_symlink_creates_target
    else
        fail output_dangling_symlink_creates_target "target not created or link replaced"
    fi
    ln -s ../nodir/new.scad "$d/links/bad.scad"
    WHY="the link was replaced or its directory made"
    if fails "cannot write $d/links/bad.scad: No such file or directory" gen -o "$d/links/bad.scad" &&
        [ -L "$d/links/bad.scad" ] && [ ! -e "$d/nodir" ]; then
        pass output_dangling_symlink_missing_dir
    else
        fail output_dangling_symlink_missing_dir "$WHY"
    fi
}
{ want output_symlink_written_through || want output_symlink_chain_written_through ||
  want output_dangling_symlink_creates_target || want output_dangling_symlink_missing_dir; } && t_symlink

# ---- a FIFO is streamed into, and stays a FIFO ----
t_fifo() {
    local d=$O/fifo
    mkdir -p "$d"
    mkfifo "$d/lib.scad"
    timeout 10 cat "$d/lib.scad" >"$d/got.scad" &
    local reader=$! rc
    timeout 10 "$TG" scad "$SPEC" --res 16 -o "$d/lib.scad"; rc=$?
    wait $reader
    if [ $rc = 0 ] && [ -p "$d/lib.scad" ] && same_as_ref "$d/got.scad" && [ -z "$(temps "$d")" ]; then
        pass output_fifo_streamed
    else
        fail output_fifo_streamed "rc=$rc, or the FIFO was replaced, or the bytes differ"
    fi
}
want output_fifo_streamed && t_fifo

# ---- a link to a pipe (as /dev/stdout is: /proc/self/fd/1 -> "pipe:[...]") ----
if want output_link_to_pipe_streamed; then
    ln -s /proc/self/fd/1 "$O/stdout"
    if gen -o "$O/stdout" | cat >"$O/piped.scad" && same_as_ref "$O/piped.scad" && [ -L "$O/stdout" ]; then
        pass output_link_to_pipe_streamed
    else
        fail output_link_to_pipe_streamed "the bytes differ or the link was replaced"
    fi
fi

# ---- device nodes (made here with mknod, as root only) ----
# can_mknod: whether this run can make and use device nodes in $O
can_mknod() {
    [ "$(id -u)" = 0 ] || { NOTE="(skipped: not root)"; return 1; }
    if ! mknod "$O/dev/probe" c 1 3 2>/dev/null || ! : >"$O/dev/probe" 2>/dev/null; then
        NOTE="(skipped: no device nodes here: mknod or nodev)"
        return 1
    fi
}
t_devices() {
    mkdir -p "$O/dev"
    if ! can_mknod; then
        pass output_null_device_stays_device "$NOTE"
        pass output_full_device_fails "$NOTE"
        return
    fi
    mknod "$O/dev/null" c 1 3
    mknod "$O/dev/full" c 1 7
    if gen -o "$O/dev/null" && [ -c "$O/dev/null" ] && [ -z "$(temps "$O/dev")" ]; then
        pass output_null_device_stays_device
    else
        fail output_null_device_stays_device "failed, or the device was replaced"
    fi
    WHY="the device was replaced or a temporary left"
    if fails "cannot write $O/dev/full: No space left on device" gen -o "$O/dev/full" &&
        [ -c "$O/dev/full" ] && [ -z "$(temps "$O/dev")" ]; then
        pass output_full_device_fails
    else
        fail output_full_device_fails "$WHY"
    fi
}
{ want output_null_device_stays_device || want output_full_device_fails; } && t_devices

# ---- a write error on a regular file: message, old file kept, no temporary ----
t_write_error() {
    local d=$O/err
    mkdir -p "$d"
    echo old >"$d/big.obj"
    local before
    before=$(sum "$d/big.obj")
    # a 100 KiB file size limit: write() fails with EFBIG (SIGXFSZ ignored)
    WHY="the old file changed or a temporary was left"
    if fails "cannot write $d/big.obj: File too large" \
        bash -c 'trap "" XFSZ; ulimit -f 100; exec "$@"' _ "$TG" mesh scenes/torus.toric --res 64 -o "$d/big.obj" &&
        [ "$(sum "$d/big.obj")" = "$before" ] && [ -z "$(temps "$d")" ]; then
        pass output_write_error_keeps_old
    else
        fail output_write_error_keeps_old "$WHY"
    fi
}
want output_write_error_keeps_old && t_write_error

# ---- -o naming the spec itself is refused, the spec unchanged ----
t_spec_itself() {
    local d=$O/spec s
    mkdir -p "$d/x"
    cp "$SPEC" "$d/s.toric"
    ln -s s.toric "$d/link.toric"
    ln "$d/s.toric" "$d/hard.toric"
    s=$(sum "$d/s.toric")
    WHY=""
    local ok=1 o
    for o in "$d/s.toric" "$d/link.toric" "$d/x/../s.toric" "$d/./s.toric" "$d/hard.toric"; do
        fails "toricgen: -o $o is the spec itself: choose another output file" \
            "$TG" scad "$d/s.toric" -o "$o" || { ok=0; break; }
    done
    # and the other way round: the spec named through the link
    [ $ok = 1 ] && { fails "is the spec itself" "$TG" scad "$d/link.toric" -o "$d/s.toric" || ok=0; }
    WHY=${WHY:-the spec or its link changed}
    if [ $ok = 1 ] && [ "$(sum "$d/s.toric")" = "$s" ] && [ -L "$d/link.toric" ] && [ -z "$(temps "$d")" ]; then
        pass output_spec_itself_refused
    else
        fail output_spec_itself_refused "$WHY"
    fi
}
want output_spec_itself_refused && t_spec_itself

# ---- a signal while writing removes the temporary ----
# t_signal NAME SIG CODE OLD [LINK]: kills a long write with SIG once its
# temporary exists; wants exit CODE, no temporary, and the old file (OLD
# nonempty) or no file.  With LINK, -o is a link in another directory and
# the temporary must appear next to the link's target.
t_signal() {
    local name=$1 sig=$2 code=$3 old=$4 link=${5:-} d=$O/sig_$1
    mkdir -p "$d/real" "$d/links"
    local out=$d/real/big.obj arg=$d/real/big.obj
    if [ -n "$link" ]; then ln -s ../real/big.obj "$d/links/big.obj"; arg=$d/links/big.obj; fi
    [ -n "$old" ] && echo old >"$out"
    # with the signals' default actions: a suite started under nohup hands
    # its children SIGHUP ignored (the generator then rightly finishes)
    env --default-signal="$sig" "$TG" mesh scenes/torus.toric --res 512 -o "$arg" 2>/dev/null &
    local pid=$! i seen=0 rc
    for ((i = 0; i < 3000; i++)); do
        if compgen -G "$d/real/.big.obj.??????" >/dev/null; then seen=1; break; fi
        kill -0 $pid 2>/dev/null || break
        sleep 0.01
    done
    # at once: the whole 60 MB file is written in a fraction of a second
    kill -"$sig" $pid 2>/dev/null
    wait $pid; rc=$?
    local left
    left=$(temps "$d")
    if [ $seen = 0 ]; then
        fail "$name" "no temporary .big.obj.XXXXXX appeared next to the target (rc=$rc)"
    elif [ $rc != "$code" ] || [ -n "$left" ]; then
        fail "$name" "rc=$rc (want $code), left: $left"
    elif [ -n "$old" ] && [ "$(cat "$out")" != old ]; then
        fail "$name" "the old file changed"
    elif [ -z "$old" ] && [ -e "$out" ]; then
        fail "$name" "a partial $out exists"
    elif [ -n "$link" ] && [ ! -L "$d/links/big.obj" ]; then
        fail "$name" "the link was replaced"
    else
        pass "$name"
    fi
}
want output_sigterm_removes_temp && t_signal output_sigterm_removes_temp TERM 143 ""
want output_sigterm_keeps_old_file && t_signal output_sigterm_keeps_old_file TERM 143 old
want output_sighup_through_link && t_signal output_sighup_through_link HUP 129 "" link

# ---- permissions: a replaced file keeps its mode, a new one 0666 & ~umask ----
t_modes() {
    local d=$O/mode
    mkdir -p "$d"
    echo old >"$d/kept.scad"
    chmod 640 "$d/kept.scad"
    gen -o "$d/kept.scad"
    local m
    m=$(stat -c %a "$d/kept.scad")
    if [ "$m" = 640 ] && same_as_ref "$d/kept.scad"; then
        pass output_replaced_file_keeps_mode
    else
        fail output_replaced_file_keeps_mode "mode $m, want 640 (or not replaced)"
    fi
    local got="" u
    for u in 022 027 002 077; do
        (umask $u && gen -o "$d/new$u.scad")
        got="$got $(stat -c %a "$d/new$u.scad")"
    done
    if [ "$got" = " 644 640 664 600" ]; then
        pass output_new_file_mode_umask
    else
        fail output_new_file_mode_umask "modes$got for umasks 022 027 002 077"
    fi
}
{ want output_replaced_file_keeps_mode || want output_new_file_mode_umask; } && t_modes

# ---- paths that cannot be written ----
t_bad_paths() {
    WHY="the directory was made"
    if fails "cannot write $O/nodir/x.scad: No such file or directory" gen -o "$O/nodir/x.scad" &&
        [ ! -e "$O/nodir" ]; then
        pass output_missing_directory_fails
    else
        fail output_missing_directory_fails "$WHY"
    fi
    mkdir -p "$O/adir"
    WHY="the directory changed"
    if fails "$O/adir is a directory" gen -o "$O/adir" && [ -d "$O/adir" ] && [ -z "$(ls -A "$O/adir")" ]; then
        pass output_directory_fails
    else
        fail output_directory_fails "$WHY"
    fi
}
{ want output_missing_directory_fails || want output_directory_fails; } && t_bad_paths

# ---- -o - is standard output ----
if want output_dash_is_stdout; then
    if gen -o - >"$O/stdout.scad" && same_as_ref "$O/stdout.scad" && [ ! -e ./- ]; then
        pass output_dash_is_stdout
    else
        fail output_dash_is_stdout "standard output differs, or a file '-' was written"
    fi
fi

# ---- after all of it ----
if want output_victim_unchanged; then
    if [ "$(sum "$O/victim.txt")" = "$VICTIM" ]; then pass output_victim_unchanged; else fail output_victim_unchanged "victim.txt changed"; fi
fi
if want output_no_temp_leftovers; then
    left=$(temps "$TMP")
    if [ -z "$left" ]; then pass output_no_temp_leftovers; else fail output_no_temp_leftovers "$left"; fi
fi
