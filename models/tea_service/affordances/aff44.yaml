format: skilligent.affordance/1
name: aff44
action: m09
actions: [m09, m12]
action_prior: [0.625, 0.375]
cluster:
  pattern: -00-00-00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 14
  primitives: {m09: 9, m12: 5}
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
    pre: {mean: 0.3400973055703231, std: 0.0392918394650094}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m09: {weight: 1.0, bias: -0.07201854827259366, std: 0.018873696092512462}
      m12: {weight: 0.30865518177800094, bias: 0.08039792112654665, std: 0.031659784174197125}
    postcondition:
      m09: [0.13854231763648095, 0.4202187419594663]
      m12: [0.08177499078655506, 0.27640838048885563]
  teabag_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m12:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m12: 0}
  teabag_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m12:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m12: 0}
  cup_distance:
    pre: {mean: 0.33101706260361813, std: 0.04353902524625059}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m09: {weight: 1.0, bias: -0.07022780697589995, std: 0.010472359168601496}
      m12: {weight: 0.00609818524889983, bias: 0.16632459500635105, std: 0.0016066478275383659}
    postcondition:
      m09: [0.11753894936998993, 0.42819180312982247]
      m12: [0.15992588726391158, 0.1764953967710858]
  cup_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m12:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m12: 0}
  cup_weight:
    pre: [0.7894736842105263, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m09:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m12:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m09: 0, m12: 0}
  kettle_distance:
    pre: {mean: 0.10296270483677993, std: 0.06887015096894528}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m09: {weight: 0.18180753882988054, bias: -0.009420158220286244, std: 0.007904665972297324}
      m12: {weight: 1.0, bias: -0.00273049362005772, std: 0.0003984213207681605}
    postcondition:
      m09: [-0.006152039701912155, 0.042597594166040156]
      m12: [0.009661682902111772, 0.01410631435719413]
  kettle_contact:
    pre: [0.625, 0.375]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m12:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
    postcondition: {m09: 0, m12: 1}
  kettle_weight:
    pre: [0.5555555555555556, 0.05555555555555555, 0.05555555555555555, 0.3333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m12:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.001658374792703151, 0.001658374792703151, 0.001658374792703151, 0.9950248756218905]
    postcondition: {m09: 0, m12: 3}
  hand_distance:
    pre: {mean: 0.35236332144978244, std: 0.047415338612487874}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m09: {weight: 0.9805578184450696, bias: -0.0056768309372525316, std: 0.00397460284741277}
      m12: {weight: 0.43245567556589076, bias: 0.10050968710474228, std: 0.0029521353057017437}
    postcondition:
      m09: [0.23002650436499564, 0.4771200922189428]
      m12: [0.17575901079212736, 0.3082122171749347]
  hand_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m12:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m12: 0}
  hand_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m12:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m12: 0}
  teabag_cup_distance:
    pre: {mean: 0.03666028551426641, std: 0.0052069654860446915}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.9889965625333774, bias: 0.00044111920272610155, std: 0.0001}
      m12: {weight: 0.9991128174933953, bias: 3.625963583787639e-05, std: 0.0001}
    postcondition:
      m09: [0.019834789966601457, 0.052690392639786546]
      m12: [0.022561079409885148, 0.05235052341340089]
  teabag_kettle_distance:
    pre: {mean: 0.2897588796396269, std: 0.04522707334045926}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.9993617806201867, bias: 0.0001574469874012959, std: 0.0001}
      m12: {weight: 0.3428487497674492, bias: 0.060691469308856785, std: 0.029283024838602904}
    postcondition:
      m09: [0.13045185385147773, 0.4195908914146207]
      m12: [0.07831853483628445, 0.25991886622134575]
  teabag_hand_distance:
    pre: {mean: 0.2597962109317864, std: 0.041031076457307206}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -5.70197442420422e-05, std: 0.0001}
      m12: {weight: 0.9999225009347431, bias: -1.6069864873236028e-05, std: 0.0001}
    postcondition:
      m09: [0.12835565544363464, 0.35762734620486086]
      m12: [0.20775191963684572, 0.37205510732858493]
  cup_kettle_distance:
    pre: {mean: 0.282304504597029, std: 0.048778791344330746}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -5.745860180119935e-06, std: 0.0001}
      m12: {weight: 0.02597377427153813, bias: 0.1501903820428685, std: 0.0010430118397109168}
    postcondition:
      m09: [0.11126779748144561, 0.4266911462625072]
      m12: [0.1541396922923019, 0.1621515264916682]
  cup_hand_distance:
    pre: {mean: 0.2531000484834894, std: 0.034603590324617364}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 4.640159082734839e-06, std: 0.0001}
      m12: {weight: 0.9996323836016576, bias: 8.90805725347943e-05, std: 0.0001}
    postcondition:
      m09: [0.1709922368991273, 0.3032250865887013]
      m12: [0.17440784383908775, 0.38934885420517434]
  kettle_hand_distance:
    pre: {mean: 0.34748543389291225, std: 0.04491704858638153}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -1.7586576269342422e-07, std: 0.0001}
      m12: {weight: 0.3739296970773191, bias: 0.11978657767353389, std: 0.005479189129867877}
    postcondition:
      m09: [0.24014128720301864, 0.4748467529513287]
      m12: [0.18139014250723676, 0.3045799948072019]
