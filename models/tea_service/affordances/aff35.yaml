format: skilligent.affordance/1
name: aff35
action: m17
actions: [m12, m16, m17]
action_prior: [0.39285714285714285, 0.21428571428571427, 0.39285714285714285]
cluster:
  pattern: -00-00000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 25
  primitives: {m17: 10, m12: 10, m16: 5}
  fixed:
    m17: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
    m12: [cup_distance, kettle_distance, teabag_cup_distance, cup_kettle_distance]
    m16: [cup_distance, kettle_distance, hand_distance, teabag_cup_distance, cup_kettle_distance, cup_hand_distance,
      kettle_hand_distance]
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
    pre: {mean: 0.2510673576585155, std: 0.042795287946071056}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m12: {weight: 0.7487247192515083, bias: 0.03119400901068335, std: 0.008575739824962837}
      m16: {weight: 0.5283648918000584, bias: 0.09364090496246764, std: 0.003958704793149648}
      m17: {weight: 0.8168429603703771, bias: 0.034316772311207236, std: 0.002241168301703248}
    postcondition:
      m12: [0.11771760213747912, 0.2617111813556597]
      m16: [0.18619930165412732, 0.3146721732365586]
      m17: [0.2243798886350922, 0.28137975877488186]
  teabag_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0, m17: 0}
  teabag_weight:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0, m17: 0}
  cup_distance:
    pre: {mean: 0.2346957078828912, std: 0.04313756405645645}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m12: {weight: 0.0, bias: 0.16795716612239736, std: 0.001936690208596171}
      m16: {weight: 1.0, bias: -0.0500742448001424, std: 0.003636073475989676}
      m17: {weight: 1.0, bias: -0.012143787209898785, std: 0.0028661130624709993}
    postcondition:
      m12: [0.1601215619942146, 0.17579277025058013]
      m16: [0.23539593918257587, 0.26295148708890403]
      m17: [0.23004031579379872, 0.24198142243884943]
  cup_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0, m17: 0}
  cup_weight:
    pre: [0.9285714285714286, 0.03571428571428571, 0.03571428571428571]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m12:
      - [0.9981851179673321, 0.0009074410163339384, 0.0009074410163339384]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m16:
      - [0.9966777408637875, 0.0016611295681063125, 0.0016611295681063125]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m17:
      - [0.9981851179673321, 0.0009074410163339384, 0.0009074410163339384]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m12: 0, m16: 0, m17: 0}
  kettle_distance:
    pre: {mean: 0.015134730495404012, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m12: {weight: 1.0, bias: -0.0017380257154905872, std: 0.001689712434363246}
      m16: {weight: 1.0, bias: -0.00020211679207534256, std: 0.001689712434363246}
      m17: {weight: 1.0, bias: -0.00011766517369448358, std: 0.001689712434363246}
    postcondition:
      m12: [0.0066319945916688055, 0.01927153876766964]
      m16: [0.010265108911968518, 0.020475145244326046]
      m17: [0.010033954170373624, 0.02045253929871521]
  kettle_contact:
    pre: [0.037037037037037035, 0.9629629629629629]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0009082652134423252, 0.9990917347865577]
      m16:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0009082652134423252, 0.9990917347865577]
    postcondition: {m12: 1, m16: 1, m17: 1}
  kettle_weight:
    pre: [0.034482758620689655, 0.5517241379310345, 0.034482758620689655, 0.3793103448275862]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0009066183136899366, 0.0009066183136899366, 0.0009066183136899366, 0.9972801450589303]
      m16:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.0016583747927031512, 0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m17:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.0009066183136899366, 0.9972801450589303, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 3, m16: 1, m17: 1}
  hand_distance:
    pre: {mean: 0.23403564081788453, std: 0.06155349541760659}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m12: {weight: 1.0, bias: -0.002091802097892914, std: 0.002157632376174572}
      m16: {weight: 1.0, bias: -0.005951567386854162, std: 0.002157632376174572}
      m17: {weight: 0.9937459048951119, bias: 0.0047855391914649655, std: 0.002157632376174572}
    postcondition:
      m12: [0.10652550682795707, 0.25873786099333235]
      m16: [0.2189226249309682, 0.23227607399504047]
      m17: [0.10094535012201405, 0.4742463356601732]
  hand_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0, m17: 0}
  hand_weight:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0, m17: 0}
  teabag_cup_distance:
    pre: {mean: 0.03874096325963334, std: 0.0040664877191473586}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -3.50714488642212e-07, std: 0.0001}
      m16: {weight: 1.0, bias: 2.009814541820143e-07, std: 0.0001}
      m17: {weight: 1.0, bias: 9.72139132970895e-08, std: 0.0001}
    postcondition:
      m12: [0.028069649804400812, 0.04999077405079945]
      m16: [0.019551229888325732, 0.05119525013890262]
      m17: [0.030901709495591283, 0.04936913691406449]
  teabag_kettle_distance:
    pre: {mean: 0.23664596889137665, std: 0.04272034185405516}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.7686085090453991, bias: 0.025487267134031665, std: 0.009074741824419653}
      m16: {weight: 0.500776508844882, bias: 0.0960701827574287, std: 0.004469212291895029}
      m17: {weight: 1.0, bias: -0.014401114973873062, std: 0.0037526095512126624}
    postcondition:
      m12: [0.10293392342360703, 0.2514029331197511]
      m16: [0.17663184532966986, 0.29774884518922745]
      m17: [0.2134162182829381, 0.2645184167358147]
  teabag_hand_distance:
    pre: {mean: 0.23243361465066986, std: 0.032759268833507535}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: 2.201095610712689e-06, std: 0.0001}
      m16: {weight: 1.0, bias: -2.1150089576926767e-07, std: 0.0001}
      m17: {weight: 1.0, bias: -2.2228054204764813e-06, std: 0.0001}
    postcondition:
      m12: [0.14913123835372352, 0.32802697225654576]
      m16: [0.12066243486825173, 0.27382755243807405]
      m17: [0.159752624604234, 0.328011989465168]
  cup_kettle_distance:
    pre: {mean: 0.22047750436405905, std: 0.043123427401675185}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.0, bias: 0.15562951050968693, std: 0.0026730842513554326}
      m16: {weight: 0.0, bias: 0.23568352940733056, std: 0.004102323933050571}
      m17: {weight: 0.0, bias: 0.22288039308753832, std: 0.0005608604132689951}
    postcondition:
      m12: [0.14764201668128887, 0.163617004338085]
      m16: [0.22343514523971278, 0.24793191357494834]
      m17: [0.22115443277415164, 0.224606353400925]
  cup_hand_distance:
    pre: {mean: 0.21630726942687015, std: 0.019805531155214058}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -3.904619722189251e-07, std: 0.0001}
      m16: {weight: 1.0, bias: 8.050729694009107e-10, std: 0.0001}
      m17: {weight: 1.0, bias: -8.299824361124308e-09, std: 0.0001}
    postcondition:
      m12: [0.16218032227114998, 0.27849092442781725]
      m16: [0.19680296818565998, 0.1974019437996948]
      m17: [0.1615530562275602, 0.2822087914966259]
  kettle_hand_distance:
    pre: {mean: 0.22749853572812306, std: 0.061003199025129164}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: 0.000763125924583602, std: 0.0026345068573819584}
      m16: {weight: 1.0, bias: 0.00011828338517896886, std: 0.0018944815653762761}
      m17: {weight: 1.0, bias: 0.003702758663331679, std: 0.0009381757473003992}
    postcondition:
      m12: [0.10436175633763767, 0.2576480356057729]
      m16: [0.21636249923478806, 0.22262584401525592]
      m17: [0.09885782652820357, 0.4661809411049888]
