format: skilligent.affordance/1
name: aff67
action: m09
actions: [m09]
action_prior: [1.0]
cluster:
  pattern: +00-00000-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m09: 7}
  fixed:
    m09: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, kettle_hand_distance]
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
    pre: {mean: 0.4182627062582326, std: 0.024724162596861887}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m09: {weight: 1.0, bias: 0.06146580096022281, std: 0.016630365553126192}
    postcondition:
      m09: [0.35870224212248925, 0.6007547723144215]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_distance:
    pre: {mean: 0.2989067509500627, std: 0.0017112388178434773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m09: {weight: 1.0, bias: -0.062300795892681636, std: 0.0017112388178434773}
    postcondition:
      m09: [0.23144838078070307, 0.24176352933405915]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 0}
  kettle_distance:
    pre: {mean: 0.015377276047387657, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m09: {weight: 1.0, bias: -0.00023277872515353168, std: 0.0011288154745483449}
    postcondition:
      m09: [0.011691214131139174, 0.01859778051332907]
  kettle_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0012484394506866417, 0.9987515605493134]
    postcondition: {m09: 1}
  kettle_weight:
    pre: [0.09090909090909091, 0.7272727272727273, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.0012453300124533003, 0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 1}
  hand_distance:
    pre: {mean: 0.2822194345893669, std: 0.019547215282593636}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m09: {weight: 1.0, bias: -0.04406915867284344, std: 0.011899989467701096}
    postcondition:
      m09: [0.1648557285954203, 0.31144482323762657]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.24853341610999796, std: 0.04170377604468854}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -1.0949382370613523e-05, std: 0.0001}
    postcondition:
      m09: [0.12407953065710269, 0.37296540279815205]
  teabag_kettle_distance:
    pre: {mean: 0.4082208391876895, std: 0.025543566453308932}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.4672237675278869, std: 0.04071161546017646}
    postcondition:
      m09: [0.3457417780065482, 0.5887057570492257]
  teabag_hand_distance:
    pre: {mean: 0.48262469558725657, std: 0.0025741082383479194}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -6.638133665177419e-06, std: 0.0001}
    postcondition:
      m09: [0.4749310501694263, 0.4903050647377564]
  cup_kettle_distance:
    pre: {mean: 0.2840532728654065, std: 0.00040378513614618437}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.22342073599650397, std: 0.00030982196237840863}
    postcondition:
      m09: [0.22240448600336232, 0.22443698598964562]
  cup_hand_distance:
    pre: {mean: 0.27908477441800067, std: 0.03824771923435487}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m09: [0.16495526071343947, 0.3932142881225619]
  kettle_hand_distance:
    pre: {mean: 0.2735346593294599, std: 0.019955553041219574}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.23792694513281548, std: 0.025622788612890617}
    postcondition:
      m09: [0.16146876646430308, 0.3143851238013279]
