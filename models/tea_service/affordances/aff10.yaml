format: skilligent.affordance/1
name: aff10
action: m10
actions: [m06, m10]
action_prior: [0.35714285714285715, 0.6428571428571429]
cluster:
  pattern: +00+00000-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 12
  primitives: {m10: 8, m06: 4}
  fixed:
    m10: [cup_distance, kettle_distance, teabag_cup_distance]
    m06: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance]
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
    pre: {mean: 0.21993787329394865, std: 0.07270754196527031}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m06: {weight: 1.0, bias: 0.031826103639306096, std: 0.002241168301703248}
      m10: {weight: 0.9967794512848265, bias: 0.06675459174769462, std: 0.010530182984342901}
    postcondition:
      m06: [0.14006604834552808, 0.17252736748062145]
      m10: [0.2609448768485615, 0.40618322399381135]
  teabag_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  teabag_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  cup_distance:
    pre: {mean: 0.19832810438019663, std: 0.08506324094923025}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m06: {weight: 1.0, bias: 0.03218297883999747, std: 0.001936690208596171}
      m10: {weight: 0.6801513871387508, bias: 0.13885821513916238, std: 0.008248574611850992}
    postcondition:
      m06: [0.10396352189989735, 0.12989288780626707]
      m10: [0.2686595580840986, 0.35609669507640873]
  cup_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  cup_weight:
    pre: [0.8666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m06:
      - [0.9960159362549802, 0.0019920318725099606, 0.0019920318725099606]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m10:
      - [0.9977827050997783, 0.0011086474501108647, 0.0011086474501108647]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m06: 0, m10: 0}
  kettle_distance:
    pre: {mean: 0.09116585938879769, std: 0.1174952006504333}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m06: {weight: 0.7403905723850576, bias: 0.0668804514595434, std: 0.0019630395728252766}
      m10: {weight: 1.0, bias: 0.0007135476924144757, std: 0.001689712434363246}
    postcondition:
      m06: [0.22969921442690527, 0.27443585742270554]
      m10: [0.006277198827943633, 0.018526671768279213]
  kettle_contact:
    pre: [0.35714285714285715, 0.6428571428571429]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
    postcondition: {m06: 0, m10: 1}
  kettle_weight:
    pre: [0.3125, 0.0625, 0.0625, 0.5625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m10:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.001107419712070875, 0.001107419712070875, 0.001107419712070875, 0.9966777408637875]
    postcondition: {m06: 0, m10: 3}
  hand_distance:
    pre: {mean: 0.3080358252378385, std: 0.06258792332075395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m06: {weight: 0.9701782772316883, bias: -0.0033685048693748235, std: 0.002157632376174572}
      m10: {weight: 1.0, bias: -0.014555226820334444, std: 0.002157632376174572}
    postcondition:
      m06: [0.1490631519631231, 0.29238312490450125]
      m10: [0.24394018374380838, 0.4200769776557905]
  hand_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  hand_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.03918403475683626, std: 0.003465841881504875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -0.00030794302242140303, std: 0.0002877233445053487}
      m10: {weight: 1.0, bias: 6.729255601096301e-08, std: 0.0001}
    postcondition:
      m06: [0.029713740254735686, 0.04929937565512706]
      m10: [0.02791537573446503, 0.049822362143803]
  teabag_kettle_distance:
    pre: {mean: 0.26605288220240003, std: 0.018916020256730746}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -3.808861928476792e-05, std: 0.00010910133692780006}
      m10: {weight: 1.0, bias: 0.06254691616580349, std: 0.010167043181921699}
    postcondition:
      m06: [0.24077905153391962, 0.30147826106443754]
      m10: [0.2450859342580628, 0.40699979976228084]
  teabag_hand_distance:
    pre: {mean: 0.3033910547802162, std: 0.02130672584495034}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -0.0002057715578255015, std: 0.00023750871865208642}
      m10: {weight: 1.0, bias: 8.566943781457281e-08, std: 0.0001}
    postcondition:
      m06: [0.24361568766127278, 0.3608769844645458]
      m10: [0.23395976733039603, 0.37376146072839345]
  cup_kettle_distance:
    pre: {mean: 0.25416065953172373, std: 0.016228265365266354}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 8.586468648597023e-07, std: 0.0001}
      m10: {weight: 0.850939258749982, bias: 0.09102976864792843, std: 0.0075577096169181296}
    postcondition:
      m06: [0.2240104997987763, 0.2925883606437517]
      m10: [0.2534151499957771, 0.357673841944376]
  cup_hand_distance:
    pre: {mean: 0.28050470706597586, std: 0.018417735447836182}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 5.602029593543278e-07, std: 0.0001}
      m10: {weight: 1.0, bias: 1.6788586899157965e-07, std: 0.0001}
    postcondition:
      m06: [0.21181880326256258, 0.3401808113993701]
      m10: [0.22959755819794667, 0.3359176516437118]
  kettle_hand_distance:
    pre: {mean: 0.34666332798108085, std: 0.024905905809439664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 6.893633781868136e-08, std: 0.0001}
      m10: {weight: 0.9943685850902424, bias: -0.016698290104967574, std: 0.0015365856926956194}
    postcondition:
      m06: [0.2802515915984207, 0.39902849336133717]
      m10: [0.24943056234292438, 0.4135789063562282]
