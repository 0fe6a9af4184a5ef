format: skilligent.models/1
seed: 0
demos:
  count: 50
  sha256: d9135ad25ce91cc38d62e2882d1990c7d48bcd504d4bde1df3d72e875732e9e1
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
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: kettle_hand_distance, kind: continuous, noise: 0.0001, effect: false}
weight_levels_kg:
  teabag_weight: [0.01500369321319368]
  cup_weight: [0.04428263785991186, 0.2594058104908865, 0.45596324910103264, 0.5815300273790523]
  kettle_weight: [0.17493618815053938, 0.4340481446904385, 0.5595739054464941]
  hand_weight: [0.005]
gripper_scale: 14.38089697383888
files:
  library: library/library.yaml
  affordances: [affordances/aff00.yaml, affordances/aff01.yaml, affordances/aff02.yaml, affordances/aff03.yaml,
    affordances/aff04.yaml, affordances/aff05.yaml, affordances/aff06.yaml, affordances/aff07.yaml, affordances/aff08.yaml,
    affordances/aff09.yaml, affordances/aff10.yaml, affordances/aff11.yaml, affordances/aff12.yaml, affordances/aff13.yaml,
    affordances/aff14.yaml, affordances/aff15.yaml, affordances/aff16.yaml, affordances/aff17.yaml, affordances/aff18.yaml,
    affordances/aff19.yaml, affordances/aff20.yaml, affordances/aff21.yaml, affordances/aff22.yaml, affordances/aff23.yaml,
    affordances/aff24.yaml, affordances/aff25.yaml, affordances/aff27.yaml, affordances/aff28.yaml, affordances/aff29.yaml,
    affordances/aff30.yaml, affordances/aff31.yaml, affordances/aff32.yaml, affordances/aff33.yaml, affordances/aff35.yaml,
    affordances/aff36.yaml, affordances/aff37.yaml, affordances/aff38.yaml, affordances/aff39.yaml, affordances/aff40.yaml,
    affordances/aff41.yaml, affordances/aff42.yaml, affordances/aff44.yaml, affordances/aff50.yaml, affordances/aff51.yaml,
    affordances/aff52.yaml, affordances/aff53.yaml, affordances/aff54.yaml, affordances/aff56.yaml, affordances/aff57.yaml,
    affordances/aff58.yaml, affordances/aff60.yaml, affordances/aff63.yaml, affordances/aff65.yaml, affordances/aff67.yaml,
    affordances/aff69.yaml, affordances/aff70.yaml, affordances/aff75.yaml, affordances/aff76.yaml]
  graph: graph.graphml
  table: table.txt
  skills: skills.yaml
summary:
  primitives: 29
  tuples: 1450
  affordances: 58
  label_purity: 0.7966
  nominal_sequence: [aff00/m00, aff42/m01, aff02/m02, aff03/m03, aff04/m04, aff05/m05, aff06/m06, aff19/m07,
    aff08/m08, aff38/m09, aff10/m10, aff57/m11, aff27/m12, aff28/m13, aff14/m14, aff15/m15, aff16/m16,
    aff16/m17, aff18/m18, aff05/m19, aff07/m20, aff12/m21, aff00/m22, aff05/m23, aff31/m24, aff32/m25,
    aff22/m26, aff23/m27, aff24/m28]
