# Toolchain file for bare-metal Arm Cortex-M with Debian's gcc-arm-none-eabi and its
# picolibc-arm-none-eabi (docs/packaging.md):
#   cmake -S app -B build -DCMAKE_TOOLCHAIN_FILE=<fixel>/cmake/arm-none-eabi.cmake
# FIXEL_ARM_CPU_FLAGS picks the core (default Cortex-M4 with its FPU, the make embedded
# m4f target's flags); the application adds its own start-up choice and memory map at link
# time (picolibc: --crt0=..., --oslib=..., -Wl,--defsym=__flash=... and the like).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(FIXEL_ARM_TRIPLET arm-none-eabi CACHE STRING "the cross compiler's prefix, without the dash")
set(FIXEL_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
    CACHE STRING "CPU, instruction set and float ABI, for every C file and the link")
set(FIXEL_ARM_LIBC_FLAGS "--specs=picolibc.specs"
    CACHE STRING "the C library's driver flags (empty: none, e.g. for a -nostdlib image)")

set(CMAKE_C_COMPILER ${FIXEL_ARM_TRIPLET}-gcc)
set(CMAKE_ASM_COMPILER ${FIXEL_ARM_TRIPLET}-gcc)
set(CMAKE_AR ${FIXEL_ARM_TRIPLET}-ar CACHE FILEPATH "archiver")
# No linker script or start-up code is known here: the compiler checks build a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Sections per function and object, collected at link: the flash the image keeps is what it
# calls (make embedded builds the core the same way).
set(CMAKE_C_FLAGS_INIT "${FIXEL_ARM_CPU_FLAGS} ${FIXEL_ARM_LIBC_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${FIXEL_ARM_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections")

# Programs the build runs are the host's; libraries and packages are searched as usual (no sysroot).
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
