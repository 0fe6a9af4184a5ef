format: skilligent.affordance/1
name: aff28
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: +00+0000+-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m10: 7}
  fixed:
    m10: [cup_distance, kettle_distance, teabag_cup_distance]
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
    pre: {mean: 0.2702400904061282, std: 0.017921211823990695}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m10: {weight: 0.9231083211586513, bias: 0.0853342059394812, std: 0.012518411942171119}
    postcondition:
      m10: [0.27217241364170264, 0.39741775056638606]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.26035827950218055, std: 0.0195148964961715}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m10: {weight: 0.7663271455219347, bias: 0.11961473317997426, std: 0.004846416377207519}
    postcondition:
      m10: [0.2715186536445976, 0.36675004700316705]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.8, 0.1, 0.1]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.0012468827930174565, 0.0012468827930174565]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.012105278764501138, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m10: {weight: 1.0, bias: 0.0013243287469333728, std: 0.001689712434363246}
    postcondition:
      m10: [0.006982926804076187, 0.019876288218792837]
  kettle_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0012484394506866417, 0.9987515605493134]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.45454545454545453, 0.18181818181818182, 0.2727272727272727, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.1988071570576541, 0.001988071570576541, 0.001988071570576541, 0.7972166998011929]
      - [0.004926108374384236, 0.4926108374384236, 0.004926108374384236, 0.49753694581280783]
      - [0.003300330033003301, 0.003300330033003301, 0.33003300330033003, 0.6633663366336633]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 3}
  hand_distance:
    pre: {mean: 0.336558210618821, std: 0.029955956817815765}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m10: {weight: 1.0, bias: -0.014853426058216521, std: 0.002157632376174572}
    postcondition:
      m10: [0.22865227635360208, 0.41475729276760687]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.03691824352717773, std: 0.007055523752204676}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 0.00041644271835637487, std: 0.001072082569980615}
    postcondition:
      m10: [0.019015413845206986, 0.05565395864586123]
  teabag_kettle_distance:
    pre: {mean: 0.2664470458642725, std: 0.0177383378385677}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9717241970399102, bias: 0.07143748893487768, std: 0.011127052250592613}
    postcondition:
      m10: [0.2691296176237731, 0.39157144363821494]
  teabag_hand_distance:
    pre: {mean: 0.3028013283302506, std: 0.02788386982695384}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -0.00040084316962750644, std: 0.0010196443732269232}
    postcondition:
      m10: [0.21661113579704472, 0.3881898345242015]
  cup_kettle_distance:
    pre: {mean: 0.2574124241826624, std: 0.019395895364780407}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.8640613300203391, bias: 0.0927366594335465, std: 0.004710247922187559}
    postcondition:
      m10: [0.26320880596140117, 0.36710475611175386]
  cup_hand_distance:
    pre: {mean: 0.2888098688257564, std: 0.01958526592163596}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -4.524694726060208e-06, std: 0.0001}
    postcondition:
      m10: [0.23038387899029128, 0.34722680927176935]
  kettle_hand_distance:
    pre: {mean: 0.3405210022961941, std: 0.030719795033530246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -0.017281096663134994, std: 0.0018776496591387125}
    postcondition:
      m10: [0.22946185898414223, 0.41701795228197575]
