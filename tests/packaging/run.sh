#!/bin/sh
# make packaging-test (docs/packaging.md): fixel taken by a small consumer project
# (tests/packaging/consumer) each way a project takes it, every build from scratch in
# WORK, every run printing the line the Makefile's library prints:
#   cmake-subdirectory  add_subdirectory; its sources, flags and objects equal the Makefile's
#   cmake-fetchcontent  FetchContent from the source archive
#   cmake-package       cmake --install, then find_package(fixel CONFIG) and pkg-config
#   cmake-options       the FX_CFG_* cache variables reach the compiler, bad values refused
#   cortex-m4           cmake/arm-none-eabi.cmake with picolibc, run on mps2-an386 under
#                       qemu; objects equal make embedded's m4f core
#   meson-subproject    dependency('fixel') falling back to subprojects/fixel
#   meson-install       meson install (objects equal the Makefile's), then pkg-config
#   debian              dpkg-buildpackage -b: contents, lintian, objects, the consumer
#                       through pkg-config and CMake, the four tools run
#   debian-armhf        dpkg-buildpackage -aarmhf -Ppkg.fixel.notools: the consumer
#                       cross-built against the package, run under qemu-arm
# A failing step prints its name and log and exits non-zero.
#
#   run.sh WORK LIB CORE_OBJ_DIR M4F_OBJ_DIR "CORE_SRC" "CORE_CFLAGS" "M4F_PROFILE"
# M4F_PROFILE: the flags make embedded's size profile adds to the m4f core
# (EMB_PROFILE_size), given to CMake as its options.
set -eu
work=$1 make_lib=$2 make_core=$3 m4f_core=$4 core_src=$5 core_cflags=$6 m4f_profile=$7
src=$(pwd)
here=$src/tests/packaging
consumer=$here/consumer
# Parent make's settings (jobserver, OUT=...) must not reach debian/rules' own make.
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES || true
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
jobs=2
QEMU_TIMEOUT=60

step_start=0
step() {   # name: starts a step, its log in $work/<name>.log
    name=$1 log=$work/$1.log step_start=$(date +%s)
    : > "$log"
}
fail() {
    echo "packaging-test: $name: $*"
    echo "packaging-test: $name: log $log (last lines):"
    tail -20 "$log"
    exit 1
}
done_step() {   # message
    echo "packaging-test: $name: $* ($(($(date +%s) - step_start)) s)"
}
run_log() {   # command...: appended to the step's log, fails the step on error
    "$@" >> "$log" 2>&1 || fail "failed: $*"
}
expect_line() {   # what, output file: the consumer's line must be the reference's
    got=$(cat "$2")
    [ "$got" = "$reference" ] || fail "$1 printed '$got', the Makefile's library '$reference'"
}
compare="python3 $here/compare_builds.py"

# ---- the reference: the consumer on the Makefile's library ----
step reference
run_log cc -std=c99 -Wall -Wextra -Werror -Iinclude "$consumer/main.c" "$make_lib" -o "$work/consumer-make"
"$work/consumer-make" > "$work/reference.txt" 2>> "$log" || fail "the consumer failed on the Makefile's library"
reference=$(cat "$work/reference.txt")
done_step "$reference"

# ---- the source archive a release ships for the library builds ----
archive=$work/fixel-src.tar.gz
tar -czf "$archive" --transform 's|^|fixel/|' CMakeLists.txt cmake meson.build meson_options.txt \
    include src embedded/fixel.pc.in

# ---- CMake ----
step cmake-subdirectory
b=$work/cmake-subdirectory
run_log cmake -S "$consumer" -B "$b" -G Ninja -DFIXEL_FROM=subdirectory -DFIXEL_SOURCE_DIR="$src" \
    -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
run_log cmake --build "$b" -j $jobs
"$b/consumer" > "$b/run.txt" 2>> "$log" || fail "the consumer failed"
expect_line "the consumer" "$b/run.txt"
run_log $compare --commands "$b/compile_commands.json" --sources "$core_src" --flags "$core_cflags" \
    --objects "$b/fixel/CMakeFiles/fixel.dir/src" --object-suffix .c.o --reference "$make_core"
done_step "sources, flags and objects equal the Makefile's; $(cat "$b/run.txt")"

