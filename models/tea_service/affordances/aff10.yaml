format: skilligent.affordance/1
name: aff10
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: 000000-++000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 32
  primitives: {m10: 32}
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
    pre: {mean: 0.2767822095284034, std: 0.04192330622804836}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m10: {weight: 1.0, bias: -0.0014410344772202753, std: 0.002472717351181521}
    postcondition:
      m10: [0.14949893523137925, 0.40118341487098685]
  teabag_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.26683991134577184, std: 0.042798235713954635}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m10: {weight: 1.0, bias: -0.0011090372029800002, std: 0.0015947032180664686}
    postcondition:
      m10: [0.13706902048054515, 0.39439272780503865]
  cup_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.8918918918918919, 0.02702702702702703, 0.02702702702702703, 0.02702702702702703, 0.02702702702702703]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m10:
      - [0.9987893462469736, 0.00030266343825665866, 0.00030266343825665866, 0.00030266343825665866, 0.00030266343825665866]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.01652850823644846, std: 0.004340051528835132}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m10: {weight: 0.02642222750926401, bias: 0.011173990051920542, std: 0.0005476814091904121}
    postcondition:
      m10: [0.009241178748372873, 0.013980241365492578]
  kettle_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.03029385034837928, 0.9697061496516207]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.9166666666666666, 0.027777777777777776, 0.027777777777777776, 0.027777777777777776]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.030275507114744173, 0.060853769300635775, 0.09112927641537995, 0.81774144716924]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 3}
  hand_distance:
    pre: {mean: 0.3534309012131082, std: 0.036184475060491765}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m10: {weight: 0.9907307916597208, bias: 0.004099083799881555, std: 0.0018375466267085713}
    postcondition:
      m10: [0.24710144345943225, 0.46140647725207345]
  hand_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.03767810640584606, std: 0.004778672039402411}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -4.241602841795135e-06, std: 0.0001}
    postcondition:
      m10: [0.023366274844079542, 0.05198145476192898]
  teabag_kettle_distance:
    pre: {mean: 0.27175559739793675, std: 0.0430107503275133}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9892776231670681, bias: 0.002638890800860617, std: 0.0026017317372364446}
    postcondition:
      m10: [0.1442771709587098, 0.39868407359536656]
  teabag_hand_distance:
    pre: {mean: 0.27277132829910444, std: 0.036173359236585385}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -3.1771919739419924e-06, std: 0.0001}
    postcondition:
      m10: [0.16482804032837706, 0.380708261885884]
  cup_kettle_distance:
    pre: {mean: 0.26296590379634804, std: 0.04398180236023436}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9911837037073358, bias: 0.0019349686070691662, std: 0.002735642064610377}
    postcondition:
      m10: [0.13224365784663064, 0.39292131631473004]
  cup_hand_distance:
    pre: {mean: 0.25920389437746955, std: 0.03330792328917302}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9999876923402828, bias: 2.581132225447369e-06, std: 0.0001}
    postcondition:
      m10: [0.1598150198040571, 0.3585915508286741]
  kettle_hand_distance:
    pre: {mean: 0.35749445416274883, std: 0.03608758463829456}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9852359206318716, bias: 0.004537472454298041, std: 0.0018782185994168164}
    postcondition:
      m10: [0.2505115306405281, 0.4629961696037166]
