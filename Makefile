# swarm-zoo: every target sets up .venv itself (torch 2.13.0 CPU first, then the rest).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
ALGO ?= ppo
EXP ?= nav_circle3_fig6_1
EPISODES ?= 1000
TABLE ?= seed004_obstacle_avoidance
TRIALS ?= 40
FOLDER ?= logs
ARGS ?=

.PHONY: help venv test test-all test-rllib maddpg-check lint format train train-table ship enjoy reproduce-table reproduce-beyond select-checkpoint visibility index-swap time-loss passages her-goals transport-diagnosis coverage-diagnosis gifs bench tune clean

help:
	@echo "make test              run the test suite (fast; slow training checks: make test-all)"
	@echo "make reproduce-table   the published tables: evaluate their shipped agents, write results/tables and figures"
	@echo "make reproduce-beyond  our rows beyond the papers' tables, and the analyses beside them"
	@echo "make train EXP=...     train one experiment of zoo_configs/$(ALGO).yml into $(FOLDER)/"
	@echo "make train-table TABLE=...   train every row of experiments/tables/<TABLE>.yaml"
	@echo "make select-checkpoint ALGO=... EXP=... RUN=logs/<algo>/<exp>_<N>   its best checkpoint"
	@echo "make ship RUN=logs/<algo>/<exp>_<N> [SHIP_AS=<exp>_<M>]   copy a run into results/trained_agents"
	@echo "make enjoy EXP=...     run a shipped agent and write a GIF to results/figures/"
	@echo "make gifs              a GIF of every shipped agent (results/figures/<exp>.gif)"
	@echo "make bench             env and training speed, written to results/bench.json"
	@echo "make visibility        do the two cars see each other? (beam hits, by distance)"
	@echo "make index-swap        does the car policy that observes its index act on it? (indices shifted)"
	@echo "make time-loss         where the navigation robots lose their time (three circles, two cars)"
	@echo "make passages          why the robots of the difficult map do not go round (routes, returns, beams)"
	@echo "make her-goals         how much of seed 004's arena the HER agents' episodes reach"
	@echo "make transport-diagnosis [RUN=logs/dqn/ct_dqn_baseline_N]   why a transport learner moves or not"
	@echo "make coverage-diagnosis   the coverage agent per map: train/test gap, refused moves"
	@echo "make tune EXP=... TRIALS=N   Optuna study of the experiment's reward weights"

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q torch==2.13.0
	$(PY) -m pip install -q -e ".[dev]"
	touch $(STAMP)

venv: $(STAMP)

test: $(STAMP)
	$(PY) -m pytest -q -m "not slow"

test-all: $(STAMP)
	$(PY) -m pytest -q

# The suite again where the rllib extra is installed: RLlib's test runs there, and ray
# pins gymnasium 1.2.2, the low end of our range (.venv has 1.4.0, the high end).
RLLIB_VENV := .venv-rllib
RLLIB_STAMP := $(RLLIB_VENV)/.installed
$(RLLIB_STAMP): pyproject.toml
	test -x $(RLLIB_VENV)/bin/python || $(PYTHON) -m venv $(RLLIB_VENV)
	$(RLLIB_VENV)/bin/python -m pip install -q --upgrade pip
	$(RLLIB_VENV)/bin/python -m pip install -q torch==2.13.0
	$(RLLIB_VENV)/bin/python -m pip install -q -e ".[dev,rllib]"
	touch $(RLLIB_STAMP)

test-rllib: $(RLLIB_STAMP)
	$(RLLIB_VENV)/bin/python -c "import gymnasium, ray; print('gymnasium', gymnasium.__version__, 'ray', ray.__version__)"
	$(RLLIB_VENV)/bin/python -m pytest -q -m "not slow"

lint: $(STAMP)
	$(VENV)/bin/ruff check . && $(VENV)/bin/ruff format --check .

format: $(STAMP)
	$(VENV)/bin/ruff check --fix . && $(VENV)/bin/ruff format .

train: $(STAMP)
	$(PY) -m experiments.train --algo $(ALGO) --env $(EXP) -f $(FOLDER) $(ARGS)

