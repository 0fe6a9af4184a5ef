format: skilligent.campaign/1
name: the paper's experiments (Lee & Suh), tea service
# Demonstrations: one set per seed, each configs x per_config demos by the classic teacher.
demos: {seeds: [0, 1, 2, 3, 4], configs: 10, per_config: 5}
# The perturbation table: every scenario file of the folder, on every demo seed's models.
perturbations: {scenarios: sim/scenarios, trials: 50, placement_seeds: [1000]}
# Sensitivity of MVP's decay d, on the first demo seed's models.
decay:
  values: [0.1, 0.3, 0.5, 0.7, 0.9]
  scenarios: [sim/scenarios/nominal.yaml, sim/scenarios/snatch_teabag.yaml]
  trials: 30
  placement_seeds: [1000]
# Fig. 9(b): the paper's four motivation-graph types (skilligent/graph_types.py), mapped onto the
# first demo seed's options, in a normal and an abnormal situation.
graphs:
  types: [type1, type2, type3, type4]
  scenarios: [sim/scenarios/nominal.yaml, sim/scenarios/snatch_teabag.yaml]
  trials: 30
  placement_seeds: [1000]
# Fig. 9(a): success against the number of demonstrations. Models learned from random subsets of the
# first demo seed's demos; each runs the whole task and, alone, the approach to the teabag.
training:
  sizes: [5, 10, 20, 30, 40, 50]
  subsets: 3
  scenarios: [sim/scenarios/nominal.yaml]
  trials: 30
  placement_seeds: [1000]
# --quick: these replace the keys above (a smoke run of every step in minutes, not a result).
quick:
  demos: {seeds: [0], configs: 2, per_config: 3}
  perturbations: {scenarios: [sim/scenarios/nominal.yaml, sim/scenarios/snatch_teabag.yaml], trials: 2}
  decay: {values: [0.1, 0.9], scenarios: [sim/scenarios/nominal.yaml], trials: 2}
  graphs: {scenarios: [sim/scenarios/nominal.yaml], trials: 1}
  training: {sizes: [3, 6], subsets: 1, trials: 1}
