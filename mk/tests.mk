# make test: three tiers, each a googletest binary built with ASan + UBSan.
#   unit      modules on the host with fake time (tests/unit)
#   firmware  firmware linked against the host bus and models (tests/firmware)
#   simavr    the real .elf images in simavr (tests/simavr)
TEST_TIERS := unit firmware simavr
TEST_DIR := $(BUILD)/host-asan/tests
GTEST_LIBS := -lgtest -lgtest_main -lpthread
# Eigen (header only) is the tests' reference for the kinematics, never in firmware.
EIGEN_INC := -I/usr/include/eigen3

define test_tier
$(1).test_src := $$(wildcard tests/$(1)/*.cpp)
$(1).test_obj := $$(patsubst %.cpp,$(BUILD)/host-asan/obj/%.o,$$($(1).test_src))
$(BUILD)/host-asan/obj/tests/$(1)/%.o: tests/$(1)/%.cpp
	@mkdir -p $$(@D)
	@echo "  TEST $$<"
	@$(HOST_CXX) $(HOST_STD) $(HOST_WARN) $(host-asan.flags) $(HOST_INC) -Itests $(servo_fw.inc) $(CM5_OS_HOST_INC) $(SIMAVR_INC) $(EIGEN_INC) -MMD -MP -c $$< -o $$@
$(TEST_DIR)/$(1)_tests: $$($(1).test_obj) $(BUILD)/host-asan/libfumanoid.a
	@mkdir -p $$(@D)
	@echo "  LINK $$@"
	@$(HOST_CXX) $(host-asan.flags) $$^ $(HOST_LIBS) $(GTEST_LIBS) -o $$@
-include $$($(1).test_obj:.o=.d)
endef
$(foreach t,$(TEST_TIERS),$(eval $(call test_tier,$(t))))

TEST_BINARIES := $(foreach t,$(TEST_TIERS),$(TEST_DIR)/$(t)_tests)

# The simavr tier loads the images from build/avr; the docs test compares
# docs/ with what tools/regmap generates.
test: deps
	@$(MAKE) --no-print-directory -j$(JOBS) avr host $(TEST_BINARIES) tools
	@tools/run_tests.sh $(TEST_BINARIES)

.PHONY: test
