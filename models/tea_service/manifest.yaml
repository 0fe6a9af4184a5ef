format: skilligent.models/1
seed: 0
demos:
  count: 50
  sha256: d181b6a707d6d016616af4d61c53b615cfd1c7184570d0587768acb36e9b1772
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
- {name: teabag_distance, kind: continuous, noise: 0.002241168301703248}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001936690208596171}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.001689712434363246}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.002157632376174572}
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
  teabag_weight: [0.015003821042322653]
  cup_weight: [0.21511376511881525, 0.5329521343362497]
  kettle_weight: [0.17493288662879652, 0.43369667369412346, 0.5592299558521748]
  hand_weight: [0.005]
agents: [hand]
gripper_scale: 14.285785159437387
files:
  library: library/library.yaml
  affordances: [affordances/aff00.yaml, affordances/aff01.yaml, affordances/aff02.yaml, affordances/aff03.yaml,
    affordances/aff04.yaml, affordances/aff05.yaml, affordances/aff06.yaml, affordances/aff07.yaml, affordances/aff08.yaml,
    affordances/aff09.yaml, affordances/aff10.yaml, affordances/aff11.yaml, affordances/aff12.yaml, affordances/aff13.yaml,
    affordances/aff14.yaml, affordances/aff15.yaml, affordances/aff16.yaml, affordances/aff17.yaml, affordances/aff18.yaml,
    affordances/aff19.yaml, affordances/aff20.yaml, affordances/aff21.yaml, affordances/aff22.yaml, affordances/aff23.yaml,
    affordances/aff24.yaml, affordances/aff25.yaml, affordances/aff26.yaml, affordances/aff27.yaml, affordances/aff28.yaml,
    affordances/aff29.yaml, affordances/aff30.yaml, affordances/aff31.yaml, affordances/aff32.yaml, affordances/aff33.yaml,
    affordances/aff34.yaml, affordances/aff35.yaml, affordances/aff36.yaml, affordances/aff38.yaml, affordances/aff39.yaml,
    affordances/aff40.yaml, affordances/aff41.yaml, affordances/aff42.yaml, affordances/aff43.yaml, affordances/aff44.yaml,
    affordances/aff45.yaml, affordances/aff46.yaml, affordances/aff47.yaml, affordances/aff48.yaml, affordances/aff52.yaml,
    affordances/aff53.yaml]
  graph: graph.graphml
  table: table.txt
  skills: skills.yaml
  calibration: calibration.yaml
summary:
  primitives: 29
  tuples: 1450
  affordances: 50
  label_purity: 0.851
  nominal_sequence: [aff00/m00, aff34/m01, aff02/m02, aff03/m03, aff04/m04, aff05/m05, aff06/m06, aff07/m07,
    aff31/m08, aff09/m09, aff06/m10, aff11/m11, aff12/m12, aff13/m13, aff14/m14, aff15/m15, aff16/m16,
    aff12/m17, aff17/m18, aff36/m19, aff19/m20, aff16/m21, aff12/m22, aff20/m23, aff21/m24, aff22/m25,
    aff23/m26, aff24/m27, aff25/m28]
