#!/bin/sh
# make test-vm: the Linux transport on a real Debian kernel under qemu (TCG), with
# gpio-sim and spi-gpio built out of tree from linux-source and a small board module that
# puts spidev on spi-gpio (REFERENCE.md, "Real-kernel GPIO/SPI test recipe").
#   sh port/vm/run-vm.sh CACHE_DIR VM_TEST_V1 VM_TEST_V2
# Prints "test-vm: SKIPPED: <why>" and exits 0 when a prerequisite cannot be had;
# exits 1 when the tests inside the guest fail.
set -u
CACHE=$1; V1=$2; V2=$3
HERE=$(cd "$(dirname "$0")" && pwd)
skip() { echo "test-vm: SKIPPED: $*"; exit 0; }
step() { echo "test-vm: $*"; }
START=$(date +%s)
mkdir -p "$CACHE" || skip "cannot create $CACHE"

# --- packages: qemu, busybox, cpio, the kernel headers matching the kernel we boot -----
command -v apt-cache >/dev/null 2>&1 || skip "not a Debian system (no apt-cache)"
kdep() { apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/.*Depends: \(linux-image-[0-9][^ ]*-amd64\)$/\1/p' | head -n 1; }
KDEP=$(kdep)
if [ -z "$KDEP" ] && [ "$(id -u)" -eq 0 ]; then
    step "apt-get update (the package lists know no linux-image-amd64)"
    apt-get update -q >"$CACHE/apt-update.log" 2>&1 || skip "apt-get update failed (see $CACHE/apt-update.log)"
    KDEP=$(kdep)
fi
[ -n "$KDEP" ] || skip "apt-cache knows no linux-image-amd64 (run apt-get update)"
KVER=${KDEP#linux-image-}
DEBVER=$(apt-cache show "$KDEP" 2>/dev/null | sed -n 's/^Version: //p' | head -n 1)
SRCPKG=linux-source-$(echo "$KVER" | cut -d. -f1,2)
step "kernel $KVER (Debian $DEBVER), source $SRCPKG=$DEBVER"
need=""
command -v qemu-system-x86_64 >/dev/null 2>&1 || need="$need qemu-system-x86"
[ -x /bin/busybox ] && file_is_static=$(ldd /bin/busybox 2>&1 | grep -c "not a dynamic") || file_is_static=0
[ "$file_is_static" -ge 1 ] 2>/dev/null || need="$need busybox-static"
command -v cpio >/dev/null 2>&1 || need="$need cpio"
[ -d "/lib/modules/$KVER/build" ] || need="$need linux-headers-$KVER"
if [ -n "$need" ]; then
    if [ "$(id -u)" -eq 0 ]; then
        step "installing$need"
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $need \
            >"$CACHE/apt-install.log" 2>&1 || skip "apt-get install$need failed (see $CACHE/apt-install.log)"
    else
        skip "missing packages:$need (run as root, or apt-get install them)"
    fi
fi
[ -d "/lib/modules/$KVER/build" ] || skip "linux-headers-$KVER did not provide /lib/modules/$KVER/build"
BUSYBOX=$(command -v busybox || echo /bin/busybox)

# --- the kernel image and the source package (same Debian version), cached -----------
cd "$CACHE" || skip "cannot enter $CACHE"
if [ ! -f "image-$KVER/boot/vmlinuz-$KVER" ]; then
    step "apt-get download $KDEP=$DEBVER"
    apt-get download "$KDEP=$DEBVER" >download.log 2>&1 || skip "apt-get download $KDEP=$DEBVER failed: $(tail -n 1 download.log)"
    rm -rf "image-$KVER" && dpkg-deb -x "${KDEP}_"*.deb "image-$KVER" && rm -f "${KDEP}_"*.deb
fi
SRC=src-$DEBVER
if [ ! -f "$SRC/drivers/spi/spi-gpio.c" ]; then
    step "apt-get download $SRCPKG=$DEBVER"
    apt-get download "$SRCPKG=$DEBVER" >download.log 2>&1 || skip "apt-get download $SRCPKG=$DEBVER failed: $(tail -n 1 download.log)"
    rm -rf srcdeb && dpkg-deb -x "${SRCPKG}_"*.deb srcdeb || skip "dpkg-deb -x $SRCPKG failed"
    rm -f "${SRCPKG}_"*.deb
    step "extracting gpio-sim, irq_sim, spi-gpio from $SRCPKG"
    mkdir -p "$SRC"
    tar -xJf srcdeb/usr/src/$SRCPKG.tar.xz -C "$SRC" --strip-components=1 \
        "$SRCPKG/drivers/gpio/gpio-sim.c" "$SRCPKG/drivers/gpio/gpiolib.h" \
        "$SRCPKG/kernel/irq/irq_sim.c" "$SRCPKG/drivers/spi/spi-gpio.c" \
        "$SRCPKG/drivers/spi/spi-bitbang-txrx.h" || skip "the source package lacks gpio-sim/spi-gpio"
    rm -rf srcdeb
fi

# --- out-of-tree modules ---------------------------------------------------------------
MOD=$CACHE/mod-$KVER
STAMP=$(cat "$HERE/fixel_board.c" "$HERE/run-vm.sh" | cksum | cut -d' ' -f1)
if [ "$(cat "$MOD/stamp" 2>/dev/null)" != "$STAMP" ] || [ ! -f "$MOD/fixel_board.ko" ]; then
    rm -rf "$MOD" && mkdir -p "$MOD"
    cp "$SRC/drivers/gpio/gpio-sim.c" "$SRC/drivers/gpio/gpiolib.h" "$SRC/drivers/spi/spi-gpio.c" \
       "$SRC/drivers/spi/spi-bitbang-txrx.h" "$HERE/fixel_board.c" "$MOD/"
    # irq_to_desc is not exported to modules: the generic handler does the same
    sed 's/handle_simple_irq(irq_to_desc(irqnum));/generic_handle_irq(irqnum);/' \
        "$SRC/kernel/irq/irq_sim.c" > "$MOD/irq_sim.c"
    printf '\n#include <linux/module.h>\nMODULE_LICENSE("GPL");\n' >> "$MOD/irq_sim.c"
    echo 'obj-m := gpio-sim.o irq_sim.o spi-gpio.o fixel_board.o' > "$MOD/Kbuild"
    step "building gpio-sim, irq_sim, spi-gpio, fixel_board against $KVER"
    make -s -C "/lib/modules/$KVER/build" M="$MOD" modules >"$MOD/build.log" 2>&1 || {
        echo "test-vm: module build failed:"; tail -n 20 "$MOD/build.log"; exit 1; }
    echo "$STAMP" > "$MOD/stamp"
else
    step "modules for $KVER cached"
fi

# --- initramfs ---------------------------------------------------------------------------
IRD=$CACHE/initramfs
rm -rf "$IRD" && mkdir -p "$IRD/bin" "$IRD/lib" "$IRD/proc" "$IRD/sys" "$IRD/dev"
cp "$BUSYBOX" "$IRD/bin/busybox"
for app in sh mount insmod cat echo ls mkdir sleep tr uname; do ln -s busybox "$IRD/bin/$app"; done
for m in fs/configfs/configfs drivers/spi/spi-bitbang; do
    f=$(ls "image-$KVER/lib/modules/$KVER/kernel/$m.ko"* 2>/dev/null | head -n 1)
    [ -n "$f" ] || skip "$m.ko not in $KDEP"
    case $f in
        *.xz) xz -dc "$f" > "$IRD/lib/$(basename "$m").ko" ;;
        *.zst) zstd -dqc "$f" > "$IRD/lib/$(basename "$m").ko" ;;
        *) cp "$f" "$IRD/lib/" ;;
    esac
