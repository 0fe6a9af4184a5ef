format: skilligent.models/1
seed: 0
demos:
  count: 50
  sha256: d48ac58f71312607d98e59ac719c02e4598a4087dcb4e07063e171f28f0652dd
  ids: [demo_c00_00, demo_c00_01, demo_c00_02, demo_c00_03, demo_c00_04, demo_c01_00, demo_c01_01, demo_c01_02,
    demo_c01_03, demo_c01_04, demo_c02_00, demo_c02_01, demo_c02_02, demo_c02_03, demo_c02_04, demo_c03_00,
    demo_c03_01, demo_c03_02, demo_c03_03, demo_c03_04, demo_c04_00, demo_c04_01, demo_c04_02, demo_c04_03,
    demo_c04_04, demo_c05_00, demo_c05_01, demo_c05_02, demo_c05_03, demo_c05_04, demo_c06_00, demo_c06_01,
    demo_c06_02, demo_c06_03, demo_c06_04, demo_c07_00, demo_c07_01, demo_c07_02, demo_c07_03, demo_c07_04,
    demo_c08_00, demo_c08_01, demo_c08_02, demo_c08_03, demo_c08_04, demo_c09_00, demo_c09_01, demo_c09_02,
    demo_c09_03, demo_c09_04]
world: {coupled_fingers: false, box_finger_pads: false}
versions: {skilligent: 0.1.0, python: 3.11.7, numpy: 2.4.6, scipy: 1.17.1, scikit-learn: 1.9.1, networkx: 3.6.1,
  pgmpy: 1.1.2, pybullet: unknown}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0016902735538046332}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001571591942086076}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0006798201127340255}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0016327628702873399}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_cup_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: kettle_hand_distance, kind: continuous, noise: 0.0001, effect: false}
weight_levels_kg:
  teabag_weight: [0.015004856003970715]
  cup_weight: [0.02320130060465045, 0.2383032812324509, 0.4566705018390938, 0.6095964264527975]
  kettle_weight: [0.17502811146953792, 0.431673052134097, 0.5571005426471916]
  hand_weight: [0.005]
agents: [hand]
gripper_scale: 15.043964241633667
files:
  library: library/library.yaml
  affordances: [affordances/aff00.yaml, affordances/aff01.yaml, affordances/aff02.yaml, affordances/aff03.yaml,
    affordances/aff04.yaml, affordances/aff05.yaml, affordances/aff06.yaml, affordances/aff07.yaml, affordances/aff08.yaml,
    affordances/aff09.yaml, affordances/aff10.yaml, affordances/aff11.yaml, affordances/aff12.yaml, affordances/aff13.yaml,
    affordances/aff14.yaml, affordances/aff15.yaml, affordances/aff16.yaml, affordances/aff17.yaml, affordances/aff18.yaml,
    affordances/aff19.yaml, affordances/aff20.yaml, affordances/aff21.yaml, affordances/aff22.yaml, affordances/aff23.yaml,
    affordances/aff24.yaml, affordances/aff25.yaml, affordances/aff26.yaml, affordances/aff28.yaml, affordances/aff29.yaml,
    affordances/aff30.yaml, affordances/aff31.yaml, affordances/aff33.yaml, affordances/aff34.yaml, affordances/aff35.yaml,
    affordances/aff36.yaml, affordances/aff38.yaml, affordances/aff39.yaml, affordances/aff40.yaml, affordances/aff42.yaml,
    affordances/aff43.yaml, affordances/aff44.yaml, affordances/aff45.yaml, affordances/aff46.yaml, affordances/aff47.yaml,
    affordances/aff48.yaml, affordances/aff49.yaml, affordances/aff50.yaml, affordances/aff53.yaml, affordances/aff54.yaml,
    affordances/aff55.yaml, affordances/aff56.yaml, affordances/aff57.yaml, affordances/aff58.yaml, affordances/aff63.yaml,
    affordances/aff64.yaml, affordances/aff65.yaml, affordances/aff66.yaml, affordances/aff67.yaml, affordances/aff68.yaml,
    affordances/aff70.yaml, affordances/aff71.yaml, affordances/aff72.yaml, affordances/aff75.yaml, affordances/aff76.yaml,
    affordances/aff78.yaml, affordances/aff84.yaml, affordances/aff85.yaml, affordances/aff94.yaml, affordances/aff96.yaml]
  graph: graph.graphml
  table: table.txt
  skills: skills.yaml
  calibration: calibration.yaml
summary:
  primitives: 35
  tuples: 1550
  affordances: 69
  label_purity: 0.7665
  nominal_sequence: [aff18/m30, aff34/m15, aff35/m16, aff36/m17, aff16/m18, aff50/m19, aff17/m20, aff64/m21,
    aff45/m31, aff40/m01, aff02/m02, aff44/m03, aff04/m04, aff05/m05, aff46/m06, aff07/m07, aff08/m08,
    aff09/m09, aff05/m10, aff10/m11, aff48/m12, aff12/m13, aff18/m22, aff05/m23, aff19/m24, aff20/m25,
    aff21/m26, aff22/m27, aff23/m28, aff24/m29, aff05/m34]
