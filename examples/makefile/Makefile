# A plain Makefile (a firmware build, say) that uses an installed underact through pkg-config:
#   PKG_CONFIG_PATH=/where/underact/is/installed/lib/pkgconfig make
# underact-gen writes gen/myarm.h and gen/myarm.c; they need nothing but libm.
PKG_CONFIG ?= pkg-config
UNDERACT_GEN := $(shell $(PKG_CONFIG) --variable=underact_gen underact)
CFLAGS += -O2 -std=c99 -Igen $(shell $(PKG_CONFIG) --cflags underact)
LDLIBS += $(shell $(PKG_CONFIG) --libs underact)
SPEC := ../common/myarm.yaml

eq20: ../common/eq20.c gen/myarm.c gen/myarm.h
	$(CC) $(CFLAGS) -o $@ ../common/eq20.c gen/myarm.c $(LDLIBS)

gen/myarm.c gen/myarm.h: $(SPEC)
	@test -n "$(UNDERACT_GEN)" || { echo "pkg-config finds no underact: set PKG_CONFIG_PATH to <prefix>/lib/pkgconfig" >&2; exit 1; }
	$(UNDERACT_GEN) $(SPEC) -o gen

clean:
	rm -rf gen eq20
.PHONY: clean