step cmake-fetchcontent
b=$work/cmake-fetchcontent
run_log cmake -S "$consumer" -B "$b" -G Ninja -DFIXEL_FROM=fetchcontent -DFIXEL_URL="file://$archive"
run_log cmake --build "$b" -j $jobs
"$b/consumer" > "$b/run.txt" 2>> "$log" || fail "the consumer failed"
expect_line "the consumer" "$b/run.txt"
done_step "FetchContent_MakeAvailable(fixel) from the source archive; same line"

step cmake-package
b=$work/cmake-package prefix=$work/cmake-prefix
mkdir -p "$b"
run_log tar -xzf "$archive" -C "$b"
run_log cmake -S "$b/fixel" -B "$b/build" -G Ninja -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib
run_log cmake --build "$b/build" -j $jobs
run_log cmake --install "$b/build"
for f in lib/libfixel.a include/fixel.h include/fixel_work.h lib/pkgconfig/fixel.pc \
         lib/cmake/fixel/fixelConfig.cmake lib/cmake/fixel/fixelConfigVersion.cmake lib/cmake/fixel/fixelTargets.cmake; do
    [ -f "$prefix/$f" ] || fail "cmake --install did not install $f"
done
run_log cmake -S "$consumer" -B "$b/consumer" -G Ninja -DFIXEL_FROM=package -DCMAKE_PREFIX_PATH="$prefix"
run_log cmake --build "$b/consumer" -j $jobs
"$b/consumer/consumer" > "$b/run.txt" 2>> "$log" || fail "the consumer failed"
expect_line "the find_package consumer" "$b/run.txt"
flags=$(PKG_CONFIG_PATH= PKG_CONFIG_LIBDIR="$prefix/lib/pkgconfig" pkg-config --cflags --libs fixel) \
    || fail "pkg-config finds no fixel in $prefix"
run_log cc -std=c99 -Wall -Wextra -Werror "$consumer/main.c" $flags -o "$b/consumer-pc"
"$b/consumer-pc" > "$b/run-pc.txt" 2>> "$log" || fail "the pkg-config consumer failed"
expect_line "the pkg-config consumer" "$b/run-pc.txt"
done_step "cmake --install; find_package(fixel CONFIG) and pkg-config ($flags) consumers: same line"

step cmake-options
b=$work/cmake-options
run_log $compare --option-names include/fixel.h CMakeLists.txt meson_options.txt
run_log cmake -S "$src" -B "$b/off" -G Ninja -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DFX_CFG_FOG=OFF \
    -DFX_CFG_FAST_SPANS=0 -DFIXEL_OPTIMIZATION=-Os
run_log $compare --commands "$b/off/compile_commands.json" --expect-flags "-DFX_CFG_FOG=0 -DFX_CFG_FAST_SPANS=0 -Os"
if cmake -S "$src" -B "$b/bad" -G Ninja -DFX_CFG_FAST_SPANS=3 >> "$log" 2>&1; then
    fail "FX_CFG_FAST_SPANS=3 was accepted"
fi
grep -q "FX_CFG_FAST_SPANS is '3'" "$log" || fail "FX_CFG_FAST_SPANS=3 refused without its message"
done_step "the options of include/fixel.h are CMake's and meson's; OFF and 0 reach the compiler; FX_CFG_FAST_SPANS=3 refused"

step cortex-m4
b=$work/cortex-m4
# the size profile's flags as the cache variables that give them
profile_options=""
for f in $m4f_profile; do
    case $f in
        -O*) profile_options="$profile_options -DFIXEL_OPTIMIZATION=$f" ;;
        -DFX_CFG_FAST_SPANS=*) profile_options="$profile_options ${f}" ;;
        -DFX_CFG_*=0) profile_options="$profile_options ${f%=0}=OFF" ;;
        *) fail "make embedded's size profile has $f, which no CMake option gives" ;;
    esac
done
run_log cmake -S "$consumer" -B "$b" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$src/cmake/arm-none-eabi.cmake" \
    -DFIXEL_FROM=subdirectory -DFIXEL_SOURCE_DIR="$src" $profile_options
