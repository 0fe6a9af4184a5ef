format: skilligent.affordance/1
name: aff12
action: m21
actions: [m12, m21]
action_prior: [0.2909090909090909, 0.7090909090909091]
cluster:
  pattern: -00-00+00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 53
  primitives: {m21: 38, m12: 15}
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
    pre: {mean: 0.29263303250436473, std: 0.04270024648872932}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m12: {weight: 0.16267617045712912, bias: 0.13201195342730404, std: 0.02287524489246898}
      m21: {weight: 1.0, bias: -0.1217447845576235, std: 0.01884100137275711}
    postcondition:
      m12: [0.11787565481121005, 0.2598338689030373]
      m21: [0.04778645705272916, 0.24915579127365844]
  teabag_contact:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_weight:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.2778480261032495, std: 0.038481554887848414}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m12: {weight: 0.0, bias: 0.1668921663964449, std: 0.0021558226233566796}
      m21: {weight: 1.0, bias: -0.12972360005894387, std: 0.013222514306193662}
    postcondition:
      m12: [0.1575825767059855, 0.17620175608690433]
      m21: [0.08683941746678378, 0.16735868359614606]
  cup_contact:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_weight:
    pre: [0.9310344827586207, 0.017241379310344827, 0.017241379310344827, 0.017241379310344827, 0.017241379310344827]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m12:
      - [0.9975062344139647, 0.000623441396508728, 0.000623441396508728, 0.000623441396508728, 0.000623441396508728]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m21:
      - [0.9989754098360658, 0.0002561475409836066, 0.0002561475409836066, 0.0002561475409836066, 0.0002561475409836066]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m12: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.05457299414806984, std: 0.027499925758551966}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m12: {weight: 1.0, bias: 0.0024531352911485033, std: 0.0003984213207681605}
      m21: {weight: 0.0, bias: 0.21723768750778033, std: 0.01846654421483138}
    postcondition:
      m12: [0.01205179663608469, 0.016504364322484786]
      m21: [0.16210887505744057, 0.27236649995812007]
  kettle_contact:
    pre: [0.7090909090909091, 0.2909090909090909]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0006246096189881324, 0.9993753903810118]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 1, m21: 0}
  kettle_weight:
    pre: [0.6842105263157895, 0.017543859649122806, 0.017543859649122806, 0.2807017543859649]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0006238303181534623, 0.0006238303181534623, 0.0006238303181534623, 0.9981285090455395]
      m21:
      - [0.9992313604919294, 0.000256213169356905, 0.000256213169356905, 0.000256213169356905]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 3, m21: 0}
  hand_distance:
    pre: {mean: 0.3030390672846179, std: 0.05184684949629723}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m12: {weight: 0.0, bias: 0.212211299820308, std: 0.039174208666746736}
      m21: {weight: 0.3479882554101907, bias: 0.10527139301712415, std: 0.02498944502050361}
    postcondition:
      m12: [0.09506066630364851, 0.3293619333369675]
      m21: [0.11454863023339165, 0.2940357555774773]
  hand_contact:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  hand_weight:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.03789332503988765, std: 0.004743484363499851}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.9943826986990242, bias: 0.0002291924292239784, std: 0.0001}
      m21: {weight: 0.9973860259704855, bias: 0.00010612048401054649, std: 0.0001}
    postcondition:
      m12: [0.024641139006121263, 0.05222572187140445]
      m21: [0.023325533364859513, 0.052060500871854376]
  teabag_kettle_distance:
    pre: {mean: 0.26109755657597533, std: 0.05676371159704128}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.14562758066601722, bias: 0.1248660708025343, std: 0.023356428648697334}
      m21: {weight: 0.9994097302214412, bias: 0.0001421009921736622, std: 0.0001}
    postcondition:
      m12: [0.1034283736282317, 0.2459907734561237]
      m21: [0.17286463053952222, 0.28526320146667006]
  teabag_hand_distance:
    pre: {mean: 0.26411892436696033, std: 0.03619618291958515}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.9961846028763471, bias: 0.0011900410826718537, std: 0.0006322068835381937}
      m21: {weight: 1.0, bias: -2.8808373401742326e-05, std: 0.00010356666539914254}
    postcondition:
      m12: [0.175856056543566, 0.36266265649684387]
      m21: [0.14832754852805632, 0.37592339456554136]
  cup_kettle_distance:
    pre: {mean: 0.24913688803060127, std: 0.05330121356074203}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.0, bias: 0.15272835177712718, std: 0.002793655965648882}
      m21: {weight: 0.9993761566481029, bias: 0.00014127587417397288, std: 0.0001}
    postcondition:
      m12: [0.14438155929658344, 0.16107514425767092]
      m21: [0.1686912635446395, 0.27014218193348705]
  cup_hand_distance:
    pre: {mean: 0.24961473007375576, std: 0.028927152963444343}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: 1.9231063519253853e-06, std: 0.0001}
      m21: {weight: 0.9999623858636022, bias: 8.571820280092004e-06, std: 0.0001}
    postcondition:
      m12: [0.17208316136105917, 0.333317572432819]
      m21: [0.15915608202996834, 0.3376373244160405]
  kettle_hand_distance:
    pre: {mean: 0.30575923756733175, std: 0.04972913916933329}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.0, bias: 0.2115240779363461, std: 0.038653341314903014}
      m21: {weight: 0.9999582265751469, bias: 1.3531996810832081e-05, std: 0.0001}
    postcondition:
      m12: [0.09618382800939584, 0.32686432786329633]
      m21: [0.15021213396411806, 0.4275820218622396]
