#!/bin/sh
# Overflow audit with clang's -fsanitize=integer (docs/errors.md, tests/fuzz/README.md):
# the unit tests and a fuzz_api / fuzz_equiv round from the committed corpus, built with
# every integer check (signed and unsigned overflow, shifts, division by zero, implicit
# truncations and sign changes), reporting rather than stopping.  Writes the distinct
# findings inside src/ to OUT/integer-audit.txt, one line per source location with the
# check's name and a count, and prints a summary.  Never fails: many unsigned wraps and
# conversions are deliberate (see the audit in tests/fuzz/README.md for which are real).
#   sh tests/fuzz/integer-audit.sh [OUT] [RUNS]
set -u
OUT=${1:-out/fuzz/integer}
RUNS=${2:-20000}
CC=${FUZZ_CC:-clang}
mkdir -p "$OUT"
LOG="$OUT/raw.log"
: > "$LOG"
SAN="-fsanitize=integer -fsanitize-recover=all -fno-omit-frame-pointer"
CFLAGS="-std=c99 -O1 -g -Iinclude -Isrc"
export UBSAN_OPTIONS="halt_on_error=0:print_stacktrace=0:report_error_type=1"

echo "integer-audit: unit tests"
for t in tests/unit/*.c; do
    n=$(basename "$t" .c)
    if $CC $CFLAGS $SAN "$t" src/*.c -lm -o "$OUT/$n" 2>>"$OUT/build.log"; then
        "$OUT/$n" >/dev/null 2>>"$LOG" || true
    else
        echo "integer-audit: $n did not build (see $OUT/build.log)"
    fi
done

for target in api equiv; do
    def=""
    [ "$target" = equiv ] && def="-DFUZZ_EQUIV"
    echo "integer-audit: fuzz_$target, $RUNS runs from tests/fuzz/corpus/$target"
    if $CC $CFLAGS $SAN -fsanitize=fuzzer $def tests/fuzz/fuzz_api.c src/*.c -o "$OUT/fuzz_$target" 2>>"$OUT/build.log"; then
        mkdir -p "$OUT/corpus-$target" "$OUT/seeds-$target"
        tar xzf tests/fuzz/corpus/$target.tar.gz -C "$OUT/seeds-$target"
        "$OUT/fuzz_$target" -seed=1 -runs="$RUNS" -max_len=4096 \
            "$OUT/corpus-$target" "$OUT/seeds-$target" >/dev/null 2>>"$LOG" || true
    fi
done

# distinct locations in src/: "src/file.c:line:col: runtime error: KIND ..."
grep -h "^src/.*runtime error" "$LOG" |
    sed -E 's/^(src\/[^:]+:[0-9]+):[0-9]+: runtime error: (.*)$/\1\t\2/' |
    sed -E 's/(implicit conversion from type .* of value )-?[0-9]+ \(.*\) to type (.*) changed the value to -?[0-9]+ .*/\1N to type \2/;
            s/(signed integer overflow: ).*/\1.../; s/(unsigned integer overflow: ).*/\1.../;
            s/(left shift of ).*/\1.../; s/(negation of ).*/\1.../' |
    sort | uniq -c | sort -k2 > "$OUT/integer-audit.txt"
echo "integer-audit: $(wc -l < "$OUT/integer-audit.txt") distinct reports in src/ -> $OUT/integer-audit.txt"
# (the character before "signed" keeps "unsigned" out of the signed count)
for k in "signed integer overflow" "unsigned integer overflow" "implicit conversion" "shift" "negation" "division"; do
    pat="$k"
    [ "$k" = "signed integer overflow" ] && pat="[^n]$k"
    printf '  %-26s %s\n' "$k" "$(grep -c "$pat" "$OUT/integer-audit.txt")"
done
exit 0
