format: skilligent.affordance/1
name: aff20
action: m24
actions: [m24]
action_prior: [1.0]
cluster:
  pattern: 0000+0000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 17
  primitives: {m24: 17}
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
    pre: {mean: 0.038125736519371504, std: 0.008816302258013244}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m24: {weight: 1.0, bias: 0.00016945428153213344, std: 0.002472717351181521}
    postcondition:
      m24: [0.010350651180021118, 0.06623973042178616]
  teabag_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  cup_distance:
    pre: {mean: 0.0014685698238857843, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m24: {weight: 1.0, bias: -5.3048469704217664e-05, std: 0.0015947032180664686}
    postcondition:
      m24: [-0.0033747645687935493, 0.006205807277156684]
  cup_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.055524708495280406, 0.9444752915047196]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1}
  cup_weight:
    pre: [0.8181818181818182, 0.045454545454545456, 0.045454545454545456, 0.045454545454545456, 0.045454545454545456]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m24:
      - [0.997782705099778, 0.0005543237250554322, 0.0005543237250554322, 0.0005543237250554322, 0.0005543237250554322]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m24: 0}
  kettle_distance:
    pre: {mean: 0.2251285915328999, std: 0.009382566555947052}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m24: {weight: 0.991714709789182, bias: 0.0019664638177635447, std: 0.0003984213207681605}
    postcondition:
      m24: [0.19743171730836415, 0.25302788196175713]
  kettle_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  kettle_weight:
    pre: [0.8571428571428571, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9983361064891845, 0.0005546311702717691, 0.0005546311702717691, 0.0005546311702717691]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0}
  hand_distance:
    pre: {mean: 0.2494814745392228, std: 0.029310206796219117}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m24: {weight: 1.0, bias: 0.00012458180272147042, std: 0.0018375466267085713}
    postcondition:
      m24: [0.1618115511369396, 0.33740056154694886]
  hand_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  hand_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_cup_distance:
    pre: {mean: 0.03704232709110956, std: 0.007921919657094097}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.00026300876791958845, std: 0.0007753932296212568}
    postcondition:
      m24: [0.012830390743191679, 0.06178028097486662]
  teabag_kettle_distance:
    pre: {mean: 0.2379199864797176, std: 0.009532490584585298}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.00022373118310566777, std: 0.0009288107365951775}
    postcondition:
      m24: [0.20923719155524867, 0.2670502437703979]
  teabag_hand_distance:
    pre: {mean: 0.2699661713280385, std: 0.03290490844515932}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.00028982142209636497, std: 0.00033987964703676495}
    postcondition:
      m24: [0.1718519425830276, 0.3686600429172421]
  cup_kettle_distance:
    pre: {mean: 0.2255609242031939, std: 0.009278928862847976}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 3.40677949725767e-05, std: 0.0003450014357606621}
    postcondition:
      m24: [0.19768105913946502, 0.25350892485686793]
  cup_hand_distance:
    pre: {mean: 0.2504468850042843, std: 0.029501818117735328}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 9.596296793277977e-05, std: 0.00011062905835640687}
    postcondition:
      m24: [0.16243162449806486, 0.33865407144636933]
  kettle_hand_distance:
    pre: {mean: 0.27693281538254483, std: 0.04816284821846388}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 0.9999999921769547, bias: 1.7246171876216048e-09, std: 0.0001}
    postcondition:
      m24: [0.13321717453997103, 0.420648455341437]
