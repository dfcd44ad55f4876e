# embedded/cross.mk - the test suite on emulated Cortex-M (QEMU MPS2 boards),
# and the library's footprint figures.  Included from the top Makefile:
#
#     include embedded/cross.mk
#
# Paths are relative to the repository root (run make there).
#
#   make cross-test         build the target tests and run them under QEMU:
#                             Cortex-M3  (mps2-an385, soft float, double):
#                               test_model test_roots test_ref
#                             Cortex-M4F (mps2-an386, hard float ABI):
#                               CROSS_M4F_REAL=double: test_model test_roots
#                               CROSS_M4F_REAL=float:  test_float firmware_estimator
#                                                      (+ CROSS_M4F_EXTRA)
#                           fails if any program fails, crashes or times out
#   make cross-build        build them only
#   make embedded-figures   .text/.rodata of the library, worst-case stack of
#                           gf_flow_solve, heap check, instructions per solve;
#                           printed and written to $(CROSS_B)/figures.txt
#   make cross-clean        remove $(CROSS_B)
#
# Needs gcc-arm-none-eabi, libnewlib-arm-none-eabi, qemu-system-arm (7.2 or
# later: semihosting exit codes) and python3 (figures only).

# (included anywhere, this file leaves the including Makefile's default goal alone)
CROSS_SAVED_GOAL := $(.DEFAULT_GOAL)

# ---- the one switch for the M4F float build ------------------------------
# double: the double tests on the M4F (software double; plumbing check);
# float:  (the default) the M4F runs the float build: tests/test_float.c (+ tests/ref_double.c)
#         and examples/firmware_estimator.c, and embedded-figures measures
#         the library with -DGRANFLOW_REAL=float.
CROSS_M4F_REAL ?= float
# more M4F programs in float mode (NAME from tests/, examples/ or embedded/)
CROSS_M4F_EXTRA ?=

# ---- tools and knobs -----------------------------------------------------
CROSS_B        ?= build/arm
CROSS_PREFIX   ?= arm-none-eabi-
CROSS_CC       ?= $(CROSS_PREFIX)gcc
CROSS_SIZE     ?= $(CROSS_PREFIX)size
CROSS_NM       ?= $(CROSS_PREFIX)nm
CROSS_OBJDUMP  ?= $(CROSS_PREFIX)objdump
CROSS_QEMU     ?= qemu-system-arm
CROSS_PYTHON   ?= /usr/bin/python3
CROSS_TIMEOUT  ?= 300
CROSS_OPT      ?= -Os
# the host's strict set (the top Makefile's STRICT), on the target too
CROSS_WARN     ?= -Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Wshadow -Werror
CROSS_CFLAGS   ?= -std=c99 $(CROSS_OPT) $(CROSS_WARN) -g -ffunction-sections -fdata-sections
CROSS_QEMU_FLAGS ?= -nographic -semihosting-config enable=on,target=native

CROSS_CPU_m3   = -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
CROSS_CPU_m4f  = -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
CROSS_BOARD_m3  = mps2-an385
CROSS_BOARD_m4f = mps2-an386
# the test programs pick their own type (test_float.c defines GRANFLOW_REAL
# float, ref_double.c beside it is the double reference); only the figures'
# library TU takes it from the command line
CROSS_REALDEF_double =
CROSS_REALDEF_float  = -DGRANFLOW_REAL=float

CROSS_TESTS_m3-double  = test_model test_roots test_ref
CROSS_TESTS_m4f-double = test_model test_roots
CROSS_TESTS_m4f-float  = test_float firmware_estimator $(CROSS_M4F_EXTRA)
# further translation units of a program (basenames; tests/, examples/, embedded/)
CROSS_EXTRA_test_float = ref_double

# variants <cpu>-<real>, each built in $(CROSS_B)/<variant>/
CROSS_M4F      = m4f-$(CROSS_M4F_REAL)
CROSS_VARIANTS = m3-double $(CROSS_M4F)

CROSS_RT_DEPS  = embedded/mps2-common.ld embedded/cross.mk
CROSS_LDFLAGS  = -nostartfiles --specs=rdimon.specs -Wl,--gc-sections -Lembedded

# ---- per-variant rules: $(call CROSS_VARIANT,variant,cpu) -----------------
define CROSS_VARIANT
$(CROSS_B)/$(1)/.dir:
	@mkdir -p $(CROSS_B)/$(1)/obj && touch $$@

$(CROSS_B)/$(1)/startup.o: embedded/startup.S embedded/cross.mk | $(CROSS_B)/$(1)/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) -g -c $$< -o $$@

$(CROSS_B)/$(1)/runtime.o: embedded/runtime.c embedded/cross.mk | $(CROSS_B)/$(1)/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_CFLAGS) -c $$< -o $$@

CROSS_RT_$(1) = $(CROSS_B)/$(1)/startup.o $(CROSS_B)/$(1)/runtime.o

