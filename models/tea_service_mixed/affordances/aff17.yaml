format: skilligent.affordance/1
name: aff17
action: m20
actions: [m20]
action_prior: [1.0]
cluster:
  pattern: +--000000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 50
  primitives: {m20: 50}
  fixed:
    m20: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance]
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
    pre: {mean: 0.012811020598703536, std: 0.0017965043729301921}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m20: {weight: 1.0, bias: 0.08639193217205475, std: 0.036212225542093086}
    postcondition:
      m20: [-0.007650748218265169, 0.20605665375978174]
  teabag_contact:
    pre: [0.019230769230769232, 0.9807692307692307]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.98039600078416, 0.019603999215840034]
    postcondition: {m20: 0}
  teabag_weight:
    pre: [0.019230769230769232, 0.9807692307692307]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.98039600078416, 0.019603999215840034]
    postcondition: {m20: 0}
  cup_distance:
    pre: {mean: 0.08557438093140877, std: 0.005583480207587985}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m20: {weight: 0.9938519932157605, bias: 0.0015580884929292335, std: 0.0017112388178434773}
    postcondition:
      m20: [0.06920809518864639, 0.1040046199109828]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_weight:
    pre: [0.9444444444444444, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m20:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m20: 0}
  kettle_distance:
    pre: {mean: 0.238828090798622, std: 0.03887056917655596}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m20: {weight: 0.9980998582725815, bias: 0.0005431419762328709, std: 0.0011288154745483449}
    postcondition:
      m20: [0.12310056901980793, 0.3547342820878895]
  kettle_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  kettle_weight:
    pre: [0.9444444444444444, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m20:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m20: 0}
  hand_distance:
    pre: {mean: 0.21848322483688015, std: 0.03366606789101877}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m20: {weight: 0.995658012239322, bias: 0.0006873822136334335, std: 0.0017263166711147682}
    postcondition:
      m20: [0.1180661337219741, 0.3183777774027427]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  teabag_cup_distance:
    pre: {mean: 0.07885867906650139, std: 0.005440258356920548}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -0.042372083231885516, std: 0.008229212381916382}
    postcondition:
      m20: [0.01833002314430044, 0.05464316852493129]
  teabag_kettle_distance:
    pre: {mean: 0.22847828515319726, std: 0.039578521663111856}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 0.024443542587714147, std: 0.0120329751606742}
    postcondition:
      m20: [0.13970349910827506, 0.3661401563735478]
  teabag_hand_distance:
    pre: {mean: 0.21959199524035036, std: 0.03360800138434139}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 0.044509053332792196, std: 0.022214838108048408}
    postcondition:
      m20: [0.13083610270386592, 0.39736599444241927]
  cup_kettle_distance:
    pre: {mean: 0.2465656081028781, std: 0.03774404351226579}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 2.917567864484827e-05, std: 0.0001}
    postcondition:
      m20: [0.13392543673739038, 0.3592641308256554]
  cup_hand_distance:
    pre: {mean: 0.25501583242772297, std: 0.03320676849509967}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 2.6456579641607192e-05, std: 0.00013062840749869243}
    postcondition:
      m20: [0.1559350362293771, 0.3541495417853521]
  kettle_hand_distance:
    pre: {mean: 0.32827980622180425, std: 0.05232649010782489}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -5.042931822685226e-09, std: 0.0001}
    postcondition:
      m20: [0.1721401045449433, 0.4844194978128016]
