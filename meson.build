# fixel's core library for meson projects (docs/packaging.md).
#   as a subproject: dependency('fixel') finds an installed fixel through pkg-config, or
#   falls back to subprojects/fixel (a copy, a wrap or a link of this tree), which
#   declares the same dependency (meson.override_dependency)
#   installed: meson setup build && meson install -C build (lib, headers, fixel.pc)
# The sources are the Makefile's (every src/*.c) and the flags its CORE_CFLAGS; make
# packaging-test (tests/packaging/run.sh) checks the objects are the same at
# --buildtype=plain.  Position-independent code is off as in the Makefile (b_staticpic: a
# parent project's value applies to a subproject).
project('fixel', 'c', version: '0.1', meson_version: '>=0.60',
        default_options: ['warning_level=0', 'werror=false', 'b_staticpic=false'])

cc = meson.get_compiler('c')
if cc.get_argument_syntax() != 'gcc'
  error('fixel\'s core flags are GCC\'s and Clang\'s; ' + cc.get_id() + ' is not supported')
endif

# The Makefile's $(wildcard src/*.c), sorted: a new source needs no edit here (meson setup
# --reconfigure picks it up).
python = import('python').find_installation()
glob = run_command(python, '-c',
  'import glob, os, sys; os.chdir(sys.argv[1]); print("\\n".join(sorted(glob.glob("src/*.c"))))',
  meson.current_source_dir(), check: true)
fixel_sources = files(glob.stdout().strip().split('\n'))

# docs/architecture.md section 1: C99, warning-free, no FPU registers where the compiler
# can be told so (the Makefile's CORE_ARCH test on the target triplet).
core_args = ['-std=c99', '-Wall', '-Wextra', '-Wpedantic', '-Wconversion', '-Wshadow']
if get_option('FIXEL_WERROR')
  core_args += '-Werror'
endif
triplet = run_command(cc.cmd_array() + ['-dumpmachine'], check: true).stdout().strip()
if triplet.contains('x86_64') or triplet.contains('aarch64') or triplet.contains('arm')
  core_args += '-mgeneral-regs-only'
endif
core_args += [get_option('FIXEL_OPTIMIZATION'), '-ffreestanding', '-fno-builtin']

foreach feature : ['STENCIL', 'FOG', 'ACCUM', 'BAND', 'TEXTURE', 'BLEND', 'LIGHTING', 'LINES', 'ATTRIB', 'DEPTH_TEXTURE']
  if not get_option('FX_CFG_' + feature)
    core_args += '-DFX_CFG_' + feature + '=0'
  endif
endforeach
if get_option('FX_CFG_FAST_SPANS') != 'default'
  core_args += '-DFX_CFG_FAST_SPANS=' + get_option('FX_CFG_FAST_SPANS')
endif

fixel_include = include_directories('include')
fixel_lib = static_library('fixel', fixel_sources, c_args: core_args,
                           include_directories: fixel_include, install: true)
install_headers('include/fixel.h', 'include/fixel_work.h')

fixel_dep = declare_dependency(link_with: fixel_lib, include_directories: fixel_include)
meson.override_dependency('fixel', fixel_dep)

# The pkg-config file from the Makefile's template (embedded/fixel.pc.in).
pc = configuration_data()
pc.set('PREFIX', get_option('prefix'))
pc.set('VERSION', meson.project_version())
pc.set('LIBDIR', '${prefix}' / get_option('libdir'))
pc.set('INCLUDEDIR', '${prefix}' / get_option('includedir'))
configure_file(input: 'embedded/fixel.pc.in', output: 'fixel.pc', configuration: pc,
               install_dir: get_option('libdir') / 'pkgconfig')
