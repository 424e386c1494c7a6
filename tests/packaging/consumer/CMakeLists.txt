# The CMake consumer of tests/packaging/run.sh: fixel taken the three ways a project takes
# it, chosen by FIXEL_FROM:
#   subdirectory  add_subdirectory(${FIXEL_SOURCE_DIR})
#   fetchcontent  FetchContent from FIXEL_URL (a source archive or git URL)
#   package       find_package(fixel CONFIG) after cmake --install (CMAKE_PREFIX_PATH)
# With cmake/arm-none-eabi.cmake as the toolchain the program is a Cortex-M4 image for
# qemu's mps2-an386 on picolibc, its output through semihosting.
cmake_minimum_required(VERSION 3.14)
project(fixel_consumer C)

set(FIXEL_FROM "package" CACHE STRING "subdirectory, fetchcontent or package")
if(FIXEL_FROM STREQUAL "subdirectory")
    add_subdirectory(${FIXEL_SOURCE_DIR} fixel)
elseif(FIXEL_FROM STREQUAL "fetchcontent")
    include(FetchContent)
    FetchContent_Declare(fixel URL ${FIXEL_URL})
    FetchContent_MakeAvailable(fixel)
elseif(FIXEL_FROM STREQUAL "package")
    find_package(fixel 0.1 CONFIG REQUIRED)
else()
    message(FATAL_ERROR "FIXEL_FROM is '${FIXEL_FROM}': subdirectory, fetchcontent or package")
endif()

add_executable(consumer main.c)
target_compile_options(consumer PRIVATE -std=c99 -Wall -Wextra -Werror)
target_link_libraries(consumer PRIVATE fixel::fixel)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
    # mps2-an386: 4 MB of code memory at 0, 4 MB of RAM at 0x20000000 (embedded/fw/mps2.ld);
    # picolibc's start-up with semihosting for stdout and the exit status.
    target_link_options(consumer PRIVATE --crt0=semihost --oslib=semihost
        -Wl,--defsym=__flash=0x0 -Wl,--defsym=__flash_size=0x400000
        -Wl,--defsym=__ram=0x20000000 -Wl,--defsym=__ram_size=0x400000)
endif()
