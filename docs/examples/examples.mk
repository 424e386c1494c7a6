# The multi-pass examples of docs/multipass.md: each is built against the library with
# the public header only, run, and fails the target if any of its checks fails.
EXAMPLES_SRC := $(wildcard docs/examples/*.c)
EXAMPLES_BIN := $(patsubst docs/examples/%.c,$(OUT)/examples/%,$(EXAMPLES_SRC))

$(OUT)/examples/%: docs/examples/%.c docs/examples/example.h include/fixel.h $(LIB)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -Iinclude $< $(LIB) -o $@

.PHONY: examples
examples: $(EXAMPLES_BIN)
	@set -e; for e in $(EXAMPLES_BIN); do echo "== $$e"; $$e; done
