# The portability matrix (issue #7): gcc and clang; -O0, -O2, -O3; C99, C11,
# C17, C++11, C++17; x86-64 and 32-bit SSE2; with and without FMA
# contraction; double and float builds.  Every configuration builds
# tests/dump.c and the fast test programs under the strict warning flags and
# runs them; the dumps must be bit-identical across -O levels and language
# standards for a given compiler, target and contraction setting.  It also
# checks that the builds the header refuses (x87 excess precision,
# -ffast-math and friends) fail with the header's message, and that a
# -ffast-math caller links with a normally compiled implementation.
# Everything goes to build/matrix/ (MATRIX.txt is the full report).
# About 4-5 minutes on 2 cores; GF_MATRIX_JOBS sets the parallelism,
# GF_MATRIX_ONLY=REGEX runs only the configurations whose name matches.
#
# This fragment is included before the Makefile's first rule: keep its rule
# from becoming the default goal.
GF_MATRIX_SAVED_GOAL := $(.DEFAULT_GOAL)

.PHONY: matrix
matrix:
	bash tests/matrix.sh

.DEFAULT_GOAL := $(GF_MATRIX_SAVED_GOAL)