train-table: $(STAMP)
	$(PY) -m experiments.train_table --table $(TABLE) -f $(FOLDER) $(ARGS)

# The run's best checkpoint on validation episodes (its training seed + 10000), as
# EvalCallback would keep it: <run>/best_model.zip and <run>/checkpoint_selection.yml
LAST ?= 20
select-checkpoint: $(STAMP)
	$(PY) -m experiments.select_checkpoint --algo $(ALGO) --env $(EXP) --run $(RUN) --last $(LAST) $(ARGS)

# A shipped agent is its run folder without the checkpoints and replay buffer (kept small; best_model.zip,
# EvalCallback's or select-checkpoint's, is kept), with the records of the runs it was resumed from
# (train_chain.yml, so that its training time sums in any clone); a run that
# stopped early (train_info.yml: completed: false) is refused.
ship: $(STAMP)
	test -f $(RUN)/train_info.yml
	@if grep -q "^completed: false" $(RUN)/train_info.yml; then \
	  echo "error: $(RUN) did not complete ($$(grep stopped_by $(RUN)/train_info.yml)); resume it with -i"; exit 1; fi
	d=results/trained_agents/$$(basename $$(dirname $(RUN)))/$(or $(SHIP_AS),$$(basename $(RUN))); \
	  mkdir -p $$d && cp -r $$(ls -d $(RUN)/* | grep -v -e rl_model_ -e replay_buffer) $$d/ && \
	  $(PY) -m experiments.slim_agent --algo $$(basename $$(dirname $(RUN))) $$d/*.zip && \
	  $(PY) -m experiments.train_records $(RUN) $$d && echo "shipped $$d"

enjoy: $(STAMP)
	$(PY) -m experiments.enjoy --algo $(ALGO) --env $(EXP) $(ARGS)

# The published tables (the specs of part paper in experiments/tables/), then the README
# summary of every table written so far.
reproduce-table: $(STAMP)
	@start=$$(date +%s); \
	$(PY) -m experiments.reproduce --part paper --n-episodes $(EPISODES) $(ARGS) && \
	$(PY) -m experiments.summary && \
	echo "make reproduce-table took $$(( $$(date +%s) - start )) s"

# Our rows beyond the papers (the specs of part beyond) and the analyses (one process)
# alongside the tables' own processes; the README summary is written once both are done.
reproduce-beyond: $(STAMP)
	@start=$$(date +%s); log=$$(mktemp); \
	( $(PY) -m experiments.analysis.maddpg_check && \
	  $(MAKE) -s visibility ARGS="--n-episodes 100" && \
	  $(MAKE) -s index-swap ARGS= && \
	  $(MAKE) -s time-loss ARGS= && \
	  $(MAKE) -s passages ARGS= && \
	  $(MAKE) -s her-goals ARGS= && \
	  $(PY) -m experiments.analysis.idrl_switching && \
	  $(PY) -m experiments.analysis.idrl_factors ) > $$log 2>&1 & extras=$$!; \
	$(PY) -m experiments.reproduce --part beyond --n-episodes $(EPISODES) $(ARGS); tables=$$?; \
	wait $$extras; extra=$$?; cat $$log; rm -f $$log; \
	test $$tables -eq 0 -a $$extra -eq 0 && \
	$(PY) -m experiments.summary && \
	echo "make reproduce-beyond took $$(( $$(date +%s) - start )) s"

# Why the four robots of Fig. 6.6 hit the walls instead of going round through a passage:
# their shortest routes, two plans' returns and what their beams saw
# (results/tables/passages_nav_circle4_difficult.md)
passages: $(STAMP)
	$(PY) -m experiments.analysis.passages --env nav_circle4_difficult \
	  --model results/trained_agents/ppo/nav_circle4_difficult_2/nav_circle4_difficult.zip $(ARGS)

# Where can the HER agents' relabelled goals lie? (results/tables/her_goals_<exp>.md)
her-goals: $(STAMP)
	@for run in ddpg/oa_ddpg_her_fixed ddpg/oa_ddpg_her_random td3/oa_td3_her_fixed td3/oa_td3_her_random \
	    td3/oa_td3_her_fixed_stop td3/oa_td3_her_fixed_terminal td3/oa_td3_her_random_frame \
	    td3/oa_td3_her_random_recipe td3/oa_td3_her_random_recipe_long \
	    sac/oa_sac_her_random_recipe_long tqc/oa_tqc_her_random_recipe_300k \
	    tqc/oa_tqc_her_random_recipe_long; do \
	  algo=$${run%%/*}; exp=$${run#*/}; \
	  $(PY) -m experiments.analysis.her_goals --algo $$algo --env $$exp \
	    --model results/trained_agents/$$algo/$${exp}_1/$$exp.zip $(ARGS) || exit 1; done