run_log cmake --build "$b" -j $jobs
run_log $compare --objects "$b/fixel/CMakeFiles/fixel.dir/src" --object-suffix .c.obj --reference "$m4f_core"
timeout $QEMU_TIMEOUT qemu-system-arm -M mps2-an386 -semihosting-config enable=on,target=native \
    -nographic -monitor none -serial none -kernel "$b/consumer" > "$b/qemu.txt" 2>&1 \
    || { cat "$b/qemu.txt" >> "$log"; fail "the Cortex-M4 image failed under qemu"; }
# semihosting writes the program's output where qemu writes its own messages
grep '^consumer: ' "$b/qemu.txt" > "$b/run.txt" || true
expect_line "the Cortex-M4 image" "$b/run.txt"
done_step "picolibc image on mps2-an386: same line; objects equal make embedded's m4f core (${profile_options# })"

# ---- meson ----
step meson-subproject
b=$work/meson-subproject
mkdir -p "$b/subprojects"
cp "$consumer/meson.build" "$consumer/main.c" "$b/"
run_log tar -xzf "$archive" -C "$b/subprojects"
run_log meson setup "$b/build" "$b" --force-fallback-for=fixel
run_log ninja -C "$b/build" -j $jobs
"$b/build/consumer" > "$b/run.txt" 2>> "$log" || fail "the consumer failed"
expect_line "the consumer" "$b/run.txt"
done_step "dependency('fixel') from subprojects/fixel: same line"

step meson-install
b=$work/meson-install prefix=$work/meson-prefix
mkdir -p "$b"
run_log tar -xzf "$archive" -C "$b"
run_log meson setup "$b/build" "$b/fixel" --buildtype=plain --prefix="$prefix" --libdir=lib
run_log ninja -C "$b/build" -j $jobs
run_log $compare --objects "$b/build/libfixel.a.p" --object-prefix src_ --object-suffix .c.o --reference "$make_core"
run_log meson install -C "$b/build"
for f in lib/libfixel.a include/fixel.h include/fixel_work.h lib/pkgconfig/fixel.pc; do
    [ -f "$prefix/$f" ] || fail "meson install did not install $f"
done
mkdir -p "$b/consumer"
cp "$consumer/meson.build" "$consumer/main.c" "$b/consumer/"
PKG_CONFIG_PATH= PKG_CONFIG_LIBDIR="$prefix/lib/pkgconfig" run_log meson setup "$b/consumer/build" "$b/consumer" \
    --wrap-mode=nofallback
run_log ninja -C "$b/consumer/build" -j $jobs
"$b/consumer/build/consumer" > "$b/run.txt" 2>> "$log" || fail "the consumer failed"
expect_line "the consumer of the installed fixel" "$b/run.txt"
done_step "objects equal the Makefile's; meson install, then dependency('fixel') through pkg-config: same line"

# ---- Debian ----
step debian
b=$work/debian
mkdir -p "$b/fixel"
# the tree as a clean clone has it: no .git, no build outputs
tar --exclude=./.git --exclude=./out --exclude="./$(basename "$(dirname "$work")")" --exclude=./build -cf - . \
    | tar -xf - -C "$b/fixel"
(cd "$b/fixel" && DEB_BUILD_OPTIONS="noddebs parallel=$jobs" dpkg-buildpackage -b -us -uc) >> "$log" 2>&1 \
    || fail "dpkg-buildpackage -b failed"
arch=$(dpkg-architecture -qDEB_HOST_ARCH) multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
dev=$b/libfixel-dev_0.1_$arch.deb tools=$b/fixel-tools_0.1_$arch.deb
for f in "$dev" "$tools"; do [ -f "$f" ] || fail "$(basename "$f") was not built"; done
lintian --pedantic --fail-on error,warning,info,pedantic "$b/fixel_0.1_$arch.changes" > "$b/lintian.txt" 2>&1 \
    || { cat "$b/lintian.txt" >> "$log"; fail "lintian reports tags"; }
dpkg-deb -c "$dev" | awk '{print $6}' > "$b/dev.list"
dpkg-deb -c "$tools" | awk '{print $6}' > "$b/tools.list"
for f in usr/include/fixel.h usr/include/fixel_work.h usr/lib/$multiarch/libfixel.a \
         usr/lib/$multiarch/pkgconfig/fixel.pc usr/lib/$multiarch/cmake/fixel/fixelConfig.cmake; do
    grep -qx "./$f" "$b/dev.list" || fail "libfixel-dev lacks /$f"
