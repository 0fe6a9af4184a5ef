format: skilligent.affordance/1
name: aff37
action: m03
actions: [m03, m26]
action_prior: [0.5384615384615384, 0.46153846153846156]
cluster:
  pattern: 000+00-00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m03: 6, m26: 5}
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
    pre: {mean: 0.021093400354678646, std: 0.016072501383767517}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m03: {weight: 1.0, bias: 0.0026413363882036092, std: 0.002472717351181521}
      m26: {weight: 0.8983996427640443, bias: 0.00552697394759309, std: 0.002472717351181521}
    postcondition:
      m03: [0.0015051601670763842, 0.02105927810572239]
      m26: [0.006713419368388925, 0.06909074489946698]
  teabag_contact:
    pre: [0.46153846153846156, 0.5384615384615384]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  teabag_weight:
    pre: [0.46153846153846156, 0.5384615384615384]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  cup_distance:
    pre: {mean: 0.13357027625020212, std: 0.13052009187437671}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m03: {weight: 0.9821173489174568, bias: 0.016301540235182776, std: 0.0015947032180664686}
      m26: {weight: 1.0, bias: 0.0074067365112898565, std: 0.0015947032180664686}
    postcondition:
      m03: [0.10049392550256131, 0.4084026672565294]
      m26: [0.004163711409565047, 0.016399789266885442]
  cup_contact:
    pre: [0.5384615384615384, 0.46153846153846156]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
    postcondition: {m03: 0, m26: 1}
  cup_weight:
    pre: [0.4375, 0.0625, 0.3125, 0.125, 0.0625]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m26:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0019841269841269845, 0.0019841269841269845, 0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845]
      - [0.004901960784313726, 0.004901960784313726, 0.004901960784313726, 0.9803921568627453, 0.004901960784313726]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m03: 0, m26: 2}
  kettle_distance:
    pre: {mean: 0.42514173806761807, std: 0.1077428672947561}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m03: {weight: 1.0, bias: -0.015101727460286716, std: 0.0018120289543901563}
      m26: {weight: 0.9375644763175736, bias: -0.01256727683662311, std: 0.002174718922111631}
    postcondition:
      m03: [0.22952793645961544, 0.7443885314505384]
      m26: [0.23281093332870306, 0.36617218992073175]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m26:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0, m26: 0}
  hand_distance:
    pre: {mean: 0.2820453035956977, std: 0.1546854748334527}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m03: {weight: 1.0, bias: -0.047753831920782926, std: 0.013068908991993785}
      m26: {weight: 1.0, bias: -0.05738118506232157, std: 0.0018375466267085713}
    postcondition:
      m03: [0.17058538363753584, 0.5594356436835182]
      m26: [0.062234225276118584, 0.07336831102516418]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.14839014300301223, std: 0.11434207514494875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9415882166881236, bias: 0.026730784800712244, std: 0.00325325301113758}
      m26: {weight: 0.9955813661488501, bias: 0.0002126602781280032, std: 0.0001}
    postcondition:
      m03: [0.11348103490158987, 0.3971989496562657]
      m26: [0.004633593032708043, 0.06569952883032112]
  teabag_kettle_distance:
    pre: {mean: 0.41630435532640814, std: 0.1158876079975498}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9863556281477248, bias: -0.0052869625552283235, std: 0.003493356706362111}
      m26: {weight: 0.9728407836492128, bias: -0.02553227169349966, std: 0.0010408669164921678}
    postcondition:
      m03: [0.24777578984494214, 0.7328815294770301]
      m26: [0.20773169307601164, 0.35001481245948723]
  teabag_hand_distance:
    pre: {mean: 0.2700978427800902, std: 0.17141953223854925}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.046430093788763366, std: 0.01254876221836475}
      m26: {weight: 1.0, bias: -0.055501768491943514, std: 0.0017045451737216842}
    postcondition:
      m03: [0.1800672789994451, 0.5579304483621286]
      m26: [-0.032495397469698005, 0.11289287079128768]
  cup_kettle_distance:
    pre: {mean: 0.30136667255276284, std: 0.04530576588491395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 1.2390374846497446e-08, std: 0.0001}
      m26: {weight: 0.9534967750890981, bias: -0.022129924457856352, std: 0.0033413543730540403}
    postcondition:
      m03: [0.14052152321611366, 0.4132277929822842]
      m26: [0.22626599928042052, 0.3602258172672688]
  cup_hand_distance:
    pre: {mean: 0.19613791424452923, std: 0.07219606881694741}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0, std: 0.0001}
      m26: {weight: 0.20885248817697438, bias: 0.04124180098453681, std: 0.0001}
    postcondition:
      m03: [0.17099868729049061, 0.34187551651925396]
      m26: [0.06539154800363647, 0.06879511189006995]
  kettle_hand_distance:
    pre: {mean: 0.32639770219677666, std: 0.05826308679470737}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9999999048626267, bias: 6.318158771168036e-08, std: 0.0001}
      m26: {weight: 1.0, bias: -8.029119730190715e-09, std: 0.0001}
    postcondition:
      m03: [0.28618938933706956, 0.45890223377790546]
      m26: [0.21047225902532066, 0.3315677334168321]
