#!/bin/sh
# Fails if the core library references any symbol but memset/memcpy, or owns writable
# static data (.data/.bss/COMMON): docs/architecture.md 1, "no globals", "only memset/memcpy".
set -u
lib=$1
status=0
# Undefined in some member and defined in none: what the library needs from outside.
defined=$(nm --defined-only "$lib" | awk 'NF >= 3 {print $3}' | sort -u)
undef=$(nm -u "$lib" | awk 'NF >= 2 {print $2}' | sort -u | grep -vxE 'memset|memcpy' |
        grep -vxF "$defined" || true)
if [ -n "$undef" ]; then
    echo "check-core: $lib references symbols beyond memset/memcpy:" $undef
    status=1
fi
writable=$(size -A "$lib" | awk '$1 ~ /^\.(data|bss|tbss|tdata)/ && $2 > 0 {print $1}' | sort -u)
if [ -n "$writable" ]; then
    echo "check-core: $lib has writable static data in:" $writable
    status=1
fi
common=$(nm "$lib" | awk '$2 ~ /^[BbDdCcVv]$/ {print $3}' | sort -u)
if [ -n "$common" ]; then
    echo "check-core: $lib defines writable symbols:" $common
    status=1
fi
[ $status -eq 0 ] && echo "check-core: $lib references only memset/memcpy and has no writable data"
exit $status
