# Objects depend on this file: a change of flags here rebuilds them.
# The host build: the same firmware sources compiled for the PC, the host
# backend, the simulator and its models.
#   build/host/       -O2, for robot_sim, the tools and the benchmarks
#   build/host-asan/  ASan + UBSan, for the tests
HOST_CXX := g++
HOST_WARN := -Wall -Wextra -Werror
# Firmware and the mcu layer are C++14 on the host as on the AVR.
FW_STD := -std=c++14
HOST_STD := -std=c++17
HOST_INC := -I. -Imcu/host
SIMAVR_INC := -I/usr/include/simavr
SIMAVR_LIBS := -lsimavr -lelf
ODE_LIBS := -lode

host_flavours := host host-asan
# -O3 and link-time optimisation: the per-byte path crosses translation
# units (the firmware's receive entry, the slave, the parser); inlined, the
# bench of 20 servos runs about 35 % faster.
host.flags := -O3 -g -flto=auto
host-asan.flags := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined

MCU_HOST_SRC := $(wildcard mcu/host/*.cpp) $(wildcard mcu/dxl/*.cpp)
# host/<part>/*.cpp is library code; programs (with a main) are
# host/robot_sim.cpp, host/bench/*.cpp and tools/*.cpp.
HOST_LIB_SRC := $(filter-out host/bench/%,$(wildcard host/*/*.cpp))
# cm5_os's walking code (the Motion layer's kinematics) is plain C++14 with
# no HAL: it links into the host library as it is.
WALK_SRC := $(wildcard cm5_os/walk/*.cpp)
# cm5_os's kernel with its host port (os/host: threads as coroutines on the
# simulated MCU, docs/cm5_os.md), C++14 as on the AVR. Parts of cm5_os that
# run on both add their folders here.
# main.cpp is the image's set-up: on the host the firmware cm5_os_firmware.
CM5_OS_HOST_SRC := $(wildcard cm5_os/os/*.cpp) $(wildcard cm5_os/os/host/*.cpp) $(wildcard cm5_os/bus/*.cpp) \
  $(wildcard cm5_os/image/*.cpp) cm5_os/main.cpp
CM5_OS_HOST_INC := -Icm5_os -Icm5_os/os/host -Icm5_os/boards/cm5
# The world model, the team messages and the CSBP layers: C++14 target code
# that links into the host library as it is.
CM5_LIB_SRC := $(foreach d,world comm csbp,$(wildcard cm5_os/$(d)/*.cpp))

# Firmware variants on the host: a board's build renames the firmware's
# namespace so all of them link into one simulator (an RX-64 leg next to an
# RX-28 arm).
HOST_FW_VARIANTS := servo_fw servo_fw_rx28 servo_fw_rx64 io_fw vision_fw
servo_fw.host_defs :=
servo_fw_rx28.host_defs := -Dservo_fw=servo_fw_rx28
servo_fw_rx64.host_defs := -Dservo_fw=servo_fw_rx64
io_fw.host_defs :=
vision_fw.host_defs :=
# A variant's host sources when they differ from its AVR ones (<fw>.host_src).
vision_fw.host_src = $(wildcard vision_fw/*.cpp) $(wildcard vision_fw/host/*.cpp)

# $(call host_rules,flavour)
define host_rules
$(BUILD)/$(1)/obj/mcu/%.o: mcu/%.cpp mk/host.mk
	@mkdir -p $$(@D)
	@echo "  HOST $(1) $$<"
	@$(HOST_CXX) $(FW_STD) $(HOST_WARN) $$($(1).flags) $(HOST_INC) -MMD -MP -c $$< -o $$@
$(BUILD)/$(1)/obj/cm5_os/walk/%.o: cm5_os/walk/%.cpp mk/host.mk
	@mkdir -p $$(@D)
	@echo "  HOST $(1) $$<"
	@$(HOST_CXX) $(FW_STD) $(HOST_WARN) $$($(1).flags) $(HOST_INC) -MMD -MP -c $$< -o $$@
$(BUILD)/$(1)/obj/cm5_os/%.o: cm5_os/%.cpp mk/host.mk
	@mkdir -p $$(@D)
	@echo "  HOST $(1) $$<"
	@$(HOST_CXX) $(FW_STD) $(HOST_WARN) $$($(1).flags) $(HOST_INC) $(CM5_OS_HOST_INC) -MMD -MP -c $$< -o $$@
$(BUILD)/$(1)/obj/host/%.o: host/%.cpp mk/host.mk
	@mkdir -p $$(@D)
	@echo "  HOST $(1) $$<"
	@$(HOST_CXX) $(HOST_STD) $(HOST_WARN) $$($(1).flags) $(HOST_INC) $(SIMAVR_INC) -MMD -MP -c $$< -o $$@
$(1).mcu_obj := $$(patsubst %.cpp,$(BUILD)/$(1)/obj/%.o,$(MCU_HOST_SRC))
$(1).host_obj := $$(patsubst %.cpp,$(BUILD)/$(1)/obj/%.o,$(HOST_LIB_SRC))
$(1).walk_obj := $$(patsubst %.cpp,$(BUILD)/$(1)/obj/%.o,$(WALK_SRC))
$(1).cm5_obj := $$(patsubst %.cpp,$(BUILD)/$(1)/obj/%.o,$(CM5_OS_HOST_SRC))
$(1).cm5_lib_obj := $$(patsubst %.cpp,$(BUILD)/$(1)/obj/%.o,$(CM5_LIB_SRC))
$(1).fw_obj :=
$$(foreach v,$(HOST_FW_VARIANTS),$$(eval $$(call host_fw_rules,$(1),$$(v))))
$(BUILD)/$(1)/libfumanoid.a: $$($(1).mcu_obj) $$($(1).host_obj) $$($(1).walk_obj) $$($(1).cm5_obj) $$($(1).cm5_lib_obj) $$($(1).fw_obj)
	@rm -f $$@
	@ar rcs $$@ $$^
-include $$($(1).mcu_obj:.o=.d) $$($(1).host_obj:.o=.d) $$($(1).walk_obj:.o=.d) $$($(1).cm5_obj:.o=.d) $$($(1).cm5_lib_obj:.o=.d)
endef

# $(call host_fw_rules,flavour,variant): the variant's sources with its board.
define host_fw_rules
$(1).$(2).obj := $$(patsubst %.cpp,$(BUILD)/$(1)/obj/$(2)/%.o,$$(or $$($(2).host_src),$$($(2).src)))
$(1).fw_obj += $$($(1).$(2).obj)
$(BUILD)/$(1)/obj/$(2)/%.o: %.cpp mk/host.mk
	@mkdir -p $$(@D)
	@echo "  HOST $(1) $(2) $$<"
	@$(HOST_CXX) $(FW_STD) $(HOST_WARN) $$($(1).flags) $(HOST_INC) $$($(2).inc) $$($(2).host_defs) -MMD -MP -c $$< -o $$@
-include $$($(1).$(2).obj:.o=.d)
endef

$(foreach f,$(host_flavours),$(eval $(call host_rules,$(f))))

HOST_LIBS := $(SIMAVR_LIBS) $(ODE_LIBS) -lpng -lpthread -lutil

$(BUILD)/host/robot_sim: $(BUILD)/host/obj/host/robot_sim.o $(BUILD)/host/libfumanoid.a
	@echo "  LINK $@"
	@$(HOST_CXX) $(host.flags) $^ $(HOST_LIBS) -o $@

host: $(BUILD)/host/robot_sim

.PHONY: host
