format: skilligent.affordance/1
name: aff24
action: m29
actions: [m21, m29]
action_prior: [0.10909090909090909, 0.8909090909090909]
cluster:
  pattern: +00+00+00+00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 53
  primitives: {m29: 48, m21: 5}
  fixed:
    m29: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance]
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
    pre: {mean: 0.046077027641614206, std: 0.026291060564693526}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m21: {weight: 1.0, bias: 0.05718762290242778, std: 0.02318606193013619}
      m29: {weight: 1.0, bias: 0.03703020552333953, std: 0.0064058307089415465}
    postcondition:
      m21: [-0.006595269182832042, 0.3222010951229491]
      m29: [0.011271924798994762, 0.14358040352549256]
  teabag_contact:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0}
  teabag_weight:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0}
  cup_distance:
    pre: {mean: 0.0158887569804702, std: 0.02399754898165371}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m21: {weight: 1.0, bias: 0.05724176853748253, std: 0.02408549737295065}
      m29: {weight: 1.0, bias: 0.03949109076831021, std: 0.0017112388178434773}
    postcondition:
      m21: [0.05360180172438557, 0.23795443828860346]
      m29: [0.0335576112429679, 0.06206716873614672]
  cup_contact:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0}
  cup_weight:
    pre: [0.9473684210526315, 0.017543859649122806, 0.017543859649122806, 0.017543859649122806]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m29:
      - [0.9993881297165003, 0.0002039567611666327, 0.0002039567611666327, 0.0002039567611666327]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m21: 0, m29: 0}
  kettle_distance:
    pre: {mean: 0.301813081794775, std: 0.049866165673771994}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m21: {weight: 1.0, bias: 0.028468933887786763, std: 0.016784616222885806}
      m29: {weight: 0.9596297138981149, bias: 0.03318671192786451, std: 0.0019116280575775702}
    postcondition:
      m21: [0.18541688363003778, 0.3102276080088206]
      m29: [0.20439710397919367, 0.4577195153271132]
  kettle_contact:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0}
  kettle_weight:
    pre: [0.9473684210526315, 0.017543859649122806, 0.017543859649122806, 0.017543859649122806]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m29:
      - [0.9993881297165003, 0.0002039567611666327, 0.0002039567611666327, 0.0002039567611666327]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m21: 0, m29: 0}
  hand_distance:
    pre: {mean: 0.08274211005237887, std: 0.04700563078666113}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m21: {weight: 1.0, bias: 0.019983208857241364, std: 0.002137704281245253}
      m29: {weight: 1.0, bias: 0.03938311077536082, std: 0.0017263166711147682}
    postcondition:
      m21: [0.11908755949808213, 0.36643065152634025]
      m29: [0.10067484059926672, 0.11440189551400622]
  hand_contact:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0}
  hand_weight:
    pre: [0.9818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0}
  teabag_cup_distance:
    pre: {mean: 0.03563516741583723, std: 0.009913509198870277}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 5.340310982303448e-05, std: 0.0001509218354738827}
      m29: {weight: 1.0, bias: -9.593131821253353e-05, std: 0.0005994283810719191}
    postcondition:
      m21: [0.022124596130576525, 0.05265617686540041]
      m29: [0.00388722975605732, 0.06683669744495702]
  teabag_kettle_distance:
    pre: {mean: 0.28839045560733956, std: 0.04932591789351551}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 7.709752551693372e-06, std: 0.0001}
      m29: {weight: 1.0, bias: -0.0005460866301961343, std: 0.0033231115682744866}
    postcondition:
      m21: [0.1830475097023307, 0.28181346134555557]
      m29: [0.14969661961881886, 0.43765205163462384]
  teabag_hand_distance:
    pre: {mean: 0.05408254187502023, std: 0.0745485819627369}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -9.782960039084188e-05, std: 0.0001}
      m29: {weight: 1.0, bias: 0.00010290547746517648, std: 0.0013947886576488433}
    postcondition:
      m21: [0.11390300694577565, 0.4250635641056563]
      m29: [-0.032138249771313875, 0.09561360838230831]
  cup_kettle_distance:
    pre: {mean: 0.2989328289757321, std: 0.048522099696071914}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -2.0147102257894733e-06, std: 0.0001}
      m29: {weight: 1.0, bias: -0.0008446250022421317, std: 0.005820737025434348}
    postcondition:
      m21: [0.21151633583919857, 0.24033121551430905]
      m29: [0.17142322181530753, 0.43996298583766236]
  cup_hand_distance:
    pre: {mean: 0.07928739045875638, std: 0.060327920826312845}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -3.3719944800281176e-07, std: 0.0001}
      m29: {weight: 1.0, bias: 0.0002703706663437358, std: 0.0017492230800540713}
    postcondition:
      m21: [0.13776196931318885, 0.3843590874554288]
      m29: [0.05456345907601985, 0.0666825891898053]
  kettle_hand_distance:
    pre: {mean: 0.2879660256175492, std: 0.045907330656906824}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -7.361959486473779e-10, std: 0.0001}
      m29: {weight: 1.0, bias: -5.846988570396006e-10, std: 0.0001}
    postcondition:
      m21: [0.16429307578370816, 0.4172745481873514]
      m29: [0.14842003670464646, 0.4269249743810174]
