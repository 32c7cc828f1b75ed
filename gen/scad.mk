# gen/scad.mk - OpenSCAD libraries (included by the Makefile).
#   lib/NAME.scad      for every scenes/NAME.toric: toricgen scad (write_scad.c)
#   build/scadcheck    test helper of tests/scad.sh (quadrature, solid checks)
#   make bench-scad    tests/bench_scad.sh: OpenSCAD time, module vs literal
LIB_SCAD = $(patsubst scenes/%.toric,lib/%.scad,$(SPECS))

lib/%.scad: scenes/%.toric build/toricgen
	@mkdir -p lib
	build/toricgen scad $< -o $@

SCADCHECK_SRCS = tests/scadcheck.c $(filter-out gen/main.c,$(GEN_SRCS))
build/scadcheck: $(SCADCHECK_SRCS) $(GEN_HDRS) | build
	$(CC) $(WARN) -O2 -Igen -o $@ $(SCADCHECK_SRCS) -lm

.PHONY: bench-scad
bench-scad: build/toricgen build/scadcheck
	@bash tests/bench_scad.sh
