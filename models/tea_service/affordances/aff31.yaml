format: skilligent.affordance/1
name: aff31
action: m24
actions: [m24]
action_prior: [1.0]
cluster:
  pattern: 0000++000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m24: 27}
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
    pre: {mean: 0.035841912397844906, std: 0.0107327946982561}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m24: {weight: 1.0, bias: -0.00015592927031654963, std: 0.002472717351181521}
    postcondition:
      m24: [0.002695682806312251, 0.06867628344874449]
  teabag_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_weight:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  cup_distance:
    pre: {mean: 0.0014907329771456869, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m24: {weight: 1.0, bias: 0.0003742674111417526, std: 0.0015947032180664686}
    postcondition:
      m24: [-0.004390226144184601, 0.00812022692075948]
  cup_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.03570153516601214, 0.9642984648339878]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1}
  cup_weight:
    pre: [0.875, 0.03125, 0.03125, 0.03125, 0.03125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m24:
      - [0.03566333808844508, 0.0003566333808844508, 0.7849500713266762, 0.0716833095577746, 0.10734664764621968]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m24: 2}
  kettle_distance:
    pre: {mean: 0.22159270756325924, std: 0.013621604500215864}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m24: {weight: 0.9984216526477544, bias: -0.000192324557625641, std: 0.0003984213207681605}
    postcondition:
      m24: [0.18043625254086879, 0.26166501294387967]
  kettle_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  kettle_weight:
    pre: [0.9032258064516129, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.998929718159115, 0.0003567606136282554, 0.0003567606136282554, 0.0003567606136282554]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0}
  hand_distance:
    pre: {mean: 0.25469902784036924, std: 0.03641248188684863}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m24: {weight: 0.9998274753204264, bias: -0.0009650671146554132, std: 0.0018375466267085713}
    postcondition:
      m24: [0.14489026533234836, 0.3624897723827476]
  hand_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  hand_weight:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_cup_distance:
    pre: {mean: 0.03517233568899377, std: 0.009455871675118563}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.00015583497183761658, std: 0.000962665389066961}
    postcondition:
      m24: [0.0057604682657510925, 0.06427253316856121]
  teabag_kettle_distance:
    pre: {mean: 0.23290863349949043, std: 0.0188167169703995}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 0.9449127664543555, bias: 0.012459864626140557, std: 0.00190635036391192}
    postcondition:
      m24: [0.17917743383163534, 0.2858989778428599]
  teabag_hand_distance:
    pre: {mean: 0.27135486199656905, std: 0.039642863571814464}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 0.9935834877343643, bias: 0.0007232511087192947, std: 0.001592666433073753}
    postcondition:
      m24: [0.15270702606863418, 0.3879668965412607]
  cup_kettle_distance:
    pre: {mean: 0.22201603805968623, std: 0.013544225186686687}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 0.9533203232513767, bias: 0.010031701115555456, std: 0.0015401022004954406}
    postcondition:
      m24: [0.1828800374535315, 0.2604881671176794]
  cup_hand_distance:
    pre: {mean: 0.25565991427797274, std: 0.03657855825082397}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.000932690168887973, std: 0.0008951996335665738}
    postcondition:
      m24: [0.14550787188010686, 0.3639465763380627]
  kettle_hand_distance:
    pre: {mean: 0.28773828266784407, std: 0.04554978506323891}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 0.9999999779704879, bias: 5.371283649339513e-09, std: 0.0001}
    postcondition:
      m24: [0.15181986439348794, 0.4236566990072995]
