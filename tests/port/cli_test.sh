#!/bin/sh
# fixel-panel's command line (make port-test): bad arguments are refused with rc 2 and a
# message (issue 17, P3), profile errors name the file, the firmware writer's output loads
# back through a profile whose firmware name has a comma, the binary needs no
# OpenImageIO (issue 18, 9), and TE sync on the emulator leaves no torn frame.
#   sh tests/port/cli_test.sh FIXEL_PANEL TMPDIR
set -u
P=$1; T=$2
mkdir -p "$T"
pass=0; fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "cli_test: FAIL: $*"; }
# expect RC PATTERN ARGS...: exit status RC and PATTERN in stdout+stderr
expect() {
    want=$1; pat=$2; shift 2
    out=$(timeout 20 "$P" "$@" 2>&1); rc=$?
    if [ "$rc" -ne "$want" ]; then bad "$* -> rc $rc (want $want): $out"; return; fi
    if [ -n "$pat" ] && ! printf '%s' "$out" | grep -q -- "$pat"; then bad "$* -> no '$pat' in: $out"; return; fi
    ok
}
E="--emulate --quiet-frames"
# (each run bounded: a wrong build may loop, "--frames 0" once meant forever)
expect 2 "whole number" $E --frames -3
expect 2 "whole number" $E --frames 0
expect 2 "whole number" $E --rotation x
expect 2 "whole number" $E --rotation 4
expect 2 "MHz" $E --clock abc
expect 2 "MHz" $E --clock 62.5x
expect 2 "MHz" $E --cmd-clock -1
expect 2 "0 or 3" $E --mode 2
expect 2 "8 or 16" $E --bits 12
expect 2 "whole number" $E --bufsiz 4k
expect 2 "cube, tris or bounce" $E --scene nope
expect 2 "needs --emulate" --png "$T/x.png"
expect 2 "unknown or incomplete" $E --frames
printf 'size 240x320\nbogus 1\n' > "$T/bogus.panel"
expect 1 "$T/bogus.panel: line 2: unknown key 'bogus'" $E --panel-file "$T/bogus.panel"
# the firmware writer, and a profile naming the file with its comma
expect 0 "panel-mipi-dbi firmware" --panel ili9341 --write-firmware "$T/ilitek,ili9341.bin"
printf 'base ili9341\nfirmware ilitek,ili9341.bin\n' > "$T/fw.panel"
expect 0 "bus-bound" $E --panel-file "$T/fw.panel" --frames 3 --png "$T/fw.png"
[ -s "$T/fw.png" ] && ok || bad "no $T/fw.png"
expect 1 "cannot write" $E --frames 1 --png "$T/no-such-dir/x.png"
# a full disk, played by a file-size limit (writes fail with EFBIG): exit 1 with the
# reason, and the PNG that was there before is left as it was
cp "$T/fw.png" "$T/keep.png"
out=$( (trap '' XFSZ; ulimit -f 8; timeout 20 "$P" $E --frames 1 --png "$T/keep.png") 2>&1); rc=$?
if [ "$rc" -eq 1 ] && printf '%s' "$out" | grep -q "cannot write.*too large"; then ok; else bad "png on a full disk: rc $rc: $out"; fi
cmp -s "$T/fw.png" "$T/keep.png" && ok || bad "the earlier PNG was replaced by a failed write"
# a name that is a device (here a link to /dev/full): written in place and refused, the
# link left as it was (a rename would replace it, or as root the device node itself)
if [ -c /dev/full ]; then
    rm -f "$T/full.png"; ln -s /dev/full "$T/full.png"
    expect 1 "cannot write" $E --frames 1 --png "$T/full.png"
    [ -L "$T/full.png" ] && ok || bad "--png over a link to /dev/full replaced the link"
fi
[ -e "$T/no-such-dir/x.png.tmp" ] && bad "temporary PNG left" || ok
expect 0 "0 of 20 frame writes torn (TE sync)" $E --panel st7789-240x240 --clock 80 --te emu --frames 20
# band streaming: the glass equals whole-frame rendering; the cube in 8-row bands fits
# 32 KB of band memory
expect 0 "= 21352 B" $E --panel ili9341 --rotation 1 --clock 62.5 --bands 8 --scene cube --frames 5 --png "$T/bands.png"
expect 0 "bus-bound" $E --panel ili9341 --rotation 1 --clock 62.5 --scene cube --frames 5 --png "$T/whole.png"
cmp -s "$T/bands.png" "$T/whole.png" && ok || bad "bands and whole frames give different glass"
expect 2 "goes with --scene cube or tris" $E --bands 8 --scene bounce
# pass files on the panel: every pass of a corpus file, checked on the emulated glass
expect 0 "5 pass(es) on ili9341 320x240 rot 90, glass exact" $E --panel ili9341 --rotation 1 \
    --pass tests/passes/accum_scenes_320.pass --png "$T/pass.png"
expect 0 "glass exact" $E --panel st7789-135x240 --rotation 3 --pass tests/passes/basic.pass
expect 1 "no-such.pass" $E --pass "$T/no-such.pass"
if command -v ldd >/dev/null 2>&1; then
    if ldd "$P" | grep -qi openimageio; then bad "fixel-panel links OpenImageIO"; else ok; fi
fi
echo "cli_test: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
