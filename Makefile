# FUmanoid firmware family: one Makefile for every firmware, the host build,
# the tests and the tools. `make help` lists the targets.
#
#   make deps      install the Debian packages (as root; else print the line)
#   make           every firmware for its MCU (build/avr) and for the host
#   make test      all tests; last line "N passed, N failed"
#   make size      flash and RAM of each firmware against its budget
#   make bench     benchmarks -> build/bench/results.json
#   make sim       the main simulation job -> build/sim/
#   make fuzz      libFuzzer on the protocol core, bounded time
#   make docs      regenerate the register maps in docs/
#   make flash-<fw> PROGRAMMER=usbasp PORT=usb   flash over ISP with avrdude

.DEFAULT_GOAL := all
SHELL := /bin/bash
BUILD := build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

include mk/deps.mk
include mk/avr.mk
include mk/flash.mk
include mk/host.mk
include mk/tests.mk
include mk/tools.mk
include mk/sim.mk

all: avr host

help:
	@sed -n 's/^#   //p' Makefile

clean:
	rm -rf $(BUILD)

.PHONY: all help clean
