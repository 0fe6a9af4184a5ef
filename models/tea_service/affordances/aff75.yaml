format: skilligent.affordance/1
name: aff75
action: m20
actions: [m19, m20]
action_prior: [0.5, 0.5]
cluster:
  pattern: 000+00+00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m20: 3, m19: 3}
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
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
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
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.23247157200395926, std: 0.011345630847678551}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m19: {weight: 1.0, bias: 0.007381341919376523, std: 0.002472717351181521}
      m20: {weight: 1.0, bias: 0.007379090356139234, std: 0.002472717351181521}
    postcondition:
      m19: [0.18533901247508333, 0.2973789266375881]
      m20: [0.22291593885852976, 0.2537732745956673]
  teabag_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0, m20: 0}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0, m20: 0}
  cup_distance:
    pre: {mean: 0.23986050796062786, std: 0.006912436172564481}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m19: {weight: 1.0, bias: 0.008465823776879386, std: 0.0017466749686435015}
      m20: {weight: 0.7755490878381582, bias: 0.06455723639163967, std: 0.0015947032180664686}
    postcondition:
      m19: [0.23507458165635178, 0.2527070266165289]
      m20: [0.234804563163477, 0.27323704470450366]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0, m20: 0}
  cup_weight:
    pre: [0.6363636363636364, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m19:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m20:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m19: 0, m20: 0}
  kettle_distance:
    pre: {mean: 0.03214407082114198, std: 0.021013612977554157}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m19: {weight: 1.0, bias: 0.020733768569205658, std: 0.005705791958916579}
      m20: {weight: 0.6841041950456841, bias: 0.03470933338628474, std: 0.001983787749528795}
    postcondition:
      m19: [0.019592141782956932, 0.06005046199527571]
      m20: [0.015655831390912756, 0.11560668692556161]
  kettle_contact:
    pre: [0.75, 0.25]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9966777408637875, 0.003322259136212625]
      - [0.0049751243781094535, 0.9950248756218907]
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0, m20: 0}
  kettle_weight:
    pre: [0.6, 0.2, 0.1, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9900990099009903, 0.0033003300330033012, 0.0033003300330033012, 0.0033003300330033012]
      - [0.004926108374384238, 0.9852216748768476, 0.004926108374384238, 0.004926108374384238]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m20:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0, m20: 0}
  hand_distance:
    pre: {mean: 0.25704625930298947, std: 0.05701876841324888}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m19: {weight: 1.0, bias: -0.003070921205865144, std: 0.0018375466267085713}
      m20: {weight: 1.0, bias: -0.0012703046439337766, std: 0.0018479101665660358}
    postcondition:
      m19: [0.11666821761878368, 0.46885225087389115]
      m20: [0.1709213657119238, 0.26306075130776163]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0, m20: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0, m20: 0}
  teabag_cup_distance:
    pre: {mean: 0.03380169480257056, std: 0.003598417375951509}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -5.096652760476031e-07, std: 0.0001}
      m20: {weight: 1.0, bias: -1.5157205816851427e-08, std: 0.0001}
    postcondition:
      m19: [0.01996267945266195, 0.05051097982176275]
      m20: [0.032054947992692526, 0.03267712229820127]
  teabag_kettle_distance:
    pre: {mean: 0.21757955656587114, std: 0.021257902373534577}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.004780796383223679, std: 0.008242029997263017}
      m20: {weight: 0.9997493994770479, bias: 5.506970708731481e-05, std: 0.0001}
    postcondition:
      m19: [0.144206933937075, 0.2980776732730632]
      m20: [0.13816236469449378, 0.2803149316979514]
  teabag_hand_distance:
    pre: {mean: 0.2169925105240553, std: 0.04934835110388776}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 0.999965210728132, bias: 9.949409120764882e-06, std: 0.0001}
      m20: {weight: 0.9999931282711388, bias: 1.4669915813688335e-06, std: 0.0001}
    postcondition:
      m19: [0.0713601539699581, 0.4183002573699934]
      m20: [0.1307028998190941, 0.24760992924815428]
  cup_kettle_distance:
    pre: {mean: 0.22251760510454585, std: 0.01596303094712803}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.003750541164243143, std: 0.006438996165750567}
      m20: {weight: 0.9997406312145501, bias: 5.9698562349034624e-05, std: 0.0001}
    postcondition:
      m19: [0.18287469276330598, 0.26386021529806786]
      m20: [0.14971586099422596, 0.28612492431202163]
  cup_hand_distance:
    pre: {mean: 0.2277791454651207, std: 0.03861662921307947}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 0.9999918867196269, bias: 2.3159189843913186e-06, std: 0.0001}
      m20: {weight: 1.0, bias: -4.2444901593441386e-08, std: 0.0001}
    postcondition:
      m19: [0.10892256413315662, 0.3871081884566989]
      m20: [0.1536022428000194, 0.26148410898713226]
  kettle_hand_distance:
    pre: {mean: 0.25712368422216864, std: 0.05719506200950367}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 0.9048168004539078, bias: 0.023140777530592755, std: 0.007141713780614436}
      m20: {weight: 0.9999447227792342, bias: 1.2881390148850036e-05, std: 0.0001}
    postcondition:
      m19: [0.14071889435071627, 0.44382339909016844]
      m20: [0.17325382898343378, 0.2603590324808791]
