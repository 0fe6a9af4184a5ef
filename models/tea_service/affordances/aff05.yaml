format: skilligent.affordance/1
name: aff05
action: m05
actions: [m05]
action_prior: [1.0]
cluster:
  pattern: +--000000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 46
  primitives: {m05: 46}
  fixed:
    m05: [cup_distance, teabag_cup_distance]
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
    pre: {mean: 0.013330038911554624, std: 0.002241168301703248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m05: {weight: 1.0, bias: 0.09465530419369791, std: 0.030971588780530558}
    postcondition:
      m05: [0.01486347096993923, 0.20110721524056585]
  teabag_contact:
    pre: [0.020833333333333332, 0.9791666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9787279302276112, 0.021272069772388855]
    postcondition: {m05: 0}
  teabag_weight:
    pre: [0.020833333333333332, 0.9791666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9787279302276112, 0.021272069772388855]
    postcondition: {m05: 0}
  cup_distance:
    pre: {mean: 0.08674872790028382, std: 0.005390581775221577}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m05: {weight: 1.0, bias: 0.001157895385027651, std: 0.001936690208596171}
    postcondition:
      m05: [0.07026491318076668, 0.10554833338985627]
  cup_contact:
    pre: [0.9791666666666666, 0.020833333333333332]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9997872793022762, 0.00021272069772388855]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  cup_weight:
    pre: [0.9591836734693877, 0.02040816326530612, 0.02040816326530612]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m05:
      - [0.9995746490854956, 0.00021267545725223313, 0.00021267545725223313]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m05: 0}
  kettle_distance:
    pre: {mean: 0.2525043249800695, std: 0.0443317859749274}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m05: {weight: 0.9974681004070156, bias: 0.000696253818505608, std: 0.001689712434363246}
    postcondition:
      m05: [0.12051505097217902, 0.3846074754296837]
  kettle_contact:
    pre: [0.9791666666666666, 0.020833333333333332]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9997872793022762, 0.00021272069772388855]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  kettle_weight:
    pre: [0.94, 0.02, 0.02, 0.02]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.9993621092919415, 0.00021263023601956202, 0.00021263023601956202, 0.00021263023601956202]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 0}
  hand_distance:
    pre: {mean: 0.22050748808982104, std: 0.03227788482692665}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m05: {weight: 0.9960505531296329, bias: 0.0005909984674059318, std: 0.002157632376174572}
    postcondition:
      m05: [0.12407418581676136, 0.3163810220802349]
  hand_contact:
    pre: [0.9791666666666666, 0.020833333333333332]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9997872793022762, 0.00021272069772388855]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  hand_weight:
    pre: [0.9791666666666666, 0.020833333333333332]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9997872793022762, 0.00021272069772388855]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  teabag_cup_distance:
    pre: {mean: 0.08016841716664913, std: 0.005336173179499938}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.0, bias: 0.03736510288322445, std: 0.004924143781838949}
    postcondition:
      m05: [0.022665665833017382, 0.05206453993343152]
  teabag_kettle_distance:
    pre: {mean: 0.2416899710043087, std: 0.04454827529907301}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.9017919696429079, bias: 0.05055955574468935, std: 0.010471345736535343}
    postcondition:
      m05: [0.14463274501549483, 0.3923945164637095]
  teabag_hand_distance:
    pre: {mean: 0.22212122081466235, std: 0.031859418012797236}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 0.048968321886410066, std: 0.019608308633079427}
    postcondition:
      m05: [0.15155412904870577, 0.39062495635343886]
  cup_kettle_distance:
    pre: {mean: 0.260042281537145, std: 0.04308948133103894}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 7.5351887260130175e-06, std: 0.0001}
    postcondition:
      m05: [0.13148488960538193, 0.3886147438463602]
  cup_hand_distance:
    pre: {mean: 0.2582212694183943, std: 0.03167473183028187}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -3.3903676556943907e-06, std: 0.0001}
    postcondition:
      m05: [0.16371718175409156, 0.3527185763473857]
  kettle_hand_distance:
    pre: {mean: 0.35656891773117616, std: 0.034352867704392206}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -9.911254802382221e-09, std: 0.0001}
    postcondition:
      m05: [0.25406141867844956, 0.45907639696139313]
