# make flash-<fw> PROGRAMMER=usbasp PORT=usb: avrdude over ISP, fuses first,
# with each image's part and fuses from mk/avr.mk (docs/flashing.md: every
# board's header and its fuses bit by bit). AVRDUDE_FLAGS adds options, e.g.
# -B 10 for a slow ISP clock: a new chip runs at 1 MHz from its RC
# oscillator until these fuses select the crystal.
PROGRAMMER ?= usbasp
PORT ?= usb
AVRDUDE_FLAGS ?=
# avrdude verifies what it wrote; a failed write leaves the chip erased,
# never locked (no ISP lock bits are set), so ISP can always flash it again.
# An image's lock byte (<fw>.lock, vision_fw's boot lock) goes after the
# flash: the chip erase before the flash clears it.
flash-%:
	@test -n "$($*.mcu)" || { echo "flash: no firmware '$*' (one of: $(FIRMWARES))" >&2; exit 2; }
	@command -v avrdude >/dev/null || { echo "flash: avrdude is missing: make deps" >&2; exit 2; }
	@$(MAKE) --no-print-directory $(AVR_DIR)/$*.hex
	avrdude -p $($*.mcu) -c $(PROGRAMMER) -P $(PORT) $(AVRDUDE_FLAGS) $($*.fuses) -U flash:w:$(AVR_DIR)/$*.hex:i $($*.lock)