done
cp "$MOD"/*.ko "$IRD/lib/"
cp "$V1" "$IRD/bin/vm-test-v1"
cp "$V2" "$IRD/bin/vm-test-v2"
cp "$HERE/init" "$IRD/init" && chmod +x "$IRD/init"
(cd "$IRD" && find . | cpio -o -H newc 2>/dev/null | gzip -1) > "$CACHE/initramfs.gz"

# --- boot --------------------------------------------------------------------------------
step "booting under qemu (TCG) after $(( $(date +%s) - START )) s of preparation"
T0=$(date +%s)
timeout 300 qemu-system-x86_64 -accel tcg -m 512 -nographic -no-reboot \
    -kernel "image-$KVER/boot/vmlinuz-$KVER" -initrd "$CACHE/initramfs.gz" \
    -append "console=ttyS0 panic=-1 quiet spidev.bufsiz=${VM_BUFSIZ:-4096}" </dev/null >"$CACHE/console.log" 2>&1
QRC=$?
grep -E "^(vm|vm-test|libgpiod|tests/)|passed|failed|fixel" "$CACHE/console.log" | tr -d '\r'
step "guest ran $(( $(date +%s) - T0 )) s (qemu exit $QRC), whole run $(( $(date +%s) - START )) s"
if grep -q "vm: result 0" "$CACHE/console.log"; then
    echo "test-vm: PASS"
    exit 0
fi
echo "test-vm: FAIL (console in $CACHE/console.log)"
exit 1
