# make sim: the main simulation job. The attacker (docs/playing.md) first:
# cm5_os's planner finds the ball and kicks it into the yellow goal. Then the 2009 FUmanoid on the field in ODE
# with its 22 servos and two IO boards on one bus, commanded only by
# Dynamixel packets (host/sim/robot_script.hpp): standing, then the scripted
# sequence (squat, lean, stand on one leg) with a push at the end, on the
# host backend; the walking engine walking (walk.args below); the scripted
# sequence with every device's real AVR image in simavr; and the servo
# bench. Report in build/sim/.
SIM_DIR := $(BUILD)/sim
SIM_DEVICES := --device servo:1 --device servo:2:rx28 --device servo:3:rx64
SIM_ROBOT := $(BUILD)/host/robot_sim --world field --robot fumanoid2009
SIM_QUIET := grep -av '^Loaded\|^skipping'

# make sim SCENARIO=frontal|walker|ode_walker|models: a model of the thesis's
# analysis instead (host/analysis, tools/walking_models.cpp,
# docs/walking_models.md): its PNG, CSV and JSON in build/sim/.
MODEL_SCENARIOS := frontal walker ode_walker models
# make sim SCENARIO=walk|walk_open|...: the walking engine on the robot
# (docs/walking.md, "Figures"), its summary, log and plots (walk_com_feet.png,
# walk_com_lag.png, walk_stance_angle.png, walk_ankle.png,
# walk_leg_length.png, walk_stance_length.png, walk_energy.png,
# walk_steps.png) in build/sim/<scenario>/:
#   walk       --vx 0.45 for 20 s, the default walk (figs. 7.9, 7.10, 7.14)
#   walk_open  the same for 25 s with the step timing open loop (fig. 7.8:
#              it falls over backwards at 19.9 s)
#   walk_push  --vx 0.3 and a 2 N s burst from behind at 5 s, eq. 7.29 alone
#              answering it: the catches off (sag_tilt=0,catch_tilt=0; fig.
#              7.12)
#   walk_energy  the same with the energy-feedback step length control
#              (step_control=energy, fig. 7.11; walk_energy.png)
#   walk_const_step  --vx 0.3 for 10 s, eq. 7.29 in full with a constant
#              step time (no contact sync) on the narrow walk
#              (width=0,catch_tilt=0): fig. 7.13's deficiencies (walk_steps.png,
#              the summary's steps_unlanded and step_length_change_mean_m)
#   walk_step_sync  the same with the contact sync: fig. 7.13's remedy
#   walk_push_matrix  tools/walk_push_matrix.sh: 2 and 4 N s from four sides
#              at five phases, survived/total per impulse (WALK_SET=... adds
#              --walk-set, e.g. upright=0.5,push_tilt=0.14; PUSH_FRAME=robot
#              pushes along the robot's heading, not the field's axes)
WALK_SCENARIOS := walk walk_open walk_push walk_energy walk_const_step walk_step_sync
# make sim SCENARIO=penalty|play_seeds: the attacker (docs/playing.md)
#   penalty     the ball on the penalty mark (1.8 m before the yellow goal,
#               KidSize 2009), the robot 0.6 m behind it facing the goal; the
#               report in build/sim/penalty/
#   play_seeds  tools/play_seeds.sh: seeds 1..10 (SEEDS=N), 120 s each,
#               each seed's result and "scored K/N" (issue 8's figure)
PLAY_SCENARIOS := penalty
penalty.args = --controller attacker --seed $(SEED) --duration 120 --ball 1.2,0 --start 0.6,0,0
SEEDS ?= 10
# make sim SCENARIO=keeper|2v2: several robots on one field (robot_sim
# --match, docs/playing.md), each on its own bus with its own 24 devices and
# cm5_os planner; summary.json (the score, each robot's figures) and
# field.png (every robot's path) in build/sim/<scenario>/:
#   keeper  the attacker (from SEED) against a goalkeeper in the yellow goal
#   2v2     two teams of two, team messages over loopback UDP, the game
#           server's start and stop
MATCH_SCENARIOS := keeper 2v2
keeper.args = --match keeper --seed $(SEED) --duration 120
2v2.args = --match 2v2 --seed $(SEED) --duration 120
# The default scenario (docs/playing.md): cm5_os's planner plays the
# Attacker on the camera's view; the run ends at the goal or after 120 s.
# make sim SEED=N draws another start (host/sim/play_start.hpp).
SEED ?= 1
play.args := --controller attacker --seed $(SEED) --duration 120
walk.args := --vx 0.45 --duration 20
walk_open.args := --vx 0.45 --duration 25 --walk-off sync
walk_push.args := --vx 0.3 --duration 10 --push 5:2,0,0 --walk-set sag_tilt=0,catch_tilt=0
walk_energy.args := --vx 0.3 --duration 10 --push 5:2,0,0 --walk-set step_control=energy,sag_tilt=0,catch_tilt=0
walk_const_step.args := --vx 0.3 --duration 10 --walk-off sync --walk-set step_gain=1,width=0,catch_tilt=0
walk_step_sync.args := --vx 0.3 --duration 10 --walk-set step_gain=1,width=0,catch_tilt=0
ifeq ($(SCENARIO),walk_push_matrix)
sim: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/host/robot_sim
	tools/walk_push_matrix.sh $(BUILD)/host/robot_sim "2 4" $(if $(WALK_SET),--walk-set $(WALK_SET))
