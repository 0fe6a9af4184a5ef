format: skilligent.affordance/1
name: aff58
action: m17
actions: [m16, m17]
action_prior: [0.4375, 0.5625]
cluster:
  pattern: -00-00000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 14
  primitives: {m17: 8, m16: 6}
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
    pre: {mean: 0.3100681887116106, std: 0.029970611629315653}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m16: {weight: 0.7834829367876331, bias: 0.046092038436154566, std: 0.002472717351181521}
      m17: {weight: 0.5008738124513925, bias: 0.09861520819518921, std: 0.002472717351181521}
    postcondition:
      m16: [0.23862101825687773, 0.3664877374742037]
      m17: [0.20703513147300262, 0.2878317029078155]
  teabag_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m17: 0}
  teabag_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m17: 0}
  cup_distance:
    pre: {mean: 0.2867252866958071, std: 0.010663920566104938}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m16: {weight: 1.0, bias: -0.020538845747522582, std: 0.0015947032180664686}
      m17: {weight: 1.0, bias: -0.0413520875257366, std: 0.0015947032180664686}
    postcondition:
      m16: [0.27165666591930343, 0.2843413966491097]
      m17: [0.23148560359676207, 0.2415419092394957]
  cup_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m17: 0}
  cup_weight:
    pre: [0.7894736842105263, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m16:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m17:
      - [0.9955752212389382, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m16: 0, m17: 0}
  kettle_distance:
    pre: {mean: 0.015399182297413843, std: 0.0003984213207681605}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m16: {weight: 1.0, bias: -7.1521568524874485e-06, std: 0.0003984213207681605}
      m17: {weight: 1.0, bias: -0.00012287285219804217, std: 0.0003984213207681605}
    postcondition:
      m16: [0.01377575661633588, 0.01701899437378361]
      m17: [0.013196280111116648, 0.017348320747567373]
  kettle_contact:
    pre: [0.0625, 0.9375]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
    postcondition: {m16: 1, m17: 1}
  kettle_weight:
    pre: [0.05555555555555555, 0.8333333333333334, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.001422475106685633, 0.9957325746799431, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m17:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.001107419712070875, 0.9966777408637875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 1, m17: 1}
  hand_distance:
    pre: {mean: 0.2372126843969205, std: 0.024222998777454173}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m16: {weight: 1.0, bias: -0.0018759664293856494, std: 0.004635119791100738}
      m17: {weight: 0.8295829474503381, bias: 0.039943278450857385, std: 0.0018375466267085713}
    postcondition:
      m16: [0.19023867305697315, 0.30210697799582664]
      m17: [0.1611642266966601, 0.29881335092290473]
  hand_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m17: 0}
  hand_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m17: 0}
  teabag_cup_distance:
    pre: {mean: 0.037919223088409566, std: 0.0049304562531262185}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 0.9992913665707884, bias: 2.841346802815066e-05, std: 0.0001}
      m17: {weight: 1.0, bias: -1.814326138016662e-05, std: 0.0001}
    postcondition:
      m16: [0.018748539761306516, 0.05627043736506854]
      m17: [0.02594942165790564, 0.05047009121952487]
  teabag_kettle_distance:
    pre: {mean: 0.29556171062398423, std: 0.029615494479658496}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 0.7647727003847499, bias: 0.04924724974365649, std: 0.0011174109673085578}
      m17: {weight: 0.4752687574086945, bias: 0.09928117589975355, std: 0.0018257109257312169}
    postcondition:
      m16: [0.22597947017786554, 0.35043445319249433]
      m17: [0.19658835054749157, 0.27087073858969246]
  teabag_hand_distance:
    pre: {mean: 0.27212005735852235, std: 0.018640305282425117}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 0.9420774185210591, bias: 0.016842796402736056, std: 0.0003826689582869069}
      m17: {weight: 0.9993100367930932, bias: 0.00018404264233843476, std: 0.0001}
    postcondition:
      m16: [0.23246431258907407, 0.33427932284622486]
      m17: [0.21818305247141595, 0.30986650910148333]
  cup_kettle_distance:
    pre: {mean: 0.2723147980665227, std: 0.010242821944545675}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.019752683513592616, std: 0.0012272875632039167}
      m17: {weight: 0.0, bias: 0.22325982436758424, std: 0.0006839949323537673}
    postcondition:
      m16: [0.259120853109833, 0.26867029837532785]
      m17: [0.22117565178064433, 0.22534399695452415]
  cup_hand_distance:
    pre: {mean: 0.2563109168686423, std: 0.015232105927755677}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 0.9999839413710031, bias: 4.148057198264758e-06, std: 0.0001}
      m17: {weight: 1.0, bias: 1.0458791243131427e-07, std: 0.0001}
    postcondition:
      m16: [0.2556612640775469, 0.27253332353450116]
      m17: [0.19591554072447498, 0.3050267973054291]
  kettle_hand_distance:
    pre: {mean: 0.2297357406673335, std: 0.024458337632629706}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0015248287418620544, std: 0.004494473332282577}
      m17: {weight: 0.8092735723504103, bias: 0.047706710752444224, std: 0.0008971699004751822}
    postcondition:
      m16: [0.18971723361613363, 0.294081288835088]
      m17: [0.15855177655073294, 0.29578535384988824]