done
for t in fixel-sim fixel-panel fixel-lightmap fixel-mipmap; do
    grep -qx "./usr/bin/$t" "$b/tools.list" || fail "fixel-tools lacks /usr/bin/$t"
    grep -qx "./usr/share/man/man1/$t.1.gz" "$b/tools.list" || fail "fixel-tools lacks $t's manual page"
done
x=$b/root
run_log dpkg-deb -x "$dev" "$x"
run_log dpkg-deb -x "$tools" "$x"
run_log $compare --archive "$x/usr/lib/$multiarch/libfixel.a" --object-suffix .c.o --reference "$make_core" \
    --normalise-as-dh-strip
flags=$(PKG_CONFIG_PATH= PKG_CONFIG_LIBDIR="$x/usr/lib/$multiarch/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$x" \
        pkg-config --cflags --libs fixel) || fail "pkg-config finds no fixel in the package"
run_log cc -std=c99 -Wall -Wextra -Werror "$consumer/main.c" $flags -o "$b/consumer-pc"
"$b/consumer-pc" > "$b/run-pc.txt" 2>> "$log" || fail "the pkg-config consumer failed"
expect_line "the consumer of the package (pkg-config)" "$b/run-pc.txt"
run_log cmake -S "$consumer" -B "$b/consumer" -G Ninja -DFIXEL_FROM=package -DCMAKE_PREFIX_PATH="$x/usr"
run_log cmake --build "$b/consumer" -j $jobs
"$b/consumer/consumer" > "$b/run-cmake.txt" 2>> "$log" || fail "the find_package consumer failed"
expect_line "the consumer of the package (find_package)" "$b/run-cmake.txt"
# the tools as installed: a pass file rendered, its image made a texture, the others' help
run_log "$x/usr/bin/fixel-sim" tests/passes/basic.pass -o "$b/sim"
png=$(ls "$b/sim"/*.png | head -1)
[ -n "$png" ] || fail "fixel-sim wrote no image"
run_log "$x/usr/bin/fixel-mipmap" "$png" -f rgb565 -n basic -o "$b/basic_tex.h"
grep -q "basic_init" "$b/basic_tex.h" || fail "fixel-mipmap wrote no basic_init"
run_log "$x/usr/bin/fixel-lightmap" --help
run_log "$x/usr/bin/fixel-panel" --emulate --frames 2 --quiet-frames
done_step "libfixel-dev and fixel-tools built, lintian clean, objects equal the Makefile's, consumers through pkg-config and find_package: same line; the tools run"

step debian-armhf
run_log dpkg-architecture -aarmhf -qDEB_HOST_MULTIARCH
(cd "$b/fixel" && DEB_BUILD_OPTIONS="noddebs parallel=$jobs" dpkg-buildpackage -aarmhf -Ppkg.fixel.notools -b -us -uc) \
    >> "$log" 2>&1 || fail "dpkg-buildpackage -aarmhf failed"
dev=$b/libfixel-dev_0.1_armhf.deb
[ -f "$dev" ] || fail "libfixel-dev_0.1_armhf.deb was not built"
[ "$(dpkg-deb -f "$dev" Architecture)" = armhf ] || fail "the package is not armhf"
x=$b/root-armhf
run_log dpkg-deb -x "$dev" "$x"
flags=$(PKG_CONFIG_PATH= PKG_CONFIG_LIBDIR="$x/usr/lib/arm-linux-gnueabihf/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$x" \
        pkg-config --cflags --libs fixel) || fail "pkg-config finds no fixel in the armhf package"
run_log arm-linux-gnueabihf-gcc -std=c99 -Wall -Wextra -Werror "$consumer/main.c" $flags -o "$b/consumer-armhf"
qemu-arm -L /usr/arm-linux-gnueabihf "$b/consumer-armhf" > "$b/run-armhf.txt" 2>> "$log" \
    || fail "the armhf consumer failed under qemu-arm"
expect_line "the armhf consumer" "$b/run-armhf.txt"
done_step "libfixel-dev_0.1_armhf.deb cross-built; the consumer linked against it under qemu-arm: same line"

echo "packaging-test: all passed"
