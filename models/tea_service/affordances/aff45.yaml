format: skilligent.affordance/1
name: aff45
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: +00+0000++00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 3
  primitives: {m10: 3}
  fixed:
    m10: [cup_distance, kettle_distance, hand_distance, teabag_cup_distance, cup_kettle_distance, cup_hand_distance,
      kettle_hand_distance]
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
    pre: {mean: 0.28829644421274164, std: 0.012666982810912867}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m10: {weight: 1.0, bias: 0.06616026783305894, std: 0.017286491735058338}
    postcondition:
      m10: [0.267278795942387, 0.44163462814921417]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.2807651400984484, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m10: {weight: 1.0, bias: 0.06153373475331203, std: 0.003954331101404184}
    postcondition:
      m10: [0.3265733316137781, 0.3580244180897426]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.16666666666666666, 0.16666666666666666]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m10:
      - [0.9950248756218907, 0.0024875621890547268, 0.0024875621890547268]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.012215499639416857, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m10: {weight: 1.0, bias: 0.0005680350600697793, std: 0.001689712434363246}
    postcondition:
      m10: [0.00700895438062931, 0.018558115018343962]
  kettle_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.42857142857142855, 0.14285714285714285, 0.2857142857142857, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.33003300330033003, 0.003300330033003301, 0.003300330033003301, 0.6633663366336633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.004926108374384236, 0.004926108374384236, 0.4926108374384236, 0.49753694581280783]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 3}
  hand_distance:
    pre: {mean: 0.33728318006129765, std: 0.002157632376174572}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m10: {weight: 1.0, bias: 0.010472179243067222, std: 0.002157632376174572}
    postcondition:
      m10: [0.339715947162873, 0.3557947714458566]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.0374918120683957, std: 0.004785581897341011}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -4.917463486941073e-07, std: 0.0001}
    postcondition:
      m10: [0.023209008467080933, 0.05177363217701307]
  teabag_kettle_distance:
    pre: {mean: 0.2841530921389948, std: 0.010271176279941594}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 0.061479765232062576, std: 0.016510369445242392}
    postcondition:
      m10: [0.26732962171700486, 0.42393609302511]
  teabag_hand_distance:
    pre: {mean: 0.27242495200732036, std: 0.01756822645438855}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -2.3045459923894582e-06, std: 0.0001}
    postcondition:
      m10: [0.22000539972578348, 0.3248398951968725]
  cup_kettle_distance:
    pre: {mean: 0.27712487423211396, std: 0.0007026372942215573}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.0, bias: 0.33356102537785554, std: 0.002018779326986616}
    postcondition:
      m10: [0.3275223343028179, 0.33959971645289316]
  cup_hand_distance:
    pre: {mean: 0.26371914072062297, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -1.2826970393250056e-08, std: 0.0001}
    postcondition:
      m10: [0.26341806670994244, 0.26402018907736274]
  kettle_hand_distance:
    pre: {mean: 0.3389239444261296, std: 0.00036406616236796897}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 0.005163492318916958, std: 0.0001813871062201552}
    postcondition:
      m10: [0.34283861454470627, 0.34533625894538694]
