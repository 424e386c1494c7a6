#!/bin/sh
# Checks for the Debian packages that building, testing and the demo need and installs
# the missing ones (as root), or prints the one command that would (otherwise).
#   sh tools/setup-deps.sh        exit 0 when everything is present
set -u
PACKAGES="make gcc g++ binutils pkg-config python3 libosmesa6-dev libopenimageio-dev openimageio-tools"
# make embedded (docs/embedded.md): bare-metal and board cross compilers, qemu system
# and user emulators, the 16-bit-int AVR compiler, valgrind for host instruction counts.
# No Debian 12 package ships qemu-plugin.h: embedded/plugin declares the API it uses.
PACKAGES="$PACKAGES gcc-arm-none-eabi gcc-riscv64-unknown-elf qemu-system-arm qemu-system-misc
  qemu-user gcc-arm-linux-gnueabihf gcc-aarch64-linux-gnu libc6-dev-armhf-cross
  libc6-dev-arm64-cross gcc-avr avr-libc valgrind"
# the port (docs/port.md): libgpiod v1 for the Linux transport (v2 comes unpacked from
# bookworm-backports, port/fetch-gpiod-v2.sh); make test-vm boots a Debian kernel under
# qemu from a busybox initramfs (the matching kernel headers it installs itself).
PACKAGES="$PACKAGES libgpiod-dev debian-archive-keyring qemu-system-x86 busybox-static cpio"
# make fuzz, fuzz-short, integer-audit (tests/fuzz/README.md): clang, and compiler-rt's
# development package, which holds libFuzzer (-fsanitize=fuzzer) and the ASan, UBSan
# runtimes (libclang-rt-14-dev on Debian 12 through the unversioned libclang-rt-dev);
# llvm brings llvm-symbolizer for readable sanitizer stacks.
PACKAGES="$PACKAGES clang libclang-rt-dev llvm"
# make bench: gnuplot draws out/bench.png from the CSV (tools/harness/bench-plot).
PACKAGES="$PACKAGES gnuplot-nox"
# fixel-lightmap (docs/lightmap.md): libpng for its pages and PNG textures, libjpeg for
# JPEG textures (OpenImageIO's start-up is too slow for it); make lightmap-test loads its
# OBJ output with assimp (assimp-utils).
PACKAGES="$PACKAGES libpng-dev libjpeg62-turbo-dev assimp-utils"
# make packaging-test (docs/packaging.md): cmake and meson (with ninja) for the consumer
# builds, debhelper and lintian for dpkg-buildpackage and its check, the armhf cross
# toolchain for the cross-built package, picolibc for the Cortex-M4 consumer; libpng-dev
# and libjpeg62-turbo-dev are build dependencies of the fixel-tools package (fixel-lightmap
# writes PNG and reads PNG and JPEG through them).
PACKAGES="$PACKAGES cmake meson ninja-build debhelper lintian crossbuild-essential-armhf
  picolibc-arm-none-eabi libpng-dev libjpeg62-turbo-dev"
PACKAGES=$(echo $PACKAGES)

if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "setup-deps: not a Debian system (no dpkg-query); install the equivalents of: $PACKAGES" >&2
    exit 1
fi

missing=""
for p in $PACKAGES; do
    status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
    [ "$status" = "installed" ] || missing="$missing $p"
done
missing=${missing# }

if [ -z "$missing" ]; then
    echo "setup-deps: all present ($PACKAGES)"
    exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
    echo "setup-deps: installing $missing"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q && apt-get install -y -q --no-install-recommends $missing
    exit $?
fi

echo "setup-deps: missing packages: $missing" >&2
echo "sudo apt-get install $missing"
exit 1
