format: skilligent.affordance/1
name: aff46
action: m07
actions: [m06, m07]
action_prior: [0.4444444444444444, 0.5555555555555556]
cluster:
  pattern: +00+0000-000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m07: 4, m06: 3}
  fixed:
    m07: [teabag_distance, cup_distance, kettle_distance, hand_distance, cup_kettle_distance]
    m06: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, cup_hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.24076229201527197, std: 0.07092855160592043}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m06: {weight: 1.0, bias: 0.03518047234499985, std: 0.007606478426558343}
      m07: {weight: 0.9877175617411325, bias: 0.01692492299073238, std: 0.0027850896295952424}
    postcondition:
      m06: [0.09078010965099309, 0.34110967016393934]
      m07: [0.13789650657354863, 0.4604550588612418]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_distance:
    pre: {mean: 0.18528106507983733, std: 0.01762825536330633}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m06: {weight: 1.0, bias: 0.03306167560049748, std: 0.0017112388178434773}
      m07: {weight: 1.0, bias: 0.015269009465348274, std: 0.003642247465898556}
    postcondition:
      m06: [0.19433247533670456, 0.2047132078917136]
      m07: [0.2010452660444221, 0.2282847316451376]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m07:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 0, m07: 0}
  kettle_distance:
    pre: {mean: 0.014753734901846343, std: 0.0015903195148237125}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m06: {weight: 1.0, bias: 0.0024535920292276235, std: 0.0011288154745483449}
      m07: {weight: 1.0, bias: -5.109392724470408e-05, std: 0.0011288154745483449}
    postcondition:
      m06: [0.012113696704753292, 0.018984056977521646]
      m07: [0.012347271904396558, 0.019545685179711468]
  kettle_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
      m07:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
    postcondition: {m06: 1, m07: 1}
  kettle_weight:
    pre: [0.09090909090909091, 0.09090909090909091, 0.45454545454545453, 0.36363636363636365]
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
      - [0.002481389578163772, 0.002481389578163772, 0.7468982630272953, 0.2481389578163772]
      m07:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.001988071570576541, 0.7972166998011929, 0.1988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 2, m07: 1}
  hand_distance:
    pre: {mean: 0.22413261469932633, std: 0.032311894827982246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m06: {weight: 1.0, bias: -0.003077424891095091, std: 0.0017263166711147682}
      m07: {weight: 0.9865995484094173, bias: 0.0075726896388696036, std: 0.0017263166711147682}
    postcondition:
      m06: [0.20068968763173195, 0.2232561021332024]
      m07: [0.10559282299828235, 0.36525171128023126]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.09819324282839281, std: 0.10184066661452267}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.3066827054403207e-07, std: 0.0001}
      m07: {weight: 1.0, bias: -5.593544408516449e-06, std: 0.0001}
    postcondition:
      m06: [0.02350739477877905, 0.05293809454719372]
      m07: [-0.21530324689543184, 0.5016340967091042]
  teabag_kettle_distance:
    pre: {mean: 0.23061791842037996, std: 0.07484799621063401}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.03452786841127361, std: 0.008865285046299135}
      m07: {weight: 1.0, bias: 0.012950126711650994, std: 0.0033201498018056237}
    postcondition:
      m06: [0.07655075628215097, 0.329045030584015]
      m07: [0.11280505983935554, 0.4678528705225621]
  teabag_hand_distance:
    pre: {mean: 0.332998143804769, std: 0.1046609463854435}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.9917939058339273e-05, std: 0.0001}
      m07: {weight: 1.0, bias: -4.5384719068453094e-06, std: 0.0001}
    postcondition:
      m06: [0.1969398663471496, 0.35840024296799017]
      m07: [-0.003743365753674399, 0.75269283323161]
  cup_kettle_distance:
    pre: {mean: 0.1722469819710048, std: 0.017135294800132463}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.18632852320681456, std: 0.0001}
      m07: {weight: 1.0, bias: 0.015193896474275263, std: 0.004122218925941185}
    postcondition:
      m06: [0.1859110358766336, 0.18674601053699552]
      m07: [0.1890162049326874, 0.21331230502006981]
  cup_hand_distance:
    pre: {mean: 0.2640143161994732, std: 0.033691954015925334}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.730391810580064e-07, std: 0.0001}
      m07: {weight: 1.0, bias: 4.6508012954693534e-08, std: 0.0001}
    postcondition:
      m06: [0.2649493128776162, 0.26554684874311857]
      m07: [0.12099444908465556, 0.4051833698552038]
  kettle_hand_distance:
    pre: {mean: 0.22188422636697225, std: 0.031732545151283535}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -0.008147467008882006, std: 0.0007770303265392614}
      m07: {weight: 1.0, bias: 0.0038224234612954863, std: 0.002476282275709627}
    postcondition:
      m06: [0.1975446374159828, 0.21698305256652903]
      m07: [0.10112931041035822, 0.35999336079642874]
