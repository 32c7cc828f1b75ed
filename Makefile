# toricgen - toric surfaces for OpenSCAD and POV-Ray.
#   make        build the generator, write lib/, render the gallery
#   make test   build and run the whole test suite (also under ASan/UBSan)
CC      ?= cc
CFLAGS  ?= -O2 -g
WARN     = -std=c11 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes \
           -Wmissing-prototypes -Wpointer-arith -Wcast-qual -Wformat=2 -Wundef
SAN      = -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
PNG_LIBS = -lpng

# libpng tools, not part of toricgen (gen/pov.mk builds them)
TOOL_SRCS = gen/contactsheet.c gen/rgbpng.c
GEN_SRCS  = $(filter-out $(TOOL_SRCS),$(sort $(wildcard gen/*.c)))
GEN_HDRS  = $(wildcard gen/*.h)
SPECS     = $(sort $(wildcard scenes/*.toric))
NAMES     = $(notdir $(SPECS:.toric=))

# Debian packages: what each is for is in README.md ("Dependencies").
DEB_BUILD = gcc make libpng-dev
DEB_TOOLS = povray openscad admesh

.PHONY: all deps lib gallery test test-core asan clean
all: deps build/toricgen lib gallery

build/toricgen: $(GEN_SRCS) $(GEN_HDRS) | build
	$(CC) $(WARN) $(CFLAGS) -o $@ $(GEN_SRCS) -lm

build/asan/toricgen: $(GEN_SRCS) $(GEN_HDRS) | build
	@mkdir -p build/asan
	$(CC) $(WARN) $(SAN) -o $@ $(GEN_SRCS) -lm

build/check_implicit: tests/check_implicit.c | build
	$(CC) $(WARN) -O2 -o $@ $< -lm
build/decasteljau: tests/decasteljau.c | build
	$(CC) $(WARN) -O2 -o $@ $< -lm
build/unit: tests/unit.c $(filter-out gen/main.c,$(GEN_SRCS)) $(GEN_HDRS) | build
	$(CC) $(WARN) $(SAN) -Igen -o $@ tests/unit.c $(filter-out gen/main.c,$(GEN_SRCS)) -lm

build:
	@mkdir -p build

asan: build/asan/toricgen

# Installs missing Debian packages when run as root, otherwise says which.
deps:
	@missing=""; \
	for p in $(DEB_BUILD) $(DEB_TOOLS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing) >/dev/null || exit 1; \
	  else \
	    echo "missing Debian packages; run: sudo apt-get install$$missing"; exit 1; \
	  fi; \
	fi

-include $(wildcard gen/*.mk)

lib: $(LIB_SCAD) $(LIB_INC)

test: deps build/toricgen build/asan/toricgen build/check_implicit build/decasteljau build/unit build/scadcheck lib
	@bash tests/run.sh

clean:
	rm -rf build
