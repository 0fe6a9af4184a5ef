format: skilligent.affordance/1
name: aff23
action: m26
actions: [m03, m26]
action_prior: [0.17857142857142858, 0.8214285714285714]
cluster:
  pattern: 000000-00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 54
  primitives: {m26: 45, m03: 9}
  fixed:
    m26: [teabag_distance, cup_distance, hand_distance, teabag_cup_distance, cup_hand_distance]
    m03: [teabag_distance, kettle_distance]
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
    pre: {mean: 0.03538256837337675, std: 0.013989888405024346}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m03: {weight: 1.0, bias: 0.003401267967752525, std: 0.002241168301703248}
      m26: {weight: 0.9912018079114884, bias: 0.0003278048538990663, std: 0.002241168301703248}
    postcondition:
      m03: [0.0008370904880894946, 0.021738427811219745]
      m26: [0.018749460471670493, 0.0629503452856788]
  teabag_contact:
    pre: [0.8214285714285714, 0.17857142857142858]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m26:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  teabag_weight:
    pre: [0.8214285714285714, 0.17857142857142858]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m26:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  cup_distance:
    pre: {mean: 0.05936848191288413, std: 0.11792303571308409}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m03: {weight: 0.9479989183899911, bias: 0.01909511066800336, std: 0.0019525956724365187}
      m26: {weight: 1.0, bias: 0.0002239908455872333, std: 0.0028792759611592222}
    postcondition:
      m03: [0.17772041278039832, 0.46125545175948324]
      m26: [-0.004040650832135754, 0.02022481850994426]
  cup_contact:
    pre: [0.17857142857142858, 0.8214285714285714]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00021734405564007825, 0.99978265594436]
    postcondition: {m03: 0, m26: 1}
  cup_weight:
    pre: [0.17543859649122806, 0.7894736842105263, 0.03508771929824561]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m03:
      - [0.9980039920159681, 0.0009980039920159682, 0.0009980039920159682]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m26:
      - [0.9803921568627451, 0.00980392156862745, 0.00980392156862745]
      - [0.00022212350066637052, 0.9995557529986674, 0.00022212350066637052]
      - [0.0049504950495049506, 0.0049504950495049506, 0.9900990099009901]
    postcondition: {m03: 0, m26: 1}
  kettle_distance:
    pre: {mean: 0.3713787801159707, std: 0.07873899687621587}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m03: {weight: 0.9610737118850536, bias: 0.0039229574023665215, std: 0.001689712434363246}
      m26: {weight: 1.0, bias: -0.029347126307054723, std: 0.003965668029684924}
    postcondition:
      m03: [0.4486763973778382, 0.5629561701573066]
      m26: [0.17687674611488577, 0.44684948564662674]
  kettle_contact:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  kettle_weight:
    pre: [0.9482758620689655, 0.017241379310344827, 0.017241379310344827, 0.017241379310344827]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m26:
      - [0.9993482511405606, 0.00021724961981316537, 0.00021724961981316537, 0.00021724961981316537]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0, m26: 0}
  hand_distance:
    pre: {mean: 0.17940831367947374, std: 0.12173244958501168}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m03: {weight: 1.0, bias: -0.03886002801632594, std: 0.0028189405590727493}
      m26: {weight: 1.0, bias: -0.057076999733705995, std: 0.002157632376174572}
    postcondition:
      m03: [0.34159322067097425, 0.4775587533233751]
      m26: [0.060978823015189886, 0.07607272434273488]
  hand_contact:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  hand_weight:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.08516257298526037, std: 0.10701669253304484}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0054128317041601875, std: 0.006535830602780585}
      m26: {weight: 1.0, bias: 4.922516708922849e-05, std: 0.00012805955645381003}
    postcondition:
      m03: [0.19112153448501804, 0.45573551760233066]
      m26: [0.017017739706054285, 0.06026460805694339]
  teabag_kettle_distance:
    pre: {mean: 0.35368946932559503, std: 0.08875028058560734}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.012107085956946052, std: 0.005188920115565924}
      m26: {weight: 1.0, bias: -0.025054690541226395, std: 0.005323548716889913}
    postcondition:
      m03: [0.4508223081670626, 0.5722100326803103]
      m26: [0.14445197232126705, 0.4448440704254554]
  teabag_hand_distance:
    pre: {mean: 0.14973021000735035, std: 0.1375586351966696}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.036082290487472565, std: 0.00575679404327469}
      m26: {weight: 0.9796556820079225, bias: -0.05442007039600487, std: 0.0016134527682250346}
    postcondition:
      m03: [0.33621745392128366, 0.4956598765782392]
      m26: [-0.015639950333650933, 0.0817115728764447]
  cup_kettle_distance:
    pre: {mean: 0.32116200340432727, std: 0.05894603788826014}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 9.42609438034678e-09, std: 0.0001}
      m26: {weight: 1.0, bias: -0.0299681539554785, std: 0.004869752133301885}
    postcondition:
      m03: [0.13626740003281612, 0.32907159056671775]
      m26: [0.16500143247486226, 0.45278327343509733]
  cup_hand_distance:
    pre: {mean: 0.1470124980789852, std: 0.05225834268089306}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0, std: 0.0001}
      m26: {weight: 0.0, bias: 0.06777053589697368, std: 0.0013748463622090168}
    postcondition:
      m03: [0.15976756804471728, 0.3584749936645154]
      m26: [0.06364642204069788, 0.07189464975324948]
  kettle_hand_distance:
    pre: {mean: 0.298770683621022, std: 0.051964587325944514}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 2.553781888428277e-08, std: 0.0001}
      m26: {weight: 1.0, bias: -3.226300696971644e-09, std: 0.0001}
    postcondition:
      m03: [0.2549766200195204, 0.45444639619274263]
      m26: [0.1450563660151238, 0.43010867519540263]