# one object per source, with its header dependencies (-MMD)
$(CROSS_B)/$(1)/obj/%.o: tests/%.c embedded/cross.mk | $(CROSS_B)/$(1)/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_CFLAGS) -MMD -MP -Itests -I. -c $$< -o $$@
$(CROSS_B)/$(1)/obj/%.o: examples/%.c embedded/cross.mk | $(CROSS_B)/$(1)/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_CFLAGS) -MMD -MP -Itests -I. -c $$< -o $$@
$(CROSS_B)/$(1)/obj/%.o: embedded/%.c embedded/cross.mk | $(CROSS_B)/$(1)/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_CFLAGS) -MMD -MP -Itests -I. -c $$< -o $$@

$(CROSS_B)/$(1)/%.elf: $(CROSS_B)/$(1)/obj/%.o $$(CROSS_RT_$(1)) embedded/$(CROSS_BOARD_$(2)).ld \
        $(CROSS_RT_DEPS)
	$(CROSS_CC) $(CROSS_CPU_$(2)) $$< $$(patsubst %,$(CROSS_B)/$(1)/obj/%.o,$$(CROSS_EXTRA_$$*)) \
	    $$(CROSS_RT_$(1)) -o $$@ $(CROSS_LDFLAGS) -T embedded/$(CROSS_BOARD_$(2)).ld \
	    -Wl,-Map=$$@.map -lm

CROSS_ELFS_$(1) = $$(patsubst %,$(CROSS_B)/$(1)/%.elf,$$(CROSS_TESTS_$(1)))
# board:elf pairs for embedded/run-qemu.sh
CROSS_RUNS_$(1) = $$(patsubst %,$(CROSS_BOARD_$(2)):%,$$(CROSS_ELFS_$(1)))
endef

$(eval $(call CROSS_VARIANT,m3-double,m3))
$(eval $(call CROSS_VARIANT,$(CROSS_M4F),m4f))

# programs with more than one translation unit
$(foreach v,$(CROSS_VARIANTS),$(foreach p,$(CROSS_TESTS_$(v)),$(if $(CROSS_EXTRA_$(p)),\
    $(eval $(CROSS_B)/$(v)/$(p).elf: $(patsubst %,$(CROSS_B)/$(v)/obj/%.o,$(CROSS_EXTRA_$(p)))))))

