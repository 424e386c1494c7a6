#!/bin/sh
# avrbuild.sh CC ARCH OUTDIR SRC...  The 16-bit-int target (AVR: int is 16 bits): every
# core file compiled with the core's warning set; reports what compiles, the warnings
# (-Wconversion finds int-width assumptions) and the flash size.  Exits 1 when a file
# fails to compile or warns: the core must stay clean on 16-bit int.
cc=$1 arch=$2 out=$3
shift 3
mkdir -p "$out"
if ! command -v "$cc" >/dev/null 2>&1; then
    echo "avr: $cc not installed (Debian package gcc-avr + avr-libc): not built"
    exit 0
fi
ok=0 bad=0 warn=0 objs=""
details=""
for src in "$@"; do
    o=$out/$(basename "$src" .c).o
    log=$out/$(basename "$src" .c).log
    if $cc -std=c99 -Os $arch -Wall -Wextra -Wpedantic -Wconversion -Wshadow -ffreestanding \
           -ffunction-sections -fdata-sections -Iinclude -c "$src" -o "$o" > "$log" 2>&1; then
        ok=$((ok + 1))
        objs="$objs $o"
    else
        bad=$((bad + 1))
        details="$details
  $(basename "$src"): $(grep -m1 'error' "$log")"
    fi
    n=$(grep -c 'warning:' "$log")
    warn=$((warn + n))
    [ "$n" -gt 0 ] && details="$details
  $(basename "$src"): $n warnings, first: $(grep -m1 'warning:' "$log" | sed 's/^[^ ]* //')"
done
size=0
[ -n "$objs" ] && size=$(avr-size $objs | awk 'NR > 1 {s += $1 + $2} END {print s}')
echo "avr ($cc $arch, 16-bit int): $ok files compile, $bad fail, $warn warnings; $size bytes of flash for the files that compile"
echo "$details" | sed '/^$/d'
[ "$bad" -eq 0 ] && [ "$warn" -eq 0 ]