else ifeq ($(SCENARIO),play_seeds)
sim: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/host/robot_sim
	tools/play_seeds.sh $(BUILD)/host/robot_sim $(SEEDS)
else ifneq ($(filter $(SCENARIO),$(PLAY_SCENARIOS)),)
sim: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/host/robot_sim
	@rm -rf $(SIM_DIR)/$(SCENARIO) && mkdir -p $(SIM_DIR)/$(SCENARIO)
	$(SIM_ROBOT) $($(SCENARIO).args) --summary $(SIM_DIR)/$(SCENARIO)/summary.json --plot $(SIM_DIR)/$(SCENARIO)
	@grep -h '"scored"\|"time_to_score_s"' $(SIM_DIR)/$(SCENARIO)/summary.json
else ifneq ($(filter $(SCENARIO),$(MATCH_SCENARIOS)),)
sim: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/host/robot_sim
	@rm -rf $(SIM_DIR)/$(SCENARIO) && mkdir -p $(SIM_DIR)/$(SCENARIO)
	$(SIM_ROBOT) $($(SCENARIO).args) --summary $(SIM_DIR)/$(SCENARIO)/summary.json --plot $(SIM_DIR)/$(SCENARIO)
	@grep -h '"scored"\|"time_to_score_s"\|"goals_team\|"real_time_factor"' $(SIM_DIR)/$(SCENARIO)/summary.json
else ifneq ($(filter $(SCENARIO),$(MODEL_SCENARIOS)),)
sim: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/host/walking_models
	$(BUILD)/host/walking_models $(if $(filter models,$(SCENARIO)),all,$(SCENARIO)) $(SIM_DIR)
else ifneq ($(filter $(SCENARIO),$(WALK_SCENARIOS)),)
sim: deps
	@$(MAKE) --no-print-directory -j$(JOBS) $(BUILD)/host/robot_sim
	@rm -rf $(SIM_DIR)/$(SCENARIO) && mkdir -p $(SIM_DIR)/$(SCENARIO)
	$(SIM_ROBOT) --seed 1 --controller walk $($(SCENARIO).args) --summary $(SIM_DIR)/$(SCENARIO)/summary.json \
	  --plot $(SIM_DIR)/$(SCENARIO)
else
sim: deps
	@$(MAKE) --no-print-directory -j$(JOBS) avr host $(BUILD)/host/robot_view
	@rm -rf $(SIM_DIR) && mkdir -p $(SIM_DIR)/stand $(SIM_DIR)/scripted $(SIM_DIR)/walk $(SIM_DIR)/simavr $(SIM_DIR)/bench
	$(SIM_ROBOT) $(play.args) --summary $(SIM_DIR)/summary.json --plot $(SIM_DIR) --monitor $(SIM_DIR)/bus.log \
	  --scene $(SIM_DIR)/run.scene
	$(BUILD)/host/robot_view --scene $(SIM_DIR)/run.scene --at 20 --png $(SIM_DIR)/view.png
	$(SIM_ROBOT) --script stand --duration 5 \
	  --summary $(SIM_DIR)/stand/summary.json --log $(SIM_DIR)/stand/log.csv --plot $(SIM_DIR)/stand
	$(SIM_ROBOT) --script scripted --duration 20 --push 19:0.3,0,0 \
	  --summary $(SIM_DIR)/scripted/summary.json --log $(SIM_DIR)/scripted/log.csv --plot $(SIM_DIR)/scripted \
	  --monitor $(SIM_DIR)/scripted/bus.log --scene $(SIM_DIR)/scripted/run.scene
	$(BUILD)/host/robot_view --scene $(SIM_DIR)/scripted/run.scene --at 12 --png $(SIM_DIR)/scripted/view.png
	$(SIM_ROBOT) --controller walk $(walk.args) --summary $(SIM_DIR)/walk/summary.json --plot $(SIM_DIR)/walk \
	  --scene $(SIM_DIR)/walk/run.scene
	$(BUILD)/host/robot_view --scene $(SIM_DIR)/walk/run.scene --at 5 --png $(SIM_DIR)/walk/view.png
	$(SIM_ROBOT) --backend simavr --avr-dir $(AVR_DIR) --script scripted --duration 20 \
	  --summary $(SIM_DIR)/simavr/summary.json --log $(SIM_DIR)/simavr/log.csv --plot $(SIM_DIR)/simavr | $(SIM_QUIET)
	$(BUILD)/host/robot_sim --world bench $(SIM_DEVICES) --duration 10 --seed 1 \
	  --summary $(SIM_DIR)/bench/summary.json --log $(SIM_DIR)/bench/log.csv --plot $(SIM_DIR)/bench
	@echo "sim: report in $(SIM_DIR)/: the attacker (seed 1): summary.json (scored, time_to_score_s, ...),"
	@echo "     field.png (the paths from above), paths.csv, log.csv, play_*.png, trunk.png, ..., bus.log, view.png;"
	@echo "     scripted/ (squat, lean, one leg, a push), walk/ (the walking engine at 0.45 m/s for 20 s),"
	@echo "     stand/, simavr/ (every device in simavr), bench/ likewise"
	@grep -h '"scored"\|"time_to_score_s"\|"real_time_factor"' $(SIM_DIR)/summary.json
endif

.PHONY: sim