# Do the two cars of Table 6.4 see each other? (results/tables/visibility_nav_car2_random.md)
visibility: $(STAMP)
	$(PY) -m experiments.analysis.visibility --env nav_car2_random \
	  --model results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip $(ARGS)

# Does a car policy that observes its one-hot index act on it? The test episodes as given and
# with each car handed the other's index (results/tables/index_swap_<exp>.md)
index-swap: $(STAMP)
	@for exp in nav_car2_random_index nav_car2_random_index_penalty nav_car2_random_index_best; do \
	  $(PY) -m experiments.analysis.index_swap --env $$exp \
	    --model results/trained_agents/ppo/$${exp}_1/$$exp.zip $(ARGS) > /dev/null || exit 1; \
	  echo "wrote results/tables/index_swap_$$exp.md"; done
	@for run in nav_car2_random_index_penalty_continued_1 nav_car2_random_index_penalty_continued_2; do \
	  $(PY) -m experiments.analysis.index_swap --env nav_car2_random_index_penalty --name $$run \
	    --model results/trained_agents/ppo/$$run/best_model.zip $(ARGS) > /dev/null || exit 1; \
	  echo "wrote results/tables/index_swap_$$run.md"; done

# Where the robots lose their time (speed, detours, crossings, who yields), for the
# 9.8M Optuna-weights agent, the best three-circle agent (its laser penalty at Table
# 6.1's), the two cars (Table 6.1's weights, the robot-robot penalty, the clock, each
# car's index), and the recurrent (ppo_lstm) agents
# of seed001_memory: results/tables/time_loss_<exp>.md (a chosen checkpoint's: _<run>.md)
time-loss: $(STAMP)
	$(PY) -m experiments.analysis.time_loss --env nav_circle3_fig6_1_tuned \
	  -conf results/optuna/nav_circle3_fig6_1_rewards_best.yml \
	  --model results/trained_agents/ppo/nav_circle3_fig6_1_tuned_2/nav_circle3_fig6_1_tuned.zip $(ARGS)
	$(PY) -m experiments.analysis.time_loss --env nav_circle3_fig6_1_tuned_near \
	  --model results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_1/nav_circle3_fig6_1_tuned_near.zip $(ARGS)
	$(PY) -m experiments.analysis.time_loss --env nav_circle3_fig6_1_tuned_near_clock \
	  --model results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_clock_1/nav_circle3_fig6_1_tuned_near_clock.zip $(ARGS)
	$(PY) -m experiments.analysis.time_loss --env nav_car2_random_penalty \
	  --model results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip $(ARGS)
	$(PY) -m experiments.analysis.time_loss --env nav_car2_random_penalty_clock \
	  --model results/trained_agents/ppo/nav_car2_random_penalty_clock_1/nav_car2_random_penalty_clock.zip $(ARGS)
	$(PY) -m experiments.analysis.time_loss --env nav_car2_random \
	  --model results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip $(ARGS)
	$(PY) -m experiments.analysis.time_loss --env nav_car2_random_index \
	  --model results/trained_agents/ppo/nav_car2_random_index_1/nav_car2_random_index.zip $(ARGS)
	$(PY) -m experiments.analysis.time_loss --env nav_car2_random_index_penalty \
	  --model results/trained_agents/ppo/nav_car2_random_index_penalty_1/nav_car2_random_index_penalty.zip $(ARGS)
	@for run in nav_car2_random_index_penalty_continued_1 nav_car2_random_index_penalty_continued_2; do \
	  $(PY) -m experiments.analysis.time_loss --env nav_car2_random_index_penalty --name $$run \
	    --model results/trained_agents/ppo/$$run/best_model.zip $(ARGS) || exit 1; done
	@for exp in nav_circle3_fig6_1_tuned_near_short nav_car2_random_short \
	    nav_circle3_fig6_1_tuned_near_6m nav_car2_random_5m nav_car2_random_5m_penalty \
	    nav_circle3_fig6_1_tuned_near_8m nav_circle3_fig6_1_tuned_near_8m_timeout \
	    nav_circle3_fig6_1_tuned_near_10m_timeout nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4 \
	    nav_car2_random_9m_penalty_wall3; do \
	  $(PY) -m experiments.analysis.time_loss --algo ppo_lstm --env $$exp \
	    --model results/trained_agents/ppo_lstm/$${exp}_1/$$exp.zip $(ARGS) || exit 1; done