-include $(wildcard $(CROSS_B)/*/obj/*.d)

CROSS_ELFS = $(foreach v,$(CROSS_VARIANTS),$(CROSS_ELFS_$(v)))
# the objects are intermediate (reached through pattern rules): keep them
CROSS_OBJS = $(foreach v,$(CROSS_VARIANTS),$(patsubst %,$(CROSS_B)/$(v)/obj/%.o,\
    $(CROSS_TESTS_$(v)) $(foreach p,$(CROSS_TESTS_$(v)),$(CROSS_EXTRA_$(p)))))
.SECONDARY: $(CROSS_OBJS)
CROSS_RUNS = $(foreach v,$(CROSS_VARIANTS),$(CROSS_RUNS_$(v)))

.PHONY: cross-test cross-build cross-clean embedded-figures

cross-build: $(CROSS_ELFS)

cross-test: $(CROSS_ELFS)
	@CROSS_QEMU='$(CROSS_QEMU)' CROSS_QEMU_FLAGS='$(CROSS_QEMU_FLAGS)' \
	    CROSS_TIMEOUT='$(CROSS_TIMEOUT)' sh embedded/run-qemu.sh $(CROSS_RUNS)

cross-clean:
	rm -rf $(CROSS_B)

# ---- embedded-figures -----------------------------------------------------
# Per variant (M3 double, M4F $(CROSS_M4F_REAL)), in $(CROSS_B)/<variant>/fig/:
#   gf_lib.o    embedded/fig_lib.c: the library alone (GRANFLOW_IMPLEMENTATION),
#               -fstack-usage -fcallgraph-info=su -> gf_lib.su, gf_lib.ci
#   fw.elf      embedded/fig_main.c (calls only the 9 firmware functions) +
#               gf_lib.o + startup.o, no stdio, --gc-sections, -Wl,-Map
#   base.elf    the same main with the calls compiled out (-DGF_FIG_BASELINE)
#   fig_count.elf embedded/fig_count.c: instructions per gf_flow_solve, run
#               under qemu -icount shift=0 (1 instruction = 1 ns of virtual time)
CROSS_FIG_VARIANTS = m3-double $(CROSS_M4F)
CROSS_FIG_CFLAGS = -std=c99 $(CROSS_OPT) $(CROSS_WARN) -ffunction-sections -fdata-sections

define CROSS_FIG
$(CROSS_B)/$(1)/fig/.dir:
	@mkdir -p $(CROSS_B)/$(1)/fig && touch $$@

$(CROSS_B)/$(1)/fig/gf_lib.o: embedded/fig_lib.c granflow.h embedded/cross.mk | $(CROSS_B)/$(1)/fig/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_FIG_CFLAGS) $(CROSS_REALDEF_$(3)) -I. \
	    -fstack-usage -fcallgraph-info=su -c $$< -o $$@

$(CROSS_B)/$(1)/fig/fig_main.o: embedded/fig_main.c granflow.h embedded/cross.mk | $(CROSS_B)/$(1)/fig/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_FIG_CFLAGS) $(CROSS_REALDEF_$(3)) -I. -c $$< -o $$@

$(CROSS_B)/$(1)/fig/fig_base.o: embedded/fig_main.c granflow.h embedded/cross.mk | $(CROSS_B)/$(1)/fig/.dir
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_FIG_CFLAGS) $(CROSS_REALDEF_$(3)) -I. -DGF_FIG_BASELINE \
	    -c $$< -o $$@

$(CROSS_B)/$(1)/fig/fw.elf: $(CROSS_B)/$(1)/fig/fig_main.o $(CROSS_B)/$(1)/fig/gf_lib.o \
        $(CROSS_B)/$(1)/startup.o embedded/$(CROSS_BOARD_$(2)).ld $(CROSS_RT_DEPS)
	$(CROSS_CC) $(CROSS_CPU_$(2)) -nostartfiles -Wl,--gc-sections -Lembedded \
	    -T embedded/$(CROSS_BOARD_$(2)).ld $(CROSS_B)/$(1)/startup.o \
	    $(CROSS_B)/$(1)/fig/fig_main.o $(CROSS_B)/$(1)/fig/gf_lib.o \
	    -Wl,-Map=$$@.map -lm -lc -lgcc -o $$@

$(CROSS_B)/$(1)/fig/base.elf: $(CROSS_B)/$(1)/fig/fig_base.o \
        $(CROSS_B)/$(1)/startup.o embedded/$(CROSS_BOARD_$(2)).ld $(CROSS_RT_DEPS)
	$(CROSS_CC) $(CROSS_CPU_$(2)) -nostartfiles -Wl,--gc-sections -Lembedded \
	    -T embedded/$(CROSS_BOARD_$(2)).ld $(CROSS_B)/$(1)/startup.o \
	    $(CROSS_B)/$(1)/fig/fig_base.o -Wl,-Map=$$@.map -lm -lc -lgcc -o $$@

# measured code = the very object measured above: gf_lib.o, linked in
$(CROSS_B)/$(1)/fig_count.elf: embedded/fig_count.c $(CROSS_B)/$(1)/fig/gf_lib.o $$(CROSS_RT_$(1)) \
        embedded/$(CROSS_BOARD_$(2)).ld $(CROSS_RT_DEPS)
	$(CROSS_CC) $(CROSS_CPU_$(2)) $(CROSS_CFLAGS) $(CROSS_REALDEF_$(3)) -I. $$< \
	    $(CROSS_B)/$(1)/fig/gf_lib.o $$(CROSS_RT_$(1)) -o $$@ $(CROSS_LDFLAGS) \
	    -T embedded/$(CROSS_BOARD_$(2)).ld -Wl,-Map=$$@.map -lm

$(CROSS_B)/$(1)/fig/figures.txt: $(CROSS_B)/$(1)/fig/fw.elf $(CROSS_B)/$(1)/fig/base.elf \
        $(CROSS_B)/$(1)/fig_count.elf embedded/figures.py
	$(CROSS_PYTHON) embedded/figures.py --variant '$(1)' --cpu '$(CROSS_CPU_$(2))' \
	    --dir $(CROSS_B)/$(1)/fig --count-elf $(CROSS_B)/$(1)/fig_count.elf \
	    --board $(CROSS_BOARD_$(2)) --qemu '$(CROSS_QEMU)' --timeout $(CROSS_TIMEOUT) \
	    --nm $(CROSS_NM) --size $(CROSS_SIZE) --objdump $(CROSS_OBJDUMP) > $$@.tmp \
	    || { cat $$@.tmp; rm -f $$@.tmp; exit 1; }
	@mv $$@.tmp $$@
endef

$(eval $(call CROSS_FIG,m3-double,m3,double))
$(eval $(call CROSS_FIG,$(CROSS_M4F),m4f,$(CROSS_M4F_REAL)))

embedded-figures: $(foreach v,$(CROSS_FIG_VARIANTS),$(CROSS_B)/$(v)/fig/figures.txt)
	@{ echo "granflow embedded figures ($(CROSS_CC) $(CROSS_OPT), $$($(CROSS_CC) -dumpversion))"; \
	   for v in $(CROSS_FIG_VARIANTS); do echo; cat $(CROSS_B)/$$v/fig/figures.txt; done; } \
	    > $(CROSS_B)/figures.txt
	@cat $(CROSS_B)/figures.txt

.DEFAULT_GOAL := $(CROSS_SAVED_GOAL)
