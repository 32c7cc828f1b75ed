# toricgen - toric surfaces for OpenSCAD and POV-Ray.
#   make              install missing Debian packages, build the generator,
#                     write lib/, render the gallery
#   make test         build and run the whole suite (tests/run.sh); T=PATTERN
#                     runs only the tests whose names match the pattern
#   make bench        the benchmarks (tests/bench)
#   make install [PREFIX=/usr/local] [DESTDIR=]
#                     toricgen, its templates, the libraries (lib/) and the
#                     library API (README.md, "Installing")
#   make lib | gallery | fuzz | npm-tools | clean
#   V=1               show every command (else one line per file made)
#
# Objects go to one folder per variant with dependency files (-MMD):
#   build/rel/  the library and tools at $(CFLAGS)
#   build/san/  the same under AddressSanitizer + UBSan (the tests use it)
# The library is build/libtoricgen.a (build/san/libtoricgen.a); toricgen,
# the unit tests and the test tools link it.
CC      ?= cc
AR      ?= ar
CFLAGS  ?= -O2 -g
WARN     = -std=c11 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes \
           -Wmissing-prototypes -Wpointer-arith -Wcast-qual -Wformat=2 -Wundef
SAN      = -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
PNG_LIBS = -lpng

# One line per file made ("  CC build/rel/eval.o"), the commands with V=1.
V ?= 0
ifeq ($(V),1)
Q   =
say = @:
else
Q   = @
say = @printf '  %-6s %s\n'
endif

# The library, one stage per file (README.md, "Layout"); gen/main.c is the
# command line.
LIB_NAMES = bigmem diag out dtoa lex expr spec lattice polygons toric covering infinity degree eval describe \
            nodes domain edgemap refine \
            assemble mesh chord offset \
            adjacency topology shell thickness pieces u64map distfield marching levelplanes conepoint levelsplit decimate crossing solid thickening job stats \
            write_obj write_stl write_info write_scad write_pov write_scene
