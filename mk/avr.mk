rparen := )
# The AVR images: build/avr/<fw>.elf, .hex (flash) and .eep (EEPROM).
AVR_CXX := avr-g++
AVR_OBJCOPY := avr-objcopy
AVR_SIZE := avr-size
AVR_CXXFLAGS := -std=gnu++14 -Os -flto -fno-exceptions -fno-rtti -fno-threadsafe-statics \
  -ffunction-sections -fdata-sections -Wall -Wextra -Werror -DF_CPU=16000000UL -I.
# -flto: the receive entry point inlines into the UART interrupt (turnaround)
# and the image shrinks by an eighth. LTO generates the code at the link, so
# the link needs -ffunction-sections too, or --gc-sections finds one .text
# and keeps what nothing calls (vision_fw: 34 B).
AVR_LDFLAGS := -Os -flto -ffunction-sections -fdata-sections -Wl,--gc-sections
AVR_DIR := $(BUILD)/avr

MCU_AVR_SRC := $(wildcard mcu/avr/*.cpp) $(wildcard mcu/dxl/*.cpp)
SERVO_SRC := $(wildcard servo_fw/*.cpp)
IO_SRC := $(wildcard io_fw/*.cpp)
# vision_fw's camera backend: vision_fw/avr on the chip, vision_fw/host on the PC.
VISION_SRC := $(wildcard vision_fw/*.cpp) $(wildcard vision_fw/avr/*.cpp)

# Each image: name, MCU, flash budget, RAM budget, sources, include dirs, fuses.
# The servo and IO boards: an ATmega8 @16 MHz with 8 KB flash and 1 KB RAM.
# Fuses: low 0x3F = 16 MHz crystal (CKSEL 1111, SUT 11), brown-out detection
# on at 4.0 V; high 0xC7 = SPI programming on, CKOPT (full-swing oscillator
# above 8 MHz), EESAVE (a reflash keeps the device's ID and settings), no
# bootloader, reset pin kept.
ATMEGA8_FUSES := -U lfuse:w:0x3f:m -U hfuse:w:0xc7:m
# $(call atmega8_image,name,sources,include flags)
define atmega8_image
$(1).mcu := atmega8
$(1).asm :=
$(1).ldflags :=
$(1).flash := 8192
$(1).ram := 1024
$(1).src := $(2)
$(1).inc := $(3)
$(1).fuses := $(ATMEGA8_FUSES)
endef

# The CM5 (thesis 3.2.1): an ATmega128 @16 MHz, 128 KB flash, 4 KB RAM.
# Fuses: low 0x3F as the ATmega8's; high 0xC7 = JTAG off (PF4-7 free), SPI
# programming on, CKOPT, EESAVE, no bootloader; extended 0xFF = not in
# ATmega103 compatibility mode, watchdog under software control. ISP
# flashing erases ROBOTIS's serial bootloader.
ATMEGA128_FUSES := -U lfuse:w:0x3f:m -U hfuse:w:0xc7:m -U efuse:w:0xff:m
# $(call atmega128_image,name,sources,include flags)
define atmega128_image
$(1).mcu := atmega128
$(1).asm :=
$(1).ldflags :=
$(1).flash := 131072
$(1).ram := 4096
$(1).src := $(2)
$(1).inc := $(3)
$(1).fuses := $(ATMEGA128_FUSES)
endef

# servo_fw is the AX-12 build; the RX boards differ only in their board
# header. io_fw is the IO board (thesis 3.2.6). vision_fw is the vision
# module (thesis 10): its 4 KB colour LUT counts in its flash.
FIRMWARES := servo_fw servo_fw_rx28 servo_fw_rx64 io_fw vision_fw vision_fw_edges vision_grid_bench boot_spm_test vision_edges_bench cm5_os cm5_os_test cm5_csbp
$(eval $(call atmega8_image,servo_fw,$(SERVO_SRC),-Iservo_fw -Iservo_fw/boards/ax12))
$(eval $(call atmega8_image,servo_fw_rx28,$(SERVO_SRC),-Iservo_fw -Iservo_fw/boards/rx28))
$(eval $(call atmega8_image,servo_fw_rx64,$(SERVO_SRC),-Iservo_fw -Iservo_fw/boards/rx64))
$(eval $(call atmega8_image,io_fw,$(IO_SRC),-Iio_fw -Iio_fw/boards/gpio))
# The vision module's flash (docs/vision_fw.md, "Memory map"): the firmware
# below 0x1700, the LUT block 0x1700-0x1EFF (32 pages, the section
# .flash_block: what self-programming may rewrite) and the boot section
# 0x1F00-0x1FFF (BOOTSZ 11, the section .boot: the SPM routine,
# mcu/avr/boot_spm.S). The linker refuses an image whose firmware reaches
# the block (overlapping sections).
VISION_FLASH_BLOCK := -DMCU_FLASH_BLOCK_START=0x1700 -DMCU_FLASH_BLOCK_SIZE=0x800
VISION_FLASH_LAYOUT := -Wl,--section-start=.flash_block=0x1700 -Wl,--section-start=.boot=0x1f00
# The vision module takes short packets in: an 8-byte receive ring (RAM; its
# parser runs a little behind back-to-back bytes, docs/vision_fw.md). Both
# images (vision_fw and vision_fw_edges below) have it.
VISION_INC := -Ivision_fw -Ivision_fw/boards/camera -DMCU_RX_RING_SIZE=8 -DMCU_TICK_HZ=250 -DMCU_UART_ARMED=0 -DMCU_UART_SKIP=1 $(VISION_FLASH_BLOCK)
$(eval $(call atmega8_image,vision_fw,$(VISION_SRC),$(VISION_INC)))
vision_fw.asm := mcu/avr/boot_spm.S
vision_fw.ldflags := $(VISION_FLASH_LAYOUT)
# vision_fw_edges: the same module built from the same sources with the
# edge clustering instead of region growing and the grid (the one image
# has no room for it: docs/vision_fw.md "The edges on the bus"); the same
# board, bootloader, memory map, fuses and lock byte (vision_fw/variant.hpp).
$(eval $(call atmega8_image,vision_fw_edges,$(VISION_SRC),$(VISION_INC) -DVISION_FW_EDGES=1))
vision_fw_edges.asm := mcu/avr/boot_spm.S
vision_fw_edges.ldflags := $(VISION_FLASH_LAYOUT)
# The vision module's boot section holds the SPM routine; BLB1 mode 2 (lock
# byte 0xEF: BLB11 programmed) keeps SPM off the boot section itself. The
# lock byte goes after the flash (a chip erase clears it; ISP is not
# locked: LB1 and LB2 stay unprogrammed). docs/flashing.md.
vision_fw.lock := -U lock:w:0xef:m
vision_fw_edges.lock := $(vision_fw.lock)
# vision_grid_bench: vision_fw's region and grid frames in turn without the
# bus slave, for the grid's cycles in simavr (tests/avr/vision_grid_bench).
VISION_FRAMES_SRC := $(addprefix vision_fw/,frames.cpp regions.cpp grid.cpp colour_lut.cpp) $(wildcard vision_fw/avr/*.cpp)
$(eval $(call atmega8_image,vision_grid_bench,tests/avr/vision_grid_bench/main.cpp $(VISION_FRAMES_SRC),-Ivision_fw -Ivision_fw/boards/camera $(VISION_FLASH_BLOCK)))
vision_grid_bench.ldflags := $(VISION_FLASH_LAYOUT)
# boot_spm_test: vision_fw's boot-section SPM routine and flash layout asked
# to program every page of the flash (tests/avr/boot_spm_test).
$(eval $(call atmega8_image,boot_spm_test,tests/avr/boot_spm_test/main.cpp,-Itests/avr/boot_spm_test -Ivision_fw/boards/camera $(VISION_FLASH_BLOCK)))
boot_spm_test.asm := mcu/avr/boot_spm.S
boot_spm_test.ldflags := $(VISION_FLASH_LAYOUT)
# vision_edges_bench: vision_fw's edge clustering on the camera's stream in
# simavr, an ATmega128 test image (tests/avr/vision_edges_bench/main.cpp).
$(eval $(call atmega128_image,vision_edges_bench,tests/avr/vision_edges_bench/main.cpp vision_fw/edges.cpp vision_fw/avr/edge_scan.cpp,-Ivision_fw -Itests/avr/cm5_board))
# cm5_os (docs/cm5_os.md); cm5_os_test is the scheduler's test image for
# simavr (tests/avr/cm5_os_test: the scenario is read from port A at reset).
# os/ is the portable kernel, os/avr its AVR port (os/host the host's, mk/host.mk).
CM5_OS_SRC := $(wildcard cm5_os/os/*.cpp) $(wildcard cm5_os/os/avr/*.cpp)
CM5_BUS_SRC := $(wildcard cm5_os/bus/*.cpp)
CM5_OS_INC := -Icm5_os -Icm5_os/os/avr -Icm5_os/boards/cm5
# The flashable image adds the user interface (cm5_os/image: the terminal,
# the station, the panel, the CSBP planner) and the console UART (USART1).
CM5_IMAGE_SRC := $(wildcard cm5_os/image/*.cpp) $(foreach d,world comm csbp,$(wildcard cm5_os/$(d)/*.cpp)) mcu/avr/console/console.cpp
$(eval $(call atmega128_image,cm5_os,cm5_os/main.cpp $(CM5_OS_SRC) $(CM5_BUS_SRC) $(CM5_IMAGE_SRC),$(CM5_OS_INC)))
# walk_kin_test: the leg kinematics in fixed point and float on the
# ATmega128 for simavr (tests/avr/walk_kin_test, docs/kinematics.md).
WALK_KIN_SRC := $(addprefix cm5_os/walk/,dh.cpp pieper.cpp pik.cpp fixed.cpp)
$(eval $(call atmega128_image,walk_kin_test,$(wildcard tests/avr/walk_kin_test/*.cpp) $(WALK_KIN_SRC),-Icm5_os -Itests/avr/cm5_board -Itests/avr/walk_kin_test))
FIRMWARES += walk_kin_test
# walk_engine_bench: the walking engine's control cycle in Fix16 (Q15.16) on
# the ATmega128 for simavr (tests/avr/walk_engine_bench, docs/walking.md).
$(eval $(call atmega128_image,walk_engine_bench,tests/avr/walk_engine_bench/main.cpp $(WALK_KIN_SRC) cm5_os/walk/fix16.cpp cm5_os/walk/walk_engine.cpp cm5_os/walk/stance_angle.cpp,-Icm5_os -Itests/avr/cm5_board -Itests/avr/walk_engine_bench))
FIRMWARES += walk_engine_bench
$(eval $(call atmega128_image,cm5_os_test,$(wildcard tests/avr/cm5_os_test/*.cpp) $(CM5_OS_SRC),$(CM5_OS_INC) -Itests/avr/cm5_os_test))
# cm5_csbp: the world model, team station and CSBP engines on the OS's
# threads (tests/avr/cm5_csbp), for simavr and make size.
CM5_CSBP_SRC := $(foreach d,world comm csbp,$(wildcard cm5_os/$(d)/*.cpp))
$(eval $(call atmega128_image,cm5_csbp,$(wildcard tests/avr/cm5_csbp/*.cpp) $(CM5_OS_SRC) $(CM5_CSBP_SRC),$(CM5_OS_INC) -Itests/avr/cm5_csbp))

define avr_image
$(1).obj := $$(patsubst %.cpp,$(AVR_DIR)/$(1)/%.o,$$($(1).src) $(MCU_AVR_SRC)) $$(patsubst %.S,$(AVR_DIR)/$(1)/%.o,$$($(1).asm))
$(AVR_DIR)/$(1)/%.o: %.cpp mk/avr.mk
	@mkdir -p $$(@D)
	@echo "  AVR  $(1) $$<"
	@$(AVR_CXX) $(AVR_CXXFLAGS) -mmcu=$$($(1).mcu) -Imcu/avr $$($(1).inc) -MMD -MP -c $$< -o $$@
$(AVR_DIR)/$(1)/%.o: %.S mk/avr.mk
	@mkdir -p $$(@D)
	@echo "  AVR  $(1) $$<"
	@$(AVR_CXX) -mmcu=$$($(1).mcu) $$($(1).inc) -MMD -MP -c $$< -o $$@
$(AVR_DIR)/$(1).elf: $$($(1).obj)
	$(AVR_CXX) -mmcu=$$($(1).mcu) $(AVR_LDFLAGS) $$($(1).ldflags) $$^ -o $$@
$(AVR_DIR)/$(1).hex: $(AVR_DIR)/$(1).elf
	$(AVR_OBJCOPY) -O ihex -R .eeprom -R .mmcu -R .fuse -R .lock $$< $$@
-include $$($(1).obj:.o=.d)
endef
$(foreach fw,$(FIRMWARES),$(eval $(call avr_image,$(fw))))

AVR_IMAGES := $(foreach fw,$(FIRMWARES),$(AVR_DIR)/$(fw).elf $(AVR_DIR)/$(fw).hex)

# The backend for the ATmega128 alone, with the test board header (cm5_os
# links it with its own board).
M128_OBJ := $(patsubst %.cpp,$(AVR_DIR)/atmega128/%.o,$(MCU_AVR_SRC))
$(AVR_DIR)/atmega128/%.o: %.cpp mk/avr.mk
	@mkdir -p $(@D)
	@echo "  AVR  atmega128 $<"
	@$(AVR_CXX) $(AVR_CXXFLAGS) -mmcu=atmega128 -Imcu/avr -Itests/avr/cm5_board -MMD -MP -c $< -o $@
-include $(M128_OBJ:.o=.d)

# cm5_os/walk (the kinematics) is not in an image yet: compiled for the
# ATmega128 so that it stays freestanding C++14 that avr-gcc 5.4 accepts.
WALK_AVR_OBJ := $(patsubst %.cpp,$(AVR_DIR)/atmega128/%.o,$(wildcard cm5_os/walk/*.cpp))
-include $(WALK_AVR_OBJ:.o=.d)
avr: $(AVR_IMAGES) $(M128_OBJ) $(WALK_AVR_OBJ)

# make size: flash = .text + .data (+ vision_fw's LUT block and boot
# section, shown apart too), RAM = .data + .bss + .noinit (static
# RAM; the stack comes on top: see the simavr high-water mark in make bench).
size: $(AVR_IMAGES)
	@fail=0; \
	for fw in $(FIRMWARES); do \
	  case $$fw in $(foreach fw,$(FIRMWARES),$(fw)$(rparen) budget=$($(fw).flash):$($(fw).ram):$($(fw).mcu);;) esac; \
	  IFS=: read flash_budget ram_budget mcu <<< "$$budget"; \
	  read flash ram boot_over parts < <($(AVR_SIZE) -A $(AVR_DIR)/$$fw.elf | awk '$$1==".text"{t=$$2} $$1==".data"{d=$$2} $$1==".bss"{b=$$2} $$1==".noinit"{n=$$2} $$1==".flash_block"{f=$$2} $$1==".boot"{o=$$2} END{print t+d+f+o, d+b+n, (o > 256), (f+o ? " (text+data " t+d ", LUT block " f+0 (o ? ", boot " o "/256" : "") ")" : "")}'); \
	  note=""; if [ $$flash -gt $$flash_budget ] || [ $$ram -gt $$ram_budget ] || [ $$boot_over = 1 ]; then note=" OVER BUDGET"; fail=1; fi; \
	  echo "$$fw $$mcu flash=$$flash/$$flash_budget ram=$$ram/$$ram_budget$${parts:+ $$parts}$$note"; \
	done; exit $$fail

# make flash-<fw>: mk/flash.mk, with the fuses above.

.PHONY: avr size
