format: skilligent.campaign/1
# Fig. 9(a) alone (skilligent paper --campaign experiments/fig9a.yaml --out DIR): the other sections at one trial,
# a smoke check only; the numbers of this campaign are its "training" block.
name: Fig. 9(a) of the paper (Lee & Suh), tea service
demos: {seeds: [0], configs: 10, per_config: 5}
perturbations: {scenarios: [sim/scenarios/nominal.yaml], trials: 1, placement_seeds: [1000]}
decay: {values: [0.5], scenarios: [sim/scenarios/nominal.yaml], trials: 1, placement_seeds: [1000]}
graphs: {types: [type1], scenarios: [sim/scenarios/nominal.yaml], trials: 1, placement_seeds: [1000]}
training:
  sizes: [5, 10, 20, 30, 40, 50]
  subsets: 3
  scenarios: [sim/scenarios/nominal.yaml]
  trials: 30
  placement_seeds: [1000]
