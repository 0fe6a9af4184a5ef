format: skilligent.affordance/1
name: aff64
action: m06
actions: [m06, m07]
action_prior: [0.75, 0.25]
cluster:
  pattern: +00+0000-+00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 14
  primitives: {m06: 11, m07: 3}
  fixed:
    m06: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance]
    m07: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_hand_distance, kettle_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0015498882480697656}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0017112388178434773}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0011288154745483449}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0017263166711147682}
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
    pre: {mean: 0.1944513859505283, std: 0.06544654573962697}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m06: {weight: 1.0, bias: 0.031893948397915796, std: 0.008386382071518038}
      m07: {weight: 0.9276938412504947, bias: 0.04089651398658015, std: 0.0015498882480697656}
    postcondition:
      m06: [0.09689258843742699, 0.3174777023548249]
      m07: [-0.04414364585012909, 0.6170678349417288]
  teabag_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_distance:
    pre: {mean: 0.17448735186482328, std: 0.013694299516039924}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m06: {weight: 1.0, bias: 0.031716239834965215, std: 0.0017532724261618993}
      m07: {weight: 1.0, bias: 0.024248144686321704, std: 0.004263505169839614}
    postcondition:
      m06: [0.19413166429962375, 0.20463103655040438]
      m07: [0.20797698550880434, 0.23952377694183125]
  cup_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_weight:
    pre: [0.8333333333333334, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m07:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 0, m07: 0}
  kettle_distance:
    pre: {mean: 0.013462019435274936, std: 0.0015576499498378977}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m06: {weight: 1.0, bias: 0.002760998880210372, std: 0.0011288154745483449}
      m07: {weight: 1.0, bias: 4.444769515400566e-05, std: 0.0011288154745483449}
    postcondition:
      m06: [0.012209589057811946, 0.019041167253999864]
      m07: [0.01205662217870976, 0.019339006585730418]
  kettle_contact:
    pre: [0.0625, 0.9375]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0008326394671107411, 0.9991673605328892]
      m07:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m06: 1, m07: 1}
  kettle_weight:
    pre: [0.05555555555555555, 0.05555555555555555, 0.2222222222222222, 0.6666666666666666]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0008312551953449709, 0.0008312551953449709, 0.915211970074813, 0.0831255195344971]
      m07:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.7468982630272953, 0.2481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 2, m07: 1}
  hand_distance:
    pre: {mean: 0.18601102566199818, std: 0.02839358853161415}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m06: {weight: 1.0, bias: 0.037296014059719586, std: 0.016035218132336417}
      m07: {weight: 1.0, bias: 0.0109399698367157, std: 0.0017263166711147682}
    postcondition:
      m06: [0.1104892184259609, 0.3337691288193988]
      m07: [0.12782279377165895, 0.27471688195204674]
  hand_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  hand_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.05670058841248237, std: 0.08052904467265991}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 3.4421094009201063e-06, std: 0.0001}
      m07: {weight: 1.0, bias: -1.631028755708433e-05, std: 0.0001}
    postcondition:
      m06: [0.0200251311522991, 0.0516789157260223]
      m07: [-0.39099279284143373, 0.6572760676979167]
  teabag_kettle_distance:
    pre: {mean: 0.18347041594052085, std: 0.06804887185770038}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.030112590546323724, std: 0.008569596353904491}
      m07: {weight: 1.0, bias: 0.021164114992122018, std: 0.00904120281992887}
    postcondition:
      m06: [0.08360108763774533, 0.30428617909637296]
      m07: [-0.07324037156522484, 0.6265315029756033]
  teabag_hand_distance:
    pre: {mean: 0.25825455923890284, std: 0.07501622083358775}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.3372361139384942e-05, std: 0.0001784086045573375}
      m07: {weight: 1.0, bias: -1.2221367085526088e-05, std: 0.0001}
    postcondition:
      m06: [0.103520358223053, 0.3868520385197205]
      m07: [-0.12544098721897884, 0.7376622453427097]
  cup_kettle_distance:
    pre: {mean: 0.16271824708140922, std: 0.013073610266899027}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.18614832671163398, std: 0.000285355334502194}
      m07: {weight: 0.0, bias: 0.21016064132272447, std: 0.004825367580065296}
    postcondition:
      m06: [0.18519800826889854, 0.18709864515436941]
      m07: [0.19575582314372422, 0.2245654595017247]
  cup_hand_distance:
    pre: {mean: 0.23437733947125824, std: 0.03404280475506435}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -4.329286376668225e-05, std: 0.0001}
      m07: {weight: 1.0, bias: -2.8404549593704274e-06, std: 0.0001}
    postcondition:
      m06: [0.13309722886479092, 0.34707229832451153]
      m07: [0.1664919041733949, 0.260085169286698]
  kettle_hand_distance:
    pre: {mean: 0.1852230430310405, std: 0.028343789655455965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.02937657890541835, std: 0.014955156863095537}
      m07: {weight: 1.0, bias: 0.009711139363889065, std: 0.0006086225540584336}
    postcondition:
      m06: [0.10245580354619245, 0.3272063896945229]
      m07: [0.1254760660625731, 0.262694817712028]
