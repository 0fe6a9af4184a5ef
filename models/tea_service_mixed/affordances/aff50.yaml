format: skilligent.affordance/1
name: aff50
action: m19
actions: [m19]
action_prior: [1.0]
cluster:
  pattern: 000-00-00000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m19: 27}
  fixed:
    m19: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance]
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
    pre: {mean: 0.014757641951478164, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m19: {weight: 1.0, bias: -0.0014673763154497287, std: 0.0016902735538046332}
    postcondition:
      m19: [0.0069343547596117374, 0.019646176512445133]
  teabag_contact:
    pre: [0.034482758620689655, 0.9655172413793104]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00035701535166012135, 0.9996429846483398]
    postcondition: {m19: 1}
  teabag_weight:
    pre: [0.034482758620689655, 0.9655172413793104]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00035701535166012135, 0.9996429846483398]
    postcondition: {m19: 1}
  cup_distance:
    pre: {mean: 0.11637683126963883, std: 0.005420156844602998}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m19: {weight: 0.9787200638437027, bias: -0.027038867121949577, std: 0.001571591942086076}
    postcondition:
      m19: [0.06982048914682928, 0.10390245606956902]
  cup_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_weight:
    pre: [0.875, 0.03125, 0.03125, 0.03125, 0.03125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m19:
      - [0.998573466476462, 0.0003566333808844507, 0.0003566333808844507, 0.0003566333808844507, 0.0003566333808844507]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m19: 0}
  kettle_distance:
    pre: {mean: 0.2425579738497243, std: 0.03864238530236798}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m19: {weight: 1.0, bias: -0.008304324927104999, std: 0.0028021554967606584}
    postcondition:
      m19: [0.11318429705226854, 0.3553230007929701]
  kettle_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  kettle_weight:
    pre: [0.9032258064516129, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.998929718159115, 0.0003567606136282554, 0.0003567606136282554, 0.0003567606136282554]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  hand_distance:
    pre: {mean: 0.2023485749731491, std: 0.036531632154490574}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m19: {weight: 1.0, bias: 0.004032004670779219, std: 0.0016327628702873399}
    postcondition:
      m19: [0.09441139941519149, 0.3183497598726653]
  hand_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  hand_weight:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.1091607628701588, std: 0.005378833163734486}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.029024445955982393, std: 0.0008448674536755769}
    postcondition:
      m19: [0.06418110019577658, 0.09609153363257622]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.00903959587465613, std: 0.0029620733140913657}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 0.001502383941050585, std: 0.0026285690888436424}
    postcondition:
      m19: [-0.00015712729293221664, 0.021241086924345644]
  teabag_kettle_distance:
    pre: {mean: 0.22899199467645495, std: 0.03851981552002794}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.005898791081992486, std: 0.003423275364058772}
    postcondition:
      m19: [0.10073908502875081, 0.34544732216017404]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.22466033552704823, std: 0.03883259887164268}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.002090086857649051, std: 0.003230876563365303}
    postcondition:
      m19: [0.10026771118728692, 0.3448727861515113]
  teabag_hand_distance:
    pre: {mean: 0.2027282358088168, std: 0.037156501247642325}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 0.005376698769362861, std: 0.0019366848578434963}
    postcondition:
      m19: [0.09503304605495579, 0.3211768231014036]
  cup_kettle_distance:
    pre: {mean: 0.24140895559871345, std: 0.03827699572947986}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 2.6161633719461535e-08, std: 0.0001}
    postcondition:
      m19: [0.12540097999000394, 0.3574169835306905]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2322947397489689, std: 0.03951143184762927}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 3.613495305445882e-12, std: 0.0001}
    postcondition:
      m19: [0.11254548921220522, 0.35204399029295963]
  cup_hand_distance:
    pre: {mean: 0.24324223564346972, std: 0.03542000980686137}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 1.0095657876557845e-08, std: 0.0001}
    postcondition:
      m19: [0.13589300100169077, 0.3505914904765644]
  kettle_hand_distance:
    pre: {mean: 0.32577988941468733, std: 0.060108561080668046}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -3.777979849024011e-08, std: 0.0001}
    postcondition:
      m19: [0.14360617887452823, 0.5079535243952495]
