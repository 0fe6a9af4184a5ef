# Every target sets up what it needs from a fresh clone: a local .venv with the project installed.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-$(shell cat pyproject.toml | cksum | cut -d' ' -f1)
OUT ?= out

.PHONY: test demo paper motion-demo bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet -e '.[test,plot,cluster]'
	touch $(STAMP)

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/python -m pytest --durations=15

demo: $(STAMP)
	$(BIN)/skilligent tea-service --trials 10

# The paper's experiments (experiments/paper.yaml): hours on two cores; resumes where it stopped.
paper: $(STAMP)
	$(BIN)/skilligent paper --out $(OUT)/paper

motion-demo: $(STAMP)
	$(BIN)/skilligent demo --out $(OUT)

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[bench]'
	$(BIN)/python benchmarks/dmp.py
	$(BIN)/python benchmarks/segmentation.py
	$(BIN)/python benchmarks/affordance.py
	$(BIN)/python benchmarks/sim.py
	$(BIN)/python benchmarks/agent.py
	$(BIN)/python benchmarks/campaign.py
	$(BIN)/python benchmarks/episode_memory.py

clean:
	rm -rf $(VENV) $(OUT) data .pytest_cache
