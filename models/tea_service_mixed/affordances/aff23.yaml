format: skilligent.affordance/1
name: aff23
action: m28
actions: [m28]
action_prior: [1.0]
cluster:
  pattern: 0000--000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 35
  primitives: {m28: 35}
  fixed:
    m28: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_hand_distance]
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
structure:
- [a, Y_teabag_distance]
- [a, Y_teabag_contact]
- [a, Y_teabag_weight]
- [a, Y_cup_distance]
- [a, Y_cup_contact]
- [a, Y_cup_weight]
- [a, Y_kettle_distance]
- [a, Y_kettle_contact]
- [a, Y_kettle_weight]
- [a, Y_hand_distance]
- [a, Y_hand_contact]
- [a, Y_hand_weight]
- [a, Y_teabag_cup_distance]
- [a, Y_teabag_cup_horizontal_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_kettle_horizontal_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_kettle_horizontal_distance]
- [a, Y_cup_hand_distance]
- [a, Y_kettle_hand_distance]
- [Z_teabag_distance, S_teabag_distance]
- [S_teabag_distance, Y_teabag_distance]
- [Z_teabag_contact, S_teabag_contact]
- [S_teabag_contact, Y_teabag_contact]
- [Z_teabag_weight, S_teabag_weight]
- [S_teabag_weight, Y_teabag_weight]
- [Z_cup_distance, S_cup_distance]
- [S_cup_distance, Y_cup_distance]
- [Z_cup_contact, S_cup_contact]
- [S_cup_contact, Y_cup_contact]
- [Z_cup_weight, S_cup_weight]
- [S_cup_weight, Y_cup_weight]
- [Z_kettle_distance, S_kettle_distance]
- [S_kettle_distance, Y_kettle_distance]
- [Z_kettle_contact, S_kettle_contact]
- [S_kettle_contact, Y_kettle_contact]
- [Z_kettle_weight, S_kettle_weight]
- [S_kettle_weight, Y_kettle_weight]
- [Z_hand_distance, S_hand_distance]
- [S_hand_distance, Y_hand_distance]
- [Z_hand_contact, S_hand_contact]
- [S_hand_contact, Y_hand_contact]
- [Z_hand_weight, S_hand_weight]
- [S_hand_weight, Y_hand_weight]
- [Z_teabag_cup_distance, S_teabag_cup_distance]
- [S_teabag_cup_distance, Y_teabag_cup_distance]
- [Z_teabag_cup_horizontal_distance, S_teabag_cup_horizontal_distance]
- [S_teabag_cup_horizontal_distance, Y_teabag_cup_horizontal_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_kettle_horizontal_distance, S_teabag_kettle_horizontal_distance]
- [S_teabag_kettle_horizontal_distance, Y_teabag_kettle_horizontal_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_kettle_horizontal_distance, S_cup_kettle_horizontal_distance]
- [S_cup_kettle_horizontal_distance, Y_cup_kettle_horizontal_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.041983522109607575, std: 0.003531725662148029}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m28: {weight: 1.0, bias: 0.005546228143116492, std: 0.0016902735538046332}
    postcondition:
      m28: [0.03570511785529721, 0.05935438265015094]
  teabag_contact:
    pre: [0.972972972972973, 0.02702702702702703]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_weight:
    pre: [0.972972972972973, 0.02702702702702703]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  cup_distance:
    pre: {mean: 0.007780141796129701, std: 0.0032746024460851095}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m28: {weight: 1.0, bias: -1.822386680597397e-05, std: 0.002950112098601642}
    postcondition:
      m28: [0.0026465683982645795, 0.012877267460382877]
  cup_contact:
    pre: [0.02702702702702703, 0.972972972972973]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9722299361288531, 0.027770063871146906]
    postcondition: {m28: 0}
  cup_weight:
    pre: [0.025, 0.025, 0.9, 0.025, 0.025]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m28:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.9714206437291899, 0.00027746947835738075, 0.027746947835738073, 0.00027746947835738075, 0.00027746947835738075]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m28: 0}
  kettle_distance:
    pre: {mean: 0.3147046354791967, std: 0.04631169691233307}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m28: {weight: 0.9973814921349277, bias: -0.0009397770614399567, std: 0.0006798201127340255}
    postcondition:
      m28: [0.17292938668609756, 0.45295221702306177]
  kettle_contact:
    pre: [0.972972972972973, 0.02702702702702703]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  kettle_weight:
    pre: [0.9230769230769231, 0.02564102564102564, 0.02564102564102564, 0.02564102564102564]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.9991673605328895, 0.0002775464890369137, 0.0002775464890369137, 0.0002775464890369137]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  hand_distance:
    pre: {mean: 0.06786565963863443, std: 0.0016327628702873399}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m28: {weight: 1.0, bias: 4.707266225657298e-05, std: 0.0016327628702873399}
    postcondition:
      m28: [0.06268693865741663, 0.07313852594436536]
  hand_contact:
    pre: [0.972972972972973, 0.02702702702702703]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  hand_weight:
    pre: [0.972972972972973, 0.02702702702702703]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_cup_distance:
    pre: {mean: 0.039876029810678636, std: 0.003481928986525487}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -2.078247812127704e-05, std: 0.0001}
    postcondition:
      m28: [0.029252388654432318, 0.050458106010682374]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.003055940871708807, std: 0.0012433396394677266}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.00017947784435246115, std: 0.0003604369425642585}
    postcondition:
      m28: [-0.0008809834029049821, 0.006633909457617675]
  teabag_kettle_distance:
    pre: {mean: 0.2966554391927507, std: 0.051126854536842715}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0026257268058541053, std: 0.005344362688719777}
    postcondition:
      m28: [0.14998147672963982, 0.43807794804415334]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2769461531427284, std: 0.05175121451509493}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0003408428666669191, std: 0.005799434479329924}
    postcondition:
      m28: [0.13190616426303944, 0.4213044562890833]
  teabag_hand_distance:
    pre: {mean: 0.02837244346290363, std: 0.003522171415508199}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.007047824585399945, std: 0.0013066653844119032}
    postcondition:
      m28: [0.011136565218467075, 0.03151267253654029]
  cup_kettle_distance:
    pre: {mean: 0.3128332573507763, std: 0.04970923657678544}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0032861713753291268, std: 0.005081685098381657}
    postcondition:
      m28: [0.16921368098264247, 0.4498804909682518]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.27664517440773917, std: 0.051647750545493594}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.00023102931707425422, std: 0.0058484249813311245}
    postcondition:
      m28: [0.13221387412228897, 0.42061441605904076]
  cup_hand_distance:
    pre: {mean: 0.06711182309127935, std: 0.0004578183187382198}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0068246023909631645, std: 0.00045645594339636264}
    postcondition:
      m28: [0.059741339441225894, 0.060833101959406485]
  kettle_hand_distance:
    pre: {mean: 0.2913776949633986, std: 0.04827930965323233}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: 1.5565810600788003e-09, std: 0.0001}
    postcondition:
      m28: [0.14505537675111102, 0.43770001628884825]
