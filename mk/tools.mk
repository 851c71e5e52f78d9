# Host programs besides robot_sim: tools/*.cpp -> build/host/<name>, and the
# benchmarks host/bench/*.cpp -> build/host/bench/<name>.
TOOL_SRC := $(wildcard tools/*.cpp)
TOOL_BIN := $(patsubst tools/%.cpp,$(BUILD)/host/%,$(TOOL_SRC))
BENCH_SRC := $(wildcard host/bench/*.cpp)
BENCH_BIN := $(patsubst host/bench/%.cpp,$(BUILD)/host/bench/%,$(BENCH_SRC))

$(BUILD)/host/obj/tools/%.o: tools/%.cpp
	@mkdir -p $(@D)
	@echo "  HOST host $<"
	@$(HOST_CXX) $(HOST_STD) $(HOST_WARN) $(host.flags) $(HOST_INC) $(servo_fw.inc) $(SIMAVR_INC) -MMD -MP -c $< -o $@
$(BUILD)/host/%: $(BUILD)/host/obj/tools/%.o $(BUILD)/host/libfumanoid.a
	@echo "  LINK $@"
	@$(HOST_CXX) $(host.flags) $^ $(HOST_LIBS) -o $@
$(BUILD)/host/bench/%: $(BUILD)/host/obj/host/bench/%.o $(BUILD)/host/libfumanoid.a
	@mkdir -p $(@D)
	@echo "  LINK $@"
	@$(HOST_CXX) $(host.flags) $^ $(HOST_LIBS) -o $@
-include $(patsubst tools/%.cpp,$(BUILD)/host/obj/tools/%.d,$(TOOL_SRC))

tools: $(TOOL_BIN)

# make bench: each benchmark prints lines "RESULT <name> <value> <unit> <limit|null>";
# tools/bench.sh gathers them into a table and build/bench/results.json.
bench: deps
	@$(MAKE) --no-print-directory -j$(JOBS) avr host $(BENCH_BIN)
	@tools/bench.sh $(BUILD)/bench $(BENCH_BIN)

.PHONY: tools bench
-include mk/fuzz.mk

# make docs: the register maps, generated from the control tables.
docs: $(BUILD)/host/regmap
	$(BUILD)/host/regmap > docs/servo_fw_registers.md
	$(BUILD)/host/regmap io_fw > docs/io_fw_registers.md
	$(BUILD)/host/regmap vision_fw > docs/vision_fw_registers.md
.PHONY: docs
# Header dependencies of the programs' own objects.
-include $(patsubst host/bench/%.cpp,$(BUILD)/host/obj/host/bench/%.d,$(BENCH_SRC)) $(BUILD)/host/obj/host/robot_sim.d

# bench_shape measures host/shape against OpenCV: its own compile and link
# rules add OpenCV (deps-bench installs it; `make test` never builds this).
bench: deps-bench
OPENCV_CFLAGS = $(shell pkg-config --cflags opencv4 2>/dev/null)
OPENCV_LIBS = -lopencv_imgproc -lopencv_core
$(BUILD)/host/obj/host/bench/bench_shape.o: host/bench/bench_shape.cpp mk/host.mk
	@mkdir -p $(@D)
	@echo "  HOST host $<"
	@$(HOST_CXX) $(HOST_STD) $(HOST_WARN) $(host.flags) $(HOST_INC) $(OPENCV_CFLAGS) -MMD -MP -c $< -o $@
$(BUILD)/host/bench/bench_shape: $(BUILD)/host/obj/host/bench/bench_shape.o $(BUILD)/host/libfumanoid.a
	@mkdir -p $(@D)
	@echo "  LINK $@"
	@$(HOST_CXX) $(host.flags) $^ $(HOST_LIBS) $(OPENCV_LIBS) -o $@
