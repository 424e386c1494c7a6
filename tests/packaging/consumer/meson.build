# The meson consumer of tests/packaging/run.sh: dependency('fixel') finds an installed
# fixel through pkg-config, or falls back to subprojects/fixel.
project('fixel_consumer', 'c', meson_version: '>=0.60')
fixel = dependency('fixel', version: '>=0.1', fallback: ['fixel'])
executable('consumer', 'main.c', dependencies: fixel, c_args: ['-std=c99', '-Wall', '-Wextra', '-Werror'])
