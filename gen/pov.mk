# gen/pov.mk - POV-Ray include files, the gallery, the image tools
# (included by the Makefile).
#   lib/NAME.inc        for every scenes/NAME.toric: toricgen pov (write_pov.c)
#   make gallery        gallery/NAME.png for every spec, the paper's Fig. 12
#                       and Fig. 14 composites, the contact sheet gallery/index.png
#   build/contactsheet  gen/contactsheet.c + gen/rgbpng.c, libpng
#   build/imgcmp        tests/imgcmp.c + gen/rgbpng.c, libpng (tests/pov.sh)
#   make bench-pov      tests/bench_pov.sh: CPU time, mesh2 vs parametric vs primitive
LIB_INC = $(patsubst scenes/%.toric,lib/%.inc,$(SPECS))

POVRAY      ?= povray
GALLERY_W   ?= 800
GALLERY_H   ?= 600
# +A0.3: antialiasing for the thin iso-parameter lines; -D: no display
# window; -GS -GR: no statistics, but POV-Ray's progress line stays.
GALLERY_POV  = +W$(GALLERY_W) +H$(GALLERY_H) +A0.3 +AM2 +R3 -D -GS -GR +FN
TEMPLATES    = $(wildcard templates/*.pov templates/*.inc)
FIG_SCENES   = $(sort $(wildcard scenes/*.pov))
FIG_NAMES    = $(notdir $(FIG_SCENES:.pov=))
GALLERY_PNG  = $(patsubst %,gallery/%.png,$(NAMES) $(FIG_NAMES))

# Views that show a surface better than the template's default
# (azimuth -62, elevation 28 degrees); POV-Ray's own Declare= options.
POV_VIEW_torus          = Declare=Toric_Elevation=40
POV_VIEW_torus_deformed = Declare=Toric_Elevation=35
POV_VIEW_plane          = Declare=Toric_Elevation=40
POV_VIEW_horn1_cyclide  = Declare=Toric_Azimuth=-40
POV_VIEW_horn2_biangle  = Declare=Toric_Show_Net=1
POV_VIEW_hexagon_patch  = Declare=Toric_Show_Net=1
POV_VIEW_bezier_quad    = Declare=Toric_Show_Net=1
POV_VIEW_bezier_triangle = Declare=Toric_Show_Net=1

lib/%.inc: scenes/%.toric build/toricgen
	@mkdir -p lib
	build/toricgen pov $< -o $@

build/gallery/%.pov: scenes/%.toric build/toricgen $(TEMPLATES)
	@mkdir -p build/gallery
	build/toricgen scene $< -o $@

# Rendered next to the scene and moved into place, so an interrupted
# render leaves no half-written gallery image.
gallery/%.png: build/gallery/%.pov
	@mkdir -p gallery
	$(POVRAY) +I$< +Obuild/gallery/$*.png $(GALLERY_POV) $(POV_VIEW_$*)
	mv build/gallery/$*.png $@

# The composite figures include lib/*.inc and templates/toric.inc; they
# are rendered from the top directory, where those paths resolve.
FIG_DEPS = $(LIB_INC) build/parts/pear_lower.inc build/parts/pear_upper.inc $(TEMPLATES)
gallery/fig%.png: scenes/fig%.pov $(FIG_DEPS)
	@mkdir -p gallery build/gallery
	$(POVRAY) +I$< +Obuild/gallery/fig$*.png $(GALLERY_POV)
	mv build/gallery/fig$*.png $@

# The two quadric patches of the pear (Fig. 14): not catalogue entries.
build/parts/%.inc: templates/parts/%.toric build/toricgen
	@mkdir -p build/parts
	build/toricgen pov $< -o $@

gallery/index.png: build/contactsheet $(GALLERY_PNG)
	build/contactsheet -w 256 $@ $(GALLERY_PNG)

gallery: $(GALLERY_PNG) gallery/index.png

# the generated scenes stay: make must not delete and rebuild them (and so
# re-render every image) on each run
.SECONDARY: $(patsubst %,build/gallery/%.pov,$(NAMES))

build/contactsheet: gen/contactsheet.c gen/rgbpng.c gen/rgbpng.h | build
	$(CC) $(WARN) $(CFLAGS) -Igen -o $@ gen/contactsheet.c gen/rgbpng.c $(PNG_LIBS) -lm
build/imgcmp: tests/imgcmp.c gen/rgbpng.c gen/rgbpng.h | build
	$(CC) $(WARN) $(CFLAGS) -Igen -o $@ tests/imgcmp.c gen/rgbpng.c $(PNG_LIBS)

# tests/pov.sh needs the comparison tool and the part includes.
test: build/imgcmp build/parts/pear_lower.inc build/parts/pear_upper.inc

.PHONY: bench-pov
bench-pov: build/toricgen build/imgcmp
	@bash tests/bench_pov.sh