# What a program linking build/libtoricgen.a needs besides it.
TG_LIBS   = -lm
REL_OBJS  = $(LIB_NAMES:%=build/rel/%.o)
SAN_OBJS  = $(LIB_NAMES:%=build/san/%.o)
SPECS     = $(sort $(wildcard scenes/*.toric))
NAMES     = $(notdir $(SPECS:.toric=))

# Debian packages: what each is for is in README.md ("Dependencies").
DEB_BUILD = gcc make libpng-dev liblapack-dev
DEB_TOOLS = povray openscad admesh

.PHONY: all deps lib gallery test bench clean
all: build/toricgen lib gallery

# $(call install_debs,PACKAGES,ON_FAILURE): installs the missing packages
# when run as root, otherwise says which; ON_FAILURE runs when they cannot
# be had.
define install_debs
	@missing=""; \
	for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing) >/dev/null || { $(2); }; \
	  else \
	    echo "missing Debian packages; run: sudo apt-get install$$missing"; $(2); \
	  fi; \
	fi
endef

# Everything that needs a package waits for it (order-only), so make -j is
# safe from a fresh machine.  The fuzzer's packages are optional: without
# them the fuzz group replays its reproducers only.  node and npm (for the
# openscad2025 group, tests/tests.mk npm-tools) are installed only when the
# commands are missing, so another node installation is left alone.
deps:
	$(call install_debs,$(DEB_BUILD) $(DEB_TOOLS),exit 1)
	$(call install_debs,$(DEB_FUZZ),echo "(the fuzz group will replay its reproducers only)")
	$(if $(HAVE_NODE),,$(call install_debs,$(DEB_NPM),echo "(the openscad2025 group will fail: node is missing)"))

build/rel build/san:
	@mkdir -p $@

build/rel/%.o: gen/%.c | deps build/rel
	$(say) CC $@
	$(Q)$(CC) $(WARN) $(CFLAGS) -MMD -MP -c -o $@ $<
build/san/%.o: gen/%.c | deps build/san
	$(say) CC $@
	$(Q)$(CC) $(WARN) $(SAN) -MMD -MP -c -o $@ $<

build/libtoricgen.a: $(REL_OBJS)
	$(say) AR $@
	$(Q)rm -f $@ && $(AR) rcs $@ $^
build/san/libtoricgen.a: $(SAN_OBJS)
	$(say) AR $@
	$(Q)rm -f $@ && $(AR) rcs $@ $^

# The scene templates' directory is compiled into the command line: the
# source tree's (absolute) for build/toricgen, so it works from any working
# directory, and PREFIX/share/toricgen/templates for the installed one
# (build/inst/).  A stamp holds each path and changes only with it.
PREFIX  ?= /usr/local
DATADIR  = $(PREFIX)/share/toricgen
# $(call path_stamp,FILE,TEXT): FILE holds TEXT, rewritten only if it differs
define path_stamp
	@mkdir -p $(dir $(1))
	@printf '%s\n' '$(2)' >$(1).tmp.new
	@$(call keep_if_same,$(1))
endef
build/rel/templatedir: FORCE
	$(call path_stamp,$@,$(abspath templates))
build/inst/templatedir: FORCE
	$(call path_stamp,$@,$(DATADIR)/templates)
FORCE:

build/rel/main.o: gen/main.c build/rel/templatedir | deps build/rel
	$(say) CC $@
	$(Q)$(CC) $(WARN) $(CFLAGS) -DTG_TEMPLATE_DIR='"$(abspath templates)"' -MMD -MP -c -o $@ $<
build/inst/main.o: gen/main.c build/inst/templatedir | deps
	$(say) CC $@
	$(Q)$(CC) $(WARN) $(CFLAGS) -DTG_TEMPLATE_DIR='"$(DATADIR)/templates"' -MMD -MP -c -o $@ $<

build/toricgen: build/rel/main.o build/libtoricgen.a
	$(say) LINK $@
	$(Q)$(CC) $(CFLAGS) -o $@ $^ $(TG_LIBS)
build/san/toricgen: build/san/main.o build/san/libtoricgen.a
	$(say) LINK $@
	$(Q)$(CC) $(SAN) -o $@ $^ $(TG_LIBS)
build/inst/toricgen: build/inst/main.o build/libtoricgen.a
	$(say) LINK $@
	$(Q)$(CC) $(CFLAGS) -o $@ $^ $(TG_LIBS)

-include $(wildcard build/rel/*.d build/san/*.d build/inst/*.d)

# A generated file keeps its timestamp when its text does not change: it is
# written to FILE.tmp.new and moved into place only if it differs, so an
# edit of the generator that leaves a library or scene alone rebuilds
# nothing behind it.  The rule that writes it records its run in a stamp
# under build/stamp/; the file's own rule only makes it when it is missing.
# $(call keep_if_same,FILE)
keep_if_same = if cmp -s $(1).tmp.new $(1); then rm -f $(1).tmp.new; else mv $(1).tmp.new $(1); fi

# ---- lib/: the OpenSCAD and POV-Ray libraries users include ----------------
LIB_SCAD = $(NAMES:%=lib/%.scad)
LIB_INC  = $(NAMES:%=lib/%.inc)
lib: $(LIB_SCAD) $(LIB_INC)

# $(call generate,COMMAND,SPEC,FILE): FILE from `toricgen COMMAND SPEC`,
# kept as it is when the text is the same
define generate
	$(say) GEN $(3)
	@mkdir -p $(dir $@) $(dir $(3))
	$(Q)build/toricgen $(1) $(2) -o $(3).tmp.new
	$(Q)$(call keep_if_same,$(3))
	@touch $@
endef
build/stamp/lib/%.scad: scenes/%.toric build/toricgen
	$(call generate,scad,$<,lib/$*.scad)
build/stamp/lib/%.inc: scenes/%.toric build/toricgen
	$(call generate,pov,$<,lib/$*.inc)
lib/%.scad: build/stamp/lib/%.scad
	$(Q)[ -f $@ ] || build/toricgen scad scenes/$*.toric -o $@
lib/%.inc: build/stamp/lib/%.inc
	$(Q)[ -f $@ ] || build/toricgen pov scenes/$*.toric -o $@

# ---- gallery/: every spec rendered, the paper's composite figures ----------
POVRAY      ?= povray
GALLERY_W   ?= 800
GALLERY_H   ?= 600
# +A0.3: antialiasing for the thin iso-parameter lines; -D: no display
# window; +WT1: one render thread, which makes the pixels the same on every
# run (with several threads POV-Ray 3.7's adaptive antialiasing differs
# between runs, also without jitter), so a fresh `make` rewrites the
# committed gallery/index.png with the same pixels; `make -j2` keeps both
# cores busy.  POV-Ray's messages go to build/log/NAME.log, shown when it
# fails.
GALLERY_POV  = +W$(GALLERY_W) +H$(GALLERY_H) +A0.3 +AM2 +R3 -D +FN +WT1
# $(call povray,SCENE,OUT.png,LOGNAME,OPTIONS): renders next to OUT and
# moves the image into place, so an interrupted render leaves nothing
define povray
	$(say) POV $(2)
	@mkdir -p build/log $(dir $(2))
	$(Q)$(POVRAY) +I$(1) +O$(2).tmp.png $(GALLERY_POV) $(4) >build/log/$(3).log 2>&1 || \
	  { tail -n 30 build/log/$(3).log; rm -f $(2).tmp.png; exit 1; }
	$(Q)mv $(2).tmp.png $(2)
endef
TEMPLATES    = $(wildcard templates/*.pov templates/*.inc)
# The composite figures: Fig. 1 drawn by build/polyfig, the others
# rendered from scenes/*.pov (the paper's figures fig*.pov, and
# moebius_solid.pov, the printable strip cut open); in the paper's order
# (sort -V: fig2 before fig12).
FIG_SCENES   = $(wildcard scenes/*.pov)
FIG_NAMES   := $(shell printf '%s\n' fig1 $(notdir $(FIG_SCENES:.pov=)) | sort -uV)
# Each spec's render carries its polygon in a corner (build/inset), drawn
# by build/polyfig to gallery/polygon_NAME.png.
POLYGON_PNG  = $(NAMES:%=gallery/polygon_%.png)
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
# the pillow as in Fig. 2: a corner in front, the seam of lines seen from
# above; the Roman surface with one lobe in front, the cavity below it
# and three of its pinch points on the outline
POV_VIEW_pillow         = Declare=Toric_Azimuth=-74 Declare=Toric_Elevation=38
POV_VIEW_projective_plane = Declare=Toric_Azimuth=20 Declare=Toric_Elevation=30

# the scene is rewritten only when its text changes, so a new generator
# that writes the same scene renders nothing again
build/stamp/gallery/%.pov: scenes/%.toric build/toricgen $(TEMPLATES)
	$(call generate,scene,$<,build/gallery/$*.pov)
build/gallery/%.pov: build/stamp/gallery/%.pov
	$(Q)[ -f $@ ] || build/toricgen scene scenes/$*.toric -o $@

# build/gallery/NAME.png is the bare render; gallery/NAME.png has the
# polygon in a corner.  Drawings, too, are written next to the target and
# moved into place (a drawing kept when its pixels are the same).
build/gallery/%.png: build/gallery/%.pov | deps
	$(call povray,$<,$@,$*,$(POV_VIEW_$*))

build/stamp/gallery/polygon_%.png: scenes/%.toric build/polyfig
	$(say) DRAW gallery/polygon_$*.png
	@mkdir -p gallery $(dir $@)
	$(Q)build/polyfig spec $< gallery/polygon_$*.png.tmp.new
	$(Q)$(call keep_if_same,gallery/polygon_$*.png)
	@touch $@
gallery/polygon_%.png: build/stamp/gallery/polygon_%.png
	$(Q)[ -f $@ ] || build/polyfig spec scenes/$*.toric $@

gallery/%.png: build/gallery/%.png gallery/polygon_%.png build/inset
	$(say) INSET $@
	@mkdir -p gallery
	$(Q)build/inset $< gallery/polygon_$*.png $@.tmp.new && mv $@.tmp.new $@

# Fig. 1, the lattice polygons with Vol2 <= 4, is drawn, not rendered.
build/stamp/gallery/fig1.png: build/polyfig
	$(say) DRAW gallery/fig1.png
	@mkdir -p gallery $(dir $@)
	$(Q)build/polyfig fig1 gallery/fig1.png.tmp.new
	$(Q)$(call keep_if_same,gallery/fig1.png)
	@touch $@
gallery/fig1.png: build/stamp/gallery/fig1.png
	$(Q)[ -f $@ ] || build/polyfig fig1 $@

# The composite figures include lib/*.inc and templates/toric.inc; they
# are rendered from the top directory, where those paths resolve.
FIG_DEPS = $(LIB_INC) build/parts/pear_lower.inc build/parts/pear_upper.inc $(TEMPLATES)
gallery/fig%.png: scenes/fig%.pov $(FIG_DEPS) | deps
	$(call povray,$<,$@,fig$*,)

# Printable solids as POV-Ray sees them: 'toricgen pov --thickness H'
# declares Toric_NAME_Solid beside the surface (H below info's
# max_thickness, or an offset solid).  The Moebius strip's, the
# cross-cap's and the 2-horn cyclide's, cut open, are in the gallery.
SOLID_THICKNESS_moebius = 0.1
# The cross-cap and the 2-horn cyclide cross or touch themselves: their
# solids are offset solids (every point within H/2), at about 4 % of size.
SOLID_THICKNESS_cross_cap = 0.16
SOLID_THICKNESS_horn2_cyclide = 0.8
SOLID_NAMES = moebius cross_cap horn2_cyclide
build/stamp/solids/%.inc: scenes/%.toric build/toricgen
	$(call generate,pov --thickness $(SOLID_THICKNESS_$*),$<,build/solids/$*.inc)
build/solids/%.inc: build/stamp/solids/%.inc
	$(Q)[ -f $@ ] || build/toricgen pov scenes/$*.toric --thickness $(SOLID_THICKNESS_$*) -o $@
gallery/%_solid.png: scenes/%_solid.pov build/solids/%.inc $(TEMPLATES) | deps
	$(call povray,$<,$@,$*_solid,)

# The two quadric patches of the pear (Fig. 14): not catalogue entries.
build/stamp/parts/%.inc: templates/parts/%.toric build/toricgen
	$(call generate,pov,$<,build/parts/$*.inc)
build/parts/%.inc: build/stamp/parts/%.inc
	$(Q)[ -f $@ ] || build/toricgen pov templates/parts/$*.toric -o $@

gallery/index.png: build/contactsheet $(GALLERY_PNG)
	$(say) SHEET $@
	$(Q)build/contactsheet -w 256 $@ $(GALLERY_PNG)

gallery: $(GALLERY_PNG) $(POLYGON_PNG) gallery/index.png

# the generated scenes and bare renders stay: make must not delete and
# rebuild them (and so re-render every image) on each run
.SECONDARY: $(patsubst %,build/gallery/%.pov,$(NAMES)) $(patsubst %,build/gallery/%.png,$(NAMES)) \
            $(patsubst %,build/stamp/gallery/%.pov,$(NAMES)) $(LIB_SCAD:%=build/stamp/%) \
            $(LIB_INC:%=build/stamp/%) build/stamp/parts/pear_lower.inc build/stamp/parts/pear_upper.inc \
            $(POLYGON_PNG:gallery/%=build/stamp/gallery/%) build/stamp/gallery/fig1.png \
            $(SOLID_NAMES:%=build/stamp/solids/%.inc) $(SOLID_NAMES:%=build/solids/%.inc)

# ---- make install -----------------------------------------------------------
# The usual places under PREFIX (DESTDIR for staged installs):
#   bin/toricgen                       the generator; finds its templates in
#                                      share/toricgen/templates (compiled in)
#   share/toricgen/templates/          the scene templates
#   share/toricgen/openscad/           NAME.scad and the demos (their
#                                      use <../lib/NAME.scad> made use
#                                      <NAME.scad>): the folder to put on
#                                      OPENSCADPATH
#   share/toricgen/povray/             NAME.inc and toric.inc: for POV-Ray's
#                                      +L (Library_Path)
#   share/toricgen/specs/              the catalogue's specs, to start from
#   include/toricgen.h, lib/libtoricgen.a   the library
INSTALL ?= install
.PHONY: install
install: build/inst/toricgen build/libtoricgen.a lib
	$(say) INSTALL $(DESTDIR)$(PREFIX)
	$(Q)$(INSTALL) -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/include $(DESTDIR)$(PREFIX)/lib \
	  $(DESTDIR)$(DATADIR)/templates $(DESTDIR)$(DATADIR)/openscad $(DESTDIR)$(DATADIR)/povray \
	  $(DESTDIR)$(DATADIR)/specs
	$(Q)$(INSTALL) -m 755 build/inst/toricgen $(DESTDIR)$(PREFIX)/bin/toricgen
	$(Q)$(INSTALL) -m 644 gen/toricgen.h $(DESTDIR)$(PREFIX)/include/toricgen.h
	$(Q)$(INSTALL) -m 644 build/libtoricgen.a $(DESTDIR)$(PREFIX)/lib/libtoricgen.a
	$(Q)$(INSTALL) -m 644 $(wildcard templates/*.pov templates/*.inc) $(DESTDIR)$(DATADIR)/templates/
	$(Q)$(INSTALL) -m 644 $(LIB_SCAD) $(DESTDIR)$(DATADIR)/openscad/
	$(Q)for f in $(wildcard scenes/*.scad); do \
	  sed 's|<\.\./lib/|<|' "$$f" >"$(DESTDIR)$(DATADIR)/openscad/$${f##*/}" || exit 1; \
	done
	$(Q)$(INSTALL) -m 644 $(LIB_INC) templates/toric.inc $(DESTDIR)$(DATADIR)/povray/
	$(Q)$(INSTALL) -m 644 $(SPECS) $(DESTDIR)$(DATADIR)/specs/

include tools/tools.mk
include tests/tests.mk

clean:
	rm -rf build
