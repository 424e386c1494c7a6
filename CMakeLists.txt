# fixel's core library for CMake projects (docs/packaging.md).
#   add_subdirectory(fixel) or FetchContent_MakeAvailable(fixel): the target fixel::fixel
#   cmake -S . -B build && cmake --build build && cmake --install build: then a consumer's
#   find_package(fixel CONFIG) gives the same fixel::fixel (and pkg-config's fixel.pc)
# The Makefile stays the project's own build.  This file compiles the same sources (src/*.c,
# as the Makefile's wildcard) with the same flags (the Makefile's CORE_CFLAGS); make
# packaging-test (tests/packaging/run.sh) checks that the objects are the same.
cmake_minimum_required(VERSION 3.13)
project(fixel VERSION 0.1 LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- build options (include/fixel.h, BUILD OPTIONS); sizes are flash on Cortex-M4 -Os,
# measured by make embedded (docs/embedded.md section 3).  ON leaves fixel.h's default (1);
# OFF compiles the library with -DFX_CFG_<X>=0.  The options change only the library's
# objects (the context's layout does not depend on them), so consumers need no define.
set(FX_CFG_STENCIL ON CACHE BOOL "stencil planes and test (OFF saves about 2.0 KB)")
set(FX_CFG_FOG ON CACHE BOOL "fog (OFF saves about 0.9 KB)")
set(FX_CFG_ACCUM ON CACHE BOOL "the accumulation buffer (OFF saves about 1.3 KB)")
set(FX_CFG_BAND ON CACHE BOOL "band rendering (OFF saves about 1.4 KB)")
set(FX_CFG_TEXTURE ON CACHE BOOL "textures, texture environments, COMBINE, texgen (OFF saves about 8 KB)")
set(FX_CFG_BLEND ON CACHE BOOL "blending and logic op (OFF saves about 0.8 KB)")
set(FX_CFG_LIGHTING ON CACHE BOOL "per-vertex lighting, normals, SPHERE_MAP texgen (flash: docs/lighting.md)")
set(FX_CFG_LINES ON CACHE BOOL "points and lines, point size, line width and stipple (OFF saves about 3.8 KB)")
set(FX_CFG_ATTRIB ON CACHE BOOL "attribute groups saved and restored, for glPushAttrib (OFF saves about 1.2 KB)")
set(FX_CFG_DEPTH_TEXTURE ON CACHE BOOL "depth textures with compare, the peel buffer, fx_copy_depth (OFF saves about 2.0 KB)")
set(FX_CFG_FAST_SPANS "" CACHE STRING
    "specialised spans: 2 every format (47 KB at -Os), 1 the RGB565_BE panel set (7.8 KB), 0 none (1.4 KB); empty: fixel.h's default (1 with -Os, else 2)")
set_property(CACHE FX_CFG_FAST_SPANS PROPERTY STRINGS "" 0 1 2)
set(FIXEL_OPTIMIZATION "-O2" CACHE STRING
    "the core's optimisation flag, after any of the build type's (-O2 as the Makefile; -Os is the size profile of docs/embedded.md)")
option(FIXEL_WERROR "core warnings are errors, as in the Makefile" ON)

set(FIXEL_FEATURE_OPTIONS STENCIL FOG ACCUM BAND TEXTURE BLEND LIGHTING LINES ATTRIB DEPTH_TEXTURE)
set(fixel_defines "")
foreach(feature IN LISTS FIXEL_FEATURE_OPTIONS)
    if(NOT FX_CFG_${feature})
        list(APPEND fixel_defines FX_CFG_${feature}=0)
    endif()
endforeach()
if(NOT FX_CFG_FAST_SPANS STREQUAL "")
    if(NOT FX_CFG_FAST_SPANS MATCHES "^[012]$")
        message(FATAL_ERROR "FX_CFG_FAST_SPANS is '${FX_CFG_FAST_SPANS}': it takes 0, 1, 2 or empty")
    endif()
    list(APPEND fixel_defines FX_CFG_FAST_SPANS=${FX_CFG_FAST_SPANS})
endif()

# ---- the core: the Makefile's CORE_CFLAGS (docs/architecture.md section 1) ----
# Globbed as the Makefile's $(wildcard src/*.c): a new source needs no edit here (rerun
# cmake; CONFIGURE_DEPENDS does it for the generators that support it).
file(GLOB fixel_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*.c")
list(SORT fixel_sources)

if(NOT CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "fixel's core flags are GCC's and Clang's; ${CMAKE_C_COMPILER_ID} is not supported")
endif()
set(fixel_warnings -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(FIXEL_WERROR)
    list(APPEND fixel_warnings -Werror)
endif()
# No FPU registers where the compiler can be told so (the Makefile's CORE_ARCH test on
# the compiler's target triplet).
execute_process(COMMAND ${CMAKE_C_COMPILER} -dumpmachine
                OUTPUT_VARIABLE fixel_target_triplet OUTPUT_STRIP_TRAILING_WHITESPACE)
set(fixel_arch "")
if(fixel_target_triplet MATCHES "x86_64|aarch64|arm")
    set(fixel_arch -mgeneral-regs-only)
endif()

add_library(fixel STATIC ${fixel_sources})
add_library(fixel::fixel ALIAS fixel)
target_compile_options(fixel PRIVATE ${fixel_warnings} ${fixel_arch} ${FIXEL_OPTIMIZATION}
                       -ffreestanding -fno-builtin)
target_compile_definitions(fixel PRIVATE ${fixel_defines})
target_include_directories(fixel PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(fixel PROPERTIES PUBLIC_HEADER
    "${PROJECT_SOURCE_DIR}/include/fixel.h;${PROJECT_SOURCE_DIR}/include/fixel_work.h")

# ---- install: what make install installs, and the CMake package ----
install(TARGETS fixel EXPORT fixelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(fixel_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/fixel)
install(EXPORT fixelTargets NAMESPACE fixel:: DESTINATION ${fixel_cmake_dir})
configure_package_config_file(cmake/fixelConfig.cmake.in
    ${PROJECT_BINARY_DIR}/fixelConfig.cmake INSTALL_DESTINATION ${fixel_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fixelConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fixelConfig.cmake ${PROJECT_BINARY_DIR}/fixelConfigVersion.cmake
        DESTINATION ${fixel_cmake_dir})

# The pkg-config file from the Makefile's template (embedded/fixel.pc.in).
set(PREFIX ${CMAKE_INSTALL_PREFIX})
set(VERSION ${PROJECT_VERSION})
# relative install directories are written against ${prefix}, as make install writes them
foreach(dir LIBDIR INCLUDEDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
        set(${dir} "${CMAKE_INSTALL_${dir}}")
    else()
        set(${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
    endif()
endforeach()
configure_file(embedded/fixel.pc.in ${PROJECT_BINARY_DIR}/fixel.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fixel.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
