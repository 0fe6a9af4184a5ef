format: skilligent.affordance/1
name: aff08
action: m08
actions: [m08]
action_prior: [1.0]
cluster:
  pattern: -00-00-00+00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 13
  primitives: {m08: 11, m21: 2}
  fixed:
    m08: [kettle_distance, teabag_cup_distance]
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
    pre: {mean: 0.33905711410399986, std: 0.025938816423886995}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m08: {weight: 0.7638092074664602, bias: 0.011931066548632357, std: 0.007037593578292664}
    postcondition:
      m08: [0.20745937279763452, 0.3343526515189128]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_distance:
    pre: {mean: 0.3141294805320707, std: 0.024926529732102222}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m08: {weight: 0.8187148086100758, bias: -0.0016618434662951072, std: 0.007582302303082865}
    postcondition:
      m08: [0.19004575350288244, 0.320995474629721]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m08:
      - [0.9983361064891847, 0.0008319467554076539, 0.0008319467554076539]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m08: 0}
  kettle_distance:
    pre: {mean: 0.136262033028289, std: 0.017413077271738214}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m08: {weight: 0.0, bias: 0.01436880024930792, std: 0.001689712434363246}
    postcondition:
      m08: [0.00925460963622372, 0.01948299086239212]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m08:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m08: 0}
  hand_distance:
    pre: {mean: 0.3296948524118783, std: 0.02670826506832562}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m08: {weight: 1.0, bias: 0.013006808242042327, std: 0.0022920622319743907}
    postcondition:
      m08: [0.25935267560578046, 0.42605064570206075]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_cup_distance:
    pre: {mean: 0.03921856949946359, std: 0.005136137761584314}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -6.77723542648905e-05, std: 0.00021563072147645675}
    postcondition:
      m08: [0.023126259665568288, 0.05517533462482911]
  teabag_kettle_distance:
    pre: {mean: 0.26508726505488117, std: 0.020915633572178995}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -4.791278708093422e-06, std: 0.0001}
    postcondition:
      m08: [0.20263628579420567, 0.32752866175814044]
  teabag_hand_distance:
    pre: {mean: 0.3006739097220452, std: 0.03420607267047015}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 2.7342180696882607e-05, std: 0.0001}
    postcondition:
      m08: [0.19873054994302236, 0.40267195386246174]
  cup_kettle_distance:
    pre: {mean: 0.2512932315775685, std: 0.021735506664471663}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -1.0832273152653036e-06, std: 0.0001}
    postcondition:
      m08: [0.18643509535800534, 0.3161492013425012]
  cup_hand_distance:
    pre: {mean: 0.27783357386748686, std: 0.03158958109960172}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -6.235297094455997e-07, std: 0.0001}
    postcondition:
      m08: [0.18357031901383836, 0.3720955816617165]
  kettle_hand_distance:
    pre: {mean: 0.3465712136796633, std: 0.028222704875536117}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -1.9975602702252102e-07, std: 0.0001}
    postcondition:
      m08: [0.26235522386219773, 0.4307868039850749]
