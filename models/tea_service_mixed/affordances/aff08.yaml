format: skilligent.affordance/1
name: aff08
action: m08
actions: [m08]
action_prior: [1.0]
cluster:
  pattern: +00+00000+00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 53
  primitives: {m08: 50, m03: 2, m21: 1}
  fixed:
    m08: [teabag_distance, cup_distance, kettle_distance, hand_distance, cup_kettle_distance, kettle_hand_distance]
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
    pre: {mean: 0.28663752554927213, std: 0.07807671880818026}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m08: {weight: 0.8726479076034924, bias: 0.12015770821779323, std: 0.00812787290967907}
    postcondition:
      m08: [0.1654387684794844, 0.5751439217785319]
  teabag_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_distance:
    pre: {mean: 0.20406125674960013, std: 0.0064198437316258725}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m08: {weight: 0.0, bias: 0.29781349697385834, std: 0.0024660269107425552}
    postcondition:
      m08: [0.28750355796787613, 0.30812343597984054]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_weight:
    pre: [0.9444444444444444, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m08:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m08: 0}
  kettle_distance:
    pre: {mean: 0.015523871349842209, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m08: {weight: 1.0, bias: -3.621422976792788e-05, std: 0.0011288154745483449}
    postcondition:
      m08: [0.011915554981304434, 0.01905975925884413]
  kettle_contact:
    pre: [0.019230769230769232, 0.9807692307692307]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
    postcondition: {m08: 1}
  kettle_weight:
    pre: [0.018518518518518517, 0.9444444444444444, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m08:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.00019596315892612192, 0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m08: 1}
  hand_distance:
    pre: {mean: 0.22247333275720022, std: 0.028940028814599804}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m08: {weight: 0.8011436483751829, bias: 0.08473081341498942, std: 0.008053006577768085}
    postcondition:
      m08: [0.1893649569002704, 0.3365628648722872]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_cup_distance:
    pre: {mean: 0.15306152649729282, std: 0.12377440217783707}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -7.973268280395129e-06, std: 0.0001}
    postcondition:
      m08: [-0.21628896387874796, 0.5223960703367728]
  teabag_kettle_distance:
    pre: {mean: 0.2784481302339899, std: 0.08300626731494852}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 0.854369060193622, bias: 0.1202008919918179, std: 0.008281726171903335}
    postcondition:
      m08: [0.14504446140690352, 0.5711522572581027]
  teabag_hand_distance:
    pre: {mean: 0.34658869330595443, std: 0.09885858283543686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 8.534860344451834e-06, std: 0.0001}
    postcondition:
      m08: [0.05165277451048361, 0.6415416818221142]
  cup_kettle_distance:
    pre: {mean: 0.190800444849551, std: 0.006305074227271556}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 0.0, bias: 0.28289985349662744, std: 0.0030768882317475}
    postcondition:
      m08: [0.273708892765509, 0.29209081422774585]
  cup_hand_distance:
    pre: {mean: 0.2550241595694422, std: 0.03320859104997132}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 2.946781707873214e-06, std: 0.0001}
    postcondition:
      m08: [0.15593342674519434, 0.3541207859571058]
  kettle_hand_distance:
    pre: {mean: 0.21801386802769274, std: 0.029192107700446314}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 0.0, bias: 0.2542156339752313, std: 0.025181366423666373}
    postcondition:
      m08: [0.17907461480855535, 0.3293566531419072]