# Why a seed 002 learner moves the object or not: exploration reach, held actions, the
# Q-values at the start state (at every checkpoint of RUN, a training run's folder, when
# given) and the discount: results/tables/transport_diagnosis_<exp>.md
DIAG_ALGO ?= dqn
DIAG_EXP ?= ct_dqn_baseline
COV_EXP ?= cov_fig4
coverage-diagnosis: $(STAMP)
	$(PY) -m experiments.analysis.coverage --algo ppo --env $(COV_EXP) \
	  --model results/trained_agents/ppo/$(COV_EXP)_1/$(COV_EXP).zip $(ARGS)

transport-diagnosis: $(STAMP)
	$(PY) -m experiments.analysis.transport --algo $(DIAG_ALGO) --env $(DIAG_EXP) \
	  --model results/trained_agents/$(DIAG_ALGO)/$(DIAG_EXP)_1/$(DIAG_EXP).zip \
	  $(if $(RUN),--run $(RUN)) $(ARGS)

# MADDPG on MPE simple_spread against a published figure (seed 000's sanity check):
# trains into $(FOLDER)/maddpg/simple_spread_<N>; ship it with make ship.
maddpg-check: $(STAMP)
	$(PY) -m experiments.analysis.maddpg_check --train -f $(FOLDER) $(ARGS)

tune: $(STAMP)
	$(PY) -m experiments.tune --exp $(EXP) --n-trials $(TRIALS) $(ARGS)

SHIPPED := ppo:nav_circle3_fig6_1 ppo:nav_circle1_empty ppo:nav_car1_corridor ppo:nav_car2_random \
	ppo:nav_circle4_difficult td3:oa_td3_random idrl:idrl_small
SAMPLED := ppo:cov_fig4 ppo:cov_random ppo:cov_fig4_ego
# seed 002's episodes run to 4500 ticks: every 10th frame; its learners play their best
# checkpoint of training seed 0 (make select-checkpoint)
LONG := transport_field:ct_field_nonconvex
BEST := dqn:ct_dqn_baseline ddqn:ct_ddqn_obstacles ddqn:ct_ddqn_nonconvex message_ddqn:ct_msg_undirected_nonconvex \
	ddqn:ct_ddqn_nonconvex_shaped ddqn:ct_ddqn_baseline_dueling_progress ddqn:ct_ddqn_obstacles_dueling_progress_cos
gifs: $(STAMP)
	for e in $(SHIPPED); do $(PY) -m experiments.enjoy --algo $${e%%:*} --env $${e#*:} || exit 1; done
	for e in $(SAMPLED); do $(PY) -m experiments.enjoy --algo $${e%%:*} --env $${e#*:} --stochastic || exit 1; done
	for e in $(LONG); do $(PY) -m experiments.enjoy --algo $${e%%:*} --env $${e#*:} --every 10 || exit 1; done
	for e in $(BEST); do a=$${e%%:*}; x=$${e#*:}; $(PY) -m experiments.enjoy --algo $$a --env $$x \
	  --model results/trained_agents/$$a/$${x}_1/best_model.zip --every 10 || exit 1; done

bench: $(STAMP)
	$(PY) -m experiments.bench $(ARGS)
	if [ -x $(RLLIB_VENV)/bin/python ]; then $(RLLIB_VENV)/bin/python -m experiments.bench --rllib; fi
	$(PY) -m experiments.summary

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache
